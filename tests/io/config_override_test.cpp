// io::ConfigOverride (--set, sweep cases): parsing `key.path=value`, applying it to the YAML
// tree before the strict parse, and errors that name the override instead of a file line.
#include <gtest/gtest.h>

#include <string>

#include "io_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/io/config_override.hpp"
#include "scole/sim/scenario.hpp"

namespace scole::io {
namespace {

using test::ErrorOf;

TEST(io_ConfigOverride, SplitsAtTheFirstEquals) {
  const ConfigOverride o = ParseSetArgument("maneuver.about=a=b");
  EXPECT_EQ(o.key, "maneuver.about");
  EXPECT_EQ(o.value, "a=b");
  EXPECT_EQ(o.origin.file, "--set maneuver.about=a=b");
  EXPECT_EQ(o.origin.line, 0);
  EXPECT_EQ(ParseSetArgument("maneuver.table[2][1]=14").key, "maneuver.table[2][1]");
  EXPECT_EQ(ParseSetArgument("maneuver.axis=[0, 1, 0]").value, "[0, 1, 0]");
}

TEST(io_ConfigOverride, MalformedArgumentsNameSet) {
  for (const char* bad : {"a.", ".a", "a..b", "a[", "a[x.y]", "a[]", "[0]=1", "a[0=1", "=1", "a b=1"}) {
    const std::string arg = std::string(bad).find('=') == std::string::npos ? std::string(bad) + "=1" : bad;
    EXPECT_EQ(ErrorOf([&] { ParseSetArgument(arg); }).rfind("--set " + arg + ": ", 0), 0u) << arg;
  }
  EXPECT_NE(ErrorOf([] { ParseSetArgument("modes.count"); }).find("expected key.path=value"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSetArgument("modes.count="); }).find("empty value"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseSetArgument("modes.count=[1"); }).find("not valid YAML"), std::string::npos);
}

class io_ScenarioOverride : public test::ScratchDir {
 protected:
  std::string Scenario() const { return test::SourcePath("data/configs/scole-roll30-table.yaml"); }
  std::string ErrorWith(const std::vector<std::string>& sets) const {
    std::vector<ConfigOverride> o;
    for (const auto& s : sets) o.push_back(ParseSetArgument(s));
    return ErrorOf([&] { sim::LoadScenario(Scenario(), o); });
  }
};

TEST_F(io_ScenarioOverride, ValuesReachTheScenario) {
  const sim::Scenario s = sim::LoadScenario(
      Scenario(), {ParseSetArgument("maneuver.table[4][1]=60"), ParseSetArgument("simulation.solver.rtol=1e-6"),
                   ParseSetArgument("simulation.equations=nonlinear"),  // which has an initial state
                   ParseSetArgument("simulation.initial.mode_amplitude=0.5"), ParseSetArgument("simulation.modes=9"),
                   ParseSetArgument("simulation.modes=10")});  // the last of a key wins
  constexpr double kDeg = 3.14159265358979323846 / 180;
  EXPECT_EQ(s.maneuver.table_angle.back(), 60 * kDeg);
  EXPECT_EQ(s.simulation->solver.rtol, 1e-6);
  EXPECT_EQ(s.simulation->initial_mode_amplitude, 0.5);  // the `initial` map was created
  EXPECT_EQ(s.simulation->modes, 10);
}

TEST_F(io_ScenarioOverride, ErrorsAtOrBelowTheKeyNameTheOverride) {
  EXPECT_EQ(ErrorWith({"simulation.solver={rtol: 2}"}).rfind(
                "--set simulation.solver={rtol: 2}: key 'simulation.solver.rtol': out of range", 0), 0u);
  EXPECT_EQ(ErrorWith({"maneuver.tabel=1"}).rfind("--set maneuver.tabel=1: key 'maneuver.tabel': unknown key", 0), 0u);
  EXPECT_NE(ErrorWith({"maneuver.table[7][0]=1"}).find("list index out of range (got '7'; allowed: 0 to 4)"),
            std::string::npos);
  // model.KEY is a key of the model file (issue 14), checked there.
  EXPECT_EQ(ErrorWith({"model.x=1"}).rfind("--set model.x=1: key 'x': unknown key", 0), 0u);
  EXPECT_NE(ErrorWith({"maneuver.table[0]=1"}).find("--set maneuver.table[0]=1: key 'maneuver.table[0]': expected a list"),
            std::string::npos);
}

