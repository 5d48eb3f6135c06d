#pragma once
/// @file csv.hpp
/// A results table as CSV text: a header of Column::Header() cells, then one line per row,
/// each cell the column's label or its value printed with the column's format (docs/results.md).
#include <string>

#include "scole/core/table.hpp"

namespace scole::io {

/// The CSV text of `table` (lines end in '\n'; a row past a column's end has an empty cell).
/// Header cells and labels are CsvField()s: a name with a comma, quote or line break (a
/// scheme's, a sensor's) stays one cell.
std::string CsvText(const Table& table);

/// One CSV field, RFC 4180: as it is, or (when it holds a comma, a double quote, CR or LF)
/// within double quotes, each double quote in it doubled.
std::string CsvField(const std::string& text);

}  // namespace scole::io
