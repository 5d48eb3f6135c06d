#include "plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "scole/core/format.hpp"
#include "scole/core/shortest_text.hpp"

namespace scole::sim::jobs {

std::string KeyOf(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

namespace {

std::string ModelKey(const Scenario& s) {
  return s.model_key + "\nenvironment " + ToString(s.environment.type) + " " + KeyOf(s.environment.gravity) +
         " stiffening basis " + (s.simulation->consistent_stiffening ? "yes" : "no");
}

std::shared_ptr<const BuiltModel> BuildModel(const Scenario& s) {
  model::Spacecraft sc = model::Spacecraft::Build(
      s.model, {s.environment.type == EnvironmentType::kLaboratory, s.environment.gravity});
  // About O, or B; the stiffening basis only when consistent stiffening is asked for.
  dynamics::InertiaIntegrals ii = dynamics::ComputeInertiaIntegrals(sc, s.simulation->consistent_stiffening);
  return std::make_shared<const BuiltModel>(BuiltModel{std::move(sc), std::move(ii)});
}

}  // namespace

Built::Built(const Scenario& s, BuildCache* cache)
    : cache_(s.model_key.empty() ? nullptr : cache), key_(cache_ ? ModelKey(s) : std::string()) {
  model_ = cache_ ? cache_->Get<BuiltModel>(key_, [&] { return BuildModel(s); }) : BuildModel(s);
}

void Reference::Motion(double t, dynamics::ReferenceMotion& r) const {
  const maneuver::AxisState a = At(t);
  if (translation) {
    r.w.setZero();
    r.dw.setZero();
    r.V = a.rate * e;
    r.dV = a.accel * e;
    return;
  }
  r.w = a.rate * e;
  r.dw = a.accel * e;
  r.V = -r.w.cross(P);  // O turns about P
  r.dV = -r.dw.cross(P);
}

Vec6 ZeroOrderResultant(const dynamics::InertiaIntegrals& in, const dynamics::ReferenceMotion& r) {
  const Vec3 p0 = in.m * r.V + r.w.cross(in.S0), h0 = in.S0.cross(r.V) + in.I0 * r.w;
  Vec6 out;
  out.head<3>() = in.m * r.dV - in.S0.cross(r.dw) + r.w.cross(p0);
  out.tail<3>() = in.S0.cross(r.dV) + in.I0 * r.dw + r.w.cross(h0) + r.V.cross(p0);
  return out;
}

namespace {

// The maneuver's profile, planned on the inertia about the axis through P (Sec. VI).
void PlanReference(const Scenario& s, const Built& built, Plan& p) {
  const ManeuverConfig& m = s.maneuver;
  const model::MassProperties mp = built.spacecraft().Mass();
  Reference& ref = p.reference;
  ref.e = m.axis;
  ref.P = (m.about == "center_of_mass") ? mp.center_of_mass : s.model.FindPoint(m.about)->x;
  if (p.laboratory) ref.P = built.spacecraft().pivot();  // the joint B (placed by the model's suspension)
  ref.translation = m.translation;
  p.planning_inertia = m.translation ? mp.mass : m.axis.dot(mp.InertiaAbout(ref.P) * m.axis);
  const double I = p.planning_inertia;
  if (m.type == ManeuverConfig::Type::kBangBang) {
    auto b = std::make_shared<const maneuver::BangBang>(I, m.angle, m.max_moment, m.actuator_rate, m.sample_period);
    p.bang = b.get();
    ref.profile = std::move(b);
  } else if (m.type == ManeuverConfig::Type::kCycloid) {
    ref.profile = std::make_shared<const maneuver::Cycloid>(I, m.angle, m.duration);
  } else if (m.type == ManeuverConfig::Type::kTable) {
    ref.profile = std::make_shared<const maneuver::TableProfile>(I, m.table_time, m.table_angle, m.table_end);
  } else if (m.type == ManeuverConfig::Type::kSpinUp) {
    ref.profile = std::make_shared<const maneuver::SpinUp>(I, m.ramp_time, m.rate);
  } else if (m.type == ManeuverConfig::Type::kConstantRate) {
    ref.profile = std::make_shared<const maneuver::ConstantRate>(m.rate);
  }
  p.maneuver_end = ref.profile ? ref.profile->final_time() : 0.0;
  p.prescribed = ref.profile && m.ResolvedDrive() == maneuver::Drive::kPrescribed;
}

// "1.2e+07": a count for a message.
std::string CountText(double n) { return Fmt("%.3g", n); }

void PlanOutputs(const Scenario& s, const SimulationConfig& c, Plan& p) {
  p.end_time = c.duration > 0 ? c.duration : p.maneuver_end + 2.0;
  if (const auto problem = OutputRowsProblem(p.end_time, c.output_step))
    throw InputError({s.file}, "simulation.output_step", problem->message, ShortestText(c.output_step), problem->allowed);
  const double rows = std::max(1.0, std::round(p.end_time / c.output_step));  // <= kMaxOutputRows
  p.steps = static_cast<int>(rows);
  p.output_times.reserve(static_cast<std::size_t>(p.steps));
  for (int i = 1; i <= p.steps; ++i) p.output_times.push_back(p.end_time * i / p.steps);
}

// The maneuver's breakpoints and time scale as the solver's step bounds (kForcedStepFraction).
void PlanStepBounds(const Scenario& s, Plan& p) {
  integrate::StepBounds& b = p.step_bounds;
  b.max_step_free = p.end_time / p.steps;  // the free response: at most one output interval per step
  const maneuver::RotationProfile* profile = p.reference.profile.get();
  if (!profile) return;
  b.breakpoints = profile->breakpoints();
  b.forcing_end = profile->forcing_end();
  const double scale = profile->time_scale();
  if (!std::isfinite(scale)) return;  // theta'' never changes: nothing to resolve
  b.max_step_forced = kForcedStepFraction * scale;
  const double steps = std::min(b.forcing_end, p.end_time) / b.max_step_forced;
  if (!(steps <= static_cast<double>(kMaxForcedSteps)))
    throw InputError({s.file}, "maneuver",
                     "its shortest time scale, " + ShortestText(scale) + " s, over its " +
                         ShortestText(std::min(b.forcing_end, p.end_time)) + " s needs " + CountText(steps) +
                         " solver steps (" + ShortestText(kForcedStepFraction) + " of the time scale each)",
                     "", "at most " + CountText(kMaxForcedSteps) +
                         " steps: a maneuver whose fastest change is not so far below its length (table rows farther "
                         "apart, a lower maneuver.actuator_rate)");
}

/// A duration that stops the run before its maneuver ends: every after-maneuver figure then
/// describes a maneuver in progress.
void WarnShortRun(const SimulationConfig& c, Plan& p) {
  if (!(c.duration > 0 && p.maneuver_end > c.duration)) return;
  char text[320];
  std::snprintf(text, sizeof text,
                "simulation.duration = %g s ends before the maneuver does (%.6g s): the run stops mid-maneuver, so "
                "the final and after-maneuver values (energy.final ...) describe a maneuver in progress",
                c.duration, p.maneuver_end);
  p.warnings.emplace_back(text);
}

void PlanSolver(const SimulationConfig& c, Plan& p) {
  p.solver.method = c.solver.method;
  p.solver.rtol = c.solver.rtol;
  p.solver.atol = c.solver.atol;
  const EnvironmentType env = p.scenario->environment.type;
  p.solver.max_order = c.solver.max_order == kAuto
                           ? SimulationConfig::ResolvedMaxOrder(c.equations, env, c.solver.method)
                           : c.solver.max_order;
  p.solver.Validate();
  p.stiffening = c.consistent_stiffening ? dynamics::Stiffening::kConsistent : dynamics::Stiffening::kConventional;
}

// The pictures that draw the deformed structure need the first-order deformation of a
// free-space run (a scenario file asking otherwise is rejected with its line by the reader,
// PicturesConfig::Use; this catches a scenario built in code).
void CheckPictures(const Scenario& s, Plan& p) {
  if (!s.pictures) return;
  const PicturesConfig& pc = *s.pictures;
  p.record_motion = !pc.timelapse.times.empty() || !pc.frames.times.empty() || pc.paraview;
  if (p.record_motion && (p.nonlinear || s.environment.type != EnvironmentType::kSpace))
    throw InputError({}, "output",
                     "time-lapses, frames and ParaView series draw the first-order deformation of a free-space run",
                     std::string(ToString(s.simulation->equations)) + " in " + ToString(s.environment.type),
                     "environment.type: space with simulation.equations: first_order or quasi_modal, or plots only");
  // An instant after the run is an input error before it (the reader has checked those after a
  // written duration, with their line; here the default end, the maneuver's + 2 s).
  for (const auto& [key, times] : {std::pair{"output.timelapse.times", &pc.timelapse.times},
                                   std::pair{"output.frames.times", &pc.frames.times}})
    for (std::size_t k = 0; k < times->size(); ++k)
      if ((*times)[k] > p.end_time)
        throw InputError({s.file}, std::string(key) + "[" + std::to_string(k) + "]", "an instant after the end of the run",
                         ShortestText((*times)[k]), "times up to the end of the run, " + ShortestText(p.end_time) + " s");
}

// The appendage's largest distance from the pivot, and the node there (the first of equals).
std::pair<double, int> AppendageSpan(const model::Spacecraft& sc) {
  double span = 0;
  int node = -1;
  for (int i = 0; i < sc.mesh().num_nodes(); ++i) {
    if (sc.roles()[i] != model::NodeRole::kAppendage) continue;
    const double d = (sc.mesh().nodes[i] - sc.pivot()).norm();
    if (node < 0 || d > span) span = d, node = i;
  }
  return {span, node};
}

}  // namespace

std::vector<double> TabulationTimes(const Plan& p, int per_output) {
  const std::size_t n = static_cast<std::size_t>(per_output) * static_cast<std::size_t>(p.steps);  // <= 4e7 (kMaxOutputRows)
  const integrate::StepBounds& b = p.step_bounds;
  const double h_uniform = p.end_time / static_cast<double>(n);
  const double forced_end = std::min(b.forcing_end, p.end_time);
  std::vector<double> t;
  std::size_t i = 0;
  if (b.max_step_forced > 0 && b.max_step_forced < h_uniform && forced_end > 0) {
    // Finer than the output grid while the forcing acts (at most kMaxForcedSteps: PlanStepBounds).
    const auto m = static_cast<std::size_t>(std::ceil(forced_end / b.max_step_forced));
    for (std::size_t k = 0; k < m; ++k) t.push_back(forced_end * static_cast<double>(k) / static_cast<double>(m));
    while (i <= n && p.end_time * static_cast<double>(i) / static_cast<double>(n) < forced_end) ++i;
  }
  for (; i <= n; ++i) t.push_back(p.end_time * static_cast<double>(i) / static_cast<double>(n));
  for (double bp : b.breakpoints)
    if (bp > 0 && bp < p.end_time) t.push_back(bp);
  std::sort(t.begin(), t.end());
  // Each instant once (a breakpoint on a grid point): an interpolation needs distinct knots.
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

void CheckRecordSize(const Plan& p, std::size_t count, std::size_t bytes_each, const std::string& what) {
  const double bytes = static_cast<double>(count) * static_cast<double>(bytes_each);
  if (bytes <= static_cast<double>(kMaxRecordBytes)) return;
  throw InputError({p.scenario->file}, "simulation.output_step",
                   what + " would take " + Fmt("%.3g", bytes / (1 << 30)) + " GiB (" + CountText(static_cast<double>(count)) +
                       " x " + CountText(static_cast<double>(bytes_each)) + " bytes)",
                   ShortestText(p.simulation().output_step),
                   "at most " + Fmt("%.3g", static_cast<double>(kMaxRecordBytes) / (1 << 30)) +
                       " GiB: a larger simulation.output_step, a shorter simulation.duration or fewer simulation.modes");
}

void CheckSimulationSize(const Scenario& s) {
  const double n = 6.0 + static_cast<double>(model::EstimatedDofs(s.model));
  const double bytes = kDenseCopies * n * n * sizeof(double);
  if (bytes <= static_cast<double>(kMaxDenseBytes)) return;
  const double n_max = std::floor(std::sqrt(static_cast<double>(kMaxDenseBytes) / (kDenseCopies * sizeof(double)))) - 6;
  throw InputError({s.file}, "model",
                   "a simulation of this model (up to " + CountText(n - 6) + " degrees of freedom) needs about " +
                       Fmt("%.3g", bytes / (1 << 30)) + " GiB for its dense N x N matrices",
                   s.model_file,
                   "at most " + Fmt("%.3g", static_cast<double>(kMaxDenseBytes) / (1 << 30)) + " GiB, about " +
                       CountText(n_max) +
                       " degrees of freedom for a simulation (the modes alone: up to 30000): fewer elements or a "
                       "lower mesh.refinement");
}

Plan MakePlan(const Scenario& s, const Built& built) {
  Plan p;
  p.scenario = &s;
  const SimulationConfig& c = *s.simulation;
  p.laboratory = s.environment.type == EnvironmentType::kLaboratory;
  p.orbit = s.environment.type == EnvironmentType::kOrbit;
  p.nonlinear = c.equations == SimulationConfig::Equations::kNonlinear;
  PlanReference(s, built, p);
  PlanOutputs(s, c, p);
  PlanStepBounds(s, p);
  p.warnings = s.warnings;
  WarnShortRun(c, p);
  PlanSolver(c, p);
  p.schemes = s.actuation.schemes;
  if (p.schemes.empty()) p.schemes.push_back({"shuttle", maneuver::SchemeSpec::Type::kShuttle, {}});
  CheckPictures(s, p);
  if (p.record_motion)  // per scheme and output time the deformed structure (RecordMotion)
    CheckRecordSize(p, (p.output_times.size() + 1) * p.schemes.size(),
                    sizeof(double) * (static_cast<std::size_t>(built.spacecraft().num_full()) + 12 + 1),
                    "the pictures' motion (every output time of every scheme)");
  std::tie(p.span, p.tip_node) = AppendageSpan(built.spacecraft());
  p.free_rotation = p.reference.profile && !p.reference.translation && s.environment.type == EnvironmentType::kSpace;
  return p;
}

}  // namespace scole::sim::jobs
