// Residual vibration (summary.json residual.*, docs/theory.md "Residual vibration"): the energy
// of the free-free flexible modes after a maneuver, which, unlike energy.final (the clamped-frame
// snapshot), does not depend on when the run stops; and the modal job's mode shapes and modal
// effective masses (MEFFMASS) summing to the total mass and inertia over all modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scole/io/config_override.hpp"
#include "scole/sim/modal_job.hpp"
#include "scole/sim/scenario.hpp"
#include "scole/sim/simulation_job.hpp"

#include "sim_test_util.hpp"

namespace scole::sim {
namespace {

using test::Source;

std::string Scratch(const std::string& name) { return test::Scratch("residual", name); }

using test::Write;

// A hub carrying a 10 m beam (the bending of the Kane-Ryan-Banerjee beam, data/models/krb-beam.yaml;
// EA a hundredth and the torsional inertia a hundred times its, so that the axial and torsion
// element modes, ~1e3 rad/s, do not set Adams' step) off its centre, so that bending in both
// planes and torsion are excited.
std::string HubBeamModel(double hub_mass, double hub_inertia, int elements) {
  return "name: hub and beam\nunits: SI\npoints:\n  root: [0.5, 0.2, 0.1]\n  tip: [10.5, 0.2, 0.1]\nsections:\n"
         "  beam: {EA: 2.8e5, EI: 1.4e4, GJ: 1.0e4, mass_per_length: 1.2, Ixx_per_m: 1.0e-2}\n"
         "bodies:\n  - name: hub\n    mass: " + std::to_string(hub_mass) + "\n    center_of_mass: [0, 0, 0]\n"
         "    inertia: {xx: " + std::to_string(hub_inertia) + ", yy: " + std::to_string(hub_inertia) +
         ", zz: " + std::to_string(hub_inertia) + "}\n    attached: [root]\nmembers:\n"
         "  - {name: beam, from: root, to: tip, section: beam, elements: " + std::to_string(elements) + "}\n";
}

// A 30-degree rest-to-rest slew of that spacecraft about z through the hub's centre.
std::string SlewConfig(const std::string& equations, double max_moment, double duration) {
  return "model: model.yaml\nenvironment:\n  type: space\nmaneuver:\n  type: bang_bang\n  axis: [0.3, 0.2, 1]\n"
         "  angle_deg: 30\n  max_moment: " + std::to_string(max_moment) + "\n  actuator_rate: 10\n"
         "simulation:\n  equations: " + equations + "\n  stiffening: conventional\n  duration: " +
         std::to_string(duration) + "\n  output_step: 0.02\n  solver: {method: adams, rtol: 1.0e-10, atol: 1.0e-12}\n";
}

SimulationJobResult RunCase(const std::string& config, const std::vector<std::string>& sets) {
  std::vector<io::ConfigOverride> overrides;
  for (const std::string& s : sets) overrides.push_back(io::ParseSetArgument(s));
  Scenario s = LoadScenario(config, overrides);
  s.pictures.reset();  // the numbers only
  return RunSimulationJob(s);
}

double Number(const io::Json& j, const std::string& path) {
  const io::Json* v = j.Find(path);
  EXPECT_NE(v, nullptr) << path;
  return v ? std::stod(v->Text()) : std::nan("");
}

const Column& HistoryColumn(const SimulationJobResult& r, const std::string& name) {
  for (const Column& c : r.tables.at(0).columns)
    if (c.name == name) return c;
  ADD_FAILURE() << "no history column " << name;
  static const Column none;
  return none;
}

// The case: SCOLE's 30-degree roll, quasi-modal, undamped, three actuation schemes, run
// to 4.77 s and to 6 s. After the maneuver the quasi-modal equations are u'' + Lambda u = 0, each
// modal energy constant; what is left is CVODE's error (rtol 1e-8, ~100-200 steps after the
// maneuver: measured 1e-10 for the shuttle's 0.27 lb ft, 4.6e-7 for the ten actuators' 5.4e-5
// lb ft, whose small amplitudes meet atol 1e-10). 1e-6, as the issue asks. energy.final, the clamped-frame snapshot, differs by a third for the shuttle.
TEST(sim_Residual, Roll30TheSameWhereverTheRunStops) {
  const std::string config = Source("data/configs/scole-roll30-actuators.yaml");
  // The time-lapse instants (to 5 s) do not matter here: the pictures are not drawn.
  const SimulationJobResult a = RunCase(config, {"simulation.duration=4.77", "output.timelapse.times=[0, 1, 2]"}),
                            b = RunCase(config, {"simulation.duration=6"});
  for (const char* scheme : {"shuttle", "ten_actuators", "distributed"}) {
    const std::string k = std::string("residual.energy.") + scheme;
    const double ea = Number(a.summary, k), eb = Number(b.summary, k);
    const double fa = Number(a.summary, std::string("energy.final.") + scheme),
                 fb = Number(b.summary, std::string("energy.final.") + scheme);
    std::printf("%-14s residual %.10g (4.77 s) %.10g (6 s), rel. %.2e; energy.final %.6g / %.6g\n", scheme, ea, eb,
                std::abs(ea - eb) / eb, fa, fb);
    EXPECT_GT(eb, 0) << scheme;
    // The ten actuators' 5.4e-5 lb ft: 2.0e-6 since the solver stops at the maneuver's
    // switches (issue 15: 4.6e-7 before), still far inside what atol 1e-10 on their ~1e-3
    // amplitudes allows over the ~1e4 steps (1e-7 each); the others 1e-7 and below.
    EXPECT_NEAR(ea, eb, (std::string(scheme) == "ten_actuators" ? 5e-6 : 1e-6) * eb) << scheme;
    // Over the 6-s run's 323 post-maneuver outputs (~1e4 steps): the ten actuators leave
    // 5e-5 lb ft, modal amplitudes ~1e-3, where atol 1e-10 is a 1e-7 local error per step
    // (measured: 1.2e-6 for them, 8e-10 for the shuttle's 0.27 lb ft); 1e-5 allowed.
    EXPECT_LT(Number(b.summary, std::string("residual.max_relative_variation.") + scheme), 1e-5) << scheme;
    // The quasi-modal run's energy is all in its own (listed) modes.
    EXPECT_NEAR(Number(b.summary, std::string("residual.listed_share.") + scheme), 1.0, 1e-9) << scheme;
  }
  const double fa = Number(a.summary, "energy.final.shuttle"), fb = Number(b.summary, "energy.final.shuttle");
  EXPECT_GT(std::abs(fa - fb), 0.1 * fb);  // what the residual is for
  EXPECT_EQ(a.summary.Find("residual.modes.shuttle[0].mode")->Text(), "7");
}

// A short run that ends before the maneuver has no residual, and says so.
TEST(sim_Residual, NoneBeforeTheManeuverEnds) {
  const SimulationJobResult r =
      RunCase(Source("data/configs/scole-roll30-actuators.yaml"), {"simulation.duration=1", "output.timelapse.times=[0]",
                                                                "output.frames.times=[0]"});
  EXPECT_EQ(r.summary.Find("residual.energy"), nullptr);
  ASSERT_NE(r.summary.Find("residual.not_reported"), nullptr);
  EXPECT_NE(r.summary.Find("residual.not_reported")->Text().find("before the maneuver does"), std::string::npos);
  const io::Json* notes = r.summary.Find("notes");
  ASSERT_NE(notes, nullptr);
  EXPECT_NE(notes->Text().find("before the maneuver does"), std::string::npos) << notes->Text();
}

// The nonlinear equations (Eq. 18) of a hub of 100 kg, 100 kg m^2 with a 12 kg, 10 m beam (400
// kg m^2 about its root: the hub wobbles strongly), a 10-degree slew with 40 N m (ends 3.06 s),
// and the same slew scaled by s = 0.1 (angle and moment: the same switching times, every
// amplitude of the linear response times s). After the slew the clamped-frame energy trades with
// the wobble, the free-free flexible energy stays. It is the linear measure of a nonlinear
// state, so what moves it is first order in the residual motion (the nonlinear kinetic energy's
// inertia depends on q; a residual rotation couples the modes): measured 4.9e-5 at s = 1 (tip
// deflection ~1e-3 of the span) and 4.3e-6 at s = 0.1, 11 times less, as first order says.
// CVODE's part (rtol 1e-10, atol 1e-12, ~7e3 steps) is ~1e-6 (measured 9e-7 at s = 0.01, where
// atol meets modal amplitudes of 1e-5; the first-order equations at this rtol: 1e-12). Allowed:
// 1e-4 at s = 1 (twice the measured), and at s = 0.1 a fifth of that at s = 1 (the nonlinear
// part shrinking with s). Against the first-order equations' residual (full FE order, not the
// 8 clamped modes): 1.4 % at s = 1, 6.3e-4 at s = 0.1; 1e-2 allowed at s = 0.1.
TEST(sim_Residual, NonlinearConstantAfterTheManeuver) {
  const std::string dir = Scratch("nonlinear");
  Write(dir + "/model.yaml", HubBeamModel(100, 100, 10));
  Write(dir + "/slew.yaml", SlewConfig("nonlinear", 40, 12));
  double variation[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const double scale = i == 0 ? 1.0 : 0.1;
    const std::vector<std::string> sets = {"simulation.modes=8", "maneuver.angle_deg=" + std::to_string(10 * scale),
                                           "maneuver.max_moment=" + std::to_string(40 * scale)};
    const SimulationJobResult r = RunCase(dir + "/slew.yaml", sets);
    variation[i] = Number(r.summary, "residual.max_relative_variation.shuttle");
    const double after = Number(r.summary, "residual.after");
    const Column& t = HistoryColumn(r, "time");
    const Column& clamped = HistoryColumn(r, "vibration energy");
    const Column& flex = HistoryColumn(r, "free-free flexible energy");
    double lo = 1e300, hi = 0;
    for (std::size_t k = 0; k < t.values.size(); ++k)
      if (t.values[k] >= after) lo = std::min(lo, clamped.values[k]), hi = std::max(hi, clamped.values[k]);
    std::vector<std::string> linear = sets;
    linear[0] = "simulation.equations=first_order";
    const double e_linear = Number(RunCase(dir + "/slew.yaml", linear).summary, "residual.energy.shuttle");
    std::printf("nonlinear, s = %g: slew ends %.4f s; residual %.8g (first order %.8g), variation after it %.2e; "
                "clamped energy %.6g .. %.6g\n", scale, after, flex.values.back(), e_linear, variation[i], lo, hi);
    EXPECT_GT(flex.values.back(), 0);
    EXPECT_GT((hi - lo) / hi, 0.05);  // the clamped energy is not the number to compare
    if (i == 1) {
      EXPECT_NEAR(flex.values.back(), e_linear, 1e-2 * e_linear);
    }
  }
  EXPECT_LT(variation[0], 1e-4);
  EXPECT_LT(variation[1], variation[0] / 5);
}

// A hub a billion times heavier than the beam (1e9 kg, 1e9 kg m^2): it hardly wobbles, so the
// clamped-frame energy and the free-free flexible one are the same number. They differ by
// 1/2 q'^T M_qr M_rr^-1 M_rq q' (docs/theory.md), the beam's share of the inertia, ~400/1e9 =
// 4e-7 relative (measured 4.6e-7); 1e-5 allowed. Full order and quasi-modal.
TEST(sim_Residual, EqualsTheClampedEnergyOnAVeryHeavyHub) {
  const std::string dir = Scratch("heavy");
  Write(dir + "/model.yaml", HubBeamModel(1e9, 1e9, 10));
  Write(dir + "/slew.yaml", SlewConfig("first_order", 4e9, 6));
  for (const char* eq : {"first_order", "quasi_modal"}) {
    const SimulationJobResult r = RunCase(dir + "/slew.yaml", {std::string("simulation.equations=") + eq});
    const Column& clamped = HistoryColumn(r, "vibration energy");
    const Column& flex = HistoryColumn(r, "free-free flexible energy");
    ASSERT_EQ(clamped.values.size(), flex.values.size());
    double peak = 0, worst = 0;
    for (double e : clamped.values) peak = std::max(peak, e);
    for (std::size_t i = 0; i < flex.values.size(); ++i) worst = std::max(worst, std::abs(flex.values[i] - clamped.values[i]));
    std::printf("%s: heavy hub, |free-free - clamped| <= %.2e of the peak %.6g\n", eq, worst / peak, peak);
    EXPECT_GT(peak, 0);
    EXPECT_LT(worst, 1e-5 * peak) << eq;
  }
}

// MEFFMASS on a small model with every mode: the effective masses sum to the total mass and the
// inertia about the reference point (free: the centre of mass; the six rigid modes carry it
// all, the flexible ones nothing, by M-orthogonality). The sums are D^T M D computed two ways
// (through the modes and directly), so they agree to the eigensolver's orthonormality, ~1e-12
// of the largest entry; 1e-9 allowed.
TEST(sim_EffectiveMass, SumsToTheTotalOverAllModes) {
  const std::string dir = Scratch("meff");
  Write(dir + "/model.yaml", HubBeamModel(20, 5, 4));
  Write(dir + "/modal.yaml", "model: model.yaml\nenvironment:\n  type: space\nmodes:\n  count: 36\n");
  Scenario s = LoadScenario(dir + "/modal.yaml");
  const ModalJobResult r = RunModalJob(s);
  const io::Json& j = r.summary;
  const int dof = std::stoi(j.Find("model.dof")->Text());
  ASSERT_EQ(dof, 6 + 6 * 4);  // four elements: four free nodes of 6 DOFs, and the rigid six
  const double mass = Number(j, "mass_properties.total_mass");
  EXPECT_NEAR(Number(j, "effective_mass.total[0]"), mass, 1e-12 * mass);
  for (int d = 0; d < 6; ++d) {
    EXPECT_NEAR(Number(j, "effective_mass.captured[" + std::to_string(d) + "]"), 1.0, 1e-9) << d;
    double flexible = 0;
    for (int k = 6; k < dof; ++k)
      flexible += Number(j, "effective_mass.effective_mass[" + std::to_string(k) + "][" + std::to_string(d) + "]");
    EXPECT_LT(flexible, 1e-9 * Number(j, "effective_mass.total[" + std::to_string(d) + "]")) << d;
  }
  // Inertia about the centre of mass, from the mass properties.
  EXPECT_NEAR(Number(j, "effective_mass.total[5]"), Number(j, "mass_properties.inertia_about_com[2][2]"),
              1e-9 * Number(j, "effective_mass.total[5]"));
  // The tables: modes, mode shapes (node, x, y, z, 6 per mode), effective masses.
  ASSERT_EQ(r.tables.size(), 3u);
  EXPECT_EQ(r.tables[1].name, "mode-shapes");
  EXPECT_EQ(r.tables[1].columns.size(), 4u + 6u * dof);
  EXPECT_EQ(r.tables[1].columns[0].values.size(), 5u);  // the root and four beam nodes
  EXPECT_EQ(r.tables[2].name, "effective-mass");
}

// The laboratory (SCOLE hanging from its cable): base excitation at the support, all modes.
// The rigid directions move the whole hanging structure with the ceiling point; every mode of
// the hybrid coordinates together carries D^T M D when D is in their span, which it is (the
// cable's nodes and the body's joint move freely): the same 1e-9.
TEST(sim_EffectiveMass, LaboratoryBaseExcitationSumsToTheHangingMass) {
  const std::string dir = Scratch("meff-lab");
  Write(dir + "/model.yaml", HubBeamModel(20, 5, 2));
  Write(dir + "/lab.yaml", "model: " + Source("data/models/scole.yaml") +
                               "\nenvironment:\n  type: laboratory\n  gravity: standard\nmodes:\n  count: 500\n");
  const ModalJobResult r = RunModalJob(LoadScenario(dir + "/lab.yaml"));
  for (int d = 0; d < 6; ++d)
    EXPECT_NEAR(Number(r.summary, "effective_mass.captured[" + std::to_string(d) + "]"), 1.0, 1e-9) << d;
}

}  // namespace
}  // namespace scole::sim
