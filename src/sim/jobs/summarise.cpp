// A finished run formatted: summary.json, the report, the tables, the matrix files.
#include "summarise.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <sstream>

#include "scole/core/format.hpp"

namespace scole::sim::jobs {
namespace {

// Small-motion range: elastic rotations of 0.1 rad (the linear kinematics u = Phi q err by
// ~theta^2/6 = 0.2 %) or deflections of 5 % of the appendage's span.
constexpr double kMaxRotation = 0.1, kMaxDeflectionShare = 0.05;
constexpr double kDeg = 180 / std::numbers::pi;
// A nonlinear run's free-free flexible energy is a linear measure, exact as the residual motion
// goes to zero; it moves by ~1e-5 to 1e-4 after a slew that leaves millimetres on a 10-m beam
// (tests/sim/residual_test.cpp). More than this and a note says the number is approximate.
constexpr double kNonlinearResidualVariation = 1e-3;

double Final(const std::vector<double>& v) { return v.empty() ? 0.0 : v.back(); }
double Peak(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

double PeakRate(const Plan& plan, const RunRecord& record) {
  double peak = 0;
  for (double t : record.times) peak = std::max(peak, std::abs(plan.reference.At(t).rate));
  return peak;
}

bool SmallMotion(const Plan& plan, const SchemeRecord& R) {
  return R.max_rotation <= kMaxRotation && R.max_deflection <= kMaxDeflectionShare * plan.span;
}

void SimulationJson(const Plan& plan, const RunRecord& record, std::chrono::steady_clock::time_point started,
                    io::Json& js) {
  const SimulationConfig& c = plan.simulation();
  const auto now = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(now - started).count();
  const double setup = std::chrono::duration<double>(record.setup_done - started).count();
  js["equations"] = ToString(c.equations);
  js["dof"] = record.dof;
  js["steps"] = static_cast<int>(record.stats.steps);
  js["rhs_evals"] = static_cast<int>(record.stats.rhs_evals);
  js["jacobian_evals"] = static_cast<int>(record.stats.jac_evals);
  js["linear_solver_setups"] = static_cast<int>(record.stats.lin_setups);
  js["wall_time_s"] = wall;
  js["setup_time_s"] = setup;
  js["integration_time_s"] = wall - setup;
  js["end_time"] = plan.end_time;
  js["stiffening"] = c.consistent_stiffening ? "consistent" : "conventional";
  js["solver"]["method"] = NameOf(c.solver.method);
  js["solver"]["rtol"] = c.solver.rtol;
  js["solver"]["atol"] = c.solver.atol;
  js["solver"]["max_order"] = plan.solver.max_order;  // `auto` resolved (0: CVODE's default)
}

void ManeuverJson(const Plan& plan, const RunRecord& record, io::Json& jm) {
  const ManeuverConfig& m = plan.scenario->maneuver;
  jm["final_time"] = plan.maneuver_end;
  jm["switch_times"] = plan.reference.profile->switch_times();
  jm["peak_rate"] = PeakRate(plan, record);
  jm["motion"] = m.translation ? "translation" : "rotation";
  jm["drive"] = plan.prescribed ? "prescribed" : "moment";
  jm[m.translation ? "mass" : "inertia_about_axis"] = plan.planning_inertia;
  if (plan.bang && m.sample_period > 0) {
    const maneuver::AxisState err = plan.bang->final_error();
    jm["sample_period"] = m.sample_period;
    jm["final_error"] = err.angle;  // overshoot past the target [rad or length]
    jm["final_rate"] = err.rate;    // at final_time
    jm["residual_rate"] = plan.bang->residual_rate();  // kept once the moment has decayed
  }
}

// Over all schemes, and per scheme under validity.by_scheme.
void ValidityJson(const Plan& plan, const RunRecord& record, io::Json& jv) {
  double max_defl = 0, max_rot = 0;
  bool small = true;
  for (const SchemeRecord& R : record.schemes) {
    io::Json& v = jv["by_scheme"][R.name];
    v["max_deflection"] = R.max_deflection;
    v["max_rotation_rad"] = R.max_rotation;
    v["small_motion"] = SmallMotion(plan, R);
    small = small && SmallMotion(plan, R);
    max_defl = std::max(max_defl, R.max_deflection);
    max_rot = std::max(max_rot, R.max_rotation);
  }
  jv["max_deflection"] = max_defl;
  jv["max_rotation_rad"] = max_rot;
  jv["span"] = plan.span;
  jv["small_motion"] = small;
}

// The tip's elastic displacement per scheme (record.hpp TipRecord).
void TipJson(const Plan& plan, const Built& built, const RunRecord& record, io::Json& jt) {
  if (plan.tip_node < 0) return;
  const Vec3& x = built.spacecraft().mesh().nodes[plan.tip_node];
  jt["node"] = plan.tip_node;
  jt["position"] = x;
  for (const SchemeRecord& R : record.schemes) {
    if (!R.tip.any) continue;
    io::Json& j = jt["by_scheme"][R.name];
    j["min"] = R.tip.min;
    j["min_time"] = R.tip.min_time;
    j["max"] = R.tip.max;
    j["max_time"] = R.tip.max_time;
    j["final"] = R.tip.final;
  }
}

io::Json EigenJson(const Plan& plan, const EigenHistory& eigen) {
  io::Json j;
  j["times"] = eigen.times;
  j["real_parts"] = eigen.real_parts;
  j["frequencies_hz"] = eigen.frequencies_hz;
  j["equations"] = ToString(plan.simulation().equations);
  j["dof"] = eigen.dof;
  return j;
}

// The extremes of one history over the record's times (NaN rows skipped): max |.|, least and
// largest with their times, the end value, and the peak-to-peak from the maneuver's end.
void ExtremesJson(const std::vector<double>& t, const std::vector<double>& v, double after, bool sensor,
                  io::Json& j) {
  double lo = 0, hi = 0, t_lo = 0, t_hi = 0, lo_after = 0, hi_after = 0, fin = 0;
  bool any = false, any_after = false;
  for (std::size_t i = 0; i < v.size() && i < t.size(); ++i) {
    if (std::isnan(v[i])) continue;
    if (!any || v[i] < lo) lo = v[i], t_lo = t[i];
    if (!any || v[i] > hi) hi = v[i], t_hi = t[i];
    if (t[i] >= after) {
      lo_after = any_after ? std::min(lo_after, v[i]) : v[i];
      hi_after = any_after ? std::max(hi_after, v[i]) : v[i];
      any_after = true;
    }
    fin = v[i];
    any = true;
  }
  if (sensor) {
    j["max_abs"] = std::max(std::abs(lo), std::abs(hi));
    j["min"] = lo;
    j["min_time"] = t_lo;
    j["max"] = hi;
    j["max_time"] = t_hi;
    j["final"] = fin;
    j["peak_to_peak_after_maneuver"] = hi_after - lo_after;
  } else {  // a non-negative error: its peak, over the run and after the maneuver
    j["peak"] = hi;
    j["peak_time"] = t_hi;
    j["peak_after_maneuver"] = hi_after;
    j["final"] = fin;
  }
}

// Sensors, lines of sight and the attitude error per scheme (record.hpp, probes.hpp).
void ProbesJson(const Plan& plan, const RunRecord& record, io::Json& j) {
  for (std::size_t c = 0; c < record.probe_columns.size(); ++c) {
    const ProbeColumn& col = record.probe_columns[c];
    if (col.kind == ProbeColumn::Kind::kHistory) continue;
    for (const SchemeRecord& R : record.schemes) {
      if (R.probes.values.size() <= c) continue;
      const bool load = col.kind == ProbeColumn::Kind::kLoad;
      const bool sensor = col.kind == ProbeColumn::Kind::kSensor || load;
      io::Json& at = load     ? j["loads"][col.group][R.name][col.key]
                     : sensor ? j["sensors"][col.group][R.name][col.key]
                     : col.group == "attitude" ? j["attitude"]["error"][R.name]
                                               : j["pointing"][col.group][R.name];
      ExtremesJson(record.times, R.probes.values[c], plan.maneuver_end, sensor, at);
    }
  }
}

// Why a run has no residual vibration (empty: it has one).
std::string NoResidualReason(const Plan& plan) {
  if (plan.laboratory)
    return "the laboratory's residual vibration (on the modes of the hanging structure) is not computed";
  if (plan.orbit)
    return "the orbit's residual vibration is not computed (gravity gradient and the orbital rate couple the rigid "
           "and flexible motion: the free-free modes are not those of the orbiting structure)";
  if (plan.prescribed)
    return "prescribed drive: the body is held on the reference, so after the maneuver the structure is the "
           "appendage clamped to a body at rest and energy.final is itself the residual vibration";
  const maneuver::RotationProfile* p = plan.reference.profile.get();
  if (p && !p->ends_at_rest()) return "the maneuver does not end at rest: no residual vibration";
  if (p && plan.end_time < plan.maneuver_end)
    return "the run ends (" + Fmt("%.6g", plan.end_time) + " s) before the maneuver does (" +
           Fmt("%.6g", plan.maneuver_end) + " s): no residual vibration";
  return "";
}

// When the residual is measured from: the maneuver's end (0: no maneuver) [s].
double ResidualAfter(const Plan& plan) { return plan.reference.profile ? plan.maneuver_end : 0.0; }

// (max - min) / max of a scheme's free-free flexible energy over the output times from `after`.
double ResidualVariation(const Plan& plan, const RunRecord& record, const ResidualRecord& r) {
  const double after = ResidualAfter(plan);
  double lo = r.energy.back(), hi = r.energy.back();
  for (std::size_t i = 0; i < r.energy.size() && i < record.times.size(); ++i)
    if (record.times[i] >= after) lo = std::min(lo, r.energy[i]), hi = std::max(hi, r.energy[i]);
  return hi > 0 ? (hi - lo) / hi : 0.0;
}

bool HasResidual(const Plan& plan, const RunRecord& record) {
  return NoResidualReason(plan).empty() && !record.schemes.empty() && !record.schemes[0].residual.energy.empty();
}

// residual.*: the free-free flexible energy after the maneuver (record.hpp ResidualRecord).
void ResidualJson(const Plan& plan, const RunRecord& record, io::Json& j) {
  io::Json& jr = j["residual"];
  if (!HasResidual(plan, record)) {
    const std::string why = NoResidualReason(plan);
    jr["not_reported"] = why.empty() ? std::string("not computed for these equations") : why;
    return;
  }
  jr["after"] = ResidualAfter(plan);
  jr["basis"] = record.schemes[0].residual.basis;
  for (const SchemeRecord& R : record.schemes) {
    const ResidualRecord& r = R.residual;
    const double end = r.energy.back();
    jr["energy"][R.name] = end;
    jr["max_relative_variation"][R.name] = ResidualVariation(plan, record, r);
    io::Json& modes = jr["modes"][R.name] = io::Json::Array();
    double listed = 0;
    for (Eigen::Index k = 0; k < r.eta.size(); ++k) {
      const double w = 2 * std::numbers::pi * r.frequencies_hz[k];
      const double e = 0.5 * (r.eta_dot[k] * r.eta_dot[k] + w * w * r.eta[k] * r.eta[k]);
      listed += e;
      io::Json m;
      m["mode"] = static_cast<int>(k) + 7;  // after the six rigid ones
      m["frequency_hz"] = r.frequencies_hz[k];
      m["amplitude"] = w > 0 ? std::hypot(r.eta[k], r.eta_dot[k] / w) : std::abs(r.eta[k]);
      m["energy_share"] = end > 0 ? e / end : 0.0;
      modes.Push(m);
    }
    jr["listed_share"][R.name] = end > 0 ? listed / end : 0.0;
  }
}

}  // namespace

io::Json SummaryJson(const Plan& plan, const Built& built, const RunRecord& record, const Analyses& analyses,
                     std::chrono::steady_clock::time_point started) {
  const Scenario& s = *plan.scenario;
  io::Json j;
  j["units"] = s.model.units.name;
  j["scenario"] = s.file;
  j["environment"] = ToString(s.environment.type);
  SimulationJson(plan, record, started, j["simulation"]);
  // Per scheme: final and peak vibration energy, actuator peaks (discrete schemes).
  for (std::size_t k = 0; k < plan.schemes.size(); ++k) {
    const SchemeRecord& R = record.schemes[k];
    j["energy"]["final"][R.name] = Final(R.energy);
    j["energy"]["peak"][R.name] = Peak(R.energy);
    j["actuation"][R.name]["type"] = maneuver::ToString(plan.schemes[k].type);
    for (const auto& [an, v] : R.peak_commands) j["actuation"][R.name]["peak_commands"][an] = v;
  }
  if (plan.reference.profile) {
    ManeuverJson(plan, record, j["maneuver"]);
  } else if (plan.nonlinear) {
    j["conservation"]["energy_rel_drift"] = record.energy_drift;
    if (!plan.laboratory) j["conservation"]["momentum_rel_drift"] = record.momentum_drift;  // gravity and the ceiling act in the lab
  }
  ValidityJson(plan, record, j["validity"]);
  TipJson(plan, built, record, j["tip"]);
  ProbesJson(plan, record, j);
  if (plan.orbit) j["orbit"]["max_angle_from_lvlh_deg"] = (record.orbit ? record.orbit->max_lvlh_angle : 0.0) * kDeg;
  const std::size_t exported = 5 * (record.matrices.size() + analyses.matrices.size());
  if (exported) j["simulation"]["exported_matrices"] = static_cast<int>(exported);
  if (record.eigen) j["eigen_history"] = EigenJson(plan, *record.eigen);
  ResidualJson(plan, record, j);
  const std::vector<std::string> notes = RunNotes(plan, record);
  if (!notes.empty()) j["notes"] = notes;
  return j;
}

std::vector<std::string> RunNotes(const Plan& plan, const RunRecord& record) {
  std::vector<std::string> notes = record.notes;
  if (!HasResidual(plan, record)) {  // why: residual.not_reported; a run cut short: a note too
    if (plan.reference.profile && plan.end_time < plan.maneuver_end) notes.push_back("residual: " + NoResidualReason(plan));
    return notes;
  }
  for (const SchemeRecord& R : record.schemes) {
    const double variation = ResidualVariation(plan, record, R.residual);
    if (plan.nonlinear && variation > kNonlinearResidualVariation)
      notes.push_back("residual (" + R.name + "): the free-free flexible energy varies by " + Fmt("%.2g", variation) +
                      (plan.reference.profile ? " after the maneuver" : " over the run") +
                      ": the residual motion is not small (rates, deflections), and the "
                      "linear measure of the nonlinear state is approximate");
  }
  return notes;
}

namespace {

std::string FirstLine(const Plan& plan, const RunRecord& record, double wall) {
  const Scenario& s = *plan.scenario;
  std::ostringstream rep;
  rep << "scole-sim: " << s.model.name << ", " << ToString(s.environment.type) << ", "
      << ToString(plan.simulation().equations) << " equations, " << record.dof << " DOFs, " << record.stats.steps
      << " steps, " << record.stats.rhs_evals << " RHS evaluations, " << Fmt("%.3f", wall) << " s\n";
  return rep.str();
}

std::string ManeuverLine(const Plan& plan, const RunRecord& record) {
  const ManeuverConfig& m = plan.scenario->maneuver;
  const std::string& L = plan.scenario->model.units.length;
  std::ostringstream rep;
  if (m.type == ManeuverConfig::Type::kSpinUp)
    rep << "maneuver: spin-up to " << Fmt("%.6g", m.rate) << " rad/s, ramp ends " << Fmt("%.4f", plan.maneuver_end)
        << " s";
  else if (m.type == ManeuverConfig::Type::kConstantRate)
    rep << "maneuver: constant rate " << Fmt("%.6g", m.rate) << " rad/s";
  else
    rep << "maneuver: " << (m.translation ? Fmt("%.4g", m.angle) + " " + L : Fmt("%.1f", m.angle * kDeg) + " deg")
        << (plan.reference.profile->ends_at_rest() ? ", ends " : ", last row ") << Fmt("%.4f", plan.maneuver_end)
        << (plan.reference.profile->ends_at_rest() ? " s" : " s, then the final rate kept");
  for (double ts : plan.reference.profile->switch_times()) rep << ", switch " << Fmt("%.4f", ts) << " s";
  rep << ", peak rate " << Fmt("%.4f", PeakRate(plan, record)) << (m.translation ? " " + L + "/s" : std::string(" rad/s"));
  if (plan.bang && m.sample_period > 0)
    rep << "; sampled every " << Fmt("%.4g", m.sample_period) << " s: ends " << Fmt("%.3g", plan.bang->final_error().angle)
        << (m.translation ? " " + L : std::string(" rad")) << " past the target";
  if (plan.prescribed) rep << "; prescribed drive (history.csv: its force and moment)";
  rep << "\n";
  return rep.str();
}

std::string OrbitLines(const Plan& plan, const RunRecord& record) {
  const Scenario& s = *plan.scenario;
  std::string rep;
  if (record.orbit)  // the nonlinear orbit run
    rep += "orbit: perigee altitude " + Fmt("%.6g", s.environment.altitude) + " " + s.model.units.length +
           ", e = " + Fmt("%.4g", s.environment.eccentricity) + ", period " + Fmt("%.2f", record.orbit->period) + " s\n";
  if (plan.orbit)
    rep += "attitude: at most " + Fmt("%.4f", record.orbit ? record.orbit->max_lvlh_angle * kDeg : 0.0) +
           " deg from the LVLH frame\n";
  return rep;
}

std::string ValidityWarning(const Plan& plan, const RunRecord& record) {
  std::string outside;  // schemes outside the range
  double max_defl = 0, max_rot = 0;
  for (const SchemeRecord& R : record.schemes) {
    if (!SmallMotion(plan, R)) outside += (outside.empty() ? "" : ", ") + R.name;
    max_defl = std::max(max_defl, R.max_deflection);
    max_rot = std::max(max_rot, R.max_rotation);
  }
  if (outside.empty()) return "";
  const std::string& L = plan.scenario->model.units.length;
  return "warning: the elastic motion leaves the small-motion range the equations assume (" + outside +
         "): deflection " + Fmt("%.3g", max_defl) + " " + L + " (" + Fmt(100 * max_defl < 1e3 * plan.span ? "%.1f" : "%.3g", 100 * max_defl / plan.span) +
         " % of the " + Fmt("%.4g", plan.span) + "-" + L + " span; limit " + Fmt("%.0f", 100 * kMaxDeflectionShare) +
         " %), rotation " + Fmt("%.3g", max_rot) + " rad (limit " + Fmt("%.2g", kMaxRotation) + ")\n";
}

}  // namespace

std::string Report(const Plan& plan, const RunRecord& record, double wall_time) {
  const Scenario& s = *plan.scenario;
  std::string rep = FirstLine(plan, record, wall_time);
  if (plan.reference.profile)
    rep += ManeuverLine(plan, record);
  else if (plan.nonlinear && plan.laboratory)
    rep += "conservation: energy of the motion about the hanging state " + Fmt("%.2e", record.energy_drift) +
           " (max relative drift)\n";
  else if (plan.nonlinear)
    rep += "conservation: energy " + Fmt("%.2e", record.energy_drift) + ", angular momentum " +
           Fmt("%.2e", record.momentum_drift) + " (max relative drift)\n";
  rep += OrbitLines(plan, record);
  rep += ValidityWarning(plan, record);
  const std::string energy_unit = s.model.units.force + " " + s.model.units.length;
  for (const SchemeRecord& R : record.schemes)
    rep += "vibration energy" + (record.schemes.size() > 1 ? " (" + R.name + ")" : std::string()) + ": final " +
           Fmt("%.6g", Final(R.energy)) + ", peak " + Fmt("%.6g", Peak(R.energy)) + " [" + energy_unit + "]" +
           (!HasResidual(plan, record)
                ? std::string()
                : "; residual (free-free flexible modes) " + Fmt("%.6g", Final(R.residual.energy))) +
           "\n";
  if (record.eigen)
    rep += "eigenvalues: " + std::to_string(record.eigen->times.size()) + " instants, " +
           std::to_string(plan.simulation().eigen_count) + " modes each (summary.json eigen_history, eigen-history.csv)\n";
  return rep;
}

namespace {

// The reference maneuver at the record's times.
struct ReferenceSamples {
  std::vector<double> angle, rate, accel, moment;
};

ReferenceSamples SampleReference(const Plan& plan, const std::vector<double>& times) {
  ReferenceSamples r;
  for (double t : times) {
    const maneuver::AxisState a = plan.reference.At(t);
    r.angle.push_back(a.angle);
    r.rate.push_back(a.rate);
    r.accel.push_back(a.accel);
    r.moment.push_back(a.moment);
  }
  return r;
}

void ReferenceColumns(const Plan& plan, const RunRecord& record, Table& t) {
  const UnitSystem& u = plan.scenario->model.units;
  const bool tr = plan.reference.translation;
  const std::string angle = tr ? u.length : "rad", moment = tr ? u.force : u.force + " " + u.length;
  const ReferenceSamples r = SampleReference(plan, record.times);
  t.Add("time", "s", "%.6g").values = record.times;
  t.Add("theta_ref", angle, "%.10g").values = r.angle;
  t.Add("rate_ref", angle + "/s", "%.10g").values = r.rate;
  t.Add("accel_ref", angle + "/s^2", "%.10g").values = r.accel;
  t.Add("moment_ref", moment).values = r.moment;
}

// A scheme's history on the record's times: NaN where it was not integrated.
std::vector<double> Padded(std::vector<double> v, const RunRecord& record) {
  v.resize(std::max(v.size(), record.times.size()), std::nan(""));
  return v;
}

// A prescribed drive: the force and the moment about P (orbit: O) it supplies, body frame.
void DriveColumns(const Plan& plan, const RunRecord& record, bool several, Table& t) {
  const UnitSystem& u = plan.scenario->model.units;
  const char* ax[3] = {"x", "y", "z"};
  for (const SchemeRecord& R : record.schemes) {
    if (R.drive.empty()) continue;
    const std::string of = several ? " " + R.name : std::string();
    for (int k = 0; k < 6; ++k) {
      Column& c = t.Add(std::string(k < 3 ? "drive force " : "drive moment ") + ax[k % 3] + of,
                        k < 3 ? u.force : u.force + " " + u.length);
      for (const Vec6& d : R.drive) c.values.push_back(d[k]);
      c.values = Padded(std::move(c.values), record);
    }
  }
}

}  // namespace

Table HistoryTable(const Plan& plan, const RunRecord& record, const Analyses& analyses) {
  const Scenario& s = *plan.scenario;
  const UnitSystem& u = s.model.units;
  const std::string energy_unit = u.force + " " + u.length;
  Table t;
  t.name = "history";
  ReferenceColumns(plan, record, t);
  const bool several = plan.schemes.size() > 1 || !s.actuation.schemes.empty();
  for (const SchemeRecord& R : record.schemes)
    t.Add("vibration energy" + (several ? " " + R.name : std::string()), energy_unit).values = Padded(R.energy, record);
  for (const SchemeRecord& R : record.schemes)
    if (!R.residual.energy.empty())
      t.Add("free-free flexible energy" + (several ? " " + R.name : std::string()), energy_unit).values =
          Padded(R.residual.energy, record);
  if (!record.tangential.empty()) {
    // Root-sum-square over the mass-normalised flexible modes: force / sqrt(mass).
    const std::string mf = u.force + "/" + u.mass + "^0.5";
    t.Add("modal force tangential", mf).values = record.tangential;
    t.Add("modal force centrifugal", mf).values = record.centrifugal;
    for (const SchemeRecord& R : record.schemes) t.Add("modal force control " + R.name, mf).values = Padded(R.control, record);
  }
  if (!analyses.zero_order_moments.empty()) {
    const std::string moment = plan.reference.translation ? u.force : u.force + " " + u.length;
    const char* ax[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      Column& c = t.Add(std::string("M_0") + ax[k], moment);
      for (const Vec3& M : analyses.zero_order_moments) c.values.push_back(M[k]);
    }
  }
  DriveColumns(plan, record, several, t);
  for (std::size_t c = 0; c < record.probe_columns.size(); ++c)  // sensors, pointing, attitude
    for (const SchemeRecord& R : record.schemes)
      if (R.probes.values.size() > c)
        t.Add(record.probe_columns[c].label + (several ? " " + R.name : std::string()), record.probe_columns[c].unit,
              "%.10g")
            .values = Padded(R.probes.values[c], record);
  if (plan.nonlinear) {
    t.Add("total energy", energy_unit, "%.12g").values = record.total_energy;
    if (plan.laboratory) t.Add("|w_B|", u.length, "%.12g").values = record.momentum;
    else t.Add("|H|", "angular momentum", "%.12g").values = record.momentum;
  }
  return t;
}

Table EigenTable(const Plan& plan, const EigenHistory& eigen) {
  Table t;
  t.name = "eigen-history";
  t.Add("time", "s", "%.6g").values = eigen.times;
  for (int i = 0; i < plan.simulation().eigen_count; ++i) {
    Column& re = t.Add("mode " + std::to_string(i + 1) + " real part", "1/s", "%.9g");
    Column& fr = t.Add("mode " + std::to_string(i + 1) + " frequency", "Hz", "%.9g");
    re.blank_nan = fr.blank_nan = true;  // fewer modes than asked for: no value
    for (Eigen::Index k = 0; k < eigen.real_parts.rows(); ++k) {
      re.values.push_back(eigen.real_parts(k, i));
      fr.values.push_back(eigen.frequencies_hz(k, i));
    }
  }
  return t;
}

namespace {

// Matrix Market "array" (dense, column-major) with a comment line.
std::string MatrixMarket(const Mat& A, const std::string& comment) {
  std::string s = "%%MatrixMarket matrix array real general\n% " + comment + "\n";
  s += std::to_string(A.rows()) + " " + std::to_string(A.cols()) + "\n";
  char b[40];
  for (Eigen::Index c = 0; c < A.cols(); ++c)
    for (Eigen::Index r = 0; r < A.rows(); ++r) {
      std::snprintf(b, sizeof b, "%.17g\n", A(r, c));
      s += b;
    }
  return s;
}

// A name as part of a file name: letters, digits, '-' and '_' kept, anything else '_'.
std::string FileSafe(std::string s) {
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
  return s;
}

// The magnitude of columns c..c+2 of a scheme's probe histories, padded to the record's times.
std::vector<double> Magnitude(const SchemeRecord& R, std::size_t c, const RunRecord& record) {
  std::vector<double> m;
  if (R.probes.values.size() < c + 3) return Padded(m, record);
  for (std::size_t i = 0; i < R.probes.values[c].size(); ++i)
    m.push_back(std::hypot(R.probes.values[c][i], R.probes.values[c + 1][i], R.probes.values[c + 2][i]));
  return Padded(m, record);
}

// A load station's figure (plot-loads-<name>.png) from its six columns at c..c+5 (axial,
// shear_y, shear_z, torque, moment_y, moment_z): the axial force, the resultant shear
// sqrt(V_y^2 + V_z^2), the torque and the resultant bending moment sqrt(M_y^2 + M_z^2).
PlotData::ProbeFigure LoadFigure(const RunRecord& record, std::size_t c) {
  const std::vector<ProbeColumn>& cols = record.probe_columns;
  const std::string& name = cols[c].group;
  PlotData::ProbeFigure f{"plot-loads-" + FileSafe(name) + ".png", "Member loads at " + name, {}};
  auto panel = [&](const std::string& title, std::size_t a, std::size_t b) {
    PlotData::ProbePanel p{title, title + " [" + cols[a].unit + "]", {}};
    for (const SchemeRecord& R : record.schemes) {
      if (R.probes.values.size() <= b) continue;
      std::vector<double> v = R.probes.values[a];
      if (b != a)
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::hypot(v[i], R.probes.values[b][i]);
      p.series.emplace_back(R.name, Padded(v, record));
    }
    f.panels.push_back(std::move(p));
  };
  panel("axial force (tension +)", c, c);
  panel("resultant shear", c + 1, c + 2);
  panel("torque", c + 3, c + 3);
  panel("resultant bending moment", c + 4, c + 5);
  return f;
}

// The plots of the probes: per sensor a figure (plot-sensor-<name>.png) with a panel per
// measure and part, the translation's magnitude in the first frame asked for; the lines of
// sight and the attitude error in plot-pointing.png. A curve per scheme.
std::vector<PlotData::ProbeFigure> ProbeFigures(const RunRecord& record) {
  std::vector<PlotData::ProbeFigure> figures;
  PlotData::ProbeFigure pointing{"plot-pointing.png", "Pointing: line-of-sight and attitude errors", {}};
  const std::vector<ProbeColumn>& cols = record.probe_columns;
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const ProbeColumn& col = cols[c];
    if (col.kind == ProbeColumn::Kind::kPeak) {
      PlotData::ProbePanel p{col.label, col.label + " [" + col.unit + "]", {}};
      for (const SchemeRecord& R : record.schemes)
        if (R.probes.values.size() > c) p.series.emplace_back(R.name, Padded(R.probes.values[c], record));
      pointing.panels.push_back(std::move(p));
      continue;
    }
    if (col.kind == ProbeColumn::Kind::kLoad) {
      if (col.key == "axial") figures.push_back(LoadFigure(record, c));
      continue;
    }
    // A sensor's translation: the x column of a (measure, part, frame) group of six.
    if (col.kind != ProbeColumn::Kind::kSensor || col.key.size() < 2 || col.key.substr(col.key.size() - 2) != " x")
      continue;
    if (figures.empty() || figures.back().title != "Sensor " + col.group)
      figures.push_back({"plot-sensor-" + FileSafe(col.group) + ".png", "Sensor " + col.group, {}});
    const std::string what = col.key.substr(0, col.key.size() - 2);  // "<measure> <part> <frame>"
    const std::string frame = what.substr(what.rfind(' ') + 1);
    const std::string first_frame = figures.back().panels.empty()
                                        ? frame
                                        : figures.back().panels.front().title.substr(
                                              figures.back().panels.front().title.rfind(' ') + 1);
    if (frame != first_frame) continue;
    PlotData::ProbePanel p{what, "magnitude [" + col.unit + "]", {}};
    for (const SchemeRecord& R : record.schemes) p.series.emplace_back(R.name, Magnitude(R, c, record));
    figures.back().panels.push_back(std::move(p));
  }
  if (!pointing.panels.empty()) figures.push_back(std::move(pointing));
  return figures;
}

}  // namespace

std::vector<NamedFile> MatrixFiles(const Plan& plan, const std::vector<MatrixSet>& sets) {
  std::vector<NamedFile> files;
  for (const MatrixSet& m : sets) {
    const std::string tag = SimulationConfig::ExportTag(m.time);
    const std::string what =
        " of " + m.equations + " at t = " + Fmt("%.6g", m.time) + " s, " + plan.scenario->model.units.name;
    files.emplace_back(tag + "M.mtx", MatrixMarket(m.M, "M" + what));
    files.emplace_back(tag + "G.mtx", MatrixMarket(m.G, "G" + what));
    files.emplace_back(tag + "K_S.mtx", MatrixMarket(m.K_S, "K_S" + what));
    files.emplace_back(tag + "K_NS.mtx", MatrixMarket(m.K_NS, "K_NS" + what));
    files.emplace_back(tag + "F.mtx", MatrixMarket(m.F, "F* (maneuver forcing)" + what));
  }
  return files;
}

PlotData PlotDataOf(const Plan& plan, const RunRecord& record, const Analyses& analyses) {
  PlotData pd;
  pd.length_unit = plan.scenario->model.units.length;
  pd.force_unit = plan.scenario->model.units.force;
  ReferenceSamples r = SampleReference(plan, record.times);
  pd.time = record.times;
  pd.theta = std::move(r.angle);
  pd.rate = std::move(r.rate);
  pd.accel = std::move(r.accel);
  pd.moment = std::move(r.moment);
  for (const SchemeRecord& R : record.schemes) {
    PlotData::Scheme ps;
    ps.scheme = R.name;
    ps.energy = R.energy;
    if (!record.tangential.empty()) {
      ps.tangential = record.tangential;
      ps.centrifugal = record.centrifugal;
      ps.control = R.control;
    }
    pd.schemes.push_back(std::move(ps));
  }
  if (analyses.forces) pd.force_distribution = analyses.forces->nodal;
  if (record.eigen) {
    pd.eigen_times = record.eigen->times;
    pd.eigen_real_parts = record.eigen->real_parts;
    pd.eigen_frequencies_hz = record.eigen->frequencies_hz;
  }
  pd.probe_figures = ProbeFigures(record);
  return pd;
}

}  // namespace scole::sim::jobs
