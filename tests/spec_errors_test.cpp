// Every spec-error class: tests/spec_errors/<case>.yaml starts with
// "# expect: LINE:COL: error: KEY: MESSAGE"; nhgen must print exactly
// "<file>:" + that on stderr, nothing on stdout, and exit with status 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "spec/spec_loader.h"
#include "transform/chained_form.h"
#include "test_support.h"

using namespace nhgen;

namespace {
std::vector<std::string> cases() {
  std::vector<std::string> v;
  for (const auto& e : std::filesystem::directory_iterator(test::source_path("tests/spec_errors")))
    if (e.path().extension() == ".yaml") v.push_back(e.path().stem().string());
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

class SpecErrors : public ::testing::TestWithParam<std::string> {};

TEST_P(SpecErrors, ExactMessageAndStatusTwo) {
  std::string path = test::source_path("tests/spec_errors/" + GetParam() + ".yaml");
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  ASSERT_EQ(first.rfind(tag, 0), 0u) << path << " has no '# expect:' line";
  std::string expected = path + ":" + first.substr(tag.size());
  test::CommandResult r = test::run_nhgen("analyze '" + path + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, expected + "\n");
  // the library reports the same, as a SpecError: from loading, or (for a
  // chained-form proposal that fails its proof) from building the chained form
  EXPECT_THROW(
      {
        Spec sys = load_system(path);
        if (sys.chained_form) build_chained_form(sys, *sys.chained_form);
      },
      SpecError);
}

INSTANTIATE_TEST_SUITE_P(Cases, SpecErrors, ::testing::ValuesIn(cases()));

TEST(SpecErrorsCli, MissingFileAndBadUsage) {
  test::CommandResult r = test::run_nhgen("analyze /nonexistent/spec.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "/nonexistent/spec.yaml: error: cannot read the spec file\n");
  test::CommandResult usage = test::run_nhgen("analyze");
  EXPECT_EQ(usage.status, 2);
  EXPECT_EQ(usage.err, "nhgen: error: spec is required (see nhgen --help)\n");  // one line, as every refusal
  test::CommandResult dir = test::run_nhgen("analyze /tmp");
  EXPECT_EQ(dir.status, 2);
  EXPECT_EQ(dir.err, "/tmp: error: cannot read the spec file (a directory)\n");
  EXPECT_EQ(test::run_nhgen("frobnicate x").status, 2);
  EXPECT_EQ(test::run_nhgen("analyze " + test::example("four_wheel_car") + " --depth 0").status, 2);
}
