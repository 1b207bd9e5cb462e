// The sweep's parts on their own, in-process (runtime/simulator): the exact
// sum, the quantile sketch, tallies that merge to the same bits, the sample
// rows, the draws, and the journal that streams samples and resumes them.
// Expectations come from arithmetic done here by hand (exact sums of chosen
// numbers, sorted order statistics, a closed-form decay), never from the code
// under test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "nhgen/simulator.hpp"
#include "nhgen_sim/exact_sum.hpp"
#include "nhgen_sim/quantile_sketch.hpp"
#include "nhgen_sim/sample_rows.hpp"
#include "nhgen_sim/summary.hpp"
#include "nhgen_sim/sweep.hpp"
#include "nhgen_sim/sweep_journal.hpp"
#include "nhgen_sim/tally_wire.hpp"
#include "runtime/test_models.hpp"
#include "runtime/unicycle_model.hpp"

namespace fs = std::filesystem;
using Unicycle = nhgen_gen::unicycle::model;

namespace {

// test_models.hpp's decay with x' = -p x, p the plant's own per-thread value
// (what a generated plant does with a drawn parameter). So a run from x0 ends
// at |x0| e^(-p T), T = t_final = 1 (RK4 at dt = 1e-3: relative error ~1e-14).
struct drawn_decay {
  struct meta : nhgen_test::decay::meta {
    static constexpr const char* system = "drawn_decay";
    static constexpr double dt = 1e-3, t_final = 1.0, success_radius = 1e-9;
  };
  struct plant : nhgen_test::decay::plant {
    static inline thread_local double p = 1.0;
    static void set_draws(const double* v) { p = v[0]; }
    static void rhs(double, const double* x, const double*, double* dx) { dx[0] = -p * x[0]; }
  };
  using transform = nhgen_test::decay::transform;
  using controller = nhgen_test::decay::controller;
};

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("nhgen_sweep_test_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

nhgen::SweepOptions quiet_options(long long samples, std::uint64_t seed) {
  nhgen::SweepOptions o;
  o.samples = samples;
  o.seed = seed;
  o.progress = false;
  o.max_failures = 7;
  return o;
}

}  // namespace

// ---------------------------------------------------------------- exact sums
TEST(ExactSum, IsTheExactSumRoundedOnce) {
  nhgen::ExactSum s;
  for (double v : {1e16, 1.0, -1e16}) s.add(v);
  EXPECT_EQ(s.value(), 1.0);  // left to right in doubles: 0
  nhgen::ExactSum tenth;
  for (int i = 0; i < 10; ++i) tenth.add(0.1);
  // 10 x 0.1000000000000000055511151231257827 = 1.0000000000000000555...: nearest double 1
  EXPECT_EQ(tenth.value(), 1.0);
  nhgen::ExactSum sub;  // subnormals: 3 - 1 = 2 units of 2^-1074
  for (double v : {5e-324, 5e-324, 5e-324, -5e-324}) sub.add(v);
  EXPECT_EQ(sub.value(), 1e-323);
  nhgen::ExactSum big;  // beyond DBL_MAX, then back
  for (double v : {1e308, 1e308, -1e308}) big.add(v);
  EXPECT_EQ(big.value(), 1e308);
  nhgen::ExactSum neg;
  for (double v : {-3.5, 1.25}) neg.add(v);
  EXPECT_EQ(neg.value(), -2.25);
  nhgen::ExactSum zero;
  EXPECT_EQ(zero.value(), 0.0);
  // rounding to nearest: 2^53 + 1 is a tie (to even, 2^53); 2^53 + 1 + 2^-60 is not (up)
  nhgen::ExactSum tie, above;
  for (double v : {9007199254740992.0, 1.0}) tie.add(v), above.add(v);
  above.add(std::ldexp(1.0, -60));
  EXPECT_EQ(tie.value(), 9007199254740992.0);
  EXPECT_EQ(above.value(), 9007199254740994.0);
}

TEST(ExactSum, AnyOrderAndGroupingGiveTheSameBits) {
  std::mt19937_64 g(5);
  std::vector<double> v;
  for (int i = 0; i < 20000; ++i)
    v.push_back(std::ldexp(std::uniform_real_distribution<double>(-1, 1)(g), std::uniform_int_distribution<int>(-80, 80)(g)));
  // integers scaled by 2^-20 have an exact sum a long long holds: the reference
  std::vector<double> q;
  long long exact = 0;
  for (int i = 0; i < 20000; ++i) {
    const long long k = std::uniform_int_distribution<long long>(-(1LL << 40), 1LL << 40)(g);
    exact += k;
    q.push_back(std::ldexp(static_cast<double>(k), -20));
  }
  nhgen::ExactSum a, b, left, right;
  for (double x : v) a.add(x);
  std::shuffle(v.begin(), v.end(), g);
  for (size_t i = 0; i < v.size(); ++i) (i % 3 ? left : right).add(v[i]);
  right.merge(left);
  b = right;
  EXPECT_EQ(a.value(), b.value());
  nhgen::ExactSum qs;
  for (double x : q) qs.add(x);
  EXPECT_EQ(qs.value(), std::ldexp(static_cast<double>(exact), -20));
  // save/load keeps it
  std::int64_t w[nhgen::ExactSum::words];
  a.save(w);
  EXPECT_EQ(nhgen::ExactSum::load(w).value(), a.value());
}

// ---------------------------------------------------------------- quantile sketch
TEST(QuantileSketch, QuantilesAreWithinTheRelativeAccuracyOfTheOrderStatistics) {
  std::mt19937_64 g(11);
  std::vector<double> v;
  nhgen::QuantileSketch k, part1, part2;
  for (int i = 0; i < 50000; ++i) {
    const double x = std::exp(std::uniform_real_distribution<double>(-20, 20)(g)) * (i % 10 == 0 ? -1 : 1);
    v.push_back(x);
    k.add(x);
    (i % 2 ? part1 : part2).add(x);
  }
  for (int z = 0; z < 100; ++z) v.push_back(0.0), k.add(0.0), part1.add(0.0);
  std::sort(v.begin(), v.end());
  for (double q : {0.0, 0.01, 0.05, 0.08, 0.0999, 0.25, 0.5, 0.9, 0.95, 0.99, 1.0}) {
    const double want = v[static_cast<size_t>(std::floor(q * static_cast<double>(v.size() - 1)))];
    const double got = k.quantile(q);
    if (want == 0) EXPECT_EQ(got, 0.0) << q;
    else EXPECT_LE(std::fabs(got - want), nhgen::QuantileSketch::relative_accuracy * std::fabs(want) * (1 + 1e-12)) << q;
  }
  part1.merge(part2);
  for (double q : {0.1, 0.5, 0.95}) EXPECT_EQ(part1.quantile(q), k.quantile(q));
  EXPECT_TRUE(std::isnan(nhgen::QuantileSketch().quantile(0.5)));
}

TEST(Stats, DescribeIsExactWhereItCanBe) {
  const nhgen::Stat s = nhgen::describe({3, 1, 2, 10});
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 10.0);
  EXPECT_EQ(s.mean, 4.0);
  EXPECT_NEAR(s.median, 2.0, 2e-3);  // the lower middle value, within 0.1 %
  EXPECT_EQ(nhgen::describe({7.25}).median, 7.25);  // clamped to what was seen: exact
  EXPECT_TRUE(std::isnan(nhgen::describe({}).median));
}

