// Sensors and pointing (output.sensors, output.pointing; src/sim/jobs/probes.hpp) through the
// scenario reader and the simulation job, on a hub with one boom and a tip mass: accelerations
// against the second differences of the displacements in every set of equations, the station
// interpolation against a cantilever's closed form, a sensor at a lumped mass against the tip
// record, the stations at a member's ends against the end points, the pointing error of a rigid
// run and of the nonlinear against the first-order equations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scole/io/config_override.hpp"
#include "scole/model/spacecraft.hpp"
#include "scole/sim/scenario.hpp"
#include "scole/sim/simulation_job.hpp"
#include "sim/jobs/probes.hpp"

#include "sim_test_util.hpp"

namespace scole::sim {
namespace {

std::string Scratch(const std::string& name) { return test::Scratch("sensors", name); }

using test::Write;

constexpr double kEI = 2.0e4, kL = 6.0;  // the boom's bending stiffness [N m^2] and length [m]

// A 500 kg hub with a 6 m boom along x0 from (0.5, 0, 0) and 5 kg at its tip, SI.
std::string HubModel() {
  return "name: hub and boom\nunits: SI\npoints:\n  root: [0.5, 0, 0]\n  tip: [6.5, 0, 0]\n  star: [0, 0, 0.8]\n"
         "sections:\n  boom: {EA: 5.0e7, EI: " + std::to_string(kEI) +
         ", GJ: 1.5e4, mass_per_length: 2.0, Ixx_per_m: 1.0e-4}\n"
         "bodies:\n  - name: hub\n    mass: 500\n    center_of_mass: [0, 0, 0]\n"
         "    inertia: {xx: 200, yy: 200, zz: 200}\n    attached: [root, star]\n"
         "members:\n  - {name: boom, from: root, to: tip, section: boom, elements: 6}\n"
         "lumped_masses:\n  - {name: tip_mass, point: tip, mass: 5}\n";
}

// A 30-degree bang-bang slew about z0 through O, with the sensors and lines of sight `output`.
std::string SlewConfig(const std::string& equations, const std::string& output, double angle_deg = 30,
                       double step = 0.005,
                       const std::string& solver = "{method: adams, rtol: 1.0e-11, atol: 1.0e-13}") {
  return "model: model.yaml\nenvironment:\n  type: space\nmaneuver:\n  type: bang_bang\n  axis: z\n  angle_deg: " +
         std::to_string(angle_deg) + "\n  max_moment: 200\n  actuator_rate: 10\n  about: center_of_mass\n"
         "simulation:\n  equations: " + equations + "\n" + (equations == "quasi_modal" ? "  modes: 14\n" : "") +
         "  duration: 6.0\n  output_step: " + std::to_string(step) +
         "\n  solver: " + solver + "\noutput:\n  plots: false\n" + output;
}

SimulationJobResult RunIn(const std::string& dir, const std::string& config) {
  Write(dir + "/model.yaml", HubModel());
  Write(dir + "/run.yaml", config);
  return RunSimulationJob(LoadScenario(dir + "/run.yaml"));
}

const std::vector<double>& Col(const SimulationJobResult& r, const std::string& name) {
  for (const Column& c : r.tables.at(0).columns)
    if (c.name == name) return c.values;
  ADD_FAILURE() << "no history column " << name;
  static const std::vector<double> none;
  return none;
}

double MaxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// The times where the maneuver's moment is not smooth: its switches (a kink: the moment's
// rate jumps) and its end (the moment left is cut: the accelerations jump, and a second
// difference across a jump is no derivative).
std::vector<double> Breaks(const SimulationJobResult& r) {
  std::vector<double> t;
  for (const char* k : {"maneuver.switch_times[0]", "maneuver.switch_times[1]", "maneuver.final_time"})
    if (const io::Json* j = r.summary.Find(k)) t.push_back(std::stod(j->Text()));
  return t;
}

// The acceleration columns against the second central differences of the displacement
// columns, over the interior output times but those within 1.5 steps of a break (Breaks).
// The tolerance: the difference's truncation, h^2/12 max|x''''| (x'''' estimated from the
// fourth differences of the same data; for a component of frequency w they give
// w^4 sinc(w h / 2)^4, half of it at w h = 1.9: the full-order equations' fastest FE modes are
// sampled that coarsely, so a factor 4), plus the integration's error, whose noise from step
// to step is of the local tolerance rtol |x| + atol and enters the second difference as
// 4 (rtol |x| + atol) / h^2 (a factor 10 for the local error's constant). Both are checked to be below 2 % of the
// acceleration's peak, so the comparison can fail.
void ExpectSecondDerivative(const SimulationJobResult& r, const std::string& disp, const std::string& acc, double h,
                            double rtol, double atol) {
  const std::vector<double>& x = Col(r, disp);
  const std::vector<double>& a = Col(r, acc);
  ASSERT_EQ(x.size(), a.size());
  ASSERT_GT(x.size(), 8u);
  const std::vector<double>& t = Col(r, "time");
  const std::vector<double> breaks = Breaks(r);
  ASSERT_EQ(breaks.size(), 3u);
  auto smooth = [&](std::size_t i, std::size_t half_width) {
    for (double b : breaks)
      if (std::abs(t[i] - b) < (half_width + 0.5) * h) return false;
    return true;
  };
  double d4 = 0, err = 0;
  for (std::size_t i = 2; i + 2 < x.size(); ++i)
    if (smooth(i, 2))
      d4 = std::max(d4, std::abs(x[i + 2] - 4 * x[i + 1] + 6 * x[i] - 4 * x[i - 1] + x[i - 2]) / std::pow(h, 4));
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (smooth(i, 1)) err = std::max(err, std::abs((x[i + 1] - 2 * x[i] + x[i - 1]) / (h * h) - a[i]));
  const double tol = 4 * h * h / 12 * d4 + 10 * 4 * (rtol * MaxAbs(x) + atol) / (h * h);
  EXPECT_LT(tol, 0.02 * MaxAbs(a)) << acc << ": the tolerance would not test anything";
  EXPECT_LE(err, tol) << acc << " against the second difference of " << disp << " (peak " << MaxAbs(a) << ")";
}

class SensorAcceleration : public testing::TestWithParam<const char*> {};

TEST_P(SensorAcceleration, IsTheSecondDerivativeOfTheDisplacement) {
  const std::string eq = GetParam();
  const double h = 0.002;  // [s] the output step: truncation ~h^2, integration noise ~1/h^2
  const SimulationJobResult r =
      RunIn(Scratch(std::string("accel-") + eq),
          SlewConfig(eq, "  sensors:\n    - {name: s, member: boom, at: 0.75, measure: [displacement, acceleration], "
                         "frame: [body, inertial]}\n",
                     30, h));
  for (const char* k : {"x", "y"})  // the slew is in the x0 y0 plane
    ExpectSecondDerivative(r, std::string("s displacement total inertial ") + k,
                           std::string("s acceleration total inertial ") + k, h, 1e-11, 1e-13);
  ExpectSecondDerivative(r, "s displacement elastic body y", "s acceleration elastic body y", h, 1e-11, 1e-13);
  ExpectSecondDerivative(r, "s displacement elastic body rz", "s acceleration elastic body rz", h, 1e-11, 1e-13);
}

INSTANTIATE_TEST_SUITE_P(sim_Sensors, SensorAcceleration, testing::Values("quasi_modal", "first_order", "nonlinear"));

TEST(sim_Sensors, AtALumpedMassIsTheNodesDisplacement) {
  // The tip mass's point is the tip node (Plan::tip_node, the farthest from the pivot): the
  // sensor's elastic displacement is the tip record's, from the same T_deform q (to rounding).
  const SimulationJobResult r = RunIn(Scratch("lumped"), SlewConfig("quasi_modal", "  sensors:\n    - {name: m, point: tip}\n"));
  const std::vector<double>& y = Col(r, "m displacement elastic body y");
  const io::Json* final_y = r.summary.Find("tip.by_scheme.shuttle.final[1]");
  const io::Json* min_y = r.summary.Find("tip.by_scheme.shuttle.min[1]");
  ASSERT_TRUE(final_y && min_y);
  EXPECT_NEAR(y.back(), std::stod(final_y->Text()), 1e-9 * MaxAbs(y));  // Text(): 10 digits
  EXPECT_NEAR(*std::min_element(y.begin() + 1, y.end()), std::stod(min_y->Text()), 1e-9 * MaxAbs(y));
  EXPECT_GT(MaxAbs(y), 1e-4);  // the slew bends the boom
}

TEST(sim_Sensors, StationsAtAMembersEndsAreItsEndPoints) {
  // at: 0 is the boom's root (on the hub: no elastic motion), at: 1 its tip node.
  const SimulationJobResult r = RunIn(
      Scratch("ends"),
      SlewConfig("first_order",
                 "  sensors:\n    - {name: a0, member: boom, at: 0, frame: [body, inertial]}\n"
                 "    - {name: a1, member: boom, at: 1, frame: [body, inertial]}\n"
                 "    - {name: root, point: root, frame: [body, inertial]}\n"
                 "    - {name: tip, point: tip, frame: [body, inertial]}\n"));
  for (const char* m : {"displacement", "velocity", "acceleration"})
    for (const char* part : {"elastic", "total"})
      for (const char* f : {"body", "inertial"})
        for (const char* k : {"x", "y", "z", "rx", "ry", "rz"}) {
          const std::string what = std::string(" ") + m + " " + part + " " + f + " " + k;
          const std::vector<double>&a0 = Col(r, "a0" + what), &root = Col(r, "root" + what);
          const std::vector<double>&a1 = Col(r, "a1" + what), &tip = Col(r, "tip" + what);
          ASSERT_EQ(a0.size(), root.size());
          ASSERT_EQ(a1.size(), tip.size());
          // The shape functions at xi = 0 and 1 are the end DOFs exactly; rounding of the
          // interpolation's sums: 1e-12 of the column's size.
          for (std::size_t i = 0; i < a0.size(); ++i) {
            EXPECT_NEAR(a0[i], root[i], 1e-12 * (1 + MaxAbs(root))) << "a0" << what;
            EXPECT_NEAR(a1[i], tip[i], 1e-12 * (1 + MaxAbs(tip))) << "a1" << what;
          }
        }
  EXPECT_EQ(MaxAbs(Col(r, "root displacement elastic body y")), 0.0);
}

TEST(sim_Sensors, StationsInterpolateACantileverExactly) {
  // A tip load P on the clamped boom bends it as w(x) = P x^2 (3L - x) / (6 EI), a cubic:
  // with the nodal values of that solution, the Hermite interpolation at any station is exact
  // (w(L) = PL^3/3EI at the tip), and so is the slope theta_y = -w'(x) (rotation about y0 of
  // a deflection along z0). To rounding: 1e-12 relative.
  const std::string dir = Scratch("cantilever");
  Write(dir + "/model.yaml", HubModel());
  Write(dir + "/run.yaml", SlewConfig("first_order", "  sensors:\n    - {name: s, member: boom, at: 0.3}\n"));
  const Scenario s = LoadScenario(dir + "/run.yaml");
  const model::Spacecraft sc = model::Spacecraft::Build(s.model, {});
  const jobs::Probes probes(s, sc);
  const double P = 100;
  auto w = [P](double x) { return P * x * x * (3 * kL - x) / (6 * kEI); };
  auto slope = [P](double x) { return P * x * (2 * kL - x) / (2 * kEI); };
  Vec u = Vec::Zero(sc.num_full());
  for (int i = 0; i < sc.mesh().num_nodes(); ++i) {
    const double x = sc.mesh().nodes[i].x() - 0.5;  // from the root
    if (x <= 0) continue;
    u[6 * i + 2] = w(x);
    u[6 * i + 4] = -slope(x);
  }
  for (double f : {0.0, 0.1, 0.3, 0.5, 0.77, 1.0}) {
    const auto e = probes.Elastic(probes.StationLocation("boom", f), u);
    EXPECT_NEAR(e[2], w(f * kL), 1e-12 * w(kL)) << "at " << f;
    EXPECT_NEAR(e[4], -slope(f * kL), 1e-12 * slope(kL)) << "at " << f;
  }
  EXPECT_NEAR(probes.Elastic(probes.StationLocation("boom", 1.0), u)[2], P * kL * kL * kL / (3 * kEI), 1e-12);
}

TEST(sim_Pointing, RigidRunHasNoPointingError) {
  // The boom 1e4 times stiffer is rigid for this slew: the zero-order moment turns the body
  // exactly along the plan, so the attitude error and the line of sight's error (rigid and
  // elastic) vanish with the elastic motion, which scales as 1/EI (measured: 6e-5 of the
  // flexible boom's). Bound: 1e-3 of the flexible run's peak errors, in both kinds of
  // equations (the nonlinear ones on 6 clamped modes, so that the stiff boom's fast FE modes
  // do not set the step).
  const std::string out = "  pointing:\n    - {name: los, point: tip, direction: x}\n";
  const std::string solver = "{method: adams, rtol: 1.0e-9, atol: 1.0e-12}";
  for (const char* eq : {"nonlinear", "quasi_modal"}) {
    std::string config = SlewConfig(eq, out, 30, 0.01, solver);
    if (std::string(eq) == "nonlinear") config.replace(config.find("equations: nonlinear\n"), 21, "equations: nonlinear\n  modes: 6\n");
    const SimulationJobResult flexible = RunIn(Scratch(std::string("flexible-") + eq), config);
    const std::string dir = Scratch(std::string("rigid-") + eq);
    std::string stiff = HubModel();
    stiff.replace(stiff.find("EI: "), std::string("EI: ").size() + std::to_string(kEI).size(), "EI: 2.0e8");
    Write(dir + "/run.yaml", config);
    Write(dir + "/model.yaml", stiff);
    const SimulationJobResult rigid = RunSimulationJob(LoadScenario(dir + "/run.yaml"));
    for (const char* c : {"los error", "attitude error"}) {
      const double f = MaxAbs(Col(flexible, c)), g = MaxAbs(Col(rigid, c));
      EXPECT_GT(f, 1e-3) << eq << " " << c << ": the flexible boom must turn the line of sight";
      EXPECT_LT(g, 1e-3 * f) << eq << " " << c;
    }
  }
}

TEST(sim_Pointing, NonlinearAndFirstOrderAgreeAsTheManeuverShrinks) {
  // The first-order equations drop terms of second order in the motion: the peak boresight
  // error of the two sets differs by a share that shrinks with the angle (about in proportion).
  const std::string out = "  pointing:\n    - {name: los, point: tip, direction: x}\n";
  double previous_share = 1;
  for (double angle : {10.0, 2.0}) {
    const SimulationJobResult nl = RunIn(Scratch("nl"), SlewConfig("nonlinear", out, angle, 0.01));
    const SimulationJobResult fo = RunIn(Scratch("fo"), SlewConfig("first_order", out, angle, 0.01));
    const double a = MaxAbs(Col(nl, "los error")), b = MaxAbs(Col(fo, "los error"));
    ASSERT_GT(b, 0);
    const double share = std::abs(a - b) / b;
    EXPECT_LT(share, 0.5 * previous_share) << "angle " << angle;
    EXPECT_LT(share, 0.05) << "angle " << angle;
    previous_share = share;
  }
}

}  // namespace
}  // namespace scole::sim
