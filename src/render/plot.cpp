// Line plots with PLplot 5.15 (C++ binding, plplot-c++) on the cairo PNG device.
// PLplot's pitfalls, and what this file does about them (docs/rendering.md lists them too):
//  - plexit() ends the process with exit() on a fatal error (e.g. an output file it cannot
//    open). Everything is checked before PLplot sees it; PLplot only ever writes a temporary
//    file this code has just created; the exit handler throws instead of exiting.
//  - plabort() prints to stderr and carries on; the abort handler records the message and the
//    figure fails with NumericalError after the stream is closed.
//  - plinit() without a device asks for one on stdin/stdout: the device is set first.
//  - All of PLplot's state is global (a stream table): calls are serialised with a mutex;
//    each figure has its own plstream, ended (plend1) when it goes out of scope.
//  - cmap0 index 0 is the background and index 1 is red by default: both are set.
//  - '#' starts PLplot's text escapes (#u, #d, #g...): it is doubled, so text is literal.
//  - plwind() fails on an empty range: equal limits are widened.
#include "scole/render/plot.hpp"

#include <plstream.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>

#include "scole/core/error.hpp"

namespace scole::render {
namespace {

constexpr int kBlack = 1, kGrey = 2, kFirstSeries = 3;

// Matplotlib's "tab10" cycle.
constexpr unsigned char kCycle[10][3] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
                                         {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {127, 127, 127},
                                         {188, 189, 34},  {23, 190, 207}};

std::string Literal(const std::string& text) {  // PLplot text with '#' escaped
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

// The finite extent of the series' x or y values, widened when empty or flat.
std::pair<double, double> Range(const PlotPanel& panel, bool x, double pad) {
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : panel.series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        const double v = x ? s.x[i] : s.y[i];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (!(lo <= hi)) return {0.0, 1.0};  // nothing finite (a log axis of non-positive values)
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
    const double w = lo == 0 ? 1 : 0.1 * std::abs(lo);
    return {lo - w, hi + w};
  }
  return {lo - pad * (hi - lo), hi + pad * (hi - lo)};
}

std::string g_abort_message;  // guarded by PlotMutex()
std::mutex& PlotMutex() {
  static std::mutex m;
  return m;
}
void OnAbort(const char* message) {
  if (g_abort_message.empty()) g_abort_message = message ? message : "plabort";
}
int OnExit(const char* message) {
  throw NumericalError(std::string("PLplot: fatal error: ") + (message ? message : ""), "plexit");
}

// Draws one panel in the viewport [left, right] x [bottom, top] (normalised page coordinates).
void DrawPanel(plstream& pls, const PlotPanel& linear, double left, double right, double bottom,
               double top, double text_scale) {
  PlotPanel panel = linear;  // a log axis: PLplot draws log10(y) with log labels
  if (panel.log_y)
    for (PlotSeries& s : panel.series)
      for (double& y : s.y) y = y > 0 ? std::log10(y) : NAN;
  pls.vpor(left, right, bottom, top);
  const auto [x0, x1] = Range(panel, true, 0);
  const auto [y0, y1] = Range(panel, false, 0.05);
  pls.wind(x0, x1, y0, y1);
  pls.schr(0, text_scale);
  pls.width(0.5);
  pls.col0(kGrey);
  pls.box("g", 0, 0, "g", 0, 0);
  pls.width(1);
  pls.col0(kBlack);
  pls.box("bcnst", 0, 0, panel.log_y ? "bcnstvl" : "bcnstv", 0, 0);
  pls.lab(Literal(panel.x_label).c_str(), Literal(panel.y_label).c_str(), Literal(panel.title).c_str());

  std::vector<PLINT> opts, text_colors, line_colors, line_styles;
  std::vector<PLFLT> line_widths;
  std::vector<std::string> texts;
  for (std::size_t j = 0; j < panel.series.size(); ++j) {
    const PlotSeries& s = panel.series[j];
    const PLINT color = kFirstSeries + static_cast<PLINT>(j);
    if (s.color) {
      pls.scol0a(color, int(std::lround(255 * s.color->r)), int(std::lround(255 * s.color->g)),
                 int(std::lround(255 * s.color->b)), s.color->a);
    } else {
      const unsigned char* c = kCycle[j % 10];
      pls.scol0(color, c[0], c[1], c[2]);
    }
    pls.col0(color);
    pls.width(s.width);
    pls.lsty(s.dashed ? 3 : 1);
    std::vector<PLFLT> xs, ys;  // one PLplot line per run of finite points
    for (std::size_t i = 0; i <= s.x.size(); ++i) {
      if (i < s.x.size() && std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xs.push_back(s.x[i]);
        ys.push_back(s.y[i]);
        continue;
      }
      if (!xs.empty()) pls.line(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
      xs.clear();
      ys.clear();
    }
    pls.lsty(1);
    if (s.label.empty()) continue;
    opts.push_back(PL_LEGEND_LINE);
    text_colors.push_back(kBlack);
    line_colors.push_back(color);
    line_styles.push_back(s.dashed ? 3 : 1);
    line_widths.push_back(s.width);
    texts.push_back(Literal(s.label));
  }
  if (!panel.legend || texts.empty()) return;
  std::vector<const char*> text_ptrs;
  for (const std::string& t : texts) text_ptrs.push_back(t.c_str());
  PLFLT legend_width = 0, legend_height = 0;
  pls.width(1);
  using C = PlotPanel::Corner;
  const C c = panel.legend_corner;
  const PLINT position = PL_POSITION_INSIDE | PL_POSITION_VIEWPORT |
                         (c == C::kTopRight || c == C::kTopLeft ? PL_POSITION_TOP : PL_POSITION_BOTTOM) |
                         (c == C::kTopRight || c == C::kBottomRight ? PL_POSITION_RIGHT : PL_POSITION_LEFT);
  pls.legend(&legend_width, &legend_height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             position, 0.01, 0.02, 0.06, 0, kBlack, 1,
             0, std::max(panel.legend_columns, 1), static_cast<PLINT>(texts.size()), opts.data(), 0.8, 0.75, 1.8, 0,
             text_colors.data(), text_ptrs.data(), nullptr, nullptr, nullptr, nullptr,
             line_colors.data(), line_styles.data(), line_widths.data(), nullptr, nullptr, nullptr,
             nullptr);
}

// Draws the figure into `file` (which exists and is writable).
void Draw(const Figure& figure, const std::string& file) {
  int max_series = 0;
  for (const PlotPanel& p : figure.panels) max_series = std::max(max_series, int(p.series.size()));
  g_abort_message.clear();
  plsabort(&OnAbort);
  plsexit(&OnExit);
  {
    plstream pls;  // a new stream; its destructor ends it (plend1) and writes the file
    pls.sdev("pngcairo");
    pls.sfnam(file.c_str());
    pls.spage(0, 0, figure.width, figure.height, 0, 0);
    pls.scmap0n(kFirstSeries + max_series);
    pls.scolbg(255, 255, 255);
    pls.scol0(kBlack, 0, 0, 0);
    pls.scol0(kGrey, 215, 215, 215);
    pls.init();
    pls.adv(0);

    // Layout in pixels from the text height (PLplot's default character is about 18 px
    // high on this device at scale 1), then in normalised page coordinates.
    const int n = static_cast<int>(figure.panels.size());
    const double W = figure.width, H = figure.height;
    const double title_px = figure.title.empty() ? 0.0 : 0.06 * H;
    const double band_px = (H - title_px) / n;
    const double scale = std::clamp(0.75 * std::min(band_px / 220, W / 640), 0.4, 0.75);
    const double ch = 18 * scale;  // character height [px]
    const double left = 5.8 * ch / W, right = 1 - 1.5 * ch / W;
    for (int i = 0; i < n; ++i) {
      const double band_top = H - title_px - i * band_px;  // from the bottom edge [px]
      const double top_px = band_top - (figure.panels[i].title.empty() ? 1.0 : 2.2) * ch;
      const double bottom_px = band_top - band_px + 4.4 * ch;  // room for the x label
      DrawPanel(pls, figure.panels[i], left, right, bottom_px / H, top_px / H, scale);
    }
    if (!figure.title.empty()) {
      pls.vpor(0, 1, 0, 1);
      pls.col0(kBlack);
      pls.schr(0, std::clamp(0.9 * W / 640, 0.5, 1.0));
      pls.mtex("t", -1.8, 0.5, 0.5, Literal(figure.title).c_str());
    }
  }
  plsabort(nullptr);
  plsexit(nullptr);
  if (!g_abort_message.empty())
    throw NumericalError("PLplot: " + g_abort_message, "plabort");
}

}  // namespace

void Figure::Validate() const {
  auto bad = [](const std::string& key, const std::string& msg, const std::string& value = {},
                const std::string& allowed = {}) { throw InputError({}, key, msg, value, allowed); };
  if (width < 50 || width > 8000) bad("figure.width", "out of range", std::to_string(width), "50 to 8000 [px]");
  if (height < 50 || height > 8000) bad("figure.height", "out of range", std::to_string(height), "50 to 8000 [px]");
  if (panels.empty()) bad("figure.panels", "a figure needs at least one panel");
  if (panels.size() > 12) bad("figure.panels", "too many panels", std::to_string(panels.size()), "1 to 12");
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const std::string key = "figure.panels[" + std::to_string(p) + "]";
    if (panels[p].series.empty()) bad(key + ".series", "a panel needs at least one series");
    for (std::size_t j = 0; j < panels[p].series.size(); ++j) {
      const PlotSeries& s = panels[p].series[j];
      const std::string skey = key + ".series[" + std::to_string(j) + "]";
      if (s.x.size() != s.y.size())
        bad(skey, "x and y differ in length", std::to_string(s.x.size()) + " vs " + std::to_string(s.y.size()));
      bool any = false;
      for (std::size_t i = 0; i < s.x.size(); ++i) any = any || (std::isfinite(s.x[i]) && std::isfinite(s.y[i]));
      if (!any) bad(skey, "no finite point to plot");
      if (!(s.width > 0 && s.width <= 20)) bad(skey + ".width", "out of range", std::to_string(s.width), "0 < width <= 20 [pt]");
      if (s.color)
        for (float v : {s.color->r, s.color->g, s.color->b, s.color->a})
          if (!(v >= 0 && v <= 1)) bad(skey + ".color", "colour channel out of range", std::to_string(v), "0 to 1");
    }
  }
}

std::string PlotPng(const Figure& figure) {
  figure.Validate();
  // PLplot's cairo device writes files only: it draws into a fresh temporary file (the one
  // place a plot touches the disk), whose bytes are returned.
  std::error_code ec;  // TMPDIR naming no directory: a picture failure, not a crash
  const std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
  if (ec) throw NumericalError("PLplot: no temporary directory for the plot (TMPDIR): " + ec.message(), "mkstemp");
  std::string temp = (dir / "scole-plot-XXXXXX").string();
  const int fd = mkstemp(temp.data());
  if (fd < 0) throw NumericalError("PLplot: cannot create a temporary file for the plot: " + temp, "mkstemp");
  close(fd);
  std::string bytes;
  try {
    std::lock_guard<std::mutex> lock(PlotMutex());
    Draw(figure, temp);
    std::ifstream in(temp, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (...) {
    std::filesystem::remove(temp);
    throw;
  }
  std::filesystem::remove(temp);
  if (bytes.empty()) throw NumericalError("PLplot wrote no PNG data", "pngcairo");
  return bytes;
}

void WritePlotPng(const Figure& figure, const std::string& path) {
  figure.Validate();
  {
    std::ofstream probe(path, std::ios::binary | std::ios::app);
    if (!probe) throw InputError({path}, "", "cannot write the plot file");
  }
  const std::string bytes = PlotPng(figure);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) throw InputError({path}, "", "cannot write the plot file");
}

}  // namespace scole::render