// ---------------------------------------------------------------- rows and draws
TEST(SampleRows, ReadBackExactly) {
  nhgen::SweepSample o;
  o.final_norm = 0.1 + 0.2;
  o.settling = -1;  // not settled: an empty cell
  o.effort = 1e-300;
  o.max_abs = std::nextafter(1.0, 2.0);
  o.chattering = 123456.789;
  o.near_time = 0;
  o.t_end = 12.5;
  o.steps = 12500;
  o.reason = static_cast<int>(nhgen::EventKind::left_domain);
  const double x0[2] = {-0.3, 1.0 / 3}, d[1] = {2.0 / 7};
  std::string row;
  nhgen::append_sample_row(row, 41, x0, 2, d, 1, o);
  ASSERT_EQ(row.back(), '\n');
  EXPECT_EQ(row.substr(0, row.find(",left_domain")), "41,-0.3,0.3333333333333333,0.2857142857142857");
  long long index = -1;
  nhgen::SweepSample back;
  ASSERT_TRUE(nhgen::parse_sample_row(std::string_view(row).substr(0, row.size() - 1), 2, 1, index, back));
  EXPECT_EQ(index, 41);
  EXPECT_EQ(back.final_norm, o.final_norm);
  EXPECT_EQ(back.settling, -1);
  EXPECT_EQ(back.effort, o.effort);
  EXPECT_EQ(back.max_abs, o.max_abs);
  EXPECT_EQ(back.chattering, o.chattering);
  EXPECT_EQ(back.t_end, 12.5);
  EXPECT_EQ(back.steps, 12500);
  EXPECT_EQ(back.reason, o.reason);
  EXPECT_FALSE(nhgen::parse_sample_row("41,1,2,converged", 2, 1, index, back));         // too few cells
  EXPECT_FALSE(nhgen::parse_sample_row(std::string_view(row).substr(0, 30), 2, 1, index, back));  // torn
}

