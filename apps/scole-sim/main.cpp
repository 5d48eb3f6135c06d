// scole-sim: the command line. Runs one scenario (sim::RunCase) or a sweep (scole::sweep); the
// work is in the libraries, this file parses arguments, prints and picks the exit code.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "progress_bar.hpp"
#include "scole/core/error.hpp"
#include "scole/io/atomic_outputs.hpp"
#include "scole/io/hdf5_results.hpp"
#include "scole/io/json.hpp"
#include "scole/sim/run_case.hpp"
#include "scole/sim/scenario.hpp"
#include "scole/sweep/communicator.hpp"
#include "scole/sweep/sweep_runner.hpp"
#include "scole/version.hpp"
#include "stop_signal.hpp"

namespace {

constexpr const char* kUsage = R"(usage: scole-sim CONFIG.yaml [-o DIR] [--hdf5] [--set KEY.PATH=VALUE ...] [--print-config] [--quiet]
       scole-sim sweep SWEEP.yaml [-o DIR] [-j N] [--resume] [--set KEY.PATH=VALUE ...] [--hdf5] [--quiet]
       scole-sim --help | --version

Runs the scenario in CONFIG.yaml (docs/config.md): without a 'simulation' section, the mass
properties, static equilibrium under gravity (laboratory) and natural modes (beside the
paper's values with a reference file); with one, the maneuver and the equations of motion integrated with CVODE.

  -o DIR          write DIR/summary.json and DIR/modes.csv or DIR/history.csv (DIR replaced
                  as a whole, with its manifest.json); a failed run writes DIR/error.json
                  instead. DIR must be absent, empty or an earlier result directory
  --hdf5          also write DIR/results.h5: the CSV tables and summary.json in one file
  --set K=V       override one value of CONFIG before it is read (repeatable), e.g.
                  --set maneuver.max_moment=20 --set simulation.solver.method=bdf;
                  the value null removes the key: --set output=null (no pictures)
  --print-config  print the resolved scenario (defaults filled in) as YAML and exit
  --quiet, -q     print nothing but errors and warnings (and no progress bar)
  --help, -h      this text
  --version       the program's version

sweep: runs every case of SWEEP.yaml (base scenario + parameters, docs/config.md) in
DIR/case-NNNN/ (default DIR: out/<SWEEP's name>) and writes the table DIR/sweep.csv; failing
cases are recorded, the sweep goes on; a case run again replaces its finished results only
when it succeeds. Under 'mpiexec -n N' the cases are spread over the ranks (as root:
'mpiexec --allow-run-as-root -n N', docs/cluster.md).
  -j N            cases at a time on this machine (threads; default 1)
  --resume        skip cases whose summary.json exists and whose config.yaml is unchanged
  --set K=V       override a value of the base scenario in every case (before the case's own)

exit codes: 0 ok (every result written; a picture that could not be drawn, or a trap in the
              scenario, is a 'scole-sim: warning:' on stderr and in summary.json 'warnings'),
            1 bad input (file:line:column, key, value, what is allowed),
            2 numerical failure (solver flag and last good time), 128+N stopped by signal N
)";

int Usage(const std::string& problem) {
  std::cerr << "scole-sim: " << problem << "\n" << kUsage;
  return 1;
}

/// The command line of a run (CONFIG ...) or of a sweep (sweep SWEEP ...).
struct Args {
  std::string file, out_dir;  ///< the scenario or sweep file; -o
  std::vector<std::string> sets;  ///< --set (a sweep: of the base, for every case)
  bool print_config = false;      ///< run
  int jobs = 1;                   ///< sweep: -j
  bool resume = false;            ///< sweep
  bool hdf5 = false;              ///< --hdf5
  bool quiet = false;
};

/// The value after option args[i]; advances i. Empty optional: missing.
std::optional<std::string> Value(const std::vector<std::string>& args, std::size_t& i) {
  if (i + 1 >= args.size()) return std::nullopt;
  return args[++i];
}

std::optional<int> Jobs(const std::optional<std::string>& v) {
  std::size_t used = 0;
  int n = 0;
  try {
    n = v ? std::stoi(*v, &used) : 0;
  } catch (const std::exception&) {
  }
  if (!v || used != v->size() || n < 1 || n > 1024) return std::nullopt;
  return n;
}

/// One option at args[i] (advancing i past its value): nullopt when taken, else the exit code
/// of a wrong one (after saying why); 0 when args[i] is no option of this command.
std::optional<int> ParseOption(const std::vector<std::string>& args, bool sweep, std::size_t& i, Args& a) {
  const std::string& s = args[i];
  if (s == "-o") {
    const auto v = Value(args, i);
    if (!v) return Usage("-o needs a directory");
    if (v->empty()) return Usage("-o '': an empty directory name (allowed: a directory path)");
    a.out_dir = *v;
  } else if (s == "--quiet" || s == "-q") {
    a.quiet = true;
  } else if (s == "--hdf5") {
    a.hdf5 = true;
  } else if (s == "--set") {
    const auto v = Value(args, i);
    if (!v) return Usage("--set needs KEY.PATH=VALUE");
    a.sets.push_back(*v);
  } else if (s.rfind("--set=", 0) == 0) {
    a.sets.push_back(s.substr(6));
  } else if (!sweep && s == "--print-config") {
    a.print_config = true;
  } else if (sweep && s == "-j") {
    const auto n = Jobs(Value(args, i));
    if (!n) return Usage("-j needs a number of jobs from 1 to 1024");
    a.jobs = *n;
  } else if (sweep && s == "--resume") {
    a.resume = true;
  } else {
    return 0;
  }
  return std::nullopt;
}

/// Fills `a`; returns an exit code when the command line is wrong (after saying why).
std::optional<int> ParseArgs(const std::vector<std::string>& args, bool sweep, Args& a) {
  const std::string what = sweep ? "sweep file" : "config file";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    if (const std::optional<int> rc = ParseOption(args, sweep, i, a); !rc) continue;
    else if (*rc != 0) return rc;
    if (!s.empty() && s[0] == '-') return Usage("unknown option '" + s + "'");
    if (!a.file.empty()) {
      std::cerr << "scole-sim: more than one " << what << " ('" << a.file << "', '" << s << "')\n";
      return 1;
    }
    a.file = s;
  }
  if (a.file.empty()) {
    if (sweep) return Usage("sweep needs a sweep file");
    std::cerr << kUsage;
    return 1;
  }
  if (sweep && a.out_dir.empty())  // out/<the sweep file's name>
    a.out_dir = (std::filesystem::path("out") / std::filesystem::path(a.file).stem()).string();
  if (a.hdf5 && a.out_dir.empty()) return Usage("--hdf5 needs -o DIR");
  if (a.hdf5 && !scole::io::Hdf5Available())
    return Usage("--hdf5: this scole-sim was built without HDF5 (install libhdf5-dev, configure again)");
  return std::nullopt;
}

std::string Format(const char* fmt, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

int RunScenario(const std::vector<std::string>& args) {
  Args a;
  if (const auto rc = ParseArgs(args, false, a)) return *rc;
  using scole::sim::RunStatus;
  try {
    std::vector<scole::io::ConfigOverride> overrides;
    for (const auto& s : a.sets) overrides.push_back(scole::io::ParseSetArgument(s));
    if (a.print_config) {
      std::cout << scole::sim::PrintScenario(scole::sim::LoadScenario(a.file, overrides));
      return 0;
    }
    scole::sim::RunRequest q;
    q.config = a.file;
    q.overrides = std::move(overrides);
    q.out_dir = a.out_dir;
    q.hdf5 = a.hdf5;
    q.stop = &scole::cli::InstallStopHandlers();
    scole::cli::ProgressBar bar("run", !a.quiet);
    q.progress = [&bar](double t, double t_end) {
      bar.Update(t_end > 0 ? t / t_end : 1, Format("t = %.2f of %.2f s", t, t_end));
    };
    const scole::sim::RunOutcome o = scole::sim::RunCase(q);
    bar.Finish();
    switch (o.status) {
      case RunStatus::kOk:
        if (!a.quiet) std::cout << o.report;
        if (!a.quiet)
          for (const std::string& note : o.notes) std::cerr << "scole-sim: note: " << note << "\n";
        for (const std::string& w : o.warnings) std::cerr << "scole-sim: warning: " << w << "\n";
        break;
      case RunStatus::kInputError: std::cerr << "scole-sim: error: " << o.message << "\n"; break;
      case RunStatus::kNumericalFailure: std::cerr << "scole-sim: numerical failure: " << o.message << "\n"; break;
      case RunStatus::kInterrupted:
        std::cerr << "scole-sim: stopped by signal " << q.stop->load() << "; no results written\n";
        break;
    }
    return scole::sim::ExitCode(o.status, q.stop->load());
  } catch (const scole::InputError& e) {
    std::cerr << "scole-sim: error: " << e.what() << "\n";
    return 1;
  }
}

/// Counts of each status, "3 ok, 1 input_error".
std::string Tally(const std::vector<scole::sweep::CaseResult>& results) {
  std::map<std::string, int> n;
  int resumed = 0;
  for (const auto& r : results) {
    ++n[scole::sim::ToString(r.status)];
    resumed += r.resumed ? 1 : 0;
  }
  std::string s;
  for (const auto& [status, count] : n) s += (s.empty() ? "" : ", ") + std::to_string(count) + " " + status;
  if (resumed) s += " (" + std::to_string(resumed) + " finished before, not run again)";
  return s;
}

/// The cases' warnings (sweep.csv `warnings`) and the report keys no case has, on stderr.
void PrintSweepWarnings(const scole::sweep::SweepSpec& spec, const std::vector<scole::sweep::CaseResult>& all) {
  for (const auto& r : all)
    if (!r.warnings.empty())
      std::cerr << "scole-sim: warning: " << scole::sweep::CaseDirName(r.id) << ": " << r.warnings << "\n";
  for (const auto& k : scole::sweep::MissingReportKeys(spec, all))
    std::cerr << "scole-sim: warning: report key '" << k << "' is in no case's summary.json (docs/results.md)\n";
}

int RunSweep(const std::vector<std::string>& args, int* argc, char*** argv) {
  Args a;
  if (const auto rc = ParseArgs(args, true, a)) return *rc;
  const auto world = scole::sweep::Communicator::Create(argc, argv);
  const bool root = world->rank() == 0;
  scole::sweep::SweepSpec spec;
  std::string error;
  try {
    spec = scole::sweep::LoadSweep(a.file);
    for (const auto& s : a.sets) spec.base_overrides.push_back(scole::io::ParseSetArgument(s));
    scole::io::CheckWritableDirectory(a.out_dir);  // before any case runs
  } catch (const scole::InputError& e) {
    error = e.what();
  }
  // Rank 0 says what is wrong; another rank only when the file loads on rank 0 but not there.
  const bool root_loaded = world->Max(root && error.empty()) == 1;
  if (root && !error.empty()) std::cerr << "scole-sim: error: " << error << "\n";
  if (!root && !error.empty() && root_loaded)
    std::cerr << "scole-sim (rank " << world->rank() << "): error: " << error << "\n";
  if (world->Min(error.empty()) == 0) return 1;  // all ranks stop together, none waits for another
  const std::atomic<int>& stop = scole::cli::InstallStopHandlers();
  scole::cli::ProgressBar bar(world->size() > 1 ? "sweep (rank 0)" : "sweep", root && !a.quiet);
  scole::sweep::SweepOptions options;
  options.out_dir = a.out_dir;
  options.jobs = a.jobs;
  options.resume = a.resume;
  options.hdf5 = a.hdf5;
  options.rank = world->rank();
  options.ranks = world->size();
  options.stop = &stop;
  // Over MPI the cases are handed out as ranks become free (null: one process, static).
  const auto schedule = world->Schedule(static_cast<int>(spec.cases.size()), &stop);
  options.source = schedule.get();
  options.on_case_done = [&](int done, int total) {
    if (world->cases_started() >= 0)  // rank 0 of an MPI sweep: how far the whole sweep is
      bar.Update(static_cast<double>(world->cases_started()) / total,
                 Format("%.0f of %.0f cases started", world->cases_started(), total));
    else
      bar.Update(static_cast<double>(done) / total, Format("%.0f of %.0f cases", done, total));
  };
  std::vector<scole::sweep::CaseResult> mine;
  try {
    mine = scole::sweep::RunSweepCases(spec, options);
  } catch (const std::bad_alloc&) {  // outside a case (each case reports its own: sim::RunCase)
    std::cerr << "scole-sim: error (rank " << world->rank() << "): too large for this machine: memory ran out\n";
    world->Abort(1);
  } catch (const std::exception& e) {
    std::cerr << "scole-sim: internal error (rank " << world->rank() << "): " << e.what() << "\n";
    world->Abort(3);
  }
  bar.Finish();
  // Every rank takes part in the gather, interrupted or not; rank 0 writes the table.
  std::vector<scole::sweep::CaseResult> all;
  for (const auto& text : world->GatherToRoot(scole::sweep::EncodeResults(mine)))
    for (auto& r : scole::sweep::DecodeResults(text)) all.push_back(std::move(r));
  const int stopped = world->Max(stop.load());
  if (!root) return stopped ? 128 + stopped : 0;
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.id < y.id; });
  if (all.size() != spec.cases.size()) {
    std::cerr << "scole-sim: sweep stopped" << (stopped ? " by signal " + std::to_string(stopped) : std::string())
              << " after " << all.size() << " of " << spec.cases.size()
              << " cases; sweep.csv not written (run again with --resume)\n";
    return 128 + (stopped ? stopped : 15);
  }
  try {  // written whole: a fresh file beside it, renamed over sweep.csv
    scole::io::WriteFileAtomically((std::filesystem::path(a.out_dir) / "sweep.csv").string(),
                                   scole::sweep::SweepTable(spec, all));
  } catch (const scole::InputError& e) {
    std::cerr << "scole-sim: error: " << e.what() << "\n";
    return 1;
  }
  PrintSweepWarnings(spec, all);
  if (!a.quiet)
    std::cout << "sweep: " << spec.cases.size() << " cases: " << Tally(all) << "; table " << a.out_dir
              << "/sweep.csv\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    for (const auto& s : args)
      if (s == "--help" || s == "-h") {
        std::cout << kUsage;
        return 0;
      } else if (s == "--version") {
        std::cout << "scole-sim " << scole::kVersion << "\n";
        return 0;
      }
    if (!args.empty() && args[0] == "sweep") return RunSweep({args.begin() + 1, args.end()}, &argc, &argv);
    return RunScenario(args);
  } catch (const std::bad_alloc&) {  // outside a run (a run reports it itself: sim::RunCase)
    std::cerr << "scole-sim: error: too large for this machine: memory ran out (allowed: smaller inputs or more memory)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "scole-sim: internal error: " << e.what() << "\n";
    return 3;
  }
}
