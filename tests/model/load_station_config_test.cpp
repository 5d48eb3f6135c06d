// The member-load stations' config (model/load_station_config.hpp): strict reading with the
// file's line in every message, round trip through --print-config's writer, and resolution
// against a built structure.
#include <gtest/gtest.h>

#include "../dynamics/test_models.hpp"
#include "../io/io_test_util.hpp"
#include "scole/io/yaml_archive.hpp"
#include "scole/model/load_station_config.hpp"

namespace scole {
namespace {

// A section holding the list, as the scenario's output section would.
struct Holder {
  std::vector<model::LoadStationConfig> loads;
  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit(SCOLE_NVP(loads));
  }
};

class LoadStationConfig : public io::test::ScratchDir {
 protected:
  std::string ReadError(const std::string& text) {
    const std::string path = Write("config.yaml", text);
    return io::test::ErrorOf([&] {
      Holder h;
      io::YamlReadArchive::Read(io::ConfigNode::Load(path), h);
    });
  }
};

TEST_F(LoadStationConfig, ReadsWritesAndReadsBack) {
  Holder h;
  io::YamlReadArchive::Read(io::ConfigNode::Load(Write("config.yaml",
      "loads:\n  - {name: root, member: arm1, at: 0}\n  - name: knee\n    member: arm2b\n    at: 0.25\n")), h);
  ASSERT_EQ(h.loads.size(), 2u);
  EXPECT_EQ(h.loads[1].name, "knee");
  EXPECT_EQ(h.loads[1].member, "arm2b");
  EXPECT_EQ(h.loads[1].at, 0.25);
  const std::string text = io::YamlWriteArchive::Write(h);
  Holder back;
  io::YamlReadArchive::Read(io::ConfigNode::Load(Write("again.yaml", text)), back);
  EXPECT_EQ(io::YamlWriteArchive::Write(back), text);
  const model::Spacecraft sc = model::Spacecraft::Build(testing::FlexibleArms(4), {});
  const auto st = model::ResolveLoadStations(sc, h.loads);
  ASSERT_EQ(st.size(), 2u);
  EXPECT_EQ(st[0].member, 0);
  EXPECT_EQ(st[1].member, 2);
}

TEST_F(LoadStationConfig, BadInputNamesTheKeyTheValueAndWhatIsAllowed) {
  const std::string unknown = ReadError("loads:\n  - {name: root, member: arm1, at: 0, where: 2}\n");
  EXPECT_NE(unknown.find("where"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find(":2:"), std::string::npos) << unknown;
  const std::string missing = ReadError("loads:\n  - {name: root, at: 0}\n");
  EXPECT_NE(missing.find("member"), std::string::npos) << missing;
  const std::string range = ReadError("loads:\n  - {name: root, member: arm1, at: 0}\n  - {name: tip, member: arm1, at: 1.5}\n");
  EXPECT_NE(range.find("loads[1].at"), std::string::npos) << range;
  EXPECT_NE(range.find("1.5"), std::string::npos) << range;
  EXPECT_NE(range.find("a number in [0, 1]"), std::string::npos) << range;
  EXPECT_NE(range.find(":3:"), std::string::npos) << range;
  const std::string name = ReadError("loads:\n  - {name: 'a b', member: arm1, at: 0}\n");
  EXPECT_NE(name.find("loads[0].name"), std::string::npos) << name;

  const model::Spacecraft sc = model::Spacecraft::Build(testing::FlexibleArms(4), {});
  const std::vector<model::LoadStationConfig> twice{{"root", "arm1", 0.0}, {"root", "arm2a", 0.0}};
  try {
    model::ResolveLoadStations(sc, twice, "output.loads", {"run.yaml", 12, 5});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output.loads[1].name");
    EXPECT_EQ(e.value(), "root");
  }
  const std::vector<model::LoadStationConfig> bad{{"root", "mast", 0.0}};
  try {
    model::ResolveLoadStations(sc, bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output.loads[0].member");
    EXPECT_EQ(e.value(), "mast");
    EXPECT_EQ(e.allowed(), "arm1, arm2a, arm2b");
  }
}

}  // namespace
}  // namespace scole