TEST(SweepDraws, ContinueTheInitialConditionsStreamFromSeedAndIndexAlone) {
  nhgen::SweepSpace sp{{-1, 0}, {1, 2}, {{"p", nhgen::SweepDraw::uniform, 0.5, 1.5}, {"q", nhgen::SweepDraw::normal, 3, 0.5}}};
  double x[2], d[2], xb[2];
  std::vector<double> ps, qs;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    nhgen::sample_point(9, i, sp, x, d);
    nhgen::sample_box(9, i, sp.lo.data(), sp.hi.data(), xb, 2);
    ASSERT_EQ(x[0], xb[0]);  // the initial condition is the box's, as before draws existed
    ASSERT_EQ(x[1], xb[1]);
    ASSERT_TRUE(d[0] >= 0.5 && d[0] < 1.5);
    ps.push_back(d[0]);
    qs.push_back(d[1]);
  }
  auto mean = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); };
  auto sd = [&](const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0;
    for (double e : v) s += (e - m) * (e - m);
    return std::sqrt(s / (v.size() - 1));
  };
  // uniform on [0.5, 1.5): mean 1, sd 1/sqrt(12); normal: mean 3, sd 0.5 (5 standard errors)
  EXPECT_NEAR(mean(ps), 1.0, 5 * 0.2887 / std::sqrt(20000.0));
  EXPECT_NEAR(sd(ps), 0.2887, 0.01);
  EXPECT_NEAR(mean(qs), 3.0, 5 * 0.5 / std::sqrt(20000.0));
  EXPECT_NEAR(sd(qs), 0.5, 0.02);
  double again[2];
  nhgen::sample_point(9, 123, sp, x, d);
  nhgen::sample_point(9, 123, sp, x, again);
  EXPECT_EQ(d[0], again[0]);
  EXPECT_EQ(d[1], again[1]);
}

TEST(SweepDraws, EachSampleRunsOnItsOwnDrawOnEveryThread) {
  const nhgen::CompiledModel m = nhgen::compiled_model<drawn_decay>();
  nhgen::SweepSpace sp{{0.5}, {2.0}, {{"p", nhgen::SweepDraw::uniform, 0.5, 3.0}}};
  nhgen::SweepOptions o = quiet_options(400, 3);
  o.threads = 2;
  o.set_draws = &drawn_decay::plant::set_draws;
  TempDir dir;
  nhgen::SweepJournal j(dir.path / "j", "id\n", m.info, sp, o);
  j.prepare(false);
  j.open_part(0);
  nhgen::run_sweep_chunks(m, sp, o, &j, nullptr);
  ASSERT_TRUE(j.close_part());
  ASSERT_TRUE(j.assemble(dir.path / "s.csv"));
  std::ifstream f(dir.path / "s.csv");
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line, "index,x,p,outcome,settling_time,control_effort,max_abs_input,final_norm,t_end,chattering,"
                  "time_near_singular,steps");
  long long rows = 0;
  while (std::getline(f, line)) {
    long long index = -1;
    nhgen::SweepSample s;
    ASSERT_TRUE(nhgen::parse_sample_row(line, 1, 1, index, s)) << line;
    double x0, p;
    nhgen::sample_point(3, static_cast<std::uint64_t>(index), sp, &x0, &p);
    EXPECT_NEAR(s.final_norm, x0 * std::exp(-p), 1e-12 * x0) << "sample " << index << " p " << p;
    ++rows;
  }
  EXPECT_EQ(rows, 400);
}

