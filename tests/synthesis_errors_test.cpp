// Every synthesis-error class: tests/synthesis_errors/<case>.yaml starts with
// "# expect: LINE:COL: error: KEY: MESSAGE"; `nhgen synthesize` must print
// exactly "<file>:" + that on stderr and exit 2, and `nhgen generate` must
// refuse the same way without creating its output directory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using namespace nhgen;

std::vector<std::string> cases() {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(test::source_path("tests/synthesis_errors")))
    if (e.path().extension() == ".yaml") v.push_back(e.path().stem().string());
  std::sort(v.begin(), v.end());
  return v;
}

class SynthesisErrors : public ::testing::TestWithParam<std::string> {};

TEST_P(SynthesisErrors, ExactMessageStatusTwoAndNoFiles) {
  const std::string path = test::source_path("tests/synthesis_errors/" + GetParam() + ".yaml");
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  ASSERT_EQ(first.rfind(tag, 0), 0u) << path << " has no '# expect:' line";
  const std::string expected = path + ":" + first.substr(tag.size()) + "\n";
  test::CommandResult r = test::run_nhgen("synthesize '" + path + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, expected);
  const fs::path out = fs::temp_directory_path() / ("nhgen_synth_err_" + GetParam() + std::to_string(::getpid()));
  fs::remove_all(out);
  test::CommandResult g = test::run_nhgen("generate '" + path + "' -o '" + out.string() + "'");
  EXPECT_EQ(g.status, 2);
  EXPECT_EQ(g.err, expected);
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(Cases, SynthesisErrors, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param; });

}  // namespace
