// Where this nhgen's templates and runtime headers are: $NHGEN_HOME (a source
// tree or an install prefix's share/nhgen), else the source tree it was
// built from. Every path nhgen hands to a compiler or a renderer comes from
// here, so nothing else names a folder fixed at build time.
#pragma once
#include <filesystem>
#include <string>

namespace nhgen {

std::string nhgen_home();
std::filesystem::path templates_dir();        // mustache templates of the emitted files
std::filesystem::path runtime_include_dir();  // holds nhgen/*.hpp, what emitted code includes

}  // namespace nhgen
