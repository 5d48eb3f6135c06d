// Running a sweep's cases on a pool of threads, and its table (docs/results.md, sweep.csv).
//
// Cases run in-process, one scenario at a time per thread: the jobs share nothing mutable
// (what they build from the model is immutable and comes from one build cache for the
// process, sim/build_cache.hpp; each has its own workspaces, CVODE context and outputs), so
// threads are safe and a case costs only its job. Pictures too: each OSMesa Renderer has its
// own context, and the render module serialises PLplot (its state is global), so cases with
// pictures run in parallel and only their PLplot figures take turns (docs/config.md, "Sweeps").
#include "scole/sweep/sweep_runner.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "scole/io/atomic_outputs.hpp"

namespace scole::sweep {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The report values of a summary: each key's value as a table cell (io::Json::Text), empty
/// when absent.
std::vector<std::string> ReportValues(const io::Json& summary, const std::vector<std::string>& keys) {
  std::vector<std::string> v;
  for (const auto& k : keys) {
    const io::Json* node = summary.Find(k);
    v.push_back(node ? node->Text() : std::string());
  }
  return v;
}

/// DIR holds a finished case: a complete result directory (io::VerifiedManifest: its manifest's
/// files there with their sizes, nothing else) whose run succeeded.
bool Finished(const fs::path& dir) {
  const auto m = io::VerifiedManifest(dir.string(), false);
  return m && m->Find("status") && m->Find("status")->Text() == "ok";
}

/// --resume: the case finished before and is verified now: every file its manifest lists has
/// its size and SHA-256, nothing else is there, the run's inputs digest (the resolved scenario
/// and every input file's content, sim::DigestInputs) equals the case's now, summary.json
/// parses as a summary (and results.h5 is there if this run asks for it). `why` says what
/// failed.
std::optional<io::Json> FinishedSummary(const fs::path& dir, const std::string& inputs_sha256, bool hdf5,
                                        std::string* why) {
  const auto m = io::VerifiedManifest(dir.string(), true, why);
  if (!m) return std::nullopt;
  const io::Json* status = m->Find("status");
  const io::Json* inputs = m->Find("inputs.sha256");
  if (!status || status->Text() != "ok" || inputs_sha256.empty() || !inputs || inputs->Text() != inputs_sha256) {
    *why = "it failed, or its inputs changed";
    return std::nullopt;
  }
  if (hdf5 && !fs::exists(dir / "results.h5")) {
    *why = "no results.h5";
    return std::nullopt;
  }
  const auto text = ReadFile(dir / "summary.json");
  try {
    io::Json summary = io::Json::Parse(text.value_or(""), (dir / "summary.json").string());
    if (summary.Find("units")) return summary;
  } catch (const InputError&) {
  }
  *why = "summary.json is not a summary";  // not one this program wrote: run the case again
  return std::nullopt;
}

/// summary.json's `warnings`, joined by "; " (a table cell).
std::string Warnings(const io::Json& summary) {
  std::string w;
  for (int i = 0;; ++i) {
    const io::Json* item = summary.Find("warnings[" + std::to_string(i) + "]");
    if (!item) return w;
    w += (w.empty() ? "" : "; ") + item->Text();
  }
}

/// The first line where two configurations differ, comment lines skipped (the headers say
/// how the text was made): "config.yaml line N: 'a' -> 'b'", N the line in `before` (a missing
/// line is empty).
std::string FirstDifference(const std::string& before, const std::string& now) {
  std::istringstream a(before), b(now);
  std::string la, lb;
  int line = 0;
  auto next = [](std::istringstream& in, std::string& text, int* count) {
    while (std::getline(in, text)) {
      if (count) ++*count;
      if (text.rfind('#', 0) != 0) return true;
    }
    text.clear();
    return false;
  };
  for (;;) {
    const bool more_a = next(a, la, &line), more_b = next(b, lb, nullptr);
    if (!more_a && !more_b) return "the same configuration";
    if (la != lb) return "config.yaml line " + std::to_string(line) + ": '" + la + "' -> '" + lb + "'";
  }
}

/// Why a failed run left the earlier finished results in `dir`, naming how its configuration
/// differs from the one that failed (`config_text`, empty when even the YAML did not read).
std::string KeptResults(const fs::path& dir, const std::string& config_text) {
  const auto before = ReadFile(dir / "config.yaml");
  return "; " + dir.string() + " keeps the finished results of the earlier run (" +
         (before ? FirstDifference(*before, config_text) : std::string("its config.yaml is missing")) +
         "): a failure never replaces them";
}

struct Runner {
  const SweepSpec& spec;
  const SweepOptions& options;

