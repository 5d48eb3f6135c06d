#pragma once
// The PLplot figures of a run (private to src/sim; pictures.hpp, MakePictures): the maneuver
// (Fig. 4), the vibration energy (Fig. 6), the modal forces (Fig. 8b) and the frozen
// eigenvalues (Tables 5-6) against time, as PNG bytes.
#include <vector>

#include "scole/sim/pictures.hpp"

namespace scole::sim::detail {

/// plot-maneuver.png, plot-energy.png, plot-modal-forces.png, plot-eigenvalues.png, then the
/// sensor and pointing figures (PlotData::probe_figures): each one
/// whose data are present, in that order. Throws InputError for histories whose length is not
/// the number of their times (the key names the PlotData member).
std::vector<NamedFile> MakePlots(const PlotData& data);

}  // namespace scole::sim::detail
