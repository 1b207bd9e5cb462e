// generated/ is what the emitter makes of the examples today: regenerating
// changes nothing, and the same spec always gives byte-identical files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <map>
#include <unistd.h>

#include "test_support.h"

namespace nhgen {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The files `nhgen generate` writes for an example, as generated/ has them
// (whatever flags nhgen was built with, in whatever address layout it runs:
// emission is deterministic per spec), in address layout `layout`.
std::map<std::string, std::string> emit(const std::string& name, const std::string& tag, int layout = 0) {
  const fs::path dir = fs::temp_directory_path() / ("nhgen_regen_" + tag + "_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto r = test::run_nhgen_in_layout(layout, "generate " + test::example(name) + " -o " + dir.string() +
                                                 " --runtime-dir ../../runtime");
  EXPECT_EQ(r.status, 0) << r.err;
  std::map<std::string, std::string> files;
  for (const auto& f : fs::directory_iterator(dir)) files[f.path().filename().string()] = read(f.path());
  fs::remove_all(dir);
  return files;
}

TEST(GeneratedFiles, UpToDate) {
  int folders = 0;
  for (const auto& entry : fs::directory_iterator(test::source_path("generated"))) {
    if (!entry.is_directory()) continue;
    const std::string name = entry.path().filename().string();
    ++folders;
    std::set<std::string> expected;
    for (const auto& [file, text] : emit(name, "a")) {
      expected.insert(file);
      EXPECT_EQ(read(entry.path() / file), text) << "generated/" << name << "/" << file
                                                 << " is stale: run bench/regenerate.sh";
    }
    for (const auto& f : fs::directory_iterator(entry.path()))
      EXPECT_TRUE(expected.count(f.path().filename().string())) << "unexpected file " << f.path();
  }
  EXPECT_GE(folders, 6);
}

// Separate processes whose address layouts differ (GiNaC's term order follows
// addresses; test::run_nhgen_in_layout moves libginac even where address
// randomization is off): the same bytes.
TEST(GeneratedFiles, Deterministic) {
  auto a = emit("ppr_planar", "a");
  EXPECT_EQ(a.size(), 9u);  // meta, plant, transform, controller, model, c_api.h, c_api.cpp, main.cpp, CMakeLists.txt
  for (int layout = 1; layout < test::kLayouts; ++layout)
    EXPECT_EQ(a, emit("ppr_planar", "b" + std::to_string(layout), layout)) << "address layout " << layout;
}

}  // namespace
}  // namespace nhgen
