#include "viz/belief_plot.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

#include "engine/base/error.h"
#include "viz/cairo_canvas.h"
#include "viz/category_palette.h"

namespace loci::viz {

namespace {

// Panel insets: room for tick labels (left, bottom) and the panel title (top).
constexpr double kInLeft = 38, kInRight = 12, kInTop = 24, kInBottom = 26;

void check(const std::vector<std::string>& categories, const std::vector<BeliefSeries>& series) {
  LOCI_REQUIRE(!categories.empty(), "belief plot: no categories");
  for (const auto& s : series) {
    LOCI_REQUIRE(s.steps.size() == s.beliefs.size(), "belief plot: '" + s.title + "' has steps and beliefs of different lengths");
    LOCI_REQUIRE(!s.truth || *s.truth < categories.size(), "belief plot: '" + s.title + "' has a bad truth index");
    for (std::size_t i = 0; i < s.beliefs.size(); ++i) {
      LOCI_REQUIRE(std::isfinite(s.steps[i]), "belief plot: non-finite step");
      LOCI_REQUIRE(i == 0 || s.steps[i] >= s.steps[i - 1], "belief plot: '" + s.title + "' steps decrease");
      LOCI_REQUIRE(s.beliefs[i].size() == categories.size(), "belief plot: '" + s.title + "' belief of wrong size");
      for (double b : s.beliefs[i])
        LOCI_REQUIRE(std::isfinite(b) && b >= -1e-9 && b <= 1 + 1e-9, "belief plot: probability outside [0, 1]");
    }
  }
}

}  // namespace

std::pair<int, int> BeliefPlot::imageSize(std::size_t numSeries, const BeliefPlotParams& p) {
  LOCI_REQUIRE(p.columns > 0 && p.panelWidth > 0 && p.panelHeight > 0 && p.margin >= 0 && p.headerHeight >= 0 &&
                   p.legendHeight >= 0,
               "belief plot: bad layout parameters");
  const int rows = static_cast<int>((std::max<std::size_t>(numSeries, 1) + p.columns - 1) / p.columns);
  return {2 * p.margin + p.columns * p.panelWidth, p.headerHeight + rows * p.panelHeight + p.legendHeight + p.margin};
}

void BeliefPlot::writePng(const std::string& path, const std::vector<std::string>& categories,
                          const std::vector<BeliefSeries>& series, const BeliefPlotParams& p) {
  check(categories, series);
  const auto [width, height] = imageSize(series.size(), p);
  const CairoCanvas canvas(width, height, "belief plot");
  cairo_t* cr = canvas.cr();

  // Shared x range (per-panel ranges are set in the loop).
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  for (const auto& s : series)
    if (!s.steps.empty()) x0 = std::min(x0, s.steps.front()), x1 = std::max(x1, s.steps.back());
  if (p.xRange) std::tie(x0, x1) = *p.xRange;
  if (!std::isfinite(x0)) x0 = 0, x1 = 1;
  if (x1 <= x0) x1 = x0 + 1;

  cairo_set_source_rgb(cr, 0, 0, 0);
  canvas.text(width / 2.0, p.headerHeight * 0.55, p.title, 18, 0.5, true);

  const double sharedX0 = x0, sharedX1 = x1;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const BeliefSeries& s = series[i];
    x0 = sharedX0;
    x1 = sharedX1;
    if (p.xAxis == BeliefPlotParams::XAxis::PerPanel && !s.steps.empty()) {
      x0 = s.steps.front();
      x1 = std::max(s.steps.back(), x0 + 1);
    }
    const double xStep = tickStep(x1 - x0, 4);
    const double px = p.margin + static_cast<double>(i % p.columns) * p.panelWidth;
    const double py = p.headerHeight + static_cast<double>(i / p.columns) * p.panelHeight;
    const double l = px + kInLeft, r = px + p.panelWidth - kInRight, t = py + kInTop, b = py + p.panelHeight - kInBottom;
    const auto X = [&](double v) { return l + (v - x0) / (x1 - x0) * (r - l); };
    const auto Y = [&](double v) { return b - v * (b - t); };

    // Title: the room and its true category.
    cairo_set_source_rgb(cr, 0, 0, 0);
    std::string title = s.title;
    if (s.truth) title += "  (truth: " + categories[*s.truth] + ")";
    canvas.text((l + r) / 2, py + 16, title, 12, 0.5, true);

    // Grid and ticks.
    cairo_set_line_width(cr, 1);
    for (double v : {0.0, 0.5, 1.0}) {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_move_to(cr, l, Y(v));
      cairo_line_to(cr, r, Y(v));
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      canvas.text(l - 5, Y(v) + 4, tickLabel(v), 10, 1.0);
    }
    for (double v = std::ceil(x0 / xStep) * xStep; v <= x1 + 1e-9; v += xStep) {
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      cairo_move_to(cr, X(v), b);
      cairo_line_to(cr, X(v), b + 4);
      cairo_stroke(cr);
      canvas.text(X(v), b + 15, tickLabel(v), 10, 0.5);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, l, t, r - l, b - t);
    cairo_stroke(cr);

    // Lines: the truth last, thick, so it stays visible.
    std::vector<std::size_t> order;
    for (std::size_t c = 0; c < categories.size(); ++c)
      if (!s.truth || c != *s.truth) order.push_back(c);
    if (s.truth) order.push_back(*s.truth);
    cairo_save(cr);
    cairo_rectangle(cr, l, t - 2, r - l, b - t + 4);
    cairo_clip(cr);
    for (std::size_t c : order) {
      if (s.beliefs.empty()) break;
      canvas.colour(categoryColour(c));
      cairo_set_line_width(cr, s.truth && c == *s.truth ? 3.5 : 1.4);
      cairo_move_to(cr, X(s.steps[0]), Y(s.beliefs[0][c]));
      for (std::size_t k = 1; k < s.steps.size(); ++k) cairo_line_to(cr, X(s.steps[k]), Y(s.beliefs[k][c]));
      if (s.steps.size() == 1) cairo_line_to(cr, X(s.steps[0]) + 1, Y(s.beliefs[0][c]));
      cairo_stroke(cr);
    }
    cairo_restore(cr);
    // The final MAP category: a dot at the last step, in its colour, ringed in black.
    if (!s.beliefs.empty()) {
      const auto& last = s.beliefs.back();
      const std::size_t m = static_cast<std::size_t>(std::max_element(last.begin(), last.end()) - last.begin());
      canvas.colour(categoryColour(m));
      cairo_arc(cr, X(s.steps.back()), Y(last[m]), 4.5, 0, 2 * std::numbers::pi);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 1.2);
      cairo_stroke(cr);
    }
  }

  // Axis labels (shared), then the legend.
  const int rows = (static_cast<int>(std::max<std::size_t>(series.size(), 1)) + p.columns - 1) / p.columns;
  const double gridBottom = p.headerHeight + rows * p.panelHeight;
  cairo_set_source_rgb(cr, 0, 0, 0);
  canvas.text(width / 2.0, gridBottom + 16, p.xLabel, 13, 0.5);
  canvas.verticalText(p.margin * 0.5 + 6, p.headerHeight + rows * p.panelHeight / 2.0, p.yLabel, 13);

  const int perRow = 6;
  const double colW = (width - 2.0 * p.margin) / perRow, ly = gridBottom + 36;
  std::vector<std::pair<std::string, std::size_t>> items;
  for (std::size_t c = 0; c < categories.size(); ++c) items.emplace_back(categories[c], c);
  for (std::size_t k = 0; k < items.size(); ++k) {
    const double ix = p.margin + static_cast<double>(k % perRow) * colW;
    const double iy = ly + static_cast<double>(k / perRow) * 18;
    canvas.colour(categoryColour(items[k].second));
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, ix, iy - 4);
    cairo_line_to(cr, ix + 22, iy - 4);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    canvas.text(ix + 28, iy, items[k].first, 12);
  }
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  canvas.text(width - p.margin, ly + 18 * ((items.size() + perRow - 1) / perRow) + 2,
       "thick line: true category;  dot: MAP category at the end", 11, 1.0);

  canvas.writePng(path);
}

}  // namespace loci::viz
