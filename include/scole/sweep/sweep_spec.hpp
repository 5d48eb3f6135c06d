#pragma once
/// @file sweep_spec.hpp
/// A sweep file (docs/config.md, "Sweeps"): a base scenario, the parameters to vary (a grid
/// of listed values, seeded uniform draws, explicit cases) and the summary values to tabulate.
/// Loading expands it into the list of cases, each a set of overrides of the base scenario.
#include <string>
#include <vector>

#include "scole/io/config_override.hpp"

namespace scole::sweep {

/// One case: its number (case-0000 ...) and the values it sets, in the order of the columns.
/// SweepSpec::CaseOverrides adds the sweep-wide ones.
struct SweepCase {
  int id = 0;
  std::vector<io::ConfigOverride> overrides;
};

struct SweepSpec {
  std::string file;                         ///< the sweep file
  std::string base;                         ///< the base scenario, resolved
  std::vector<std::string> parameter_keys;  ///< every key a case sets (table columns), in file order
  std::vector<SweepCase> cases;             ///< grid x samples first, then the explicit cases
  /// Applied to the base in every case before the case's own values (`sweep --set`).
  std::vector<io::ConfigOverride> base_overrides;
  std::vector<std::string> report;          ///< summary.json key paths (energy.final, ...)
};

/// Every override of case `c`: the sweep-wide ones (`--set`), then the case's own.
std::vector<io::ConfigOverride> CaseOverrides(const SweepSpec& spec, const SweepCase& c);

/// Reads and expands a sweep file. Throws InputError (file:line:column, key, value, allowed).
SweepSpec LoadSweep(const std::string& path);

/// The case's directory name: case-0000, case-0001, ...
std::string CaseDirName(int id);

}  // namespace scole::sweep
