// io::Json (the summary.json writer). io::AtomicOutputs: atomic_outputs_test.cpp.
#include <cmath>
#include <limits>
#include <string>

#include "io_test_util.hpp"
#include "scole/core/error.hpp"
#include "scole/io/json.hpp"

namespace scole::io {
namespace {

TEST(io_Json, ScalarsAndEmptyContainers) {
  EXPECT_EQ(Json().Dump(), "null\n");
  EXPECT_EQ(Json(3).Dump(), "3\n");
  EXPECT_EQ(Json(0.25).Dump(), "0.25\n");
  EXPECT_EQ(Json(-1.5e-20).Dump(), "-1.5e-20\n");
  EXPECT_EQ(Json(true).Dump(), "true\n");
  EXPECT_EQ(Json(false).Dump(), "false\n");
  EXPECT_EQ(Json("text").Dump(), "\"text\"\n");
  EXPECT_EQ(Json::Object().Dump(), "{}\n");
  EXPECT_EQ(Json::Array().Dump(), "[]\n");
}

TEST(io_Json, NestedObjectsKeepInsertionOrder) {
  Json j;
  j["units"] = "SI";
  j["model"]["name"] = "boom";
  j["model"]["dof"] = 30;
  j["a"]["b"]["c"] = 1.5;
  j["units"] = "ft-slug-s";  // setting a key again replaces it, in place
  EXPECT_EQ(j.Dump(),
            "{\n"
            "  \"units\": \"ft-slug-s\",\n"
            "  \"model\": {\n"
            "    \"name\": \"boom\",\n"
            "    \"dof\": 30\n"
            "  },\n"
            "  \"a\": {\n"
            "    \"b\": {\n"
            "      \"c\": 1.5\n"
            "    }\n"
            "  }\n"
            "}\n");
}

TEST(io_Json, Arrays) {
  Json j;
  j["v"] = Vec3(1, -2, 0.5);
  j["list"] = std::vector<double>{1, 2, 3};
  j["names"] = std::vector<std::string>{"mast", "antenna"};
  Mat m(2, 2);
  m << 1, 2, 3, 4;
  j["m"] = m;
  Json a = Json::Array();
  a.Push(1);
  Json inner;
  inner["k"] = true;
  a.Push(inner);
  j["mixed"] = a;
  EXPECT_EQ(j.Dump(),
            "{\n"
            "  \"v\": [1, -2, 0.5],\n"
            "  \"list\": [1, 2, 3],\n"
            "  \"names\": [\"mast\", \"antenna\"],\n"
            "  \"m\": [\n"
            "    [1, 2],\n"
            "    [3, 4]\n"
            "  ],\n"
            "  \"mixed\": [\n"
            "    1,\n"
            "    {\n"
            "      \"k\": true\n"
            "    }\n"
            "  ]\n"
            "}\n");
}

TEST(io_Json, NonFiniteNumbersAreNull) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Json j;
  j["nan"] = nan;
  j["inf"] = inf;
  j["minus_inf"] = -inf;
  Vec v(3);
  v << 1, nan, -inf;
  j["vec"] = v;
  const std::string s = j.Dump();
  EXPECT_EQ(s,
            "{\n"
            "  \"nan\": null,\n"
            "  \"inf\": null,\n"
            "  \"minus_inf\": null,\n"
            "  \"vec\": [1, null, null]\n"
            "}\n");
}

TEST(io_Json, StringEscaping) {
  EXPECT_EQ(Json("quote \" backslash \\ slash /").Dump(), "\"quote \\\" backslash \\\\ slash /\"\n");
  EXPECT_EQ(Json("line\nnext\ttab").Dump(), "\"line\\nnext\\ttab\"\n");
  EXPECT_EQ(Json(std::string("ctl\x01\x1f\r", 6)).Dump(), "\"ctl\\u0001\\u001f\\u000d\"\n");
  EXPECT_EQ(Json("caf\xc3\xa9 \xe2\x80\x94").Dump(), "\"caf\xc3\xa9 \xe2\x80\x94\"\n");  // UTF-8 passes through
  Json j;
  j["key \"q\"\n"] = 1;  // keys are escaped too
  EXPECT_EQ(j.Dump(), "{\n  \"key \\\"q\\\"\\n\": 1\n}\n");
}

TEST(io_Json, NumbersKeepTenSignificantDigits) {
  EXPECT_EQ(Json(23.88400001).Dump(), "23.88400001\n");
  EXPECT_EQ(Json(1.0 / 3.0).Dump(), "0.3333333333\n");
  EXPECT_EQ(Json(1e300).Dump(), "1e+300\n");
}

// Parse reads back what Dump writes (the sweep's --resume reads summary.json so), Find walks
// the sweep's report keys, Text prints a value as a sweep.csv cell.
TEST(io_Json, ParseReadsBackWhatDumpWrites) {
  Json j;
  j["units"] = "ft-slug-s";
  j["energy"]["final"]["shuttle"] = 0.3977071234;
  j["energy"]["final"]["other"] = -1.5e-20;
  j["maneuver"]["switch_times"] = std::vector<double>{1.3157, 2.7008};
  j["validity"]["small_motion"] = true;
  j["text"] = "a \"quoted\" \\ line\nand a tab\t\x01";
  j["none"] = Json();
  j["matrix"] = Mat(Mat::Identity(2, 2));
  const std::string text = j.Dump();
  EXPECT_EQ(Json::Parse(text, "summary.json").Dump(), text);
  const Json back = Json::Parse(text, "summary.json");
  ASSERT_NE(back.Find("energy.final.shuttle"), nullptr);
  EXPECT_EQ(back.Find("energy.final.shuttle")->Text(), "0.3977071234");
  EXPECT_EQ(back.Find("energy.final.other")->Text(), "-1.5e-20");
  EXPECT_EQ(back.Find("maneuver.switch_times[1]")->Text(), "2.7008");
  EXPECT_EQ(back.Find("maneuver.switch_times")->Text(), "[1.3157, 2.7008]");
  EXPECT_EQ(back.Find("validity.small_motion")->Text(), "true");
  EXPECT_EQ(back.Find("units")->Text(), "ft-slug-s");
  EXPECT_EQ(back.Find("none")->Text(), "");
  EXPECT_EQ(back.Find("matrix")->Text(), "[[1, 0], [0, 1]]");
  EXPECT_EQ(back.Find("energy")->Find("final.shuttle")->Text(), "0.3977071234");
  EXPECT_EQ(back.Find("energy.final.missing"), nullptr);
  EXPECT_EQ(back.Find("maneuver.switch_times[2]"), nullptr);
  EXPECT_EQ(back.Find("maneuver.switch_times[x]"), nullptr);
  EXPECT_EQ(back.Find("units.deeper"), nullptr);
}

TEST(io_Json, ParseRefusesWhatIsNotJson) {
  for (const char* bad : {"", "{", "{\"a\": }", "[1, 2", "{\"a\" 1}", "\"open", "{} x", "nonsense"})
    EXPECT_THROW(Json::Parse(bad, "summary.json"), InputError) << bad;
  EXPECT_THROW(Json::Parse(std::string(100, '[') + std::string(100, ']'), "deep.json"), InputError);
  EXPECT_NO_THROW(Json::Parse(std::string(60, '[') + std::string(60, ']'), "deep.json"));
}

}  // namespace
}  // namespace scole::io
