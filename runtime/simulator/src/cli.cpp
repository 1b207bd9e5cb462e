// nhgen simulator: the command line of a generated standalone simulator (sim_main, nhgen/simulator.hpp).
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
//
//   sim run   --out DIR [--integrator rk4|adaptive] [--log-stride K] [--threads T] [--substeps S]
//             [--abs-tol A] [--rel-tol R] [--t-final T]
//       every compiled-in initial condition: DIR/run_<k>.csv (k = 0, 1, ...) and DIR/summary.json,
//       the runs on T threads (default: one per hardware thread), reported in order;
//       the CSV logs every K-th period (default: 1, or more to stay within max_csv_rows rows, csv.hpp)
//   sim sweep --out DIR [--samples N] [--seed S] [--threads T] [--max-failures M] [--no-progress]
//             [--resume] [--journal J] [--keep-journal] [--lanes L] [--no-lanes] [--integrator ...] [--substeps S]
//             [--abs-tol A] [--rel-tol R] [--t-final T]
//       Monte Carlo over the compiled-in box and draws: DIR/sweep.json, DIR/sweep_samples.csv (one
//       row per sample, streamed to the journal J, default DIR/sweep.journal, as chunks finish),
//       success rate and CI on stdout. --resume goes on from the journal of an interrupted sweep;
//       --keep-journal leaves a finished sweep's journal (a resume then runs nothing again).
//       RK4 samples run side by side in SIMD lanes when the simulator has a lane kernel for this
//       CPU (nhgen/simulate_lanes.hpp: AVX-512 8, AVX2 4; --lanes avx512|avx2 picks one, an error
//       where this simulator or CPU has not got it); --no-lanes (--lanes off) runs them one at a time.
//       Linked with nhgen_simulator_mpi and started by mpirun or srun, the ranks share the
//       samples (rank 0 deals the chunks as the ranks ask), each with T threads; DIR must be on a file
//       system every rank sees.
//   sim bench [--repeat R] [--integrator ...] [--substeps S] [--abs-tol A] [--rel-tol R] [--t-final T]
//       the compiled-in initial conditions R times, no logging: controller steps per second
// Exit status: 0 done (whatever the runs' outcome), 1 an output could not be
// written, 2 bad command line, 3 internal error (compiled-in data inconsistent).
// Hand-parsed on purpose: the simulator depends on nothing but the standard library.
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "nhgen/options.hpp"
#include "nhgen/simulator.hpp"
#include "nhgen_sim/atomic_file.hpp"
#include "nhgen_sim/csv.hpp"
#include "nhgen_sim/process_group.hpp"
#include "nhgen_sim/sample_rows.hpp"
#include "nhgen_sim/summary.hpp"
#include "nhgen_sim/sweep.hpp"
#include "nhgen_sim/sweep_journal.hpp"
#include "nhgen_sim/tally_wire.hpp"

namespace nhgen {

namespace cli {
namespace {

constexpr int exit_ok = 0, exit_io = 1, exit_usage = 2, exit_internal = 3;

const char* usage_text() {
  return "usage: sim run   --out DIR [--integrator rk4|adaptive] [--log-stride K] [--threads T]\n"
         "                 [--substeps S] [--abs-tol A] [--rel-tol R] [--t-final T]\n"
         "       sim sweep --out DIR [--samples N] [--seed S] [--threads T] [--max-failures M]\n"
         "                 [--no-progress] [--resume] [--journal J] [--keep-journal]\n"
         "                 [--lanes auto|avx512|avx2|off] [--no-lanes]\n"
         "                 [--integrator rk4|adaptive]\n"
         "                 [--substeps S] [--abs-tol A] [--rel-tol R] [--t-final T]\n"
         "       sim bench [--repeat R] [--integrator rk4|adaptive] [--substeps S]\n"
         "                 [--abs-tol A] [--rel-tol R] [--t-final T]\n"
         "       sim --help\n";
}

struct UsageError {
  std::string message;
};

// Strict number parsing: the whole string, nothing else.
double parse_double(std::string_view opt, const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(d))
    throw UsageError{std::string(opt) + " expects a number, got '" + v + "'"};
  return d;
}
long long parse_int(std::string_view opt, const std::string& v, long long min) {
  char* end = nullptr;
  errno = 0;
  const long long i = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno == ERANGE || i < min)
    throw UsageError{std::string(opt) + " expects an integer >= " + std::to_string(min) + ", got '" + v + "'"};
  return i;
}
std::uint64_t parse_u64(std::string_view opt, const std::string& v) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long i = std::strtoull(v.c_str(), &end, 10);
  if (v.empty() || v[0] == '-' || v[0] == '+' || *end != '\0' || errno == ERANGE)
    throw UsageError{std::string(opt) + " expects an unsigned integer, got '" + v + "'"};
  return static_cast<std::uint64_t>(i);
}

