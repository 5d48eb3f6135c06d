// One scenario run into an output directory (the command line, each sweep case).
#include "scole/sim/run_case.hpp"

#include <chrono>
#include <cmath>
#include <new>
#include <string>

#include "jobs/build_stage.hpp"
#include "scole/core/error.hpp"
#include "scole/io/atomic_outputs.hpp"
#include "scole/io/config_node.hpp"
#include "scole/io/csv.hpp"
#include "scole/io/hdf5_results.hpp"
#include "scole/io/json.hpp"
#include "scole/io/sha256.hpp"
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

/// The job's results: summary.json's text, the tables, the other files, the report.
struct JobOutput {
  io::Json summary;
  std::string summary_text, report;
  std::vector<std::string> notes, warnings;
  std::vector<Table> tables;
  std::vector<std::pair<std::string, std::string>> files;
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
    o.summary = std::move(r.summary);
    o.tables = std::move(r.tables);
    o.files = std::move(r.files);  // matrices, pictures
    o.report = std::move(r.report);
    o.notes = std::move(r.notes);
    o.warnings = std::move(r.warnings);
  } else {
    ModalJobResult r = RunModalJob(scenario);
    if (stop && stop->load() != 0) throw Interrupted();
    o.summary = std::move(r.summary);
    o.tables = std::move(r.tables);
    o.files = std::move(r.files);  // mode pictures
    o.report = std::move(r.report);
    o.notes = std::move(r.notes);
    o.warnings = std::move(r.warnings);
  }
  o.summary_text = o.summary.Dump();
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

/// Writes DIR/error.json (and config.yaml for a sweep case) as DIR's whole new content, the
/// files of an earlier successful result kept beside it (a sweep case's finished result is
/// left as it is, with no error.json); a directory that cannot take it is added to the message.
void WriteError(const RunRequest& q, io::Json error, const std::string& config_text, std::string& message) {
  if (q.out_dir.empty()) return;
  if (q.failure_keeps_results) {
    const auto m = io::VerifiedManifest(q.out_dir, false);
    if (m && m->Find("status") && m->Find("status")->Text() == "ok") return;
  }
  error["config"] = q.config;
  io::AtomicOutputs out(q.out_dir);
  out.SetStatus(error.Find("status")->Text());
  out.Add("error.json", error.Dump());
  if (q.write_config && !config_text.empty()) out.Add("config.yaml", config_text);
  out.KeepEarlierResult();
  if (q.stale_cleaned_by_caller) out.SkipStaleCleanup();
  try {
    out.Commit();
  } catch (const InputError& e) {
    message += std::string("; and error.json could not be written: ") + e.what();
  }
}

/// One input file's entry in the manifest (`inputs.files`), its digest appended to `all`.
void AddInput(io::Json& files, std::string& all, const std::string& what, const std::string& path) {
  if (path.empty()) return;
  const auto d = io::Sha256OfFile(path);
  io::Json f = io::Json::Object();
  f["role"] = what;
  f["path"] = path;
  f["size"] = d ? static_cast<double>(d->size) : -1.0;
  f["sha256"] = d ? d->sha256 : std::string("unreadable");
  all += what + '\0' + path + '\0' + (d ? d->sha256 : std::string("unreadable")) + '\n';
  files.Push(std::move(f));
}

}  // namespace

InputsDigest DigestInputs(const Scenario& s, const std::string& config_text) {
  InputsDigest d;
  d.files = io::Json::Array();
  std::string all = std::string("scenario") + '\0' + io::Sha256Hex(config_text) + '\n';
  AddInput(d.files, all, "scenario", s.file);
  AddInput(d.files, all, "model", s.model_file);
  if (!s.resolved_model.empty()) all += std::string("resolved model") + '\0' + io::Sha256Hex(s.resolved_model) + '\n';
  AddInput(d.files, all, "urdf", s.model.rigid_parts_urdf);
  for (const auto& mesh : s.model.visual_meshes) AddInput(d.files, all, "mesh", mesh.file);
  AddInput(d.files, all, "reference", s.reference_file);
  d.sha256 = io::Sha256Hex(all);
  return d;
}

InputsDigest CaseInputs(const std::string& config, const std::vector<io::ConfigOverride>& overrides,
                        BuildCache* cache) {
  try {
    const Scenario s = LoadScenario(config, overrides, cache);
    return DigestInputs(s, PrintScenario(s));
  } catch (const InputError&) {
    return {};
  }
}

RunOutcome RunCase(const RunRequest& q) {
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome o;
  auto finish = [&](RunStatus s) {
    o.status = s;
    o.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return o;
  };
  try {
    if (!q.out_dir.empty()) io::CheckOutputDir(q.out_dir, !q.stale_cleaned_by_caller);  // before any work ("-o")
    const Scenario scenario = LoadScenario(q.config, q.overrides, q.cache);
    o.config_text = PrintScenario(scenario);
    JobOutput job = RunJob(scenario, q.progress, q.stop, q.cache);
    if (!q.out_dir.empty()) {
      io::AtomicOutputs out(q.out_dir);
      // The tables twice from the same doubles: CSV text, and (asked for) HDF5 at full precision.
      if (q.hdf5 || (scenario.pictures && scenario.pictures->hdf5))
        out.Add("results.h5", io::Hdf5ResultsImage(job.summary_text, job.tables));
      out.Add("summary.json", job.summary_text);
      for (const Table& t : job.tables) out.Add(t.name + ".csv", io::CsvText(t));
      for (auto& [name, text] : job.files) out.Add(name, std::move(text));
      if (q.write_config) out.Add("config.yaml", o.config_text);
      // With model overrides the resolved model, which config.yaml names (PrintScenario).
      if (!scenario.resolved_model.empty()) out.Add("model.yaml", scenario.resolved_model);
      if (q.stale_cleaned_by_caller) out.SkipStaleCleanup();
      InputsDigest inputs = DigestInputs(scenario, o.config_text);
      out.SetInputs(std::move(inputs.sha256), std::move(inputs.files));
      out.Commit();  // DIR's whole new content: an earlier run's files and error.json are gone
    }
    o.summary = std::move(job.summary);
    o.report = std::move(job.report);
    o.notes = std::move(job.notes);
    o.warnings = std::move(job.warnings);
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
  } catch (const std::bad_alloc&) {
    // Input too large for this machine (the stack is unwound: what was built is freed). The
    // stage is the innermost one that was running (jobs/build_stage.hpp).
    const std::string stage = jobs::BuildStage::TakeFailed();
    const InputError e({q.config}, "", "too large for this machine: memory ran out while " +
                                           (stage.empty() ? std::string("reading the scenario or writing the results") : stage),
                       "", "a smaller model, fewer output rows (a larger simulation.output_step) or more memory");
    o.message = e.what();
    WriteError(q, InputErrorJson(e), o.config_text, o.message);
    return finish(RunStatus::kInputError);
  }
}

}  // namespace scole::sim
