// The command line: text and JSON reports, and JSON expressions that read back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>
#include <nlohmann/json.hpp>

#include "algebra/trig_form.h"
#include "spec/expression_parser.h"
#include "spec/spec_loader.h"
#include "test_support.h"

using namespace nhgen;
using nlohmann::json;

TEST(Cli, AnalyzeJsonHasTheContractKeysAndReadableExpressions) {
  std::string spec = test::example("four_wheel_car");
  test::CommandResult r = test::run_nhgen("analyze '" + spec + "' --json --samples 100");
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["system"], "four_wheel_car");
  EXPECT_EQ(j["n"], 4);
  EXPECT_EQ(j["order"], 1);
  EXPECT_EQ(j["state"], (std::vector<std::string>{"x", "y", "theta", "phi"}));
  ASSERT_EQ(j["fields"].size(), 2u);
  EXPECT_EQ(j["fields"][0]["name"], "g1");
  const json& L = j["larc"];
  EXPECT_TRUE(L["holds"].get<bool>());
  EXPECT_EQ(L["generic_rank"], 4);
  EXPECT_EQ(L["depth"], 3);
  EXPECT_EQ(L["basis"].size(), 4u);
  for (const char* k : {"determinant", "singular_set", "resolved", "unresolved", "samples"}) EXPECT_TRUE(L.contains(k)) << k;
  for (const char* k : {"seed", "count", "min_singular_value", "rank_deficient"}) EXPECT_TRUE(L["samples"].contains(k)) << k;
  EXPECT_EQ(L["samples"]["count"], 100);
  EXPECT_TRUE(j["constraints"].is_array());
  // every expression parses back with the spec's own names
  Spec sys = load_system(spec);
  NameTable t;
  t.description = "spec names";
  for (size_t i = 0; i < sys.n(); ++i) t.names[sys.state_names[i]] = sys.state[i];
  for (const auto& p : sys.parameters) t.names[p.name] = p.symbol;
  TrigForm trig;
  GiNaC::ex det = parse_expression(L["determinant"].get<std::string>(), t, {"json", 0, 0}, "determinant");
  // det = sec(phi)^4 / l^2
  GiNaC::ex expected = 1 / (GiNaC::pow(GiNaC::cos(sys.state[3]), 4) * GiNaC::pow(sys.parameters[0].symbol, 2));
  EXPECT_TRUE(trig.is_zero(trig.to_sc(det - expected)).zero) << L["determinant"];
  for (const auto& f : j["fields"])
    for (const auto& c : f["components"]) EXPECT_NO_THROW(parse_expression(c.get<std::string>(), t, {"json", 0, 0}, "c"));
  for (const auto& s : L["singular_set"]) EXPECT_NO_THROW(parse_expression(s.get<std::string>(), t, {"json", 0, 0}, "s"));
}

TEST(Cli, ConstraintSpecReportsIntegrability) {
  test::CommandResult r = test::run_nhgen("analyze '" + test::source_path("tests/data/integrable_constraint.yaml") + "' --json --samples 10");
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  ASSERT_EQ(j["constraints"].size(), 1u);
  EXPECT_TRUE(j["constraints"][0]["integrable"].get<bool>());
  EXPECT_FALSE(j["larc"]["holds"].get<bool>());
}