struct Args {
  std::string command;
  std::string out;
  SimOptions sim;
  long long samples = -1;
  std::uint64_t seed = 0;
  bool seed_given = false;
  bool log_stride_given = false;
  int threads = 0;
  long long max_failures = 100;
  bool progress = true;
  bool resume = false;
  bool keep_journal = false;
  std::string lanes = "auto";
  std::string journal;
  long long repeat = 10;
};

// The options each command takes.
bool option_allowed(const std::string& command, std::string_view opt) {
  static const char* const common[] = {"--integrator", "--substeps", "--t-final", "--abs-tol", "--rel-tol"};
  for (const char* c : common)
    if (opt == c) return true;
  if (command == "run") return opt == "--out" || opt == "--log-stride" || opt == "--threads";
  if (command == "sweep")
    return opt == "--out" || opt == "--samples" || opt == "--seed" || opt == "--threads" ||
           opt == "--max-failures" || opt == "--no-progress" || opt == "--resume" || opt == "--journal" ||
           opt == "--keep-journal" || opt == "--no-lanes" || opt == "--lanes";
  return opt == "--repeat";
}

// One option with its value, checked.
void set_option(Args& a, const std::string& opt, const std::string& val) {
  if (opt == "--out" || opt == "--journal") {
    if (val.empty()) throw UsageError{opt + " needs a directory"};
    (opt == "--out" ? a.out : a.journal) = val;
  } else if (opt == "--integrator") {
    const auto integ = parse_integrator(val);
    if (!integ) throw UsageError{"--integrator expects rk4 or adaptive, got '" + val + "'"};
    a.sim.integrator = *integ;
  } else if (opt == "--log-stride") {
    const long long k = parse_int(opt, val, 1);
    if (k > 1000000000LL) throw UsageError{"--log-stride expects an integer <= 1000000000, got '" + val + "'"};
    a.sim.log_stride = static_cast<int>(k);
    a.log_stride_given = true;
  } else if (opt == "--substeps") {
    a.sim.rk4_substeps = static_cast<int>(parse_int(opt, val, 1));
  } else if (opt == "--t-final") {
    const double tf = parse_double(opt, val);
    if (tf < 0) throw UsageError{"--t-final must be >= 0"};
    a.sim.t_final = tf;
  } else if (opt == "--abs-tol" || opt == "--rel-tol") {
    const double tol = parse_double(opt, val);
    if (!(tol > 0)) throw UsageError{opt + " must be > 0"};
    (opt == "--abs-tol" ? a.sim.adaptive.abs_tol : a.sim.adaptive.rel_tol) = tol;
  } else if (opt == "--samples") {
    a.samples = parse_int(opt, val, 1);
  } else if (opt == "--seed") {
    a.seed = parse_u64(opt, val);
    a.seed_given = true;
  } else if (opt == "--threads") {
    a.threads = static_cast<int>(parse_int(opt, val, 0));
  } else if (opt == "--max-failures") {
    a.max_failures = parse_int(opt, val, 0);
  } else if (opt == "--lanes") {
    if (val != "auto" && val != "off" && val != "avx512" && val != "avx2")
      throw UsageError{"--lanes expects auto, avx512, avx2 or off, got '" + val + "'"};
    a.lanes = val;
  } else if (opt == "--repeat") {
    a.repeat = parse_int(opt, val, 1);
  }
}

