#pragma once
/// @file plot.hpp
/// Line plots to PNG with PLplot's cairo PNG device (pngcairo): one figure of one or more
/// panels stacked top to bottom, each with its series, axis labels (with units), title and
/// legend. Safe to call repeatedly in one process (each call opens and ends its own PLplot
/// stream); prints nothing to stdout. No PLplot type appears here.
#include <optional>
#include <string>
#include <vector>

#include "scole/render/scene.hpp"

namespace scole::render {

/// One curve y(x). Points with a non-finite x or y are left out (the curve is broken there).
struct PlotSeries {
  std::vector<double> x, y;  ///< same length, >= 1 point
  std::string label;         ///< legend entry (UTF-8); empty: not in the legend
  /// Unset: the i-th colour of a fixed cycle (blue, orange, green, red, ...; matplotlib's).
  std::optional<Color> color;
  double width = 1.5;        ///< line width [pt]
  bool dashed = false;
};

/// One set of axes. Text is literal UTF-8 ('#', PLplot's escape character, is escaped).
struct PlotPanel {
  std::string title;            ///< above the panel; may be empty
  std::string x_label, y_label; ///< with units, e.g. "t [s]", "θ [rad]"
  std::vector<PlotSeries> series;
  bool legend = true;           ///< draw a legend of the labelled series, inside the axes
  enum class Corner { kTopRight, kTopLeft, kBottomRight, kBottomLeft } legend_corner = Corner::kTopRight;
  bool log_y = false;           ///< logarithmic y axis (points with y <= 0 are left out)
  int legend_columns = 1;       ///< the legend's entries in this many columns (>= 1)
};

/// A figure (the plot module's options): panels stacked from the top, the same width.
struct Figure {
  std::string title;  ///< above the top panel; may be empty
  std::vector<PlotPanel> panels;
  int width = 1000, height = 750;  ///< [px]
  /// Throws InputError for no panels, a panel without series, a series of mismatched or zero
  /// length or without a finite point, a size outside 50..8000 px, a non-positive width.
  void Validate() const;
};

/// Validates the figure, checks that `path` can be written (InputError naming it if not),
/// and draws the figure into the PNG file `path`.
void WritePlotPng(const Figure& figure, const std::string& path);
/// The same figure's PNG bytes (no file is left behind). Throws as Validate; NumericalError
/// when PLplot fails or no temporary file can be made for it (TMPDIR).
std::string PlotPng(const Figure& figure);

}  // namespace scole::render
