#include "viz/line_plot.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/base/error.h"
#include "viz/cairo_canvas.h"
#include "viz/category_palette.h"

namespace loci::viz {

namespace {

// Plot-area insets: tick labels and axis labels (left, bottom), the title (top).
constexpr double kLeft = 78, kRight = 16, kTop = 46, kBottom = 54;

void check(const std::vector<LineSeries>& series, const LinePlotParams& p) {
  LOCI_REQUIRE(!series.empty(), "line plot: no series");
  LOCI_REQUIRE(p.width > p.legendWidth + kLeft + kRight + 20 && p.height > kTop + kBottom + 20 && p.legendWidth >= 0,
               "line plot: image too small");
  for (const LineSeries& s : series) {
    LOCI_REQUIRE(s.x.size() == s.y.size(), "line plot: '" + s.name + "' has x and y of different lengths");
    LOCI_REQUIRE(s.spread.empty() || s.spread.size() == s.y.size(), "line plot: '" + s.name + "' spread of wrong size");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      LOCI_REQUIRE(std::isfinite(s.x[i]) && std::isfinite(s.y[i]), "line plot: '" + s.name + "' has a non-finite point");
      LOCI_REQUIRE(s.spread.empty() || (std::isfinite(s.spread[i]) && s.spread[i] >= 0),
                   "line plot: '" + s.name + "' has a bad spread");
    }
  }
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  void settle() {
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) lo -= 0.5, hi += 0.5;
  }
};

}  // namespace

void LinePlot::writePng(const std::string& path, const std::vector<LineSeries>& series, const LinePlotParams& p) {
  check(series, p);
  Range xr, yr;
  for (const LineSeries& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      xr.add(s.x[i]);
      const double e = s.spread.empty() ? 0 : s.spread[i];
      yr.add(s.y[i] - e);
      yr.add(s.y[i] + e);
    }
  xr.settle();
  yr.settle();
  const double pad = 0.06 * (yr.hi - yr.lo);
  yr.lo -= pad, yr.hi += pad;
  const double xpad = 0.04 * (xr.hi - xr.lo);
  xr.lo -= xpad, xr.hi += xpad;

  const CairoCanvas canvas(p.width, p.height, "line plot");
  cairo_t* cr = canvas.cr();
  const double l = kLeft, r = p.width - p.legendWidth - kRight, t = kTop, b = p.height - kBottom;
  const auto X = [&](double v) { return l + (v - xr.lo) / (xr.hi - xr.lo) * (r - l); };
  const auto Y = [&](double v) { return b - (v - yr.lo) / (yr.hi - yr.lo) * (b - t); };

  canvas.colour(0, 0, 0);
  canvas.text((l + r) / 2, kTop * 0.6, p.title, 16, 0.5, true);
  // Grid, ticks and labels.
  cairo_set_line_width(cr, 1);
  const double ys = tickStep(yr.hi - yr.lo, 6);
  for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi + 1e-9 * ys; v += ys) {
    canvas.colour(0.88, 0.88, 0.88);
    cairo_move_to(cr, l, Y(v));
    cairo_line_to(cr, r, Y(v));
    cairo_stroke(cr);
    canvas.colour(0.2, 0.2, 0.2);
    canvas.text(l - 6, Y(v) + 4, tickLabel(v), 11, 1.0);
  }
  const double xs = p.integerX ? std::max(1.0, std::round(tickStep(xr.hi - xr.lo, 8))) : tickStep(xr.hi - xr.lo, 8);
  for (double v = std::ceil(xr.lo / xs) * xs; v <= xr.hi + 1e-9 * xs; v += xs) {
    canvas.colour(0.2, 0.2, 0.2);
    cairo_move_to(cr, X(v), b);
    cairo_line_to(cr, X(v), b + 5);
    cairo_stroke(cr);
    canvas.text(X(v), b + 18, tickLabel(v), 11, 0.5);
  }
  canvas.colour(0, 0, 0);
  cairo_rectangle(cr, l, t, r - l, b - t);
  cairo_stroke(cr);
  canvas.text((l + r) / 2, p.height - 14, p.xLabel, 13, 0.5);
  canvas.verticalText(18, (t + b) / 2, p.yLabel, 13);

  // The series: error bars, line, markers; then the legend entry.
  for (std::size_t k = 0; k < series.size(); ++k) {
    const LineSeries& s = series[k];
    canvas.colour(categoryColour(k));
    cairo_set_line_width(cr, 1.2);
    for (std::size_t i = 0; i < s.spread.size(); ++i) {
      const double x = X(s.x[i]) + 3.0 * (static_cast<double>(k) - 0.5 * static_cast<double>(series.size() - 1));
      cairo_move_to(cr, x, Y(s.y[i] - s.spread[i]));
      cairo_line_to(cr, x, Y(s.y[i] + s.spread[i]));
      cairo_move_to(cr, x - 3, Y(s.y[i] - s.spread[i]));
      cairo_line_to(cr, x + 3, Y(s.y[i] - s.spread[i]));
      cairo_move_to(cr, x - 3, Y(s.y[i] + s.spread[i]));
      cairo_line_to(cr, x + 3, Y(s.y[i] + s.spread[i]));
    }
    cairo_stroke(cr);
    cairo_set_line_width(cr, p.markers ? 2.4 : 1.6);
    for (std::size_t i = 0; p.lines && i < s.x.size(); ++i)
      (i ? cairo_line_to : cairo_move_to)(cr, X(s.x[i]), Y(s.y[i]));
    cairo_stroke(cr);
    for (std::size_t i = 0; p.markers && i < s.x.size(); ++i) {
      cairo_arc(cr, X(s.x[i]), Y(s.y[i]), 3.8, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
    }
    if (static_cast<int>(k) >= p.legendRows) continue;
    const double ly = t + 14 + 22.0 * static_cast<double>(k), lx = r + 16;
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, lx, ly - 4);
    cairo_line_to(cr, lx + 24, ly - 4);
    cairo_stroke(cr);
    canvas.colour(0, 0, 0);
    canvas.text(lx + 30, ly, s.name, 12);
  }
  canvas.writePng(path);
}

}  // namespace loci::viz
