// scole-sim: the command line. Only main catches: bad input -> exit 1, numerical failure -> 2.
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "scole/core/error.hpp"
#include "scole/io/json.hpp"
#include "scole/sim/modal_job.hpp"
#include "scole/sim/scenario.hpp"
#include "scole/sim/simulation_job.hpp"
#include "scole/version.hpp"

namespace {

constexpr const char* kUsage = R"(usage: scole-sim CONFIG.yaml [-o DIR] [--quiet]
       scole-sim --help | --version

Runs the scenario in CONFIG.yaml (docs/config.md): without a 'simulation' section, the mass
properties, static equilibrium under gravity (laboratory) and natural modes beside the paper's
values; with one, the maneuver and the equations of motion integrated with CVODE.

  -o DIR      write DIR/summary.json and DIR/modes.csv or DIR/history.csv (whole, or not at all)
  --quiet     print nothing but errors
  --help      this text
  --version   the program's version

exit codes: 0 ok, 1 bad input (file:line:column, key, value, what is allowed),
            2 numerical failure (solver flag and last good time)
)";

struct Args {
  std::string config;
  std::string out_dir;
  bool quiet = false;
};

}  // namespace

int main(int argc, char** argv) {
  Args a;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    if (s == "--help" || s == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (s == "--version") {
      std::cout << "scole-sim " << scole::kVersion << "\n";
      return 0;
    } else if (s == "-o") {
      if (i + 1 >= args.size()) {
        std::cerr << "scole-sim: -o needs a directory\n" << kUsage;
        return 1;
      }
      a.out_dir = args[++i];
    } else if (s == "--quiet" || s == "-q") {
      a.quiet = true;
    } else if (!s.empty() && s[0] == '-') {
      std::cerr << "scole-sim: unknown option '" << s << "'\n" << kUsage;
      return 1;
    } else if (a.config.empty()) {
      a.config = s;
    } else {
      std::cerr << "scole-sim: more than one config file ('" << a.config << "', '" << s << "')\n";
      return 1;
    }
  }
  if (a.config.empty()) {
    std::cerr << kUsage;
    return 1;
  }
  try {
    const scole::sim::Scenario scenario = scole::sim::LoadScenario(a.config);
    scole::io::AtomicOutputs out(a.out_dir);
    std::string report;
    if (scenario.simulation) {
      const scole::sim::SimulationJobResult r = scole::sim::RunSimulationJob(scenario);
      out.Add("summary.json", r.summary.Dump());
      out.Add("history.csv", r.history_csv);
      for (const auto& [name, text] : r.files) out.Add(name, text);
      report = r.report;
    } else {
      const scole::sim::ModalJobResult r = scole::sim::RunModalJob(scenario);
      out.Add("summary.json", r.summary.Dump());
      out.Add("modes.csv", r.modes_csv);
      for (const auto& [name, bytes] : r.files) out.Add(name, bytes);
      report = r.report;
    }
    if (!a.out_dir.empty()) out.Commit();
    if (!a.quiet) std::cout << report;
    return 0;
  } catch (const scole::InputError& e) {
    std::cerr << "scole-sim: error: " << e.what() << "\n";
    return 1;
  } catch (const scole::NumericalError& e) {
    std::cerr << "scole-sim: numerical failure: " << e.what();
    if (!e.flag().empty()) std::cerr << " [" << e.flag() << "]";
    std::cerr << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "scole-sim: internal error: " << e.what() << "\n";
    return 3;
  }
}
