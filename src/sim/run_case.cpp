// One scenario run into an output directory (the command line, each sweep case).
#include "scole/sim/run_case.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "scole/io/config_node.hpp"
#include "scole/core/error.hpp"
#include "scole/io/hdf5_results.hpp"
#include "scole/io/json.hpp"
#include "scole/sim/modal_job.hpp"

namespace scole::sim {

const char* ToString(RunStatus s) {
  switch (s) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kInputError: return "input_error";
    case RunStatus::kNumericalFailure: return "numerical_failure";
    case RunStatus::kInterrupted: return "interrupted";
  }
  return "?";
}

int ExitCode(RunStatus s, int signal_number) {
  switch (s) {
    case RunStatus::kOk: return 0;
    case RunStatus::kInputError: return 1;
    case RunStatus::kNumericalFailure: return 2;
    case RunStatus::kInterrupted: return 128 + signal_number;
  }
  return 3;
}

std::string CaseConfigText(const std::string& config, const std::vector<io::ConfigOverride>& overrides,
                           BuildCache* cache) {
  try {
    return PrintScenario(LoadScenario(config, overrides, cache));
  } catch (const InputError&) {
  }
  try {
    return "# scole-sim: " + config + " with the overrides applied (it does not load)\n" +
           io::OverriddenYamlText(config, overrides) + "\n";
  } catch (const InputError&) {
    return "";
  }
}

namespace {

/// The job's files and report.
struct JobOutput {
  std::string summary, report;
  std::vector<std::pair<std::string, std::string>> files;  // summary.json first
};

JobOutput RunJob(const Scenario& scenario, const ProgressFn& progress, const std::atomic<int>* stop,
                 BuildCache* cache) {
  JobOutput o;
  if (scenario.simulation) {
    auto hook = [&](double t, double t_end) {
      if (stop && stop->load() != 0) throw Interrupted();
      if (progress) progress(t, t_end);
    };
    SimulationJobResult r = RunSimulationJob(scenario, hook, cache);
    o.summary = r.summary.Dump();
    o.files = {{"summary.json", o.summary}, {"history.csv", std::move(r.history_csv)}};
    for (auto& f : r.files) o.files.push_back(std::move(f));  // matrices, tables, pictures
    o.report = std::move(r.report);
  } else {
    ModalJobResult r = RunModalJob(scenario);
    if (stop && stop->load() != 0) throw Interrupted();
    o.summary = r.summary.Dump();
    o.files = {{"summary.json", o.summary}, {"modes.csv", std::move(r.modes_csv)}};
    for (auto& f : r.files) o.files.push_back(std::move(f));  // mode pictures
    o.report = std::move(r.report);
  }
  return o;
}

/// error.json's common part (docs/results.md).
io::Json ErrorJson(RunStatus s, const std::string& message) {
  io::Json j = io::Json::Object();
  j["status"] = ToString(s);
  j["exit_code"] = ExitCode(s);
  j["message"] = message;
  return j;
}

/// results.h5: the job's CSV tables and its summary.
std::string Hdf5Of(const JobOutput& job) {
  std::vector<std::pair<std::string, std::string>> tables;
  for (const auto& [name, text] : job.files)
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".csv") == 0) tables.emplace_back(name, text);
  return io::Hdf5ResultsImage(job.summary, tables);
}

io::Json InputErrorJson(const InputError& e) {
  io::Json j = ErrorJson(RunStatus::kInputError, e.what());
  j["file"] = e.where().file;
  if (e.where().line > 0) j["line"] = e.where().line;
  if (e.where().column > 0) j["column"] = e.where().column;
  if (!e.key().empty()) j["key"] = e.key();
  return j;
}

io::Json NumericalErrorJson(const NumericalError& e) {
  io::Json j = ErrorJson(RunStatus::kNumericalFailure, e.what());
  j["solver_flag"] = e.flag();
  j["last_good_time"] = e.last_good_time();  // null when there is no time axis (NaN)
  return j;
}

/// Writes DIR/error.json (and config.yaml for a sweep case); a directory that cannot take it
/// is added to the message.
void WriteError(const RunRequest& q, io::Json error, const std::string& config_text, std::string& message) {
  if (q.out_dir.empty()) return;
  error["config"] = q.config;
  io::AtomicOutputs out(q.out_dir);
  out.Add("error.json", error.Dump());
  if (q.write_config && !config_text.empty()) out.Add("config.yaml", config_text);
  try {
    out.Commit();
  } catch (const InputError& e) {
    message += std::string("; and error.json could not be written: ") + e.what();
  }
}

}  // namespace

RunOutcome RunCase(const RunRequest& q) {
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome o;
  auto finish = [&](RunStatus s) {
    o.status = s;
    o.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return o;
  };
  try {
    const Scenario scenario = LoadScenario(q.config, q.overrides, q.cache);
    o.config_text = PrintScenario(scenario);
    JobOutput job = RunJob(scenario, q.progress, q.stop, q.cache);
    if (!q.out_dir.empty()) {
      io::AtomicOutputs out(q.out_dir);
      if (q.hdf5 || (scenario.pictures && scenario.pictures->hdf5)) out.Add("results.h5", Hdf5Of(job));  // before the tables are moved out of `job`
      for (auto& [name, text] : job.files) out.Add(name, std::move(text));
      if (q.write_config) out.Add("config.yaml", o.config_text);
      out.Commit();
      std::error_code ec;
      std::filesystem::remove(std::filesystem::path(q.out_dir) / "error.json", ec);
    }
    o.summary_json = std::move(job.summary);
    o.report = std::move(job.report);
    return finish(RunStatus::kOk);
  } catch (const Interrupted&) {
    return finish(RunStatus::kInterrupted);
  } catch (const InputError& e) {
    o.message = e.what();
    if (o.config_text.empty()) o.config_text = CaseConfigText(q.config, q.overrides, q.cache);
    // An output directory that cannot be written cannot hold error.json either.
    if (e.key() != "-o") WriteError(q, InputErrorJson(e), o.config_text, o.message);
    return finish(RunStatus::kInputError);
  } catch (const NumericalError& e) {
    o.message = e.what();
    if (!e.flag().empty()) o.message += " [" + e.flag() + "]";
    WriteError(q, NumericalErrorJson(e), o.config_text, o.message);
    return finish(RunStatus::kNumericalFailure);
  }
}

}  // namespace scole::sim