Args parse_args(int argc, char** argv) {
  Args a;
  if (argc < 2) throw UsageError{"missing command (run, sweep or bench)"};
  a.command = argv[1];
  if (a.command == "--help" || a.command == "-h" || a.command == "help") return a;
  if (a.command != "run" && a.command != "sweep" && a.command != "bench")
    throw UsageError{"unknown command '" + a.command + "' (run, sweep or bench)"};
  for (int i = 2; i < argc; ++i) {
    std::string opt = argv[i], val;
    bool has_val = false;
    if (const auto eq = opt.find('='); opt.rfind("--", 0) == 0 && eq != std::string::npos) {
      val = opt.substr(eq + 1);
      opt = opt.substr(0, eq);
      has_val = true;
    }
    if (opt == "--help" || opt == "-h") {
      a.command = "--help";
      return a;
    }
    if (!option_allowed(a.command, opt)) throw UsageError{"unknown option '" + opt + "' for 'sim " + a.command + "'"};
    if (opt == "--no-progress" || opt == "--resume" || opt == "--keep-journal" || opt == "--no-lanes") {
      if (has_val) throw UsageError{opt + " takes no value"};
      if (opt == "--resume") a.resume = true;
      else if (opt == "--keep-journal") a.keep_journal = true;
      else if (opt == "--no-lanes") a.lanes = "off";
      else a.progress = false;
      continue;
    }
    if (!has_val) {
      if (i + 1 >= argc) throw UsageError{opt + " needs a value"};
      val = argv[++i];
    }
    set_option(a, opt, val);
  }
  if ((a.command == "run" || a.command == "sweep") && a.out.empty())
    throw UsageError{"'sim " + a.command + "' needs --out DIR"};
  return a;
}

bool make_out_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    std::fprintf(stderr, "sim: cannot create output directory '%s'%s%s\n", dir.c_str(), ec ? ": " : "",
                 ec ? ec.message().c_str() : "");
    return false;
  }
  return true;
}

// norms are distances to the model's target (said so when it is not the
// origin), or to the tracked reference at the same time
void print_run_line(std::size_t k, const RunResult& r, bool to_target) {
  const char* at_end = r.tracking ? "|x - x_d| at t_final" : to_target ? "|x(t_final) - target|" : "|x(t_final)|";
  const char* last = r.tracking ? "|x - x_d|" : to_target ? "|x - target|" : "|x|";
  if (r.converged && r.tracking)
    std::printf("run %zu: tracking, transient %.6g s, %s = %.3g, rms error %.3g, effort %.6g, max|u| %.6g\n", k,
                *r.settling_time, at_end, r.final_norm, r.tracking->rms, r.control_effort, r.max_abs_input);
  else if (r.converged)
    std::printf("run %zu: converged, settling time %.6g s, %s = %.3g, effort %.6g, max|u| %.6g\n", k,
                *r.settling_time, at_end, r.final_norm, r.control_effort, r.max_abs_input);
  else
    std::printf("run %zu: not converged (%s at t = %.6g), %s = %.3g\n", k, r.failure_reason().c_str(), r.t_end, last,
                r.final_norm);
}

