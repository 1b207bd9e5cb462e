# The generator links GiNaC and is GPL-2.0-or-later (see LICENSE).
add_library(nhgen_core STATIC
  cli/pipeline.cpp
  cli/sim_commands.cpp
  cli/child_process.cpp
  cli/run_plots.cpp
  spec/spec_error.cpp
  spec/expression_parser.cpp
  spec/spec_loader.cpp
  algebra/work_limits.cpp
  algebra/trig_form.cpp
  algebra/lie.cpp
  algebra/hall_basis.cpp
  algebra/exact_rank.cpp
  algebra/structural_order.cpp
  algebra/expr_printer.cpp
  algebra/readable.cpp
  algebra/trig_factor.cpp
  algebra/determinant.cpp
  numeric/compiled_expr.cpp
  numeric/interval.cpp
  analysis/larc.cpp
  analysis/singular_set.cpp
  analysis/constraints.cpp
  analysis/report_text.cpp
  analysis/report_json.cpp
  transform/chained_form.cpp
  synthesis/control_law.cpp
  synthesis/nonsmooth.cpp
  synthesis/gains.cpp
  synthesis/chained_frame.cpp
  synthesis/certificate.cpp
  synthesis/linear_design.cpp
  synthesis/method.cpp
  synthesis/sigma_process.cpp
  synthesis/sigma_process_order_p.cpp
  synthesis/mccloskey_murray.cpp
  synthesis/puol.cpp
  synthesis/ism.cpp
  synthesis/thesis_extended.cpp
  synthesis/thesis_chain.cpp
  synthesis/law_report.cpp
  numeric/plant_model.cpp
  numeric/law_simulator.cpp
  emit/straightline.cpp
  emit/cpp_printer.cpp
  emit/template_renderer.cpp
  emit/units.cpp
)
target_include_directories(nhgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(nhgen_core PUBLIC NHGEN_VERSION="${PROJECT_VERSION}" NHGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(nhgen_core PRIVATE -Wall -Wextra)
target_link_libraries(nhgen_core PUBLIC PkgConfig::GINAC Eigen3::Eigen fmt::fmt yaml-cpp nlohmann_json::nlohmann_json)

add_executable(nhgen cli/main.cpp)
target_link_libraries(nhgen PRIVATE nhgen_core CLI11::CLI11)
target_compile_options(nhgen PRIVATE -Wall -Wextra)
set_target_properties(nhgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