TEST_F(io_ScenarioOverride, ListElementsByName) {
  // [name] selects the element whose `name` is that, in the scenario and in the model file.
  const sim::Scenario s = sim::LoadScenario(test::SourcePath("data/configs/scole-roll30-actuators.yaml"),
                                            {ParseSetArgument("actuation.schemes[distributed].type=distributed_rigid"),
                                             ParseSetArgument("model.members[mast_lower].elements=3"),
                                             ParseSetArgument("model.lumped_masses[mast_extra].mass=0.5")});
  EXPECT_EQ(s.actuation.schemes[2].type, maneuver::SchemeSpec::Type::kDistributedRigid);
  EXPECT_EQ(s.model.members[1].elements, 3);
  EXPECT_EQ(s.model.lumped_masses[3].mass, 0.5);
  EXPECT_NE(s.resolved_model.find("mass: 0.5"), std::string::npos);
  // A name no element has: the names there are, from the override.
  EXPECT_EQ(ErrorWith({"model.members[mast].elements=3"})
                .rfind("--set model.members[mast].elements=3: key 'members[mast].elements': no element of 'members' has "
                       "this name (got 'mast'; allowed: [i], or the name of an element: mast_upper, mast_lower",
                       0),
            0u);
  // Errors below a named element are located at the override, as for [i].
  EXPECT_EQ(ErrorWith({"model.members[mast_lower].elements=0"}).rfind("--set model.members[mast_lower].elements=0: ", 0),
            0u);
}

// Issue 14: the value null removes a key (a whole section), which must be there.
TEST_F(io_ScenarioOverride, NullRemovesAKey) {
  const sim::Scenario with = sim::LoadScenario(Scenario(), {ParseSetArgument("output.plots=true")});
  ASSERT_TRUE(with.pictures.has_value());  // the map was created
  const sim::Scenario without = sim::LoadScenario(
      Scenario(), {ParseSetArgument("output.plots=true"), ParseSetArgument("output=null")});
  EXPECT_FALSE(without.pictures.has_value());
  const sim::Scenario rest = sim::LoadScenario(Scenario(), {ParseSetArgument("simulation.duration=~")});
  EXPECT_EQ(rest.simulation->duration, 0);  // back to the default: the maneuver's end + 2 s
  EXPECT_EQ(ErrorWith({"outptu=null"}).rfind(
                "--set outptu=null: key 'outptu': nothing to remove: 'outptu' is not in the scenario", 0), 0u);
  EXPECT_NE(ErrorWith({"simulation.solver.order=null"}).find("nothing to remove: 'simulation.solver.order'"),
            std::string::npos);
  EXPECT_NE(ErrorWith({"maneuver.table[1]=null"}).find("a list element cannot be removed"), std::string::npos);
  EXPECT_NE(ErrorWith({"maneuver.table[9].x=null"}).find("nothing to remove"), std::string::npos);
}

TEST_F(io_ScenarioOverride, OtherKeysKeepTheirFileLocation) {
  // The override is fine; the file's own mistake (made by a second override of another key
  // would name that one) is reported at its line.
  const std::string file = Write("bad.yaml", "model: " + test::SourcePath("data/models/scole.yaml") +
                                                 "\nenvironment: {type: spcae}\nmodes: {count: 4}\n");
  const std::string e = ErrorOf([&] { sim::LoadScenario(file, {ParseSetArgument("modes.count=5")}); });
  EXPECT_NE(e.find("bad.yaml:2:21: key 'environment.type': not an allowed value"), std::string::npos) << e;
}

}  // namespace
}  // namespace scole::io