// ---------------------------------------------------------------- tallies
TEST(SweepTally, MergesToTheSameBitsInAnyGroupingAndTravelsIntact) {
  std::mt19937_64 g(2);
  std::vector<nhgen::SweepSample> all(3000);
  for (auto& s : all) {
    s.reason = std::uniform_int_distribution<int>(-2, 5)(g);
    if (s.reason == 2) s.reason = -1;  // near_singular does not end a run
    s.final_norm = std::exp(std::uniform_real_distribution<double>(-15, 1)(g));
    s.settling = s.reason == -1 ? std::uniform_real_distribution<double>(0, 20)(g) : -1;
    s.effort = std::uniform_real_distribution<double>(0, 1e3)(g);
    s.max_abs = std::uniform_real_distribution<double>(0, 50)(g);
    s.chattering = std::uniform_real_distribution<double>(0, 5)(g);
    s.near_time = g() % 4 ? 0.0 : 0.25;
    s.t_end = 20;
    s.steps = 20000;
  }
  nhgen::SweepTally whole;
  whole.max_failures = 9;
  for (size_t i = 0; i < all.size(); ++i) whole.add(static_cast<long long>(i), all[i]);
  // three parts, interleaved, added in reverse, merged in another order
  std::vector<nhgen::SweepTally> parts(3);
  for (auto& p : parts) p.max_failures = 9;
  for (size_t i = all.size(); i-- > 0;) parts[i % 3].add(static_cast<long long>(i), all[i]);
  nhgen::SweepTally merged = parts[2];
  merged.merge(nhgen::unpack_tally(nhgen::pack_tally(parts[0])));
  merged.merge(parts[1]);
  EXPECT_EQ(nhgen::pack_tally(merged), nhgen::pack_tally(whole));
  long long failures = 0, converged = 0;
  for (const auto& s : all) failures += s.reason != -1, converged += s.reason == -1;
  EXPECT_EQ(whole.failures_total, failures);
  EXPECT_EQ(whole.outcomes.converged, converged);
  ASSERT_EQ(whole.failures.size(), 9u);
  size_t listed = 0;  // the lowest nine indices that failed, in order, with their outcome
  for (size_t i = 0; i < all.size() && listed < 9; ++i)
    if (all[i].reason != -1) {
      EXPECT_EQ(whole.failures[listed].index, static_cast<long long>(i));
      EXPECT_EQ(whole.failures[listed].reason, all[i].reason);
      EXPECT_EQ(whole.failures[listed].final_norm, all[i].final_norm);
      ++listed;
    }
  EXPECT_EQ(listed, 9u);
  EXPECT_THROW(nhgen::unpack_tally(std::vector<char>(10, 0)), std::runtime_error);
}

// ---------------------------------------------------------------- the journal
namespace {
struct JournalRun {
  std::string csv, json;
  long long ran = 0;
};

// a sweep of the unicycle into a journal at dir (resume or not), ranks x threads
JournalRun journal_sweep(const fs::path& dir, bool resume, int ranks, int threads) {
  const nhgen::CompiledModel m = nhgen::compiled_model<Unicycle>();
  const nhgen::SweepSpace sp{{-1, -1, -0.5}, {1, 1, 1.5}, {}};
  nhgen::SweepOptions o = quiet_options(300, 2024);
  o.threads = threads;
  o.ranks = ranks;
  nhgen::SweepJournal j(dir / "journal", "unicycle 300 2024\n", m.info, sp, o);
  nhgen::SweepTally total = j.prepare(resume);
  JournalRun r;
  for (int rank = 0; rank < ranks; ++rank) {  // the ranks one after another, each its own part
    nhgen::SweepOptions ro = o;
    ro.rank = rank;
    nhgen::SweepJournal part(dir / "journal", "unicycle 300 2024\n", m.info, sp, ro);
    part.set_finished_chunks(j.finished_chunks());
    part.open_part(rank);
    const nhgen::SweepTally t = nhgen::run_sweep_chunks(m, sp, ro, &part, nullptr);
    EXPECT_TRUE(part.close_part());
    r.ran += t.samples;
    total.merge(t);
  }
  EXPECT_TRUE(j.assemble(dir / "sweep_samples.csv"));
  r.csv = read(dir / "sweep_samples.csv");
  r.json = nhgen::sweep_summary_json(nhgen::summary_info(m.info, o.sim), nhgen::sweep_result(total, sp, o));
  return r;
}
}  // namespace

