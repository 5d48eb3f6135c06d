// Hostile and extreme input to the readers (issue 15), one test per class of failure: generated
// large inputs (a 27 000-digit number, a 1 MB string, 60 000 points), deep YAML and URDF
// nesting, special files (/dev/zero, a FIFO, a directory, a file over the size limit), a second
// YAML document. Each must end as one InputError naming the file (no crash, no hang, no silent
// acceptance). No timings are asserted; a hang shows as the test's CTest timeout.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>
#include <vector>

#include "io_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/core/input_file.hpp"
#include "scole/io/config_node.hpp"
#include "scole/io/config_override.hpp"
#include "scole/io/model_file.hpp"

namespace scole::io {
namespace {

using test::ErrorOf;
using test::ScratchDir;

bool Has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A valid model (11 lines) with `extra_points` as lines 8... under 'points' and `elements` as
// the boom's element count.
std::string Model(const std::string& extra_points = "", const std::string& elements = "2") {
  return "name: tiny boom\nunits: SI\n"
         "bodies:\n  - {name: hub, mass: 10, center_of_mass: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}, attached: [A]}\n"
         "points:\n  A: [0, 0, -0.5]\n  T: [0, 0, -2.5]\n" + extra_points +
         "sections:\n  tube: {EA: 7.0e7, EI: 1.0e4, GJ: 8.0e3, mass_per_length: 1.0, Ixx_per_m: 1.0e-3}\n"
         "members:\n  - {name: boom, from: A, to: T, section: tube, elements: " + elements + "}\n";
}

using io_Hostile = ScratchDir;

// Class 2a: a number of 27 000 characters crashed the std::regex of the number check (one
// recursion per character). In a file and in a --set value it is now a length error at its
// key, and so are a 1 MB string and key; within the limit the hand-written scanner accepts
// exactly the documented grammar.
TEST_F(io_Hostile, LongNumbersAndStringsAreLengthErrors) {
  const std::string digits(27000, '1');
  const std::string in_file = ErrorOf([&] { LoadModel(Write("m.yaml", Model("", digits))); });
  EXPECT_TRUE(Has(in_file, "m.yaml:11:") && Has(in_file, "key 'members[0].elements': the number is too long") &&
              Has(in_file, "(27000 characters)") && Has(in_file, "at most 100 characters"))
      << in_file.substr(0, 400);
  const std::string model = Write("ok.yaml", Model());
  const std::string by_set = ErrorOf([&] {
    LoadModel(model, ReadModelText(model), {ParseSetArgument("members[0].elements=" + digits)});
  });
  EXPECT_TRUE(Has(by_set, "--set members[0].elements=1111") && Has(by_set, "the number is too long")) << by_set.substr(0, 400);
  EXPECT_LT(by_set.size(), 1000u) << "the value is not echoed whole";

  const std::string mb(1 << 20, 'x');  // a 1 MB string: a value and a key
  const std::string value = ErrorOf([&] { LoadModel(Write("s.yaml", "name: " + mb + "\n" + Model().substr(16))); });
  EXPECT_TRUE(Has(value, "s.yaml:1:7: key 'name': the value is too long") && Has(value, "at most 65536 characters"))
      << value.substr(0, 400);
  // A plain key of more than 1024 characters is a syntax error to YAML itself; an explicit
  // key ('? KEY') may be longer, and is held to the limit.
  const std::string plain = ErrorOf([&] { LoadModel(Write("p.yaml", Model("  " + mb + ": [1, 2, 3]\n"))); });
  EXPECT_TRUE(Has(plain, "p.yaml:8:") && Has(plain, "YAML syntax error")) << plain.substr(0, 400);
  const std::string key = ErrorOf([&] { LoadModel(Write("k.yaml", Model("  ? " + mb + "\n  : [1, 2, 3]\n"))); });
  EXPECT_TRUE(Has(key, "k.yaml:8:5: key 'points.xxxx") && Has(key, "the key is too long")) << key.substr(0, 400);
  const std::string set_string =
      ErrorOf([&] { LoadModel(model, ReadModelText(model), {ParseSetArgument("name=" + mb)}); });
  EXPECT_TRUE(Has(set_string, "--set name=xxx") && Has(set_string, "key 'name': the value is too long")) << set_string.substr(0, 400);
  // A key path of 60 000 steps overflowed the stack (one recursive call per step).
  std::string deep_key;
  for (int i = 0; i < 60000; ++i) deep_key += "a.";
  const std::string steps = ErrorOf([&] { ParseSetArgument(deep_key + "b=1"); });
  EXPECT_TRUE(Has(steps, "the key path is too long") && Has(steps, "at most 1000 characters")) << steps.substr(0, 400);
  const std::string many_steps = ErrorOf([&] { ParseSetArgument(deep_key.substr(0, 2 * 101) + "b=1"); });
  EXPECT_TRUE(Has(many_steps, "the key path has too many steps (got '102 steps'")) << many_steps;
  const std::string set_huge = ErrorOf([&] { ParseSetArgument("name=[" + mb + "]"); });
  EXPECT_TRUE(Has(set_huge, "the value is too long") && Has(set_huge, "at most 1048576 characters of YAML"))
      << set_huge.substr(0, 400);

  // The grammar [+-]?(D+.?D*|.D+)([eE][+-]?D+)?, as the regex had it.
  for (const std::string& ok : std::vector<std::string>{"1", "-1", "+2.", "3.25", ".5", "-.5e-3", "1E+10", "007",
                                                          std::string(100, '9')})
    EXPECT_EQ(ErrorOf([&] { LoadModel(model, ReadModelText(model), {ParseSetArgument("points.T[0]=" + ok)}); }), "") << ok;
  for (const char* bad : {".", "+", "-e", "1e", "1e+", "e5", "1.2.3", "0x10", "1_000", "--1", ".e1", "1.5e3.5", "\"7\""}) {
    const std::string e = ErrorOf([&] { LoadModel(Write("g.yaml", Model("  P: [" + std::string(bad) + ", 0, 0]\n"))); });
    EXPECT_TRUE(Has(e, "g.yaml:8:") && Has(e, "expected a number")) << bad << ": " << e;
  }
}

// Class 6: the duplicate-key check compared every key with every earlier one (60 000 points:
// 1.8e9 comparisons). 60 000 points load, and a duplicate among them is still found.
TEST_F(io_Hostile, SixtyThousandPointsLoadAndDuplicatesAreFound) {
  std::string points;
  for (int i = 0; i < 60000; ++i) points += "  p" + std::to_string(i) + ": [" + std::to_string(i) + ", 0, 1]\n";
  const model::ModelSpec m = LoadModel(Write("many.yaml", Model(points)));
  EXPECT_EQ(m.points.size(), 60002u);
  const std::string dup = ErrorOf([&] { LoadModel(Write("dup.yaml", Model(points + "  p59999: [0, 0, 2]\n"))); });
  EXPECT_TRUE(Has(dup, "dup.yaml:60008:3: key 'points.p59999': duplicate key")) << dup;
}

// Deep nesting: yaml-cpp refuses about 500 levels and more (its own depth guard) as a syntax error.
TEST_F(io_Hostile, DeepYamlNestingIsASyntaxError) {
  const std::string deep = "name: " + std::string(30000, '[') + std::string(30000, ']') + "\n";
  const std::string e = ErrorOf([&] { LoadModel(Write("deep.yaml", deep)); });
  EXPECT_TRUE(Has(e, "deep.yaml:1:") && Has(e, "YAML syntax error")) << e.substr(0, 400);
  const std::string set = ErrorOf([&] { ParseSetArgument("name=" + std::string(30000, '[') + std::string(30000, ']')); });
  EXPECT_TRUE(Has(set, "--set name=[[[") && Has(set, "not valid YAML")) << set.substr(0, 400);
}

// Class 7: a second document was ignored; now an error at the line where it starts (its
// content, after the '---'). A document end marker '...' alone is still one document.
TEST_F(io_Hostile, ASecondYamlDocumentIsAnError) {
  const std::string e = ErrorOf([&] { LoadModel(Write("two.yaml", Model() + "---\nname: other\n")); });
  EXPECT_TRUE(Has(e, "two.yaml:13:1: a second YAML document (after '---') in the file")) << e;
  const std::string empty = ErrorOf([&] { LoadModel(Write("two-empty.yaml", Model() + "---\n")); });
  EXPECT_TRUE(Has(empty, "two-empty.yaml") && Has(empty, "a second YAML document")) << empty;
  EXPECT_EQ(ErrorOf([&] { LoadModel(Write("one.yaml", "---\n" + Model() + "...\n")); }), "");
  const std::string set = ErrorOf([&] { ParseSetArgument("name=a\n---\nb"); });
  EXPECT_TRUE(Has(set, "--set name=a") && Has(set, "a second YAML document")) << set;
}

// Found by fuzz_scenario and fuzz_model (class 2): after an indented line, a line that starts
// with ',' makes yaml-cpp 0.7's parser return empty documents forever without reading on, and
// YAML::LoadAll collected them until memory ran out (17 GB in a minute for 44 bytes). Now a
// syntax error at the ',' that stops it, in a file and in a --set value.
TEST_F(io_Hostile, AParserThatStopsReadingIsASyntaxErrorNotALoop) {
  const std::string e = ErrorOf([&] { LoadModel(Write("stuck.yaml", "# a comment\n ,name: x\nunits: SI\n")); });
  EXPECT_TRUE(Has(e, "stuck.yaml:2:2: YAML syntax error: cannot be read from here on (',')")) << e;
  const std::string set = ErrorOf([&] { ParseSetArgument("name=\n ,a: b\nc: d"); });
  EXPECT_TRUE(Has(set, "--set name=") && Has(set, "not valid YAML")) << set;
}

// Class 5: special files. /dev/zero was read until memory ran out; a FIFO blocked in open()
// (ctest's timeout would end this test if it still did); a file above the limit is refused
// before it is read.
TEST_F(io_Hostile, OnlyRegularFilesOfBoundedSizeAreRead) {
  const std::string zero = ErrorOf([] { ReadInputFile("/dev/zero"); });
  EXPECT_TRUE(Has(zero, "/dev/zero: not a regular file (got 'a character device'") &&
              Has(zero, "allowed: a regular file of at most 67108864 bytes")) << zero;
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string f = ErrorOf([&] { ReadInputFile(fifo); });
  EXPECT_TRUE(Has(f, "fifo: not a regular file (got 'a FIFO (named pipe)'")) << f;
  EXPECT_TRUE(Has(ErrorOf([&] { ReadInputFile(dir_.string()); }), ": is a directory, not a file"));
  EXPECT_TRUE(Has(ErrorOf([&] { ReadInputFile((dir_ / "none").string()); }),
                  "none: cannot open file (got 'No such file or directory'"));
  const std::string big = Write("big.yaml", std::string(1001, 'x'));
  EXPECT_TRUE(Has(ErrorOf([&] { ReadInputFile(big, 1000); }), "big.yaml: the file is too large (got '1001 bytes'"));
  EXPECT_EQ(ReadInputFile(big, 1001).size(), 1001u);
  // A file whose stated size is not its content (procfs says 0) is read to the limit only.
  EXPECT_TRUE(Has(ErrorOf([] { ReadInputFile("/proc/self/maps", 10); }), "the file is too large (got 'more than 10 bytes'"));

  // Through the readers: the model, a scenario's model, a URDF.
  EXPECT_TRUE(Has(ErrorOf([] { LoadModel("/dev/zero"); }), "/dev/zero: not a regular file"));
  EXPECT_TRUE(Has(ErrorOf([&] { ConfigNode::Load(fifo); }), "fifo: not a regular file"));
  const std::string urdf = ErrorOf([&] {
    LoadModel(Write("u.yaml", "name: u\nunits: SI\nrigid_parts: {urdf: fifo, attached: [A]}\n"
                              "points: {T: [0, 0, -2.5]}\nsections: {tube: {EA: 1, EI: 1, GJ: 1, mass_per_length: 1, Ixx_per_m: 1}}\n"
                              "members: [{name: boom, from: A, to: T, section: tube}]\n"));
  });
  EXPECT_TRUE(Has(urdf, "u.yaml:3:21: key 'rigid_parts.urdf': ") && Has(urdf, "fifo: cannot read the URDF file: not a regular file"))
      << urdf;
}

// Class 2c: TinyXML recursed once per level (30 000 levels: 45 s or a stack overflow). The
// nesting and the element count are checked in one linear pass first, with the line.
TEST_F(io_Hostile, DeepOrHugeUrdfIsRefusedBeforeParsing) {
  const std::string head =
      "<robot name=\"r\">\n<link name=\"hub\"><inertial><mass value=\"10\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n";
  const std::string tail =
      "\n<link name=\"A\"/><joint name=\"j\" type=\"fixed\"><parent link=\"hub\"/><child link=\"A\"/>"
      "<origin xyz=\"0 0 -0.5\"/></joint></robot>\n";
  const std::string model = "name: u\nunits: SI\nrigid_parts: {urdf: r.urdf, attached: [A]}\n"
                            "points: {T: [0, 0, -2.5]}\nsections: {tube: {EA: 1, EI: 1, GJ: 1, mass_per_length: 1, Ixx_per_m: 1}}\n"
                            "members: [{name: boom, from: A, to: T, section: tube}]\n";
  const std::string path = Write("u.yaml", model);
  std::string nested;
  for (int i = 0; i < 30000; ++i) nested += "<a>\n";
  for (int i = 0; i < 30000; ++i) nested += "</a>";
  Write("r.urdf", head + nested + tail);
  const std::string deep = ErrorOf([&] { LoadModel(path); });
  EXPECT_TRUE(Has(deep, "r.urdf:102: XML elements nested too deeply") && Has(deep, "at most 100 levels")) << deep;
  // Markup that is not an element does not count: comments, CDATA, self-closed elements, '>'
  // inside attribute values; 98 levels of <a> under <robot> are within the limit (urdfdom
  // ignores unknown elements).
  std::string ok;
  for (int i = 0; i < 98; ++i) ok += "<a b=\"x>y\"><!-- <c> --><![CDATA[<d>]]><e/>";
  for (int i = 0; i < 98; ++i) ok += "</a>";
  Write("r.urdf", head + ok + tail);
  EXPECT_EQ(ErrorOf([&] { LoadModel(path); }), "");
  std::string many;
  for (int i = 0; i < 100001; ++i) many += "<e/>";
  Write("r.urdf", head + many + tail);
  const std::string huge = ErrorOf([&] { LoadModel(path); });
  EXPECT_TRUE(Has(huge, "r.urdf:3: too many XML elements") && Has(huge, "at most 100000 elements")) << huge;
}

}  // namespace
}  // namespace scole::io
