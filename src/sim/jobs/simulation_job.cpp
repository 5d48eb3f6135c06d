// The simulation job as a pipeline of values: the model built (or taken from the cache), the
// run planned and checked, integrated by the Run* of its equations, the analyses beside it,
// then formatted; the pictures drawn from the same record.
#include "scole/sim/simulation_job.hpp"

#include <chrono>
#include <optional>
#include <string>

#include "analyses.hpp"
#include "build_stage.hpp"
#include "plan.hpp"
#include "runs.hpp"
#include "summarise.hpp"

namespace scole::sim {
namespace {

jobs::RunRecord Run(const jobs::Plan& plan, const jobs::Built& built, const ProgressFn& progress) {
  if (plan.nonlinear && plan.laboratory) return jobs::RunLaboratory(plan, built, progress);
  if (plan.nonlinear) return jobs::RunNonlinear(plan, built, progress);
  if (plan.laboratory || plan.orbit) return jobs::RunTabulated(plan, built, progress);
  return jobs::RunFirstOrder(plan, built, progress);
}

jobs::Analyses Analyse(const jobs::Plan& plan, const jobs::Built& built, const jobs::RunRecord& record) {
  jobs::Analyses a;
  a.matrices = jobs::FreeSpaceMatrices(plan, built);
  if (plan.free_rotation) {
    a.forces = jobs::DistributedForces(plan, built);
    a.zero_order_moments = jobs::ZeroOrderMoments(plan, built, record.times);
  }
  return a;
}

std::vector<NamedFile> Pictures(const jobs::Plan& plan, const jobs::Built& built, jobs::RunRecord& record,
                                const jobs::Analyses& analyses, std::vector<std::string>& warnings) {
  const Scenario& s = *plan.scenario;
  if (!s.pictures) return {};
  std::vector<SchemeMotion> motions;
  if (plan.record_motion)
    for (jobs::SchemeRecord& R : record.schemes) motions.push_back(std::move(R.motion));
  return MakePictures(*s.pictures, built.spacecraft(), motions, jobs::PlotDataOf(plan, record, analyses),
                      &warnings);
}

}  // namespace

SimulationJobResult RunSimulationJob(const Scenario& s, const ProgressFn& progress, BuildCache* cache) {
  const auto started = std::chrono::steady_clock::now();  // setup (model, integrals, modes) included
  jobs::CheckSimulationSize(s);  // before anything is built
  std::optional<jobs::BuildStage> stage;
  stage.emplace("building the model (mesh, matrices, inertia integrals, modes: up to " +
                std::to_string(model::EstimatedDofs(s.model)) + " degrees of freedom)");
  const jobs::Built built(s, cache);
  stage.emplace("planning the run");
  const jobs::Plan plan = jobs::MakePlan(s, built);
  stage.emplace("building and integrating the equations of motion (" + std::to_string(plan.output_times.size()) +
                " output rows, " + std::to_string(plan.schemes.size()) + " schemes)");
  jobs::RunRecord record = Run(plan, built, progress);
  stage.emplace("the analyses and results of the run (" + std::to_string(record.dof) + " degrees of freedom)");
  const jobs::Analyses analyses = Analyse(plan, built, record);

  SimulationJobResult out;
  out.warnings = plan.warnings;
  out.summary = jobs::SummaryJson(plan, built, record, analyses, started);
  out.notes = jobs::RunNotes(plan, record);
  out.report = jobs::Report(plan, record, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  out.tables.push_back(jobs::HistoryTable(plan, record, analyses));
  if (record.eigen) out.tables.push_back(jobs::EigenTable(plan, *record.eigen));
  if (analyses.forces) out.tables.push_back(jobs::ForceDistributionTable(plan, built, *analyses.forces));
  out.files = jobs::MatrixFiles(plan, record.matrices);
  for (auto& f : jobs::MatrixFiles(plan, analyses.matrices)) out.files.push_back(std::move(f));
  // After the integration and every result: a picture that cannot be drawn is a warning.
  stage.emplace("drawing the pictures");
  for (auto& f : Pictures(plan, built, record, analyses, out.warnings)) out.files.push_back(std::move(f));
  if (!out.warnings.empty()) out.summary["warnings"] = out.warnings;
  return out;
}

}  // namespace scole::sim
