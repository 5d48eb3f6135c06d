#include "scole/sim/simulation_job.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "sim/format.hpp"
#include "sim/job.hpp"

namespace scole::sim {

SimulationJobResult RunSimulationJob(const Scenario& s, const ProgressFn& progress, BuildCache* cache) {
  detail::Job job(s, progress, cache);
  const bool nonlinear = s.simulation->equations == SimulationConfig::Equations::kNonlinear;
  if (nonlinear && s.environment.type == EnvironmentType::kLaboratory)
    job.RunLaboratory();
  else if (nonlinear)
    job.RunNonlinear();
  else if (s.environment.type != EnvironmentType::kSpace)
    job.RunTabulated();
  else
    job.RunFirstOrder();
  return job.Summarise();
}

namespace detail {

// summary.json, history.csv, the report and the extra files (eigen history, matrices, Fig. 7's
// force distribution, the pictures) of a finished run.
SimulationJobResult Job::Summarise() {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!res.ok)
    throw NumericalError("CVODE failed: " + res.message + " (last good time " + Fmt("%.6g", res.last_good_time) + " s)",
                         res.flag, res.last_good_time);

  SimulationJobResult out;
  io::Json& j = out.summary;
  j["units"] = s.model.units.name;
  j["scenario"] = s.file;
  j["environment"] = ToString(s.environment.type);
  io::Json& js = j["simulation"];
  js["equations"] = ToString(c.equations);
  js["dof"] = dof;
  js["steps"] = static_cast<int>(stats.steps);
  js["rhs_evals"] = static_cast<int>(stats.rhs_evals);
  js["jacobian_evals"] = static_cast<int>(stats.jac_evals);
  js["linear_solver_setups"] = static_cast<int>(stats.lin_setups);
  js["wall_time_s"] = wall;
  js["setup_time_s"] = setup;
  js["integration_time_s"] = wall - setup;
  js["end_time"] = t_end;
  js["stiffening"] = c.consistent_stiffening ? "consistent" : "conventional";
  js["solver"]["method"] = NameOf(c.solver.method);
  js["solver"]["rtol"] = c.solver.rtol;
  js["solver"]["atol"] = c.solver.atol;
  // Per scheme: final and peak vibration energy, actuator peaks (discrete schemes).
  for (std::size_t k = 0; k < schemes.size(); ++k) {
    const SchemeRecord& R = rec[k];
    const std::string& name = schemes[k].name;
    j["energy"]["final"][name] = R.energy.empty() ? 0.0 : R.energy.back();
    j["energy"]["peak"][name] = R.energy.empty() ? 0.0 : *std::max_element(R.energy.begin(), R.energy.end());
    j["actuation"][name]["type"] = maneuver::ToString(schemes[k].type);
    for (const auto& [an, v] : R.peak_commands) j["actuation"][name]["peak_commands"][an] = v;
  }
  if (ref.profile) {
    j["maneuver"]["final_time"] = t_man;
    j["maneuver"]["switch_times"] = ref.profile->switch_times();
    j["maneuver"]["peak_rate"] = peak_rate;
    j["maneuver"]["motion"] = m.translation ? "translation" : "rotation";
    j["maneuver"][m.translation ? "mass" : "inertia_about_axis"] = I_axis;
    if (bang && m.sample_period > 0) {
      const maneuver::AxisState err = bang->final_error();
      j["maneuver"]["sample_period"] = m.sample_period;
      j["maneuver"]["final_error"] = err.angle;  // overshoot past the target [rad or length]
      j["maneuver"]["final_rate"] = err.rate;    // at final_time
      j["maneuver"]["residual_rate"] = bang->residual_rate();  // kept once the moment has decayed
    }
  } else if (nonlinear) {
    j["conservation"]["energy_rel_drift"] = dE;
    if (!lab) j["conservation"]["momentum_rel_drift"] = dH;  // gravity and the ceiling act in the lab
  }
  // Small-motion range: elastic rotations of 0.1 rad (the linear kinematics u = Phi q err by
  // ~theta^2/6 = 0.2 %) or deflections of 5 % of the appendage's span.
  // Over all schemes, and per scheme under validity.by_scheme.
  constexpr double kMaxRotation = 0.1, kMaxDeflectionShare = 0.05;
  double max_defl = 0, max_rot = 0;
  std::string outside;  // schemes outside the range
  for (std::size_t k = 0; k < schemes.size(); ++k) {
    const SchemeRecord& R = rec[k];
    const bool ok = R.max_rot <= kMaxRotation && R.max_defl <= kMaxDeflectionShare * span;
    io::Json& v = j["validity"]["by_scheme"][schemes[k].name];
    v["max_deflection"] = R.max_defl;
    v["max_rotation_rad"] = R.max_rot;
    v["small_motion"] = ok;
    if (!ok) outside += (outside.empty() ? "" : ", ") + schemes[k].name;
    max_defl = std::max(max_defl, R.max_defl);
    max_rot = std::max(max_rot, R.max_rot);
  }
  const bool small = outside.empty();
  j["validity"]["max_deflection"] = max_defl;
  j["validity"]["max_rotation_rad"] = max_rot;
  j["validity"]["span"] = span;
  j["validity"]["small_motion"] = small;
  std::ostringstream rep;
  rep << "scole-sim: " << s.model.name << ", " << ToString(s.environment.type) << ", " << ToString(c.equations)
      << " equations, " << dof << " DOFs, " << stats.steps << " steps, " << stats.rhs_evals << " RHS evaluations, "
      << Fmt("%.3f", wall) << " s\n";
  if (ref.profile) {
    rep << "maneuver: "
        << (m.translation ? Fmt("%.4g", m.angle) + " " + s.model.units.length
                          : Fmt("%.1f", m.angle * 180 / 3.14159265358979323846) + " deg")
        << ", ends " << Fmt("%.4f", t_man) << " s";
    for (double ts : ref.profile->switch_times()) rep << ", switch " << Fmt("%.4f", ts) << " s";
    rep << ", peak rate " << Fmt("%.4f", peak_rate) << (m.translation ? " " + s.model.units.length + "/s" : std::string(" rad/s"));
    if (bang && m.sample_period > 0)
      rep << "; sampled every " << Fmt("%.4g", m.sample_period) << " s: ends " << Fmt("%.3g", bang->final_error().angle)
          << (m.translation ? " " + s.model.units.length : std::string(" rad")) << " past the target";
    rep << "\n";
  } else if (nonlinear && lab) {
    rep << "conservation: energy of the motion about the hanging state " << Fmt("%.2e", dE) << " (max relative drift)\n";
  } else if (nonlinear) {
    rep << "conservation: energy " << Fmt("%.2e", dE) << ", angular momentum " << Fmt("%.2e", dH) << " (max relative drift)\n";
  }
  if (orbit) {
    j["orbit"]["max_angle_from_lvlh_deg"] = lvlh_angle * 180 / 3.14159265358979323846;
    orbit_report += "attitude: at most " + Fmt("%.4f", lvlh_angle * 180 / 3.14159265358979323846) +
                    " deg from the LVLH frame\n";
  }
  rep << orbit_report;
  if (!small)
    rep << "warning: the elastic motion leaves the small-motion range the equations assume (" << outside
        << "): deflection "
        << Fmt("%.3g", max_defl) << " " << s.model.units.length << " (" << Fmt("%.1f", 100 * max_defl / span)
        << " % of the " << Fmt("%.4g", span) << "-" << s.model.units.length << " span; limit "
        << Fmt("%.0f", 100 * kMaxDeflectionShare) << " %), rotation " << Fmt("%.3g", max_rot) << " rad (limit "
        << Fmt("%.2g", kMaxRotation) << ")\n";
  const std::string energy_unit = s.model.units.force + " " + s.model.units.length;
  for (std::size_t k = 0; k < schemes.size(); ++k)
    rep << "vibration energy" << (schemes.size() > 1 ? " (" + schemes[k].name + ")" : std::string()) << ": final "
        << Fmt("%.6g", rec[k].energy.empty() ? 0.0 : rec[k].energy.back()) << ", peak "
        << Fmt("%.6g", rec[k].energy.empty() ? 0.0 : *std::max_element(rec[k].energy.begin(), rec[k].energy.end()))
        << " [" << energy_unit << "]\n";
  if (!c.export_times.empty() && s.environment.type == EnvironmentType::kSpace) {
    // Eq. 50 at each export time, full order: x = [R_1 | beta | q] (body frame, units of the model).
    const dynamics::FirstOrderFree full(ii, stiff);
    for (double t : c.export_times) {
      dynamics::ReferenceMotion r;
      ref.Motion(t, r);
      const auto mats = full.Assemble(r);
      Vec F(full.dof());
      full.Forcing(r, F);
      ExportMatrices(t, mats.M, mats.G, mats.K_S, mats.K_NS, F, "Eq. 50, x = [R_1 | beta | q]");
    }
  }
  if (!exported.empty()) {
    out.files = exported;
    j["simulation"]["exported_matrices"] = static_cast<int>(exported.size());
  }
  // Fig. 7: the distributed scheme's force over the structure per unit angular acceleration
  // (a rotation in free space): nodal loads of m(p) (w' x r) about the maneuver's pivot.
  std::vector<Vec3> force_distribution;
  if (ref.profile && !m.translation && s.environment.type == EnvironmentType::kSpace) {
    const maneuver::Actuation dist(sc, {"distributed", maneuver::SchemeSpec::Type::kDistributed, {}});
    const Vec P = dist.Loads({-ref.e.cross(ref.P), Vec3::Zero(), ref.e});
    std::ostringstream f;
    const std::string& L = s.model.units.length;
    const std::string fu = s.model.units.force + "/(rad/s^2)";
    f << "node,x [" << L << "],y [" << L << "],z [" << L << "],f_x [" << fu << "],f_y [" << fu << "],f_z [" << fu
      << "],part\n";
    for (int i = 0; i < sc.mesh().num_nodes(); ++i) {
      const Vec3& x = sc.mesh().nodes[i];
      const Vec3 fi = P.segment<3>(6 * i);
      force_distribution.push_back(fi);
      if (sc.roles()[i] != model::NodeRole::kAppendage) continue;
      f << i << "," << Fmt("%.6g", x[0]) << "," << Fmt("%.6g", x[1]) << "," << Fmt("%.6g", x[2]) << ","
        << Fmt("%.8g", fi[0]) << "," << Fmt("%.8g", fi[1]) << "," << Fmt("%.8g", fi[2]) << ",appendage\n";
    }
    const Vec3 Fb = P.segment<3>(sc.body_dof()), Mb = P.segment<3>(sc.body_dof() + 3);
    f << "body,0,0,0," << Fmt("%.8g", Fb[0]) << "," << Fmt("%.8g", Fb[1]) << "," << Fmt("%.8g", Fb[2])
      << ",body force at O (its moment: " << Fmt("%.6g", Mb[0]) << " " << Fmt("%.6g", Mb[1]) << " "
      << Fmt("%.6g", Mb[2]) << ")\n";
    out.files.emplace_back("force-distribution.csv", f.str());
  }
  if (!c.eigen_times.empty()) {
    j["eigen_history"] = eigen_json;
    std::ostringstream head;
    head << "time [s]";
    for (int i = 1; i <= c.eigen_count; ++i) head << ",mode " << i << " real part [1/s],mode " << i << " frequency [Hz]";
    out.files.emplace_back("eigen-history.csv", head.str() + "\n" + eigen_csv.str());
    rep << "eigenvalues: " << c.eigen_times.size() << " instants, " << c.eigen_count
        << " modes each (summary.json eigen_history, eigen-history.csv)\n";
  }
  // history.csv: the reference, then per scheme its vibration energy (and, for the free-space
  // linear runs, the modal forces of Fig. 8b), the nonlinear runs' conservation columns.
  std::ostringstream csv;
  const std::string moment_unit = m.translation ? s.model.units.force : s.model.units.force + " " + s.model.units.length;
  const std::string angle_unit = m.translation ? s.model.units.length : "rad";
  csv << "time [s],theta_ref [" << angle_unit << "],rate_ref [" << angle_unit << "/s],accel_ref [" << angle_unit
      << "/s^2],moment_ref [" << moment_unit << "]";
  const bool several = schemes.size() > 1 || !s.actuation.schemes.empty();
  for (const auto& sc_k : schemes)
    csv << ",vibration energy" << (several ? " " + sc_k.name : std::string()) << " [" << energy_unit << "]";
  const bool modal = !tangential.empty();
  if (modal) {
    // Root-sum-square over the mass-normalised flexible modes: force / sqrt(mass).
    const std::string mf = " [" + s.model.units.force + "/" + s.model.units.mass + "^0.5]";
    csv << ",modal force tangential" << mf << ",modal force centrifugal" << mf;
    for (const auto& sc_k : schemes) csv << ",modal force control " << sc_k.name << mf;
  }
  // Free space: the three components of the zero-order moment about the rotation point (Eq. 57:
  // a rotation about a non-principal axis needs moments about the other two axes too).
  const bool moments = ref.profile && !m.translation && s.environment.type == EnvironmentType::kSpace;
  const maneuver::Actuation zero_order_loads(sc, {"shuttle", maneuver::SchemeSpec::Type::kShuttle, {}});
  if (moments)
    for (const char* a : {"x", "y", "z"}) csv << ",M_0" << a << " [" << moment_unit << "]";
  if (nonlinear) csv << ",total energy [" << energy_unit << "]"
                     << (lab ? ",|w_B| [" + s.model.units.length + "]" : std::string(",|H| [angular momentum]"));
  csv << "\n";
  for (std::size_t i = 0; i < out_t.size(); ++i) {
    const maneuver::AxisState a = ref.At(out_t[i]);
    csv << Fmt("%.6g", out_t[i]) << "," << Fmt("%.10g", a.angle) << "," << Fmt("%.10g", a.rate) << ","
        << Fmt("%.10g", a.accel) << "," << Fmt("%.8g", a.moment);
    for (const SchemeRecord& R : rec) csv << "," << Fmt("%.8g", i < R.energy.size() ? R.energy[i] : NAN);
    if (modal) {
      csv << "," << Fmt("%.8g", tangential[i]) << "," << Fmt("%.8g", centrifugal[i]);
      for (const SchemeRecord& R : rec) csv << "," << Fmt("%.8g", i < R.control.size() ? R.control[i] : NAN);
    }
    if (moments) {
      dynamics::ReferenceMotion r;
      ref.Motion(out_t[i], r);
      const maneuver::Vec6 b = zero_order_loads.Required({r.dV + r.w.cross(r.V), r.w, r.dw});
      const Vec3 MP = b.tail<3>() - ref.P.cross(b.head<3>());  // about P
      for (int k = 0; k < 3; ++k) csv << "," << Fmt("%.8g", MP[k]);
    }
    if (nonlinear) csv << "," << Fmt("%.12g", tot_energy[i]) << "," << Fmt("%.12g", momentum[i]);
    csv << "\n";
  }
  out.history_csv = csv.str();
  if (s.pictures) {  // the output: section (pictures.hpp)
    if (record_motion && rec.front().motion.times.empty())
      throw InputError({}, "output",
                       "time-lapses, frames and ParaView series draw the first-order deformation of a free-space run",
                       std::string(ToString(c.equations)) + " in " + ToString(s.environment.type),
                       "environment.type: space with simulation.equations: first_order or quasi_modal, or plots only");
    PlotData pd;
    pd.length_unit = s.model.units.length;
    pd.force_unit = s.model.units.force;
    for (double t : out_t) {
      const maneuver::AxisState a = ref.At(t);
      pd.time.push_back(t);
      pd.theta.push_back(a.angle);
      pd.rate.push_back(a.rate);
      pd.accel.push_back(a.accel);
      pd.moment.push_back(a.moment);
    }
    std::vector<SchemeMotion> motions;
    for (std::size_t k = 0; k < schemes.size(); ++k) {
      PlotData::Scheme ps;
      ps.scheme = schemes[k].name;
      ps.energy = rec[k].energy;
      if (!tangential.empty()) {
        ps.tangential = tangential;
        ps.centrifugal = centrifugal;
        ps.control = rec[k].control;
      }
      pd.schemes.push_back(std::move(ps));
      if (record_motion) motions.push_back(std::move(rec[k].motion));
    }
    pd.force_distribution = force_distribution;
    if (!c.eigen_times.empty()) {
      pd.eigen_times = c.eigen_times;
      pd.eigen_real_parts = eig_re;
      pd.eigen_frequencies_hz = eig_fr;
    }
    for (auto& f : MakePictures(*s.pictures, sc, motions, pd)) out.files.push_back(std::move(f));
  }
  out.report = rep.str();
  return out;
}

}  // namespace detail
}  // namespace scole::sim
