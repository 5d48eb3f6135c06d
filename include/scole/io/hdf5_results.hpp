#pragma once
/// @file hdf5_results.hpp
/// The results of one run as a single HDF5 file (`scole-sim ... -o DIR --hdf5` ->
/// DIR/results.h5, docs/results.md): each results table as a 2-D dataset of its doubles (full
/// precision, the same values the CSV prints rounded) with its column names, and
/// summary.json's text. Optional: built when CMake finds HDF5.
#include <string>
#include <vector>

#include "scole/core/table.hpp"

namespace scole::io {

/// True when the program was built with HDF5.
bool Hdf5Available();

/// The bytes of an HDF5 file holding `/summary.json` (the JSON text, a string dataset) and,
/// for each table, a dataset `/<table.name>` [rows x columns] of its values (NaN past a
/// column's end; a label-only cell is NaN) with a string-list attribute `columns` (the CSV
/// header cells). Built in memory (no file is touched). Throws NumericalError if HDF5 fails,
/// InputError without HDF5 support.
std::string Hdf5ResultsImage(const std::string& summary_json, const std::vector<Table>& tables);

}  // namespace scole::io