int cmd_run(const Args& a, const CompiledModel& m, const std::vector<std::vector<double>>& ics) {
  namespace fs = std::filesystem;
  if (!make_out_dir(a.out)) return exit_io;
  SimOptions opt = a.sim;
  // without --log-stride a CSV keeps at most max_csv_rows rows (csv.hpp)
  if (!a.log_stride_given)
    opt.log_stride = static_cast<int>(std::min<long long>(csv_log_stride(std::llround((opt.t_final ? *opt.t_final : m.info.t_final) / m.info.dt)), 1000000000LL));
  // the initial conditions on parallel threads, each its own CSV; reported in order as they finish
  struct Outcome {
    RunResult result;
    bool done = false, written = false;
    std::exception_ptr error;
  };
  std::vector<Outcome> outcomes(ics.size());
  const auto csv_path = [&](std::size_t k) { return fs::path(a.out) / ("run_" + std::to_string(k) + ".csv"); };
  std::mutex mutex;
  std::condition_variable finished;
  std::atomic<std::size_t> next{0};
  const auto run_one = [&](std::size_t k) {
    Outcome o;
    try {
      AtomicFile f(csv_path(k));
      if (f) {
        CsvLogger log = CsvLogger::for_model(m.info, f.get());
        o.result = m.simulate(ics[k].data(), opt, &log);
        o.written = f.commit();
      }
    } catch (...) {
      o.error = std::current_exception();
    }
    o.done = true;
    const std::lock_guard<std::mutex> lock(mutex);
    outcomes[k] = std::move(o);
    finished.notify_all();
  };
  // one thread: the runs on this one, each reported before the next starts
  const int threads = m.reentrant ? worker_count(a.threads, ics.size()) : 1;
  std::vector<std::thread> pool;
  if (threads > 1)
    for (int w = 0; w < threads; ++w)
      pool.emplace_back([&] {
        for (std::size_t k; (k = next++) < ics.size();) run_one(k);
      });
  const bool to_target = std::any_of(m.info.target.begin(), m.info.target.end(), [](double v) { return v != 0.0; });
  std::vector<RunResult> runs;
  int status = exit_ok;
  std::exception_ptr error;
  for (std::size_t k = 0; k < ics.size() && status == exit_ok && !error; ++k) {
    if (pool.empty()) run_one(k);
    std::unique_lock<std::mutex> lock(mutex);
    finished.wait(lock, [&] { return outcomes[k].done; });
    const Outcome& o = outcomes[k];
    if (o.error) {
      error = o.error;
    } else if (!o.written) {
      std::fprintf(stderr, "sim: cannot write '%s'\n", csv_path(k).string().c_str());
      status = exit_io;
    } else {
      runs.push_back(o.result);
      print_run_line(k, runs.back(), to_target);
      std::fflush(stdout);
    }
  }
  next = ics.size();  // after a failure nothing more starts
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (status != exit_ok) return status;
  const fs::path summary = fs::path(a.out) / "summary.json";
  if (!write_file_atomic(summary, run_summary_json(summary_info(m.info, opt), runs))) {
    std::fprintf(stderr, "sim: cannot write '%s'\n", summary.string().c_str());
    return exit_io;
  }
  return exit_ok;
}

SweepSpace space_of(const SimConfig& cfg) {
  SweepSpace sp{cfg.sweep_lo, cfg.sweep_hi, {}};
  for (const auto& d : cfg.draws)
    sp.draws.push_back({d.name, d.kind == 1 ? SweepDraw::normal : SweepDraw::uniform, d.a, d.b});
  return sp;
}

// What a journal belongs to: a resumed sweep must be this same one (every
// number exact, so that a changed option is a different identity).
std::string journal_identity(const ModelInfo& info, const SimConfig& cfg, const SweepOptions& so,
                             const SweepSpace& sp) {
  std::string id = "nhgen sweep journal 1\n";
  auto num = [&](double v) {
    std::string t;
    detail::put_double(t, v);
    return t;
  };
  id += "model " + info.system + " " + info.method + " " + cfg.fingerprint + "\n";
  id += "states " + std::to_string(info.nx) + "\n";
  id += std::string("integrator ") + to_string(so.sim.integrator) + " substeps " + std::to_string(so.sim.rk4_substeps) +
        " abs_tol " + num(so.sim.adaptive.abs_tol) + " rel_tol " + num(so.sim.adaptive.rel_tol) + " t_final " +
        (so.sim.t_final ? num(*so.sim.t_final) : "spec") + "\n";
  id += "samples " + std::to_string(so.samples) + " seed " + std::to_string(so.seed) + " chunk " +
        std::to_string(sweep_chunk_size(so.samples)) + "\n";
  id += "box";
  for (std::size_t j = 0; j < sp.lo.size(); ++j) id += " [" + num(sp.lo[j]) + ", " + num(sp.hi[j]) + "]";
  id += "\n";
  for (const auto& d : sp.draws)
    id += "draw " + d.name + (d.kind == SweepDraw::normal ? " normal " : " uniform ") + num(d.a) + " " + num(d.b) + "\n";
  return id;
}