  CaseResult Run(const SweepCase& c, sim::BuildCache& cache) {
    CaseResult r;
    r.id = c.id;
    const fs::path dir = fs::path(options.out_dir) / CaseDirName(c.id);
    sim::RunRequest q;
    q.config = spec.base;
    q.overrides = CaseOverrides(spec, c);
    q.write_config = true;
    q.hdf5 = options.hdf5;
    q.stop = options.stop;
    q.cache = &cache;
    const bool finished = Finished(dir);
    if (finished && options.resume) {
      std::string why;
      const sim::InputsDigest now = sim::CaseInputs(spec.base, q.overrides, &cache);
      if (const auto summary = FinishedSummary(dir, now.sha256, options.hdf5, &why)) {
        r.resumed = true;
        r.values = ReportValues(*summary, spec.report);
        r.warnings = Warnings(*summary);
        return r;
      }
    }
    // Finished results are replaced only by a successful run (the whole case directory at once,
    // io::AtomicOutputs); a failure leaves them as they were, with no error.json over them.
    q.out_dir = dir.string();
    q.failure_keeps_results = true;
    q.stale_cleaned_by_caller = true;  // RunSweepCases, once for DIR
    sim::RunOutcome o = sim::RunCase(q);
    r.status = o.status;
    r.message = o.message;
    if (finished && o.status != sim::RunStatus::kOk && o.status != sim::RunStatus::kInterrupted)
      r.message += KeptResults(dir, o.config_text);
    r.wall_time = o.wall_time;
    for (const std::string& w : o.warnings) r.warnings += (r.warnings.empty() ? "" : "; ") + w;
    r.values = o.status == sim::RunStatus::kOk ? ReportValues(o.summary, spec.report)
                                               : std::vector<std::string>(spec.report.size());
    return r;
  }
};

}  // namespace

std::vector<int> DealCases(int cases, int ranks) {
  // Round-robin over a fixed shuffle of the cases (Fisher-Yates on mt19937's specified output
  // stream: the same on every rank and every machine), so that each rank gets cases/ranks of
  // them (+-1) and a grid whose fastest axis has a multiple of `ranks` values does not put all
  // cases of one value (say, the expensive actuation scheme) on one rank.
  std::vector<int> order(static_cast<std::size_t>(cases));
  for (int i = 0; i < cases; ++i) order[static_cast<std::size_t>(i)] = i;
  std::mt19937 gen(20261213u);
  for (int i = cases - 1; i > 0; --i)
    std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(gen() % static_cast<unsigned>(i + 1))]);
  std::vector<int> rank(static_cast<std::size_t>(cases));
  for (int p = 0; p < cases; ++p) rank[static_cast<std::size_t>(order[static_cast<std::size_t>(p)])] = p % std::max(1, ranks);
  return rank;
}

