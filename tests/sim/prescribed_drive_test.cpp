// The prescribed drive (maneuver.drive: prescribed) through the scenario reader and the
// simulation job: against a moment-driven hub of huge inertia (the stand-in users had to build),
// against the closed-form moment of a rigid beam, and the nonlinear run against the first-order
// one at a small spin rate. The Kane-Ryan-Banerjee beam of data/models/krb-beam.yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <utility>
#include <string>
#include <vector>

#include "scole/io/config_override.hpp"
#include "scole/sim/scenario.hpp"
#include "scole/sim/simulation_job.hpp"

#include "sim_test_util.hpp"

namespace scole::sim {
namespace {

using test::Source;

std::string Scratch(const std::string& name) { return test::Scratch("prescribed", name); }

using test::Write;

// The beam of data/models/krb-beam.yaml with the hub's mass and inertia given, its stiffnesses
// (EA, EI, GJ) times `stiffer`.
std::string BeamModel(double hub_mass, double hub_inertia, double stiffer) {
  return "name: test beam\nunits: SI\npoints:\n  root: [0, 0, 0]\n  tip: [10, 0, 0]\nsections:\n"
         "  beam: {EA: " + std::to_string(2.8e7 * stiffer) + ", EI: " + std::to_string(1.4e4 * stiffer) +
         ", GJ: " + std::to_string(1.0e4 * stiffer) + ", mass_per_length: 1.2, Ixx_per_m: 1.0e-4}\n"
         "bodies:\n  - name: hub\n    mass: " + std::to_string(hub_mass) + "\n    center_of_mass: [0, 0, 0]\n"
         "    inertia: {xx: " + std::to_string(hub_inertia) + ", yy: " + std::to_string(hub_inertia) +
         ", zz: " + std::to_string(hub_inertia) + "}\n    attached: [root]\nmembers:\n"
         "  - {name: beam, from: root, to: tip, section: beam, elements: 20}\n";
}

SimulationJobResult RunScenario(const std::string& config, const std::vector<std::string>& sets) {
  std::vector<io::ConfigOverride> overrides;
  for (const std::string& s : sets) overrides.push_back(io::ParseSetArgument(s));
  return RunSimulationJob(LoadScenario(config, overrides));
}

double Number(const SimulationJobResult& r, const std::string& path) {
  const io::Json* j = r.summary.Find(path);
  EXPECT_NE(j, nullptr) << path;
  return j ? std::stod(j->Text()) : std::nan("");
}

const Column& HistoryColumn(const SimulationJobResult& r, const std::string& name) {
  for (const Column& c : r.tables.at(0).columns)
    if (c.name == name) return c;
  ADD_FAILURE() << "no history column " << name;
  static const Column none;
  return none;
}

TEST(sim_Prescribed, MatchesAHubOfHugeInertiaDrivenByTheMoment) {
  // The stand-in: a hub of 1e8 kg and 1e8 kg m^2 driven by the zero-order moment (a free
  // body). The beam's reaction turns and moves it by (reaction / stand-in) ~ beam / hub
  // inertia ~ 400 / 1e8 = 4e-6 of the rigid motion, so the stand-in's tip deflection differs
  // from the prescribed one by at most about that share (measured: 2e-7); 2e-5 is allowed.
  // Omega_s = 2 rad/s, T = 15 s, full FE order.
  const std::string dir = Scratch("standin");
  Write(dir + "/heavy.yaml", BeamModel(1e8, 1e8, 1.0));
  const std::string config = Source("data/configs/krb-spinup.yaml");
  const std::vector<std::string> common = {"simulation.equations=first_order", "maneuver.final_rate=2",
                                           "simulation.output_step=0.05"};
  std::vector<std::string> prescribed = common, standin = common;
  standin.push_back("model=" + dir + "/heavy.yaml");
  standin.push_back("maneuver.drive=moment");
  const SimulationJobResult p = RunScenario(config, prescribed), s = RunScenario(config, standin);
  const double vp = Number(p, "tip.by_scheme.shuttle.min[1]"), vs = Number(s, "tip.by_scheme.shuttle.min[1]");
  std::printf("min in-plane tip deflection: prescribed %.8g m, 1e8 stand-in %.8g m (rel. %.2e)\n", vp, vs,
              std::abs(vp - vs) / std::abs(vp));
  EXPECT_LT(vp, -1e-3);  // it does deflect (against the rotation)
  EXPECT_NEAR(vs, vp, 2e-5 * std::abs(vp));
  EXPECT_NEAR(Number(s, "tip.by_scheme.shuttle.final[1]"), Number(p, "tip.by_scheme.shuttle.final[1]"),
              2e-5 * std::abs(vp));
}

// The drive's moment about the root of a (nearly) rigid beam: (I_hub + rho A L^3 / 3) theta''
// (I_hub = 0.01, rho A L^3 / 3 = 400 kg m^2), with no part from the rate (the centrifugal
// forces pass through the axis); its force m x_c (-theta'^2, theta'', 0) with m x_c = 60 kg m.
// The stiffnesses are 1e4 times the beam's. The elastic share of the drive's loads then scales
// as 1/1e4 (measured: 1.1e-5 of the moment and 2.4e-5 of the force at 1e3, ten times less at
// 1e4; mostly the centrifugal stretch, u_x ~ rho A w^2 L^3 / 3 EA, which moves mass outward).
// Stiffer still, the undamped element modes (1e6 rad/s) make q'' noisy at the solver's
// tolerance and the reaction M_rq q'' with it (2e-4 at 1e6).
TEST(sim_Prescribed, DriveMomentOfARigidBeamInEveryEquations) {
  const std::string dir = Scratch("rigid");
  Write(dir + "/rigid.yaml", BeamModel(1.0, 0.01, 1e4));
  const double I = 0.01 + 1.2 * 1000.0 / 3.0, mx = 1.2 * 10 * 5;
  for (const char* eq : {"nonlinear", "first_order", "quasi_modal"}) {
    const SimulationJobResult r =
        RunScenario(Source("data/configs/krb-spinup.yaml"),
            {"model=" + dir + "/rigid.yaml", std::string("simulation.equations=") + eq, "simulation.output_step=0.5"});
    const Column &rate = HistoryColumn(r, "rate_ref"), &accel = HistoryColumn(r, "accel_ref");
    const Column &Mz = HistoryColumn(r, "drive moment z"), &Fx = HistoryColumn(r, "drive force x"),
                 &Fy = HistoryColumn(r, "drive force y"), &Mx = HistoryColumn(r, "drive moment x");
    ASSERT_EQ(Mz.values.size(), rate.values.size()) << eq;
    double worst_M = 0, worst_F = 0;
    for (std::size_t i = 0; i < Mz.values.size(); ++i) {
      const double w = rate.values[i], a = accel.values[i];
      worst_M = std::max(worst_M, std::abs(Mz.values[i] - I * a) / (I * 6 / 15 * 2));  // / peak I theta''
      worst_F = std::max(worst_F, std::abs(Fx.values[i] + mx * w * w) / (mx * 36));    // / peak m x_c w^2
      worst_F = std::max(worst_F, std::abs(Fy.values[i] - mx * a) / (mx * 36));
      EXPECT_NEAR(Mx.values[i], 0.0, 1e-6 * I) << eq << " row " << i;
    }
    std::printf("%s: drive moment vs (I_hub + rho A L^3/3) theta'': %.2e; force vs m x_c (-w^2, a): %.2e (relative)\n",
                eq, worst_M, worst_F);
    // 1e-5: four times the elastic share (2.4e-6) measured at this stiffness.
    EXPECT_LT(worst_M, 1e-5) << eq;
    EXPECT_LT(worst_F, 1e-5) << eq;
  }
}

TEST(sim_Prescribed, NonlinearAgreesWithFirstOrderAtASmallRate) {
  // Omega_s = 0.5 rad/s (1/8 of the first bending frequency): the tip deflects eps = 5e-3 of
  // the span, and the nonlinear and first-order equations differ by terms of second order in
  // the deflection, ~eps^2 = 2.5e-5 relative (measured: 3.6e-6); 1e-4 is allowed. The stiffening is the conventional one in both (the
  // comparison is of the drive and the elastic response, not of the stiffness model).
  const std::string config = Source("data/configs/krb-spinup.yaml");
  const std::vector<std::string> common = {"maneuver.final_rate=0.5", "simulation.stiffening=conventional",
                                           "simulation.output_step=0.05"};
  std::vector<std::string> nl = common, fo = common;
  nl.push_back("simulation.equations=nonlinear");
  fo.push_back("simulation.equations=first_order");
  const SimulationJobResult a = RunScenario(config, nl), b = RunScenario(config, fo);
  const double va = Number(a, "tip.by_scheme.shuttle.min[1]"), vb = Number(b, "tip.by_scheme.shuttle.min[1]");
  std::printf("Omega_s = 0.5: min in-plane tip deflection nonlinear %.8g m, first-order %.8g m (rel. %.2e)\n", va, vb,
              std::abs(va - vb) / std::abs(vb));
  EXPECT_LT(vb, 0.0);
  EXPECT_NEAR(va, vb, 1e-4 * std::abs(vb));
  // The drive's moment agrees as well (its elastic part is the reaction of the same deflection).
  const Column &ma = HistoryColumn(a, "drive moment z"), &mb = HistoryColumn(b, "drive moment z");
  ASSERT_EQ(ma.values.size(), mb.values.size());
  double peak = 0, diff = 0;
  for (std::size_t i = 0; i < ma.values.size(); ++i) {
    peak = std::max(peak, std::abs(mb.values[i]));
    diff = std::max(diff, std::abs(ma.values[i] - mb.values[i]));
  }
  EXPECT_LT(diff, 1e-4 * peak);
}

TEST(sim_Prescribed, RotatingBeamFrequenciesAgainstWrightEtAl) {
  // A cantilever clamped to a hub turning at a constant rate about an axis normal to it: the
  // frozen eigenvalues of the prescribed-drive equations (consistent stiffening) are those of
  // the rotating beam. Wright, Smith, Thresher and Wang (1982), first flapwise mode, in
  // lambda = omega / sqrt(EI / rho A L^4) at Omega* = Omega / sqrt(EI / rho A L^4) = 5 and 10:
  // 6.4495 and 11.2023 (the classical table; 20 elements and 10 clamped modes: measured 1.7e-4
  // and 3.6e-4 above it, 1e-3 allowed). The chordwise (in-plane) mode is the flapwise one shifted
  // by the centrifugal softening, omega_chord^2 = omega_flap^2 - Omega^2, exactly in this model
  // (same EI, mass and geometric stiffness in both planes; no axial mode among the 10 to couple
  // through Coriolis): to the eigen-solver's 1e-6.
  const double s = std::sqrt(1.4e4 / (1.2 * 1e4));  // sqrt(EI / rho A L^4) [1/s]
  const std::string dir = Scratch("wright");
  for (const auto& [Wstar, flap] : {std::pair{5.0, 6.4495}, std::pair{10.0, 11.2023}}) {
    const std::string config = dir + "/constant.yaml";
    Write(config, "model: " + Source("data/models/krb-beam.yaml") +
                      "\nenvironment: {type: space}\nmaneuver: {type: constant_rate, axis: z, about: root, rate: " +
                      std::to_string(Wstar * s) +
                      "}\nsimulation: {equations: quasi_modal, modes: 10, stiffening: consistent, duration: 1,"
                      " eigenvalues_at: [0.5], eigen_count: 2}\n");
    const SimulationJobResult r = RunScenario(config, {});
    ASSERT_GE(r.tables.size(), 2u);
    const Table& eig = r.tables[1];
    ASSERT_EQ(eig.name, "eigen-history");
    const double chord = eig.columns[2].values.at(0) * 2 * std::numbers::pi / s;  // mode 1 [Hz] -> lambda
    const double flap_model = eig.columns[4].values.at(0) * 2 * std::numbers::pi / s;
    std::printf("Omega* = %g: flapwise lambda %.6f (Wright et al. %.4f), chordwise %.6f\n", Wstar, flap_model, flap,
                chord);
    EXPECT_NEAR(flap_model, flap, 1e-3 * flap);
    EXPECT_NEAR(chord * chord, flap_model * flap_model - Wstar * Wstar, 1e-6 * flap * flap);
  }
}

TEST(sim_Prescribed, OrbitNonlinearAgreesWithItsLinearisation) {
  // SCOLE in a circular LVLH orbit, its roll about x0 prescribed (spin-up to 0.3 rad/s over
  // 10 s): the nonlinear equations (NonlinearPrescribed) against the linearised ones with their
  // rigid rows and columns dropped (RunTabulated). They differ by the deflection's second order
  // (eps^2 = (0.024 / 11)^2 = 5e-6) and by the tabulated matrices' linear interpolation between
  // knots h = 0.05 s apart (h^2 / 8 |K''| / |K|, K ~ theta'^2: ~6e-5); measured 7e-5 on the tip
  // and 2e-5 on the drive's moment; 3e-4 allowed.
  const std::string dir = Scratch("orbit");
  const std::string config = dir + "/orbit.yaml";
  Write(config, "model: " + Source("data/models/scole.yaml") +
                    "\nenvironment: {type: orbit, altitude: 1.0e6, eccentricity: 0.0, attitude: lvlh}\n"
                    "maneuver: {type: spin_up, axis: x, about: B, ramp_time: 10, final_rate: 0.3}\n"
                    "simulation: {equations: nonlinear, modes: 8, duration: 20.0, output_step: 0.1}\n");
  const SimulationJobResult a = RunScenario(config, {}), b = RunScenario(config, {"simulation.equations=first_order"});
  for (int k = 0; k < 3; ++k) {
    const std::string key = "tip.by_scheme.shuttle.min[" + std::to_string(k) + "]";
    const double va = Number(a, key), vb = Number(b, key);
    std::printf("orbit: tip min %d nonlinear %.8g, linearised %.8g ft\n", k, va, vb);
    EXPECT_NEAR(va, vb, 3e-4 * std::abs(Number(b, "tip.by_scheme.shuttle.min[1]")));
  }
  const Column &ma = HistoryColumn(a, "drive moment x"), &mb = HistoryColumn(b, "drive moment x");
  ASSERT_EQ(ma.values.size(), mb.values.size());
  double peak = 0, diff = 0;
  for (std::size_t i = 0; i < ma.values.size(); ++i) {
    peak = std::max(peak, std::abs(mb.values[i]));
    diff = std::max(diff, std::abs(ma.values[i] - mb.values[i]));
  }
  std::printf("orbit: drive moment x differs by %.2e of its peak %.6g lb ft\n", diff / peak, peak);
  EXPECT_LT(diff, 3e-4 * peak);
}

TEST(sim_Prescribed, TheDefaultDriveIsNotPrinted) {
  const Scenario s = LoadScenario(Source("data/configs/krb-spinup.yaml"), {io::ParseSetArgument("maneuver.drive=prescribed")});
  EXPECT_EQ(s.maneuver.ResolvedDrive(), maneuver::Drive::kPrescribed);
  EXPECT_EQ(s.maneuver.DefaultDrive(), maneuver::Drive::kPrescribed);
  const std::string printed = PrintScenario(s);
  EXPECT_EQ(printed.find("drive:"), std::string::npos) << "the default drive is not printed";
  const Scenario m = LoadScenario(Source("data/configs/krb-spinup.yaml"), {io::ParseSetArgument("maneuver.drive=moment")});
  EXPECT_NE(PrintScenario(m).find("drive: moment"), std::string::npos);
}

}  // namespace
}  // namespace scole::sim