TEST(SweepJournal, AnyLayoutWritesTheSameFiles) {
  TempDir a, b, c;
  const JournalRun one = journal_sweep(a.path, false, 1, 1);
  const JournalRun two_threads = journal_sweep(b.path, false, 1, 2);
  const JournalRun three_ranks = journal_sweep(c.path, false, 3, 2);
  EXPECT_EQ(one.ran, 300);
  EXPECT_EQ(three_ranks.ran, 300);
  EXPECT_EQ(one.csv, two_threads.csv);
  EXPECT_EQ(one.csv, three_ranks.csv);
  EXPECT_EQ(one.json, two_threads.json);
  EXPECT_EQ(one.json, three_ranks.json);
  // one row per sample, in index order
  std::istringstream rows(one.csv);
  std::string line;
  std::getline(rows, line);
  for (long long i = 0; std::getline(rows, line); ++i) ASSERT_EQ(line.substr(0, line.find(',')), std::to_string(i));
}

TEST(SweepJournal, AnInterruptedSweepResumesWithoutRerunningFinishedChunks) {
  TempDir full, cut;
  const JournalRun whole = journal_sweep(full.path, false, 1, 2);
  // The same sweep killed part-way: its journal keeps the first records of a
  // part, and the last one torn mid-line (no closing #chunk line).
  const nhgen::CompiledModel m = nhgen::compiled_model<Unicycle>();
  const nhgen::SweepSpace sp{{-1, -1, -0.5}, {1, 1, 1.5}, {}};
  nhgen::SweepOptions o = quiet_options(300, 2024);
  o.threads = 1;
  {
    nhgen::SweepJournal j(cut.path / "journal", "unicycle 300 2024\n", m.info, sp, o);
    j.prepare(false);
    j.open_part(0);
    nhgen::run_sweep_chunks(m, sp, o, &j, nullptr);
    ASSERT_TRUE(j.close_part());
  }
  fs::path part;
  for (const auto& e : fs::directory_iterator(cut.path / "journal"))
    if (e.path().filename().string().rfind("part-", 0) == 0) part = e.path();
  std::string text = read(part);
  // chunk size 8 at 300 samples: keep 15 whole records (120 samples), then half a row
  size_t at = 0;
  for (int k = 0; k < 15; ++k) at = text.find("#chunk ", at) + 1;
  at = text.find('\n', at) + 1;
  const std::string torn = text.substr(0, at) + text.substr(at, 25);
  std::ofstream(part, std::ios::binary | std::ios::trunc) << torn;
  // a wrong identity is refused, and says so
  {
    nhgen::SweepJournal other(cut.path / "journal", "another sweep\n", m.info, sp, o);
    try {
      other.prepare(true);
      ADD_FAILURE() << "resumed another sweep's journal";
    } catch (const nhgen::JournalError& e) {
      EXPECT_TRUE(e.mismatch);
      EXPECT_NE(std::string(e.what()).find("another sweep"), std::string::npos);
    }
  }
  const JournalRun resumed = journal_sweep(cut.path, true, 1, 2);
  EXPECT_EQ(resumed.ran, 300 - 120);
  EXPECT_EQ(resumed.csv, whole.csv);
  EXPECT_EQ(resumed.json, whole.json);
}

// --journal may name any folder: one that holds anything but a journal is
// refused (nothing in it removed), and a finished sweep removes only its own files.
TEST(SweepJournal, AFolderThatIsNotAJournalIsLeftAlone) {
  TempDir d;
  const nhgen::CompiledModel m = nhgen::compiled_model<Unicycle>();
  const nhgen::SweepSpace sp{{-1, -1, -0.5}, {1, 1, 1.5}, {}};
  const nhgen::SweepOptions o = quiet_options(4, 1);
  std::ofstream(d.path / "thesis.tex") << "keep me\n";
  nhgen::SweepJournal j(d.path, "id\n", m.info, sp, o);
  try {
    j.prepare(false);
    ADD_FAILURE() << "a folder with a user's file was taken as a journal";
  } catch (const nhgen::JournalError& e) {
    EXPECT_TRUE(e.mismatch);
    EXPECT_NE(std::string(e.what()).find("thesis.tex"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(d.path / "thesis.tex"), "keep me\n");
  // an empty folder of the user's: used, and left (empty) after the sweep
  const fs::path mine = d.path / "mine";
  fs::create_directories(mine / "sub");
  nhgen::SweepJournal k(mine / "sub", "id\n", m.info, sp, o);
  k.prepare(false);
  k.open_part(0);
  nhgen::run_sweep_chunks(m, sp, o, &k, nullptr);
  ASSERT_TRUE(k.close_part());
  ASSERT_TRUE(k.assemble(d.path / "s.csv"));
  k.remove();
  EXPECT_FALSE(fs::exists(mine / "sub"));
  EXPECT_TRUE(fs::exists(mine));
}