TEST(Cli, TextReportShowsVerdictAndSeed) {
  test::CommandResult r = test::run_nhgen("analyze '" + test::example("hopping_robot") + "' --seed 5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("verdict: LARC holds"), std::string::npos);
  EXPECT_NE(r.out.find("seed 5"), std::string::npos);
  EXPECT_NE(r.out.find("[g2,[g1,g2]]"), std::string::npos);
}

TEST(Cli, ChainedFormJsonHasTheContractKeys) {
  test::CommandResult r = test::run_nhgen("analyze '" + test::example("four_wheel_car") + "' --json --samples 10");
  ASSERT_EQ(r.status, 0) << r.err;
  json c = json::parse(r.out)["chained_form"];
  for (const char* k : {"coordinates", "state_names", "inputs", "inverse_inputs", "chains", "verified", "singular_set",
                        "valid_in_domain", "conditions"})
    EXPECT_TRUE(c.contains(k)) << k;
  EXPECT_TRUE(c["verified"].get<bool>());
  EXPECT_TRUE(c["valid_in_domain"].get<bool>());
  EXPECT_EQ(c["state_names"][0], "z1");
  EXPECT_EQ(c["coordinates"].size(), 4u);
  EXPECT_TRUE(c["conditions"]["murray_sastry"].get<bool>());
  // the chained subcommand prints the same chained form
  test::CommandResult only = test::run_nhgen("chained '" + test::example("four_wheel_car") + "' --json");
  ASSERT_EQ(only.status, 0) << only.err;
  EXPECT_EQ(json::parse(only.out)["chained_form"]["coordinates"], c["coordinates"]);
}

TEST(Cli, FindChainedListsWorkingCandidates) {
  test::CommandResult r = test::run_nhgen("analyze '" + test::example("underwater_vehicle") + "' --find-chained --json --samples 10");
  ASSERT_EQ(r.status, 0) << r.err;
  json c = json::parse(r.out)["chained_candidates"];
  bool found = false;
  for (const auto& k : c)
    if (k["generator"] == "x" && k["chains"] == json({"y", "z", "phi"})) found = k["works"].get<bool>() && k["valid_in_domain"].get<bool>();
  EXPECT_TRUE(found);
}

TEST(Cli, ChainedWithoutChainedFormIsABadInput) {
  test::CommandResult r = test::run_nhgen("chained '" + test::example("hopping_robot") + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("chained_form"), std::string::npos);
}

TEST(Cli, SynthesizeJsonHasTheLaw) {
  auto r = test::run_nhgen("synthesize " + test::example("four_wheel_car") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "sigma-process");
  EXPECT_FALSE(j["thesis_reproduction"].get<bool>());
  for (const char* key : {"gains", "definitions", "internal_states", "latched", "modes", "certificates", "notes"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_EQ(j["modes"].size(), 3u);
  EXPECT_EQ(j["modes"][1]["name"], "sigma");
  EXPECT_EQ(j["modes"][1]["inputs"]["v1"], "-z1");
  ASSERT_FALSE(j["certificates"].empty());
  EXPECT_EQ(j["certificates"][0]["status"], "verified");
  EXPECT_NE(j["certificates"][0]["scope"].get<std::string>().find("sigma phase"), std::string::npos);
  // every gain is reported, defaults marked
  bool k_default = false;
  for (const auto& g : j["gains"])
    if (g["name"] == "k") k_default = g["default"].get<bool>() && g["value"].get<double>() == 1.0;
  EXPECT_TRUE(k_default);
}

TEST(Cli, SynthesizeMethodListSaysWhatAppliesAndWhy) {
  auto r = test::run_nhgen("synthesize " + test::example("ppr_jerk") + " --method list --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["default"], "sigma-process-p");
  std::map<std::string, bool> applies;
  for (const auto& m : j["methods"]) {
    applies[m["name"]] = m["applies"];
    EXPECT_FALSE(m["reason"].get<std::string>().empty()) << m["name"];
    // ls-steering and the first-order chained-form laws (re-centred) steer to a target
    const std::set<std::string> to_target = {"ls-steering", "sigma-process", "puol", "mccloskey-murray"};
    EXPECT_EQ(m["targets"].get<bool>(), to_target.count(m["name"]) == 1) << m["name"];
    EXPECT_EQ(m["tracking"].get<bool>(), m["name"] == "chained-tracking") << m["name"];
    const std::string limits = m["limits"];
    EXPECT_TRUE(limits == "time-scaled" || limits == "planned" || limits == "saturates only") << limits;
  }
  EXPECT_TRUE(applies["sigma-process-p"]);
  EXPECT_FALSE(applies["sigma-process"]);
  EXPECT_FALSE(applies["puol"]);
  // a first-order system with drift and no chained form: nothing applies, said so
  auto none = test::run_nhgen("synthesize " + test::source_path("tests/synthesis_errors/no_controller_block.yaml") +
                              " --method list");
  ASSERT_EQ(none.status, 0);
  EXPECT_NE(none.out.find("no stabilizing method applies"), std::string::npos) << none.out;
}

TEST(Cli, SynthesizeThesisMethodSaysItIsAReproduction) {
  auto r = test::run_nhgen("synthesize " + test::example("hopping_robot") + " --method thesis-extended");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("NOT claimed to stabilize the real plant"), std::string::npos);
}

TEST(Cli, ThesisMethodsKeepTheirOwnSwitchingOnPerturbedSpecs) {
  // a perturbed spec without a controller block gets ISM with super-twisting by
  // default, but only for the working methods: the thesis' laws use sgn
  for (const char* name : {"underwater_vehicle", "underwater_vehicle_case2"}) {
    auto r = test::run_nhgen("synthesize " + test::example(name) + " --method thesis-chain --json");
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["thesis_reproduction"].get<bool>());
    auto d = test::run_nhgen("synthesize " + test::example(name) + " --json");
    ASSERT_EQ(d.status, 0) << d.err;
    EXPECT_EQ(nlohmann::json::parse(d.out)["method"], "sigma-process+ism");
  }
}

// `nhgen name` prints the namespace and include folder nhgen_generate() needs
// (the spec's name; s_<name> where C++ reserves it), and refuses a bad spec
// like every command: file:line:col, exit 2, nothing on stdout.
TEST(Cli, NamePrintsTheNamespaceOfGeneratedCode) {
  test::CommandResult r = test::run_nhgen("name '" + test::example("four_wheel_car") + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "four_wheel_car\n");
  const std::string dir = ::testing::TempDir() + "nhgen_name_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/int.yaml") << "name: int\nstates: [x, y, z]\ninputs: [u1, u2]\n"
                                      "dynamics: {x: u1, y: u2, z: x*u2}\n";
  r = test::run_nhgen("name '" + dir + "/int.yaml'");
  EXPECT_EQ(r.out, "s_int\n");
  r = test::run_nhgen("name '" + test::source_path("tests/spec_errors/bad_name.yaml") + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("bad_name.yaml:2:7: error: name:"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

// --python adds python.cpp (the module named after the system) to the files
// of generate; generating again without it replaces the folder (python.cpp is
// nhgen's own file, not the user's).
TEST(Cli, GeneratePythonAddsTheModuleSource) {
  const std::string out = ::testing::TempDir() + "nhgen_py_" + std::to_string(::getpid());
  test::CommandResult r = test::run_nhgen("generate '" + test::example("four_wheel_car") + "' -o '" + out + "' --python");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out + "/python.cpp");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("PYBIND11_MODULE(four_wheel_car, m)"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + "/c_api.h"));
  r = test::run_nhgen("generate '" + test::example("four_wheel_car") + "' -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/python.cpp"));
  std::filesystem::remove_all(out);
}
