#pragma once
// The PLplot figures of a run (private to src/sim; pictures.hpp, MakePictures): the maneuver
// (Fig. 4), the vibration energy (Fig. 6), the modal forces (Fig. 8b) and the frozen
// eigenvalues (Tables 5-6) against time, as PNG bytes.
#include <string>
#include <utility>
#include <vector>

#include "scole/core/error.hpp"

#include "scole/sim/pictures.hpp"

namespace scole::sim::detail {

/// plot-maneuver.png, plot-energy.png, plot-modal-forces.png, plot-eigenvalues.png, then the
/// sensor and pointing figures (PlotData::probe_figures): each one
/// whose data are present, in that order. Throws InputError for histories whose length is not
/// the number of their times (the key names the PlotData member).
/// With `warnings`, a figure that cannot be drawn is left out and described there (the others
/// are drawn); without, the failure is thrown.
std::vector<NamedFile> MakePlots(const PlotData& data, std::vector<std::string>* warnings = nullptr);

/// Runs `make`, one picture stage adding its files to `files`. Without `warnings` a failure
/// passes through. With them, an InputError or NumericalError (what the renderer, PLplot and
/// the figure checks throw) removes the files the stage had added and becomes the warning
/// "<what> not written: <reason>": a picture never costs a run its results.
template <class Make>
void PictureStage(const std::string& what, std::vector<NamedFile>& files, std::vector<std::string>* warnings,
                  Make&& make) {
  if (!warnings) return make();
  const std::size_t before = files.size();
  std::string reason;
  try {
    make();
    return;
  } catch (const InputError& e) {
    reason = e.what();
  } catch (const NumericalError& e) {
    reason = e.what();
  }
  files.erase(files.begin() + static_cast<std::ptrdiff_t>(before), files.end());
  warnings->push_back(what + " not written: " + reason);
}

}  // namespace scole::sim::detail
