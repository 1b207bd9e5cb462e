// Symbolic work is bounded: a spec whose brackets grow without bound ends with
// exit status 4 and one line naming the step and the limit, never a hang.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "algebra/work_limits.h"
#include "test_support.h"

using namespace nhgen;
namespace fs = std::filesystem;

std::string fmt_name(const std::string& tag);

namespace {

// The unicycle with the y field replaced by `y_rhs`.
std::string write_spec(const std::string& tag, const std::string& y_rhs) {
  fs::path p = fs::temp_directory_path() / fmt_name(tag);
  std::ofstream(p) << "name: unicycle\nstates: [x, y, theta]\ninputs: [v, w]\ndynamics:\n"
                      "  x: cos(theta)*v\n  y: " << y_rhs << "\n  theta: w\n";
  return p.string();
}

}  // namespace

std::string fmt_name(const std::string& tag) { return "nhgen_work_" + tag + std::to_string(::getpid()) + ".yaml"; }

TEST(WorkLimits, CountsNodesOfATree) {
  GiNaC::symbol x("x"), y("y"), z("z");
  // (x + y) * z is mul(add(x, y), z): 5 nodes, counted by hand
  EXPECT_EQ(expression_nodes((x + y) * z, 100), 5u);
  EXPECT_EQ(expression_nodes((x + y) * z, 3), 4u);  // stops one past the cap
  EXPECT_EQ(expression_nodes(x, 100), 1u);
}

TEST(WorkLimits, TimeLimitEndsNestedFunctionsWithStatusFour) {
  std::string nested = "theta";
  for (int i = 0; i < 25; ++i) nested = "sin(" + nested + ")";  // its determinant alone takes minutes
  std::string spec = write_spec("time", nested + "*v");
  auto t0 = std::chrono::steady_clock::now();
  test::CommandResult r = test::run_nhgen("--time-limit 2 analyze '" + spec + "'");
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, kExitWorkLimit) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("nhgen: error: work limit: the LARC check", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("past the time limit of 2 s (raise it with --time-limit)\n"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // the watchdog's backstop is 1.1 * limit + 5 s
  EXPECT_LT(seconds, 2 * 1.1 + 5 + 3);
  fs::remove(spec);
}

TEST(WorkLimits, SizeLimitNamesTheStep) {
  std::string spec = write_spec("size", "sin(theta)*v");
  test::CommandResult ok = test::run_nhgen("analyze '" + spec + "'");
  EXPECT_EQ(ok.status, 0) << ok.err;
  // a field of 400 terms has well over 1000 nodes: its normal form must stop at the cap
  std::string big = "v*(";
  for (int i = 0; i < 400; ++i) big += (i ? "+" : "") + std::string("theta^") + std::to_string(i + 1) + "*x";
  big += ")";
  std::string spec2 = write_spec("size2", big);
  test::CommandResult r = test::run_nhgen("analyze '" + spec2 + "' --max-nodes 1000");
  EXPECT_EQ(r.status, kExitWorkLimit) << r.err;
  EXPECT_NE(r.err.find("work limit: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("an expression of more than 1000 nodes (raise it with --max-nodes)"), std::string::npos)
      << r.err;
  fs::remove(spec);
  fs::remove(spec2);
}