// A phase's outcome on one rank: its exit status and what to say.
struct Phase {
  int status = exit_ok;
  std::string message;
};

// Every rank agrees whether all passed; a rank that failed exits with its own
// status, and rank 0 fails too when another rank did.
bool all_passed(ProcessGroup& group, const Phase& mine, int& exit_status) {
  if (group.all(mine.status == exit_ok)) return true;
  exit_status = mine.status != exit_ok ? mine.status : group.rank() == 0 ? exit_io : exit_ok;
  return false;
}

// Rank 0: the output folder, and the tally and finished-chunk map of what an
// interrupted run left (or a fresh journal).
Phase open_journal(const Args& a, SweepJournal& journal, SweepTally& prior, std::vector<char>& finished,
                   long long samples) {
  Phase ph;
  try {
    if (!make_out_dir(a.out)) throw JournalError("", false);  // make_out_dir said why
    bool discarded = false;
    prior = journal.prepare(a.resume, &discarded);
    if (discarded)
      std::fprintf(stderr, "sim: an unfinished sweep in %s was discarded (--resume goes on with one)\n",
                   journal.dir().string().c_str());
    if (a.resume)
      std::fprintf(stderr, "sim: resuming: %lld of %lld samples were finished\n", journal.finished_samples(), samples);
    finished = journal.finished_chunks();
  } catch (const JournalError& e) {
    ph = {e.mismatch ? exit_usage : exit_io, e.what()};
  } catch (const std::exception& e) {  // a file system error: every rank must hear of it
    ph = {exit_io, std::string("the sweep journal ") + journal.dir().string() + ": " + e.what()};
  }
  return ph;
}

// This rank's chunks, streamed into its part of the journal.
Phase run_my_chunks(const CompiledModel& m, const SweepSpace& space, const SweepOptions& so, SweepJournal& journal,
                    int rank, SweepTally& mine, int& threads) {
  Phase ph;
  try {
    journal.open_part(rank);
    mine = run_sweep_chunks(m, space, so, &journal, &threads);
    if (!journal.close_part()) throw JournalError("cannot write the sweep journal in " + journal.dir().string(), false);
  } catch (const JournalError& e) {
    ph = {exit_io, e.what()};
  } catch (const std::exception& e) {
    ph = {exit_internal, std::string("internal error: ") + e.what()};
  }
  return ph;
}

// Rank 0, every rank's tally in hand: sweep_samples.csv from the journal, then sweep.json.
int write_sweep_outputs(const Args& a, const CompiledModel& m, const SweepResult& s, const SweepJournal& journal) {
  namespace fs = std::filesystem;
  const fs::path path = fs::path(a.out) / "sweep.json", samples = fs::path(a.out) / "sweep_samples.csv";
  if (!journal.assemble(samples)) {
    std::fprintf(stderr, "sim: cannot assemble '%s' from the journal %s (it is kept: --resume)\n",
                 samples.string().c_str(), journal.dir().string().c_str());
    return exit_io;
  }
  if (!write_file_atomic(path, sweep_summary_json(summary_info(m.info, a.sim), s))) {
    std::fprintf(stderr, "sim: cannot write '%s'\n", path.string().c_str());
    return exit_io;
  }
  if (!a.keep_journal) journal.remove();
  return exit_ok;
}

