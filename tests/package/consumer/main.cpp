// The SCOLE free-free frequencies through the installed public API: the model file shipped in
// share/scole/models, the spacecraft without suspension, its lowest sixteen modes (Table 4
// column 2). Exit 0 when the first flexible frequency is the one the repository's tests hold.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "scole/io/model_file.hpp"
#include "scole/model/modes.hpp"
#include "scole/model/spacecraft.hpp"
#include "scole/version.hpp"

int main() {
  try {
    const scole::model::ModelSpec spec = scole::io::LoadModel(SCOLE_MODEL_FILE);
    const scole::model::Spacecraft sc = scole::model::Spacecraft::Build(spec, {});
    const scole::model::Modes modes = scole::model::ComputeModes(sc, sc.K_elastic(), 16);
    std::vector<double> f(modes.frequencies_hz.begin(), modes.frequencies_hz.end());
    std::sort(f.begin(), f.end());
    std::printf("scole %s, %s: free-free frequencies [Hz]:", scole::kVersion, SCOLE_MODEL_FILE);
    for (double x : f) std::printf(" %.4f", x);
    std::printf("\n");
    // Modes 1-6 are rigid; mode 7 is the first flexible one: 0.9563 Hz in Table 4 column 2
    // (data/reference/scole-paper.yaml), held within 1 % by tests/model/scole_test.cpp.
    const double paper = 0.9563;
    const double rel = std::abs(f[6] - paper) / paper;
    if (rel >= 0.01) {
      std::fprintf(stderr, "first flexible frequency %.6f Hz is %.2f %% from the paper's %.4f Hz\n",
                   f[6], 100 * rel, paper);
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
