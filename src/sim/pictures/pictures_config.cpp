// The checks of the `output` section's options (PicturesConfig, pictures.hpp): thrown with
// keys relative to the subsection; the config reader places them in the file.
#include <cstdio>
#include <string>

#include "scole/core/error.hpp"
#include "scole/core/shortest_text.hpp"
#include "scole/io/hdf5_results.hpp"
#include "scole/sim/pictures.hpp"

namespace scole::sim {

namespace {

using C = PicturesConfig;

void CheckInstants(const std::vector<double>& times) {
  if (times.size() > std::size_t(C::kMaxInstants))
    throw InputError({}, "times", "too many instants", std::to_string(times.size()),
                     "at most " + std::to_string(C::kMaxInstants));
}

void CheckSize(const char* key, int v) {
  if (v < C::kMinSize || v > C::kMaxSize)
    throw InputError({}, key, "image size out of range", std::to_string(v),
                     "an integer from " + std::to_string(C::kMinSize) + " to " + std::to_string(C::kMaxSize) + " px");
}

void CheckLook(const Vec3& view, const Vec3& up) {
  if (view.cross(up).norm() < 1e-6)
    throw InputError({}, "up", "the up direction is parallel to the view direction", "",
                     "a direction not parallel to 'view'");
}

}  // namespace

void PicturesConfig::Timelapse::Validate() const {
  CheckInstants(times);
  // The pictures are named by the instant to 3 decimals (timelapse-<scheme>-t<time>.png):
  // two instants that print alike would overwrite each other; an input error before the run.
  for (std::size_t i = 0; i < times.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      char a[40], b[40];
      std::snprintf(a, sizeof a, "%.3f", times[i]);
      std::snprintf(b, sizeof b, "%.3f", times[j]);
      if (std::string(a) == b)
        throw InputError({}, "times", "two instants give the same picture name", std::string("t") + a,
                         "times differing in the first 3 decimals");
    }
  CheckLook(view, up);
  CheckSize("width", width);
  CheckSize("height", height);
  if (times.size() * std::size_t(width) > std::size_t(kMaxCompositeWidth))
    throw InputError({}, "times", "the composite picture would be too wide",
                     std::to_string(times.size()) + " instants x " + std::to_string(width) + " px",
                     "instants x width <= " + std::to_string(kMaxCompositeWidth) + " px");
}

void PicturesConfig::Frames::Validate() const {
  CheckInstants(times);
  CheckSize("width", width);
  CheckSize("height", height);
}

void PicturesConfig::Modes::Validate() const {
  if (count < 0 || count > kMaxCount)
    throw InputError({}, "count", "out of range", std::to_string(count),
                     "an integer from 0 (no mode pictures) to " + std::to_string(kMaxCount));
  if (amplification > 1)
    throw InputError({}, "amplification", "out of range", ShortestText(amplification),
                     "a fraction of the structure's size, > 0 and <= 1");
  CheckLook(view, up);
  CheckSize("width", width);
  CheckSize("height", height);
  const int rows = (count + kColumns - 1) / kColumns;
  if (rows * height > kMaxCompositeWidth)  // only with a count given (12: 3 rows fit)
    throw InputError({}, "count", "the composite picture would be too tall",
                     std::to_string(rows) + " rows x " + std::to_string(height) + " px",
                     "rows of " + std::to_string(kColumns) + " modes x height <= " +
                         std::to_string(kMaxCompositeWidth) + " px");
}

void PicturesConfig::Validate() const {
  if (hdf5 && !io::Hdf5Available())
    throw InputError({}, "hdf5", "this scole-sim was built without HDF5", "true", "false, or a build with libhdf5-dev");
}

}  // namespace scole::sim
