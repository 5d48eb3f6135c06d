// The sweep module: expanding a sweep file into cases (grid order, seeded draws, explicit
// cases, errors with file:line:column), the table and the results' wire format between ranks,
// one build cache for all the threads of a process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "scole/core/error.hpp"
#include "scole/io/config_override.hpp"
#include "scole/sim/build_cache.hpp"
#include "scole/sweep/sweep_runner.hpp"
#include "scole/sweep/sweep_spec.hpp"

namespace scole::sweep {
namespace {

namespace fs = std::filesystem;

class sweep_Spec : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("scole-sweep-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ofstream(dir_ / "base.yaml") << "model: m.yaml\nenvironment: {type: space}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Sweep(const std::string& text) {
    const fs::path p = dir_ / "sweep.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  /// The message of the InputError that loading `text` throws ("" if none).
  std::string ErrorOf(const std::string& text) {
    try {
      LoadSweep(Sweep(text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

std::string Values(const SweepCase& c) {
  std::string s;
  for (const auto& o : c.overrides) s += (s.empty() ? "" : " ") + o.key + "=" + o.value;
  return s;
}

TEST_F(sweep_Spec, GridIsTheCartesianProductFirstKeySlowest) {
  const SweepSpec s = LoadSweep(Sweep(
      "base: base.yaml\n"
      "parameters:\n"
      "  - {key: a.x, values: [1, 2]}\n"
      "  - {key: b, values: [p, q, r]}\n"
      "report: [energy.final]\n"));
  ASSERT_EQ(s.cases.size(), 6u);
  EXPECT_EQ(Values(s.cases[0]), "a.x=1 b=p");
  EXPECT_EQ(Values(s.cases[2]), "a.x=1 b=r");
  EXPECT_EQ(Values(s.cases[3]), "a.x=2 b=p");
  EXPECT_EQ(Values(s.cases[5]), "a.x=2 b=r");
  for (int i = 0; i < 6; ++i) EXPECT_EQ(s.cases[static_cast<std::size_t>(i)].id, i);
  EXPECT_EQ(s.parameter_keys, (std::vector<std::string>{"a.x", "b"}));
  EXPECT_EQ(s.report, (std::vector<std::string>{"energy.final"}));
  EXPECT_EQ(s.base, (dir_ / "base.yaml").lexically_normal().string());
  // Each value remembers its place in the sweep file, for the case's error message.
  EXPECT_EQ(s.cases[3].overrides[0].origin.line, 3);
  EXPECT_EQ(s.cases[3].overrides[0].origin.column, 28);  // the "2" of [1, 2]
}

TEST_F(sweep_Spec, ListValuesKeepTheirYamlText) {
  const SweepSpec s = LoadSweep(Sweep("base: base.yaml\nparameters:\n  - {key: m.axis, values: [[0, 1, 0], x]}\n"));
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].overrides[0].value, "[0, 1, 0]");
  EXPECT_EQ(s.cases[1].overrides[0].value, "x");
}

TEST_F(sweep_Spec, UniformDrawsAreSeededAndInRange) {
  const std::string text =
      "base: base.yaml\n"
      "parameters:\n"
      "  - {key: g, values: [1, 2]}\n"
      "  - {key: u, uniform: [5, 20]}\n"
      "samples: 50\n"
      "seed: 3\n";
  const SweepSpec a = LoadSweep(Sweep(text));
  const SweepSpec b = LoadSweep(Sweep(text));
  ASSERT_EQ(a.cases.size(), 100u);  // grid x samples
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    EXPECT_EQ(Values(a.cases[i]), Values(b.cases[i]));
    const double u = std::stod(a.cases[i].overrides[1].value);
    EXPECT_GE(u, 5);
    EXPECT_LT(u, 20);
    EXPECT_EQ(a.cases[i].overrides[0].value, i < 50 ? "1" : "2");
  }
  const SweepSpec c = LoadSweep(Sweep(text.substr(0, text.size() - 2) + "4\n"));  // seed: 4
  EXPECT_NE(Values(a.cases[0]), Values(c.cases[0]));
}

TEST_F(sweep_Spec, ExplicitCasesFollowTheGridAndAddColumns) {
  const SweepSpec s = LoadSweep(Sweep(
      "base: base.yaml\n"
      "parameters: [{key: a, values: [1]}]\n"
      "cases:\n"
      "  - {a: -1, b.c: 7}\n"));
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(Values(s.cases[1]), "a=-1 b.c=7");
  EXPECT_EQ(s.parameter_keys, (std::vector<std::string>{"a", "b.c"}));
}

TEST_F(sweep_Spec, MistakesNameTheLineAndWhatIsAllowed) {
  EXPECT_NE(ErrorOf("base: base.yaml\nparameters: [{key: a, values: [1]}]\nextra: 1\n")
                .find(":3:1: key 'extra': unknown key"), std::string::npos);
  EXPECT_NE(ErrorOf("base: none.yaml\ncases: [{a: 1}]\n").find("key 'base': cannot read the base scenario"),
            std::string::npos);
  EXPECT_NE(ErrorOf("base: base.yaml\nparameters: [{key: a, uniform: [1, 2]}]\n")
                .find("uniform parameters need 'samples'"), std::string::npos);
  EXPECT_NE(ErrorOf("base: base.yaml\nparameters: [{key: a, uniform: [2, 1]}]\nsamples: 2\nseed: 1\n")
                .find("empty interval"), std::string::npos);
  EXPECT_NE(ErrorOf("base: base.yaml\nparameters: [{key: a, values: [1], uniform: [1, 2]}]\n")
                .find("either 'values'"), std::string::npos);
  EXPECT_NE(ErrorOf("base: base.yaml\nparameters: [{key: 'a..b', values: [1]}]\n").find("not a key path"),
            std::string::npos);
  EXPECT_NE(ErrorOf("base: base.yaml\n").find("no cases"), std::string::npos);
}

TEST(sweep_Deal, EveryRankGetsItsShareAndGridsAreMixed) {
  for (int ranks : {1, 2, 3, 7}) {
    for (int cases : {0, 1, 5, 40, 301}) {
      const std::vector<int> r = DealCases(cases, ranks);
      ASSERT_EQ(static_cast<int>(r.size()), cases);
      std::vector<int> count(ranks, 0);
      for (int k : r) {
        ASSERT_GE(k, 0);
        ASSERT_LT(k, ranks);
        ++count[k];
      }
      for (int c : count) EXPECT_LE(std::abs(c - cases / ranks), 1) << cases << " cases on " << ranks;
      EXPECT_EQ(r, DealCases(cases, ranks)) << "the same on every rank";
    }
  }
  // A grid of 20 x 2 (the fastest axis: two actuation schemes) on 2 ranks: round-robin by id
  // would give rank 0 every case of the first scheme; the deal gives each rank both. Bounds:
  // a fair shuffle puts 10 +- 2.3 (hypergeometric) there; 3..17 is three standard deviations.
  const std::vector<int> r = DealCases(40, 2);
  int first_scheme_on_rank0 = 0;
  for (int i = 0; i < 40; i += 2) first_scheme_on_rank0 += r[i] == 0;
  EXPECT_GT(first_scheme_on_rank0, 2);
  EXPECT_LT(first_scheme_on_rank0, 18);
}

TEST(sweep_Results, EncodeDecodeRoundTrip) {
  std::vector<CaseResult> r(2);
  r[0].id = 3;
  r[0].values = {"1.5", "", "[1, 2]"};
  r[0].wall_time = 0.125;
  r[0].warnings = "plot-energy.png not written: PLplot: no; two\nlines";
  r[1].id = 8;
  r[1].status = sim::RunStatus::kNumericalFailure;
  r[1].message = "line one\nline\\two, \"quoted\"";
  r[1].values = {"", "", ""};
  r[1].resumed = true;
  const std::vector<CaseResult> d = DecodeResults(EncodeResults(r));
  ASSERT_EQ(d.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(d[i].id, r[i].id);
    EXPECT_EQ(d[i].status, r[i].status);
    EXPECT_EQ(d[i].values, r[i].values);
    EXPECT_EQ(d[i].message, r[i].message);
    EXPECT_EQ(d[i].warnings, r[i].warnings);
    EXPECT_EQ(d[i].wall_time, r[i].wall_time);
    EXPECT_EQ(d[i].resumed, r[i].resumed);
  }
}

TEST(sweep_Results, TableQuotesFieldsWithCommas) {
  SweepSpec s;
  s.parameter_keys = {"a"};
  s.report = {"energy.final"};
  s.cases = {{0, {io::ConfigOverride{"a", "[1, 2]", {}}}}};
  CaseResult r;
  r.status = sim::RunStatus::kInputError;
  r.message = "bad, very \"bad\"";
  r.values = {""};
  r.wall_time = 0.5;
  CaseResult w = r;  // an ok case with a warning (issue 14)
  w.id = 0;
  w.status = sim::RunStatus::kOk;
  w.message.clear();
  w.warnings = "plot-energy.png not written: x, y";
  EXPECT_EQ(SweepTable(s, {r, w}),
            "case,a,status,energy.final,message,warnings,wall_time [s]\n"
            "case-0000,\"[1, 2]\",input_error,,\"bad, very \"\"bad\"\"\",,0.5000\n"
            "case-0000,\"[1, 2]\",ok,,,\"plot-energy.png not written: x, y\",0.5000\n");
}

TEST(sweep_Results, ReportKeysNoSuccessfulCaseHasAreMissing) {
  SweepSpec s;
  s.report = {"energy.final", "enrgy.final", "maneuver.final_time"};
  CaseResult ok, failed;
  ok.values = {"0.5", "", ""};
  failed.status = sim::RunStatus::kNumericalFailure;
  failed.values = {"", "", ""};
  EXPECT_EQ(MissingReportKeys(s, {ok, failed}), (std::vector<std::string>{"enrgy.final", "maneuver.final_time"}));
  EXPECT_TRUE(MissingReportKeys(s, {failed}).empty());  // nothing to judge by
}

// The table without its timing column (the last).
std::string WithoutTimings(const std::string& table) {
  std::string out, line;
  std::istringstream in(table);
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

TEST(sweep_Cache, TwoThreadsBuildTheModelOnceAndTabulateAsOne) {
  // The bundled sweep (nine cases on one model, maneuver axis and equations; one input error),
  // as `scole-sim sweep data/sweeps/roll30-mmax-actuation.yaml -j 2` runs it: the process's one
  // cache builds the model and each operator once, as -j 1 does (a cache per thread built them
  // twice), and the table is the -j 1 one.
  const SweepSpec spec = LoadSweep(std::string(SCOLE_SOURCE_DIR) + "/data/sweeps/roll30-mmax-actuation.yaml");
  const fs::path dir = fs::temp_directory_path() / ("scole-sweep-cache-test-" + std::to_string(::getpid()));
  std::map<int, std::map<std::string, long>> builds;
  std::map<int, std::string> tables;
  for (int jobs : {1, 2}) {
    sim::BuildCache cache;
    SweepOptions o;
    o.out_dir = (dir / ("j" + std::to_string(jobs))).string();
    o.jobs = jobs;
    o.cache = &cache;
    const std::vector<CaseResult> results = RunSweepCases(spec, o);
    ASSERT_EQ(results.size(), spec.cases.size());
    tables[jobs] = WithoutTimings(SweepTable(spec, results));
    builds[jobs] = cache.builds();
    EXPECT_GT(cache.hits(), 0);
    std::cout << "-j " << jobs << ": " << cache.misses() << " built, " << cache.hits() << " reused:";
    for (const auto& [type, count] : builds[jobs]) std::cout << " " << type << " x" << count;
    std::cout << "\n";
  }
  fs::remove_all(dir);
  EXPECT_EQ(tables[1], tables[2]);
  EXPECT_EQ(builds[1], builds[2]);
  long models = 0;
  for (const auto& [type, count] : builds[2]) {
    EXPECT_EQ(count, 1) << type << " built more than once";
    if (type.find("BuiltModel") != std::string::npos) models += count;
  }
  EXPECT_EQ(models, 1) << "the spacecraft and its inertia integrals (sim/jobs/plan.hpp, BuiltModel)";
  EXPECT_GE(builds[2].size(), 4u) << "the model file, the model, the quasi-modal operator, its single-axis matrices";
}

// Issue 15, class 2b: the case count is computed with overflow checks before any case is made.
// 1024 values on each of 7 axes are 2^70 cases (the product wrapped to 0: "no cases"; other
// counts divided by zero or generated cases until memory ran out).
TEST_F(sweep_Spec, CaseCountsBeyondTheLimitAreRefusedWithoutOverflow) {
  std::string values;
  for (int k = 0; k < 1024; ++k) values += (k ? ", " : "") + std::to_string(k);
  std::string axes;
  for (int a = 0; a < 7; ++a) axes += "  - {key: modes.count, values: [" + values + "]}\n";
  const std::string e = ErrorOf("base: base.yaml\nparameters:\n" + axes);
  EXPECT_NE(e.find("sweep.yaml:3:3: key 'parameters': too many cases (got '1024 x 1024 x 1024 x 1024 x 1024 x 1024 x 1024'; "
                   "allowed: at most 1000000 cases in all)"),
            std::string::npos) << e;
  std::string twos;  // 2^64 exactly: wrapped to 0 before
  for (int a = 0; a < 64; ++a) twos += "  - {key: modes.count, values: [4, 5]}\n";
  EXPECT_NE(ErrorOf("base: base.yaml\nparameters:\n" + twos).find("too many cases"), std::string::npos);
  // The limit counts the listed cases too: 1000 x 1000 grid points and one case are one too many.
  std::string thousand;
  for (int k = 0; k < 1000; ++k) thousand += (k ? ", " : "") + std::to_string(k);
  EXPECT_NE(ErrorOf("base: base.yaml\nparameters:\n  - {key: a, values: [" + thousand + "]}\n  - {key: b, values: [" +
                    thousand + "]}\ncases: [{a: 1}]\n").find("too many cases (got '1000000 + 1 listed'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("base: base.yaml\nparameters: [{key: a, uniform: [0, 1]}, {key: b, values: [" + thousand +
                    "]}]\nsamples: 1001\nseed: 1\n").find("too many cases (got '1000 x 1001 samples'"),
            std::string::npos);
}

// Issue 15, class 7: a quoted value in a sweep is a string, as in a file or --set: the case's
// override keeps the quotes (it ran as the number 20 before), also inside lists and maps.
TEST_F(sweep_Spec, QuotedValuesStayStrings) {
  const SweepSpec s = LoadSweep(Sweep(
      "base: base.yaml\n"
      "parameters:\n"
      "  - {key: maneuver.max_moment, values: [\"20\", 20, '7', [\"1\", 2], {a: \"3\"}]}\n"
      "cases:\n"
      "  - {maneuver.max_moment: \"30\"}\n"));
  ASSERT_EQ(s.cases.size(), 6u);
  EXPECT_EQ(s.cases[0].overrides[0].value, "\"20\"");
  EXPECT_EQ(s.cases[1].overrides[0].value, "20");
  EXPECT_EQ(s.cases[2].overrides[0].value, "\"7\"");
  EXPECT_EQ(s.cases[3].overrides[0].value, "[\"1\", 2]");
  EXPECT_EQ(s.cases[4].overrides[0].value, "{a: \"3\"}");
  EXPECT_EQ(s.cases[5].overrides[0].value, "\"30\"");
}

}  // namespace
}  // namespace scole::sweep
