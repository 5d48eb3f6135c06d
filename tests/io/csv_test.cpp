// io::CsvText and io::CsvField: RFC 4180 quoting, read back by an RFC 4180 reader (a header or
// label with a comma, a double quote or a line break stays one cell; issue 15).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scole/io/csv.hpp"

namespace scole::io {
namespace {

// An RFC 4180 reader: records of fields, quoted fields may hold commas, doubled quotes, CR, LF.
std::vector<std::vector<std::string>> ReadCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1);
  std::string field;
  bool quoted = false, in_quotes = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') in_quotes = false;
      else field += c;
    } else if (c == '"' && field.empty() && !quoted) {
      in_quotes = quoted = true;
    } else if (c == ',' || c == '\n') {
      rows.back().push_back(field);
      field.clear();
      quoted = false;
      if (c == '\n') rows.emplace_back();
    } else {
      field += c;
    }
  }
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

TEST(Csv, FieldsQuotedOnlyWhenNeeded) {
  EXPECT_EQ(CsvField("vibration energy shuttle [lb ft]"), "vibration energy shuttle [lb ft]");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvField("cr\r"), "\"cr\r\"");
  EXPECT_EQ(CsvField(""), "");
}

TEST(Csv, HostileNamesReadBackAsOneCellEach) {
  const std::vector<std::string> names = {"time", "energy a,b", "q \"x\"", "line\nbreak", "\"", ",", "plain"};
  Table t;
  t.name = "history";
  for (std::size_t k = 0; k < names.size(); ++k) {
    Column& c = t.Add(names[k], k == 1 ? "lb, ft" : "");
    c.values = {1.5, 2.5};
    if (k == 6) c.labels = {"a,\"b\"", "c\nd"};
  }
  const auto rows = ReadCsv(CsvText(t));
  ASSERT_EQ(rows.size(), 3u);  // the header and two rows, whatever the names hold
  for (const auto& r : rows) ASSERT_EQ(r.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_EQ(rows[0][k], t.columns[k].Header());
  EXPECT_EQ(rows[1][6], "a,\"b\"");
  EXPECT_EQ(rows[2][6], "c\nd");
  EXPECT_EQ(rows[1][0], "1.5") << "numbers are not quoted";
}

}  // namespace
}  // namespace scole::io
