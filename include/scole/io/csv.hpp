#pragma once
/// @file csv.hpp
/// A results table as CSV text: a header of Column::Header() cells, then one line per row,
/// each cell the column's label or its value printed with the column's format (docs/results.md).
#include <string>

#include "scole/core/table.hpp"

namespace scole::io {

/// The CSV text of `table` (lines end in '\n'; a row past a column's end has an empty cell).
std::string CsvText(const Table& table);

}  // namespace scole::io
