# nhgen_generate(<target> SPEC <file> [METHOD <method>] [OUTPUT_DIR <dir>] [PYTHON])
#
# Runs `nhgen generate` at build time (again whenever the spec or the nhgen
# command changes) and defines <target>, a static library whose include
# directory provides <name>/controller.hpp, plant.hpp, transform.hpp, meta.hpp,
# model.hpp and c_api.h (namespace nhgen_gen::<name>; <name> is the system's
# name, `nhgen name SPEC`), with the C ABI compiled in and nhgen::runtime
# linked. PYTHON also builds the pybind11 module <name> as <target>_python
# (needs pybind11, Boost and a Python with its headers; the module lands in
# <dir>/python). The default <dir> is ${CMAKE_CURRENT_BINARY_DIR}/<target>.
#
# A spec nhgen cannot read stops the configure step with nhgen's message
# (file:line:col); one it can read but not control stops the build with it.
# The generated files are the user's product (MIT), docs/packaging.md.
function(nhgen_generate target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "PYTHON" "SPEC;METHOD;OUTPUT_DIR" "")
  if(ARG_UNPARSED_ARGUMENTS OR ARG_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "nhgen_generate(${target}): unexpected arguments '${ARG_UNPARSED_ARGUMENTS}"
                        "${ARG_KEYWORDS_MISSING_VALUES}' (expected SPEC <file> [METHOD <m>] [OUTPUT_DIR <dir>] [PYTHON])")
  endif()
  if(NOT ARG_SPEC)
    message(FATAL_ERROR "nhgen_generate(${target}): SPEC <file> is required")
  endif()
  get_filename_component(spec "${ARG_SPEC}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${spec}")
    message(FATAL_ERROR "nhgen_generate(${target}): spec '${spec}' does not exist")
  endif()
  if(ARG_OUTPUT_DIR)
    get_filename_component(out "${ARG_OUTPUT_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  else()
    set(out "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  endif()

  # The system's name fixes the generated paths, so it is read now; the
  # configure step runs again when the spec changes.
  get_target_property(nhgen_exe nhgen::nhgen LOCATION)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${spec}")
  execute_process(COMMAND "${nhgen_exe}" name "${spec}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE name ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    # indented lines are shown as they are (CMake wraps the others)
    string(STRIP "${err}" err)
    string(REPLACE "\n" "\n  " err "${err}")
    message(FATAL_ERROR "nhgen_generate(${target}): nhgen refused ${ARG_SPEC}:\n  ${err}")
  endif()

  set(dir "${out}/${name}")
  set(files controller.hpp plant.hpp transform.hpp meta.hpp model.hpp c_api.h c_api.cpp)
  set(args generate "${spec}" -o "${dir}")
  if(ARG_METHOD)
    list(APPEND args --method "${ARG_METHOD}")
  endif()
  if(ARG_PYTHON)
    list(APPEND args --python)
    list(APPEND files python.cpp)
  endif()
  list(TRANSFORM files PREPEND "${dir}/" OUTPUT_VARIABLE outputs)
  file(MAKE_DIRECTORY "${out}")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND nhgen::nhgen ${args}
    DEPENDS "${spec}" "$<TARGET_FILE:nhgen::nhgen>"
    COMMENT "nhgen: generating ${name} from ${ARG_SPEC}"
    VERBATIM)

  set(library_sources ${outputs})
  list(FILTER library_sources EXCLUDE REGEX "/python\\.cpp$")
  add_library(${target} STATIC ${library_sources})
  target_include_directories(${target} PUBLIC "${out}")
  target_link_libraries(${target} PUBLIC nhgen::runtime)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE CXX)

  if(ARG_PYTHON)
    if(NOT DEFINED PYBIND11_FINDPYTHON)
      set(PYBIND11_FINDPYTHON ON)
    endif()
    find_package(pybind11 CONFIG REQUIRED)
    if(POLICY CMP0167)
      cmake_policy(SET CMP0167 NEW)
    endif()
    find_package(Boost REQUIRED)  # headers only: Boost.Odeint (simulate(integrator='adaptive'))
    pybind11_add_module(${target}_python "${dir}/python.cpp")
    add_dependencies(${target}_python ${target})  # python.cpp is generated with the library's files
    set_target_properties(${target}_python PROPERTIES OUTPUT_NAME "${name}" LIBRARY_OUTPUT_DIRECTORY "${out}/python")
    target_link_libraries(${target}_python PRIVATE ${target} Boost::headers)
  endif()
endfunction()
