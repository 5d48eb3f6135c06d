#pragma once
/// @file table.hpp
/// A results table: named columns of doubles with their units, as the jobs return them. CSV
/// (io/csv.hpp) and HDF5 (io/hdf5_results.hpp) are two writers of the same doubles: the CSV
/// prints each column with its format, HDF5 stores the doubles themselves.
#include <algorithm>
#include <cstddef>
#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace scole {

struct Column {
  std::string name;             ///< e.g. "vibration energy shuttle"
  std::string unit;             ///< e.g. "lb ft"; empty: none (a count, a label)
  std::string format = "%.8g";  ///< printf conversion of the CSV cells
  std::vector<double> values;   ///< one per row
  /// Labels that replace the CSV cells where not empty (a row named "body" in a column of node
  /// numbers, a text column); empty, or one per row. The values stay what HDF5 stores (NaN
  /// where a label has no number).
  std::vector<std::string> labels;
  bool blank_nan = false;       ///< a NaN is an empty CSV cell (a value that does not exist), else "nan"

  /// "name [unit]", or "name" without a unit: the CSV header cell and HDF5's column name.
  std::string Header() const { return unit.empty() ? name : name + " [" + unit + "]"; }
};

struct Table {
  std::string name;  ///< file stem: "history" -> history.csv, dataset /history.csv in results.h5
  std::deque<Column> columns;  ///< a deque: a column stays where it is while more are added

  /// Appends an empty column and returns it (the reference stays valid as columns are added).
  Column& Add(std::string column_name, std::string unit, std::string format = "%.8g") {
    Column c;
    c.name = std::move(column_name);
    c.unit = std::move(unit);
    c.format = std::move(format);
    columns.push_back(std::move(c));
    return columns.back();
  }
  /// The number of rows: the longest column's length (shorter columns end in empty cells).
  std::size_t rows() const {
    std::size_t n = 0;
    for (const Column& c : columns) n = std::max(n, std::max(c.values.size(), c.labels.size()));
    return n;
  }
};

}  // namespace scole
