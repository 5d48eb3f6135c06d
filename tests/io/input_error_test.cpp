// InputError's message: "file:line:column: key 'path': message (got 'value'; allowed: ...)",
// built directly and as io::LoadModel reports a real mistake.
#include <string>

#include "io_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/io/model_file.hpp"

namespace scole {
namespace {

TEST(io_InputError, FullMessage) {
  const InputError e({"model.yaml", 12, 7}, "members[2].section", "unknown section", "pipe",
                     "a name under 'sections'");
  EXPECT_STREQ(e.what(),
               "model.yaml:12:7: key 'members[2].section': unknown section (got 'pipe'; allowed: a name under 'sections')");
  EXPECT_EQ(e.where().file, "model.yaml");
  EXPECT_EQ(e.where().line, 12);
  EXPECT_EQ(e.where().column, 7);
  EXPECT_EQ(e.key(), "members[2].section");
}

TEST(io_InputError, PartsLeftOutWhenUnknown) {
  EXPECT_STREQ(InputError({"a.yaml", 3, 0}, "units", "unknown unit system", "imperial").what(),
               "a.yaml:3: key 'units': unknown unit system (got 'imperial')");
  EXPECT_STREQ(InputError({"a.yaml", 0, 0}, "", "cannot open file", "", "an existing file").what(),
               "a.yaml: cannot open file (allowed: an existing file)");
  EXPECT_STREQ(InputError({"", 0, 0}, "-o", "cannot write").what(), "<input>: key '-o': cannot write");
}

TEST(io_InputError, IsARuntimeError) {
  try {
    throw InputError({"f.yaml", 1, 1}, "k", "m");
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "f.yaml:1:1: key 'k': m");
  }
}

class io_InputErrorFromModel : public io::test::ScratchDir {};

TEST_F(io_InputErrorFromModel, NamesFileLineColumnKeyValueAndChoices) {
  // The third member (members[2]) names a section that does not exist.
  const std::string text =
      "name: three members\n"
      "units: SI\n"
      "points:\n"
      "  A: [0, 0, -0.5]\n"
      "  M: [0, 0, -1.5]\n"
      "  T: [0, 0, -2.5]\n"
      "  U: [0, 0, -3.5]\n"
      "sections:\n"
      "  tube: {EA: 7.0e7, EI: 1.0e4, GJ: 8.0e3, mass_per_length: 1.0, Ixx_per_m: 1.0e-3}\n"
      "bodies:\n"
      "  - {name: hub, mass: 10, center_of_mass: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}, attached: [A]}\n"
      "members:\n"
      "  - {name: m0, from: A, to: M, section: tube}\n"
      "  - {name: m1, from: M, to: T, section: tube}\n"
      "  - {name: m2, from: T, to: U, section: pipe}\n";
  const std::string path = Write("three.yaml", text);
  const std::string bad_line = "  - {name: m2, from: T, to: U, section: pipe}";
  const int line = 15;
  const int column = static_cast<int>(bad_line.find("pipe")) + 1;
  try {
    io::LoadModel(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "members[2].section");
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, line);
    EXPECT_EQ(e.where().column, column);
    EXPECT_EQ(std::string(e.what()),
              path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                  ": key 'members[2].section': unknown section (got 'pipe'; allowed: a name under 'sections')");
  }
}

TEST_F(io_InputErrorFromModel, UnknownKeyPointsAtTheKeyAndListsTheAllowedOnes) {
  const std::string path = Write("k.yaml",
                                 "name: x\n"
                                 "units: SI\n"
                                 "mesh:\n"
                                 "  refinment: 2\n");
  try {
    io::LoadModel(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "mesh.refinment");
    EXPECT_EQ(e.where().line, 4);
    EXPECT_EQ(e.where().column, 3);
    EXPECT_EQ(std::string(e.what()),
              path + ":4:3: key 'mesh.refinment': unknown key (got 'refinment'; allowed: refinement)");
  }
}

TEST_F(io_InputErrorFromModel, YamlSyntaxErrorHasALine) {
  const std::string path = Write("s.yaml", "name: x\nunits: [SI\npoints: {}\n");
  try {
    io::LoadModel(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_GT(e.where().line, 0);
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scole
