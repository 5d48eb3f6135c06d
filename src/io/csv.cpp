#include "scole/io/csv.hpp"

#include <cmath>

#include "scole/core/format.hpp"

namespace scole::io {

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + '"';
}

std::string CsvText(const Table& table) {
  std::string s;
  for (std::size_t k = 0; k < table.columns.size(); ++k) {
    if (k) s += ',';
    s += CsvField(table.columns[k].Header());
  }
  s += '\n';
  const std::size_t rows = table.rows();
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t k = 0; k < table.columns.size(); ++k) {
      const Column& c = table.columns[k];
      if (k) s += ',';
      if (i < c.labels.size() && !c.labels[i].empty()) {
        s += CsvField(c.labels[i]);
      } else if (i < c.values.size() && !(c.blank_nan && std::isnan(c.values[i]))) {
        s += Fmt(c.format.c_str(), c.values[i]);
      }
    }
    s += '\n';
  }
  return s;
}

}  // namespace scole::io