namespace {

std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::vector<CaseResult> RunSweepCases(const SweepSpec& spec, const SweepOptions& options) {
  if (options.rank == 0) {  // an earlier run's table would describe other results
    std::error_code ec;
    fs::remove(fs::path(options.out_dir) / "sweep.csv", ec);
  }
  // The staging directories of this host's dead processes (a sweep killed while a case
  // committed), once for every case directory (docs/results.md, "Guarantees").
  io::RemoveStaleStaging(options.out_dir);
  const int n = static_cast<int>(spec.cases.size());
  std::vector<int> mine;  // the static share (positions), when there is no source
  if (!options.source) {
    const std::vector<int> rank_of = DealCases(n, options.ranks);
    for (int i = 0; i < n; ++i)
      if (rank_of[static_cast<std::size_t>(i)] == options.rank) mine.push_back(i);
  }
  std::atomic<std::size_t> next{0};
  auto next_case = [&]() -> int {
    if (options.source) return options.source->Next();
    const std::size_t k = next++;
    return k < mine.size() ? mine[k] : -1;
  };
  const int total = options.source ? n : static_cast<int>(mine.size());
  std::vector<std::optional<CaseResult>> slots(spec.cases.size());
  Runner runner{spec, options};
  std::mutex done_lock;
  int done = 0;
  std::exception_ptr bug;  // the first unexpected exception of a worker, rethrown after the join
  std::atomic<bool> failed{false};
  std::atomic<int> finished{0};  // workers that have returned
  sim::BuildCache own_cache;  // one for the process: cases that share a model build it once
  sim::BuildCache& cache = options.cache ? *options.cache : own_cache;
  auto work = [&] {
    for (int i = next_case(); i >= 0; i = next_case()) {
      if ((options.stop && options.stop->load() != 0) || failed) break;
      CaseResult r;
      try {
        r = runner.Run(spec.cases[static_cast<std::size_t>(i)], cache);
      } catch (...) {
        const std::lock_guard<std::mutex> g(done_lock);
        if (!bug) bug = std::current_exception();
        failed = true;
        break;
      }
      if (r.status == sim::RunStatus::kInterrupted) break;
      slots[static_cast<std::size_t>(i)] = std::move(r);
      const std::lock_guard<std::mutex> g(done_lock);
      ++done;
      if (options.on_case_done) options.on_case_done(done, total);
    }
    ++finished;
  };
  // Static: the main thread is one of the workers. Dynamic: it serves the source meanwhile.
  const int threads = options.source ? std::max(1, options.jobs) : std::max(1, std::min(options.jobs, total));
  std::vector<std::thread> pool;
  for (int t = options.source ? 0 : 1; t < threads; ++t) pool.emplace_back(work);
  if (options.source)
    options.source->Serve([&] { return finished.load() == threads; });
  else
    work();
  for (auto& t : pool) t.join();
  if (bug) std::rethrow_exception(bug);
  std::vector<CaseResult> results;
  for (auto& s : slots)
    if (s) results.push_back(std::move(*s));
  return results;
}

std::string SweepTable(const SweepSpec& spec, const std::vector<CaseResult>& results) {
  std::string t;
  auto cell = [&t](const std::string& text) {  // appends ",text" (+= avoids GCC 12's -Wrestrict false alarm)
    t += ',';
    t += CsvCell(text);
  };
  t += "case";
  for (const auto& k : spec.parameter_keys) cell(k);
  cell("status");
  for (const auto& k : spec.report) cell(k);
  cell("message");
  cell("warnings");
  cell("wall_time [s]");
  t += '\n';
  for (const auto& r : results) {
    t += CaseDirName(r.id);
    for (const auto& k : spec.parameter_keys) {
      std::string v;
      for (const auto& o : spec.cases[static_cast<std::size_t>(r.id)].overrides)
        if (o.key == k) v = o.value;
      cell(v);
    }
    cell(sim::ToString(r.status));
    for (const auto& v : r.values) cell(v);
    cell(r.message);
    cell(r.warnings);
    char time[32] = "";
    if (!r.resumed) std::snprintf(time, sizeof time, "%.4f", r.wall_time);
    cell(time);
    t += '\n';
  }
  return t;
}

std::vector<std::string> MissingReportKeys(const SweepSpec& spec, const std::vector<CaseResult>& results) {
  std::vector<std::string> missing;
  for (std::size_t k = 0; k < spec.report.size(); ++k) {
    bool any_ok = false, found = false;
    for (const auto& r : results)
      if (r.status == sim::RunStatus::kOk) {
        any_ok = true;
        found = found || (k < r.values.size() && !r.values[k].empty());
      }
    if (any_ok && !found) missing.push_back(spec.report[k]);
  }
  return missing;
}

namespace {
constexpr char kSep = '\x1f';  // between fields of an encoded result

std::string Escape(const std::string& s) {
  std::string e;
  for (char c : s) e += c == '\n' ? std::string("\\n") : c == '\\' ? std::string("\\\\") : std::string(1, c);
  return e;
}
std::string Unescape(const std::string& s) {
  std::string u;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      u += s[i + 1] == 'n' ? '\n' : s[i + 1];
      ++i;
    } else {
      u += s[i];
    }
  }
  return u;
}
}  // namespace

std::string EncodeResults(const std::vector<CaseResult>& results) {
  std::string out;
  for (const auto& r : results) {
    char time[40];
    std::snprintf(time, sizeof time, "%.17g", r.wall_time);
    out += std::to_string(r.id) + kSep + std::to_string(static_cast<int>(r.status)) + kSep +
           (r.resumed ? "1" : "0") + kSep + time + kSep + Escape(r.message) + kSep + Escape(r.warnings);
    for (const auto& v : r.values) out += kSep + Escape(v);
    out += '\n';
  }
  return out;
}

std::vector<CaseResult> DecodeResults(const std::string& text) {
  std::vector<CaseResult> results;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i)
      if (i == line.size() || line[i] == kSep) {
        f.push_back(line.substr(start, i - start));
        start = i + 1;
      }
    if (f.size() < 6) continue;
    CaseResult r;
    r.id = std::stoi(f[0]);
    r.status = static_cast<sim::RunStatus>(std::stoi(f[1]));
    r.resumed = f[2] == "1";
    r.wall_time = std::stod(f[3]);
    r.message = Unescape(f[4]);
    r.warnings = Unescape(f[5]);
    for (std::size_t i = 6; i < f.size(); ++i) r.values.push_back(Unescape(f[i]));
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace scole::sweep
