#include "viz/heatmap_plot.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/base/error.h"
#include "viz/cairo_canvas.h"

namespace loci::viz {
namespace {

// The panel's plot area in pixels: the longer side panelSize, the other in proportion
// (metres stay square).
std::pair<double, double> plotArea(const Heatmap& h, const HeatmapPlotParams& p) {
  const double w = h.xMax - h.xMin, hh = h.yMax - h.yMin;
  const double s = p.panelSize / std::max(w, hh);
  return {std::max(40.0, w * s), std::max(40.0, hh * s)};
}

void check(const std::vector<Heatmap>& panels) {
  LOCI_REQUIRE(!panels.empty(), "heat map: no panels");
  for (const Heatmap& h : panels) {
    LOCI_REQUIRE(h.nx > 0 && h.ny > 0 && h.values.size() == h.nx * h.ny,
                 "heat map: '" + h.title + "' needs nx * ny values");
    LOCI_REQUIRE(std::isfinite(h.xMin) && std::isfinite(h.xMax) && h.xMax > h.xMin && std::isfinite(h.yMin) &&
                     std::isfinite(h.yMax) && h.yMax > h.yMin,
                 "heat map: '" + h.title + "' has an empty range");
    for (double v : h.values) LOCI_REQUIRE(std::isfinite(v) && v >= 0, "heat map: values must be finite and >= 0");
  }
}

// White -> light blue -> dark blue, t in [0, 1].
Rgb scale(double t) {
  const Rgb a{1, 1, 1}, b{0.42, 0.68, 0.84}, c{0.03, 0.19, 0.42};
  auto mix = [](const Rgb& x, const Rgb& y, double u) {
    return Rgb{x.r + (y.r - x.r) * u, x.g + (y.g - x.g) * u, x.b + (y.b - x.b) * u};
  };
  t = std::clamp(t, 0.0, 1.0);
  return t < 0.5 ? mix(a, b, 2 * t) : mix(b, c, 2 * t - 1);
}

}  // namespace

std::pair<int, int> HeatmapPlot::imageSize(const std::vector<Heatmap>& panels, const HeatmapPlotParams& p) {
  double w = 0, h = 0;
  for (const Heatmap& m : panels) {
    const auto [pw, ph] = plotArea(m, p);
    w += pw + 2 * p.margin;
    h = std::max(h, ph + 2 * p.margin);
  }
  return {static_cast<int>(std::ceil(w)), static_cast<int>(std::ceil(h + p.headerHeight))};
}

void HeatmapPlot::writePng(const std::string& path, const std::vector<Heatmap>& panels, const HeatmapPlotParams& p) {
  check(panels);
  const auto [width, height] = imageSize(panels, p);
  const CairoCanvas canvas(width, height, "heat map");
  cairo_t* cr = canvas.cr();
  canvas.colour(0, 0, 0);
  canvas.text(width / 2.0, p.headerHeight * 0.65, p.title, 16, 0.5, true);

  double left = 0;
  for (const Heatmap& h : panels) {
    // Named members, not a structured binding: the lambdas below use them, and clang
    // before 16 (Debian 12 has 14, the sanitizer build's compiler) cannot capture one.
    const std::pair<double, double> area = plotArea(h, p);
    const double pw = area.first, ph = area.second;
    const double l = left + p.margin, t = p.headerHeight + p.margin, r = l + pw, b = t + ph;
    auto X = [&](double x) { return l + (x - h.xMin) / (h.xMax - h.xMin) * pw; };
    auto Y = [&](double y) { return b - (y - h.yMin) / (h.yMax - h.yMin) * ph; };
    const double top = *std::max_element(h.values.begin(), h.values.end());
    const double cw = pw / static_cast<double>(h.nx), ch = ph / static_cast<double>(h.ny);
    for (std::size_t j = 0; j < h.ny; ++j)
      for (std::size_t i = 0; i < h.nx; ++i) {
        canvas.colour(scale(top > 0 ? h.values[i + h.nx * j] / top : 0.0));
        // Cells overlap by a fraction of a pixel, so no seams show.
        cairo_rectangle(cr, l + static_cast<double>(i) * cw, b - static_cast<double>(j + 1) * ch, cw + 0.5, ch + 0.5);
        cairo_fill(cr);
      }
    cairo_set_line_width(cr, 1.5);
    for (const HeatmapOutline& o : h.outlines) {
      canvas.colour(0.85, 0.2, 0.1);
      cairo_rectangle(cr, X(std::min(o.x0, o.x1)), Y(std::max(o.y0, o.y1)), std::abs(X(o.x1) - X(o.x0)),
                      std::abs(Y(o.y1) - Y(o.y0)));
      cairo_stroke(cr);
      if (!o.label.empty()) canvas.text(X(std::min(o.x0, o.x1)) + 3, Y(std::max(o.y0, o.y1)) - 4, o.label, 11);
    }
    if (h.marker) {
      canvas.colour(0.85, 0.2, 0.1);
      cairo_arc(cr, X(h.marker->first), Y(h.marker->second), 5, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
    }
    // Frame, ticks, labels.
    canvas.colour(0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, l, t, pw, ph);
    cairo_stroke(cr);
    const double sx = tickStep(h.xMax - h.xMin, 5), sy = tickStep(h.yMax - h.yMin, 5);
    for (double v = std::ceil(h.xMin / sx) * sx; v <= h.xMax + 1e-9 * sx; v += sx) {
      cairo_move_to(cr, X(v), b);
      cairo_line_to(cr, X(v), b + 4);
      cairo_stroke(cr);
      canvas.text(X(v), b + 16, tickLabel(v), 11, 0.5);
    }
    for (double v = std::ceil(h.yMin / sy) * sy; v <= h.yMax + 1e-9 * sy; v += sy) {
      cairo_move_to(cr, l - 4, Y(v));
      cairo_line_to(cr, l, Y(v));
      cairo_stroke(cr);
      canvas.text(l - 6, Y(v) + 4, tickLabel(v), 11, 1.0);
    }
    canvas.text((l + r) / 2, t - 10, h.title, 13, 0.5, true);
    canvas.text((l + r) / 2, b + 34, h.xLabel, 12, 0.5);
    canvas.verticalText(l - 40, (t + b) / 2, h.yLabel, 12);
    left += pw + 2 * p.margin;
  }
  canvas.writePng(path);
}

}  // namespace loci::viz