// The sweep on every rank: rank 0 opens the journal, every rank runs its
// chunks, rank 0 merges the tallies and writes the outputs. Every rank calls
// the same collectives in the same order, failing or not, so none waits forever.
int cmd_sweep(const Args& a, const CompiledModel& m, const SimConfig& cfg, ProcessGroup& group) {
  namespace fs = std::filesystem;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const bool root = group.rank() == 0;
  if (cfg.sweep_lo.empty()) {
    if (root) std::fprintf(stderr, "sim: this simulator was generated without a sweep box\n");
    return exit_usage;
  }
  if (!cfg.draws.empty() && !cfg.set_draws) {
    if (root) std::fprintf(stderr, "sim: internal error: the sweep draws values the model cannot take\n");
    return exit_internal;
  }
  SweepOptions so;
  so.samples = a.samples > 0 ? a.samples : cfg.samples;
  so.seed = a.seed_given ? a.seed : cfg.seed;
  so.threads = a.threads;
  so.lanes = a.lanes;
  so.sim = a.sim;
  so.progress = a.progress;
  so.max_failures = static_cast<std::size_t>(a.max_failures);
  so.rank = group.rank();
  so.ranks = group.size();
  so.set_draws = cfg.set_draws;
  const SweepSpace space = space_of(cfg);
  if (a.lanes != "auto" && a.lanes != "off" && sweep_lanes(m, space, so).width == 0) {
    std::string have;
    for (const LaneKernel& k : m.lanes) have += std::string(have.empty() ? "" : ", ") + k.name;
    if (root)
      std::fprintf(stderr, "sim: --lanes %s: %s\n", a.lanes.c_str(),
                   a.sim.integrator != Integrator::rk4 ? "the lanes integrate with rk4 only"
                   : have.empty() ? "this simulator has no SIMD lanes on this CPU (built without -DNHGEN_LANES, "
                                    "or the CPU has neither AVX2 nor AVX-512F)"
                                  : ("this simulator's lanes on this CPU are " + have).c_str());
    return exit_usage;
  }
  const fs::path journal_dir = a.journal.empty() ? fs::path(a.out) / "sweep.journal" : fs::path(a.journal);
  SweepJournal journal(journal_dir, journal_identity(m.info, cfg, so, space), m.info, space, so);
  int status = exit_ok;

  SweepTally prior;
  std::vector<char> finished;
  const Phase opened = root ? open_journal(a, journal, prior, finished, so.samples) : Phase{};
  if (!opened.message.empty()) std::fprintf(stderr, "sim: %s\n", opened.message.c_str());
  if (!all_passed(group, opened, status)) return status;
  group.broadcast(finished);
  // the ranks take the unfinished chunks as they go (an MPI job; null for one process)
  const long long unfinished = std::count(finished.begin(), finished.end(), 0);
  const std::unique_ptr<ChunkDealer> dealer =
      group.chunk_dealer(unfinished, a.threads > 0 ? a.threads : static_cast<int>(std::thread::hardware_concurrency()));
  so.dealer = dealer.get();
  journal.set_finished_chunks(std::move(finished));

  SweepTally mine;
  int threads = 0;
  const Phase ran = run_my_chunks(m, space, so, journal, group.rank(), mine, threads);
  if (!ran.message.empty()) std::fprintf(stderr, "sim: rank %d: %s\n", group.rank(), ran.message.c_str());
  if (!all_passed(group, ran, status)) return status;

  const std::vector<std::vector<char>> tallies = group.gather(pack_tally(mine));
  if (!root) return exit_ok;
  SweepTally all = prior;
  all.max_failures = so.max_failures;
  for (const auto& t : tallies) all.merge(unpack_tally(t));
  if (all.samples != so.samples) {
    std::fprintf(stderr, "sim: internal error: the ranks ran %lld of %lld samples\n", all.samples, so.samples);
    return exit_internal;
  }
  const SweepResult s = sweep_result(all, space, so);
  if (const int written = write_sweep_outputs(a, m, s, journal); written != exit_ok) return written;
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("success rate %.4f (%lld/%lld), 95%% CI [%.4f, %.4f]; seed %llu, ", s.success_rate, s.successes,
              s.samples, s.ci95.lo, s.ci95.hi, static_cast<unsigned long long>(s.seed));
  if (group.size() > 1) std::printf("%d ranks x ", group.size());
  std::printf("%d threads", threads);
  if (const LaneKernel lanes = sweep_lanes(m, space, so); lanes.width > 1)
    std::printf(" x %d lanes (%s)", lanes.width, lanes.isa);
  std::printf(", %.2f s", wall);
  if (prior.samples > 0) std::printf(" (%lld samples resumed)", prior.samples);
  std::printf("\n");
  return exit_ok;
}

