// Determinism by construction: the same spec gives byte-identical emitted
// files, JSON and text in separate processes whose address layouts differ
// (environment sizes, preloaded libraries; see test::run_nhgen_in_layout).
// GiNaC orders terms, and picks the signs of sum factors, by hashes of
// addresses; nhgen orders and signs by structural keys
// (generator/algebra/structural_order.h), so nothing may change.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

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

// Every byte one layout's process writes: the files of `generate`, and
// stdout/stderr of analyze (text and JSON) and synthesize (the default law and
// the thesis' two, whose certificates evaluate residuals at the reset).
std::map<std::string, std::string> outputs(const std::string& spec, int layout) {
  std::map<std::string, std::string> out;
  const fs::path dir =
      fs::temp_directory_path() / ("nhgen_det_" + spec + "_" + std::to_string(layout) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto g = test::run_nhgen_in_layout(layout, "generate " + test::example(spec) + " -o " + dir.string() +
                                                 " --runtime-dir ../../runtime");
  EXPECT_EQ(g.status, 0) << g.err;
  if (fs::exists(dir))
    for (const auto& f : fs::directory_iterator(dir)) out["generate/" + f.path().filename().string()] = read(f.path());
  fs::remove_all(dir);
  for (const std::string& cmd : {"analyze --json", "analyze", "synthesize", "synthesize --method thesis-chain",
                                 "synthesize --method thesis-extended"}) {
    auto r = test::run_nhgen_in_layout(layout, cmd.substr(0, cmd.find(' ')) + " " + test::example(spec) +
                                                   (cmd.find(' ') == std::string::npos ? "" : cmd.substr(cmd.find(' '))));
    out[cmd + " (stdout)"] = r.out;
    out[cmd + " (stderr)"] = r.err;
    out[cmd + " (status)"] = std::to_string(r.status);
  }
  return out;
}

class Determinism : public ::testing::TestWithParam<std::string> {};

TEST_P(Determinism, SameBytesInEveryAddressLayout) {
  const auto first = outputs(GetParam(), 0);
  EXPECT_GE(first.size(), 7u + 9u);
  for (int layout = 1; layout < test::kLayouts; ++layout) {
    const auto other = outputs(GetParam(), layout);
    ASSERT_EQ(first.size(), other.size()) << "address layout " << layout;
    for (const auto& [what, bytes] : first) {
      auto it = other.find(what);
      ASSERT_NE(it, other.end()) << what << " missing in address layout " << layout;
      EXPECT_TRUE(bytes == it->second) << what << " differs in address layout " << layout;
    }
  }
}

// The examples whose output differed most before the structural order (all
// kinds of emitted units: plant, transform, controller with sliding modes and
// latches; angle sums, poles, solved singular factors).
INSTANTIATE_TEST_SUITE_P(Examples, Determinism,
                         ::testing::Values("ppr_planar", "ppr_jerk", "fire_truck", "underwater_vehicle_case2",
                                           "manipulator_3dof", "four_wheel_car"));

}  // namespace
}  // namespace nhgen
