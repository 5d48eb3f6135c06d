// The run's time histories as PLplot figures (picture_plots.hpp).
#include "picture_plots.hpp"


#include <cmath>
#include <cstdlib>
#include <iterator>
#include <optional>

#include "scole/core/error.hpp"
#include "scole/render/plot.hpp"

namespace scole::sim::detail {
namespace {

namespace r = scole::render;
using History = std::vector<double>;

[[noreturn]] void Bad(const std::string& key, const std::string& message, const std::string& value = {},
                      const std::string& allowed = {}) {
  throw InputError({}, key, message, value, allowed);
}

/// `y` must have one value per time (or be empty: not recorded).
void CheckLength(const History& y, std::size_t n, const std::string& key) {
  if (!y.empty() && y.size() != n)
    Bad(key, "one value per time needed", std::to_string(y.size()) + " values", std::to_string(n));
}

bool AnyFinite(const History& y) {
  for (double v : y)
    if (std::isfinite(v)) return true;
  return false;
}

/// A panel of y against t, one series; nullopt when y is empty or has no finite value.
std::optional<r::PlotPanel> TimePanel(const History& t, const History& y, const std::string& y_label) {
  if (y.empty() || !AnyFinite(y)) return std::nullopt;
  r::PlotPanel p;
  p.x_label = "t [s]";
  p.y_label = y_label;
  p.series.push_back({t, y, "", std::nullopt, 1.5, false});
  p.legend = false;
  return p;
}

/// Fig. 4: theta, its rate and acceleration, and the moment, in stacked panels.
std::optional<r::Figure> ManeuverFigure(const PlotData& d) {
  const std::size_t n = d.time.size();
  CheckLength(d.theta, n, "plots.theta");
  CheckLength(d.rate, n, "plots.rate");
  CheckLength(d.accel, n, "plots.accel");
  CheckLength(d.moment, n, "plots.moment");
  r::Figure f;
  f.title = "Maneuver";
  const std::string moment_unit = d.force_unit + " " + d.length_unit;
  for (auto panel : {TimePanel(d.time, d.theta, "θ [rad]"), TimePanel(d.time, d.rate, "θ' [rad/s]"),
                     TimePanel(d.time, d.accel, "θ'' [rad/s²]"), TimePanel(d.time, d.moment, "M [" + moment_unit + "]")})
    if (panel) f.panels.push_back(*panel);
  if (f.panels.empty()) return std::nullopt;
  f.width = 800;
  f.height = 250 * static_cast<int>(f.panels.size()) + 60;
  return f;
}

/// One panel with a curve per scheme of the history `member` (schemes without it are left
/// out); nullopt when no scheme has it.
std::optional<r::PlotPanel> SchemePanel(const PlotData& d, History PlotData::Scheme::*member, const std::string& name,
                                        const std::string& y_label) {
  r::PlotPanel p;  // no title: the y label names the history
  p.x_label = "t [s]";
  p.y_label = y_label;
  for (std::size_t s = 0; s < d.schemes.size(); ++s) {
    const History& y = d.schemes[s].*member;
    CheckLength(y, d.time.size(), "plots.schemes[" + std::to_string(s) + "]." + name);
    if (!y.empty() && AnyFinite(y)) p.series.push_back({d.time, y, d.schemes[s].scheme, std::nullopt, 1.5, false});
  }
  if (p.series.empty()) return std::nullopt;
  return p;
}

/// The energy panel on a log scale, clipped eight decades below the largest value (below that
/// is round-off): a value under the clip (a zero, a scheme that leaves no vibration) is not
/// drawn, and a scheme with nothing above it is left out of the panel and named in its title.
/// nullopt when no scheme has a positive value (all zero: nothing to draw on a log scale).
std::optional<r::PlotPanel> LogEnergyPanel(const r::PlotPanel& linear, const PlotData& d) {
  r::PlotPanel log = linear;
  log.log_y = true;
  log.legend = false;  // the linear panel's legend names the colours
  double peak = 0;
  for (const auto& series : log.series)
    for (double y : series.y)
      if (std::isfinite(y)) peak = std::max(peak, y);
  if (!(peak > 0)) return std::nullopt;
  std::vector<r::PlotSeries> kept;
  std::string dropped;
  for (auto& series : log.series) {
    bool any = false;
    for (double& y : series.y) {
      if (!(y >= 1e-8 * peak)) y = NAN;
      any = any || std::isfinite(y);
    }
    if (any) kept.push_back(std::move(series));
    else dropped += (dropped.empty() ? "" : ", ") + series.label;
  }
  log.series = std::move(kept);
  if (!dropped.empty()) log.title = "log scale; below 1e-8 of the peak throughout, not drawn: " + dropped;
  log.y_label = "vibration energy, log scale [" + d.force_unit + " " + d.length_unit + "]";
  return log;  // at least the series with the peak
}

/// Fig. 6: the vibration energy of each scheme.
std::optional<r::Figure> EnergyFigure(const PlotData& d) {
  auto panel = SchemePanel(d, &PlotData::Scheme::energy, "energy",
                           "vibration energy [" + d.force_unit + " " + d.length_unit + "]");
  if (!panel) return std::nullopt;
  r::Figure f;
  f.title = "Vibration energy";
  f.panels.push_back(*panel);
  // The same on a log scale: the schemes differ by orders of magnitude (Fig. 6).
  if (auto log = LogEnergyPanel(*panel, d)) f.panels.push_back(std::move(*log));
  f.width = 900;
  f.height = 900;
  return f;
}

/// Fig. 8b: the tangential, centrifugal and control modal forces summed over the flexible
/// modes, a panel each, a curve per scheme.
std::optional<r::Figure> ModalForcesFigure(const PlotData& d) {
  // Fig. 8b: per scheme, the disturbance (tangential, centrifugal) and the control modal
  // forces, each the root-sum-square over the flexible modes (history.csv's columns).
  const std::string y_label = "modal force [" + d.force_unit + "/√mass]";
  r::Figure f;
  f.title = "Modal forces (root-sum-square over the flexible modes)";
  for (std::size_t s = 0; s < d.schemes.size(); ++s) {
    const PlotData::Scheme& sc = d.schemes[s];
    r::PlotPanel p;
    p.title = sc.scheme;
    p.x_label = "t [s]";
    p.y_label = y_label;
    for (const auto& [y, name] : {std::pair{&sc.tangential, "tangential"}, std::pair{&sc.centrifugal, "centrifugal"},
                                  std::pair{&sc.control, "control"}}) {
      CheckLength(*y, d.time.size(), "plots.schemes[" + std::to_string(s) + "]." + name);
      if (!y->empty() && AnyFinite(*y)) p.series.push_back({d.time, *y, name, std::nullopt, 1.5, false});
    }
    if (!p.series.empty()) f.panels.push_back(std::move(p));
  }
  if (f.panels.empty()) return std::nullopt;
  f.width = 900;
  f.height = 300 * static_cast<int>(f.panels.size()) + 60;
  return f;
}

/// Tables 5-6 as tracks: the real part and the frequency of each frozen eigenvalue against
/// time, a curve per mode (column).
std::optional<r::Figure> EigenvalueFigure(const PlotData& d) {
  const std::size_t n = d.eigen_times.size();
  if (n == 0) return std::nullopt;
  for (const auto& [m, key] : {std::pair{&d.eigen_real_parts, "plots.eigen_real_parts"},
                               std::pair{&d.eigen_frequencies_hz, "plots.eigen_frequencies_hz"}})
    if (std::size_t(m->rows()) != n)
      Bad(key, "one row per eigenvalue time needed", std::to_string(m->rows()) + " rows", std::to_string(n));
  if (d.eigen_real_parts.cols() != d.eigen_frequencies_hz.cols())
    Bad("plots.eigen_frequencies_hz", "as many modes as eigen_real_parts needed",
        std::to_string(d.eigen_frequencies_hz.cols()), std::to_string(d.eigen_real_parts.cols()));
  const int modes = static_cast<int>(d.eigen_real_parts.cols());
  // A legend naming every track (mode k: the k-th eigenvalue by frequency), six to a column.
  r::PlotPanel re{"", "t [s]", "real part [1/s]", {}, true};
  r::PlotPanel fr{"", "t [s]", "frequency [Hz]", {}, true};
  re.legend_columns = fr.legend_columns = std::max(1, (modes + 5) / 6);
  fr.legend_corner = r::PlotPanel::Corner::kTopLeft;
  for (int k = 0; k < modes; ++k) {
    const std::string name = "mode " + std::to_string(k + 1);
    const Vec a = d.eigen_real_parts.col(k), b = d.eigen_frequencies_hz.col(k);
    const History ya(a.data(), a.data() + n), yb(b.data(), b.data() + n);
    const bool dashed = k >= 10;  // the colour cycle has ten: modes 11.. repeat them, dashed
    if (AnyFinite(ya)) re.series.push_back({d.eigen_times, ya, name, std::nullopt, 1.5, dashed});
    if (AnyFinite(yb)) fr.series.push_back({d.eigen_times, yb, name, std::nullopt, 1.5, dashed});
  }
  r::Figure f;
  f.title = "Frozen eigenvalues along the maneuver";
  for (auto* p : {&re, &fr})
    if (!p->series.empty()) f.panels.push_back(*p);
  if (f.panels.empty()) return std::nullopt;
  f.width = 900;
  f.height = 380 * static_cast<int>(f.panels.size()) + 60;
  return f;
}

/// The sensor and pointing figures (PlotData::probe_figures): a panel per quantity, a curve
/// per scheme; panels without a finite value are left out.
std::optional<r::Figure> ProbeFigure(const PlotData& d, const PlotData::ProbeFigure& pf) {
  r::Figure f;
  f.title = pf.title;
  for (const PlotData::ProbePanel& pp : pf.panels) {
    r::PlotPanel p;
    p.title = pp.title;
    p.x_label = "t [s]";
    p.y_label = pp.y_label;
    for (const auto& [scheme, y] : pp.series) {
      CheckLength(y, d.time.size(), "plots." + pf.file + "." + pp.title);
      if (AnyFinite(y)) p.series.push_back({d.time, y, scheme, std::nullopt, 1.5, false});
    }
    p.legend = p.series.size() > 1;
    if (!p.series.empty()) f.panels.push_back(std::move(p));
  }
  if (f.panels.empty()) return std::nullopt;
  f.width = 900;
  f.height = 300 * static_cast<int>(f.panels.size()) + 60;
  return f;
}

}  // namespace

std::vector<NamedFile> MakePlots(const PlotData& data, std::vector<std::string>* warnings) {
  std::vector<NamedFile> files;
  auto add = [&](const char* name, std::optional<r::Figure> (*figure)(const PlotData&)) {
    PictureStage(name, files, warnings, [&] {
      if (const std::optional<r::Figure> f = figure(data)) files.emplace_back(name, r::PlotPng(*f));
    });
  };
  add("plot-maneuver.png", ManeuverFigure);
  add("plot-energy.png", EnergyFigure);
  add("plot-modal-forces.png", ModalForcesFigure);
  add("plot-eigenvalues.png", EigenvalueFigure);
  for (const PlotData::ProbeFigure& pf : data.probe_figures)
    PictureStage(pf.file.c_str(), files, warnings, [&] {
      if (const std::optional<r::Figure> f = ProbeFigure(data, pf)) files.emplace_back(pf.file, r::PlotPng(*f));
    });
  return files;
}

}  // namespace scole::sim::detail