int cmd_bench(const Args& a, const CompiledModel& m, const std::vector<std::vector<double>>& ics) {
  using Clock = std::chrono::steady_clock;
  if (ics.empty()) {
    std::fprintf(stderr, "sim: no initial conditions compiled in\n");
    return exit_usage;
  }
  long long steps = 0;
  double sink = 0;  // keeps the runs observable to the optimiser
  const auto t0 = Clock::now();
  for (long long r = 0; r < a.repeat; ++r)
    for (const auto& x0 : ics) {
      const RunResult res = m.simulate(x0.data(), a.sim);
      steps += res.steps;
      sink += res.final_norm;
    }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("bench: %lld controller steps (%s) in %.4f s: %.4g steps/s [checksum %.6g]\n", steps,
              to_string(a.sim.integrator), s, s > 0 ? static_cast<double>(steps) / s : 0.0, sink);
  return exit_ok;
}

}  // namespace
}  // namespace cli

int sim_main(int argc, char** argv, const CompiledModel& m, const SimConfig& cfg) {
  const std::size_t nx = m.info.nx;
  // The compiled-in data come from the generator; a mismatch is its bug.
  const std::vector<std::vector<double>>& ics = cfg.initial_conditions;
  for (std::size_t k = 0; k < ics.size(); ++k) {
    const auto& v = ics[k];
    if (v.size() != nx) {
      std::fprintf(stderr, "sim: internal error: initial condition %zu has %zu values, the model %zu states\n", k,
                   v.size(), nx);
      return cli::exit_internal;
    }
  }
  if (!m.rk4) {
    std::fprintf(stderr, "sim: internal error: the model has no RK4 loop\n");
    return cli::exit_internal;
  }
  if (!cfg.sweep_lo.empty() || !cfg.sweep_hi.empty()) {
    bool ok = cfg.sweep_lo.size() == nx && cfg.sweep_hi.size() == nx;
    for (std::size_t i = 0; ok && i < nx; ++i) ok = cfg.sweep_lo[i] <= cfg.sweep_hi[i];
    if (!ok) {
      std::fprintf(stderr, "sim: internal error: the sweep box needs %zu bounds lo <= hi on each side\n", nx);
      return cli::exit_internal;
    }
  }
  cli::Args a;
  try {
    a = cli::parse_args(argc, argv);
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "sim: %s\n%s", e.message.c_str(), cli::usage_text());
    return cli::exit_usage;
  }
  if (a.command == "--help" || a.command == "-h" || a.command == "help") {
    std::fputs(cli::usage_text(), stdout);
    return cli::exit_ok;
  }
  try {
    if (a.command == "run") return cli::cmd_run(a, m, ics);
    if (a.command == "sweep") {
      // MPI starts here, after the command line is known good (run and bench stay one process)
      std::unique_ptr<ProcessGroup> group = make_process_group(argc, argv);
      return cli::cmd_sweep(a, m, cfg, *group);
    }
    return cli::cmd_bench(a, m, ics);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim: internal error: %s\n", e.what());
    return cli::exit_internal;
  }
}

}  // namespace nhgen
