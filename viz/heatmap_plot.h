// A PNG of one or more heat maps side by side, e.g. a relation density seen from above
// and from the front (loci density --png). Each panel is a grid of nonnegative values
// over a rectangle in metres, drawn with a sequential colour scale from white (zero) to
// dark blue (the panel's largest value), with axes, optional outlines (a landmark's
// footprint) and an optional marker (the most likely cell). Takes plain data.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace loci::viz {

struct HeatmapOutline {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // a rectangle in the panel's coordinates
  std::string label;
};

struct Heatmap {
  std::string title;
  std::string xLabel = "x (m)", yLabel = "y (m)";
  std::size_t nx = 0, ny = 0;
  std::vector<double> values;  // values[i + nx * j], cell (i, j); >= 0, finite
  double xMin = 0, xMax = 1, yMin = 0, yMax = 1;
  std::vector<HeatmapOutline> outlines;
  std::optional<std::pair<double, double>> marker;
};

struct HeatmapPlotParams {
  int panelSize = 360;  // pixels of the longer side of a panel's plot area
  int margin = 56;      // around each panel: room for ticks and labels
  int headerHeight = 44;
  std::string title;
};

class HeatmapPlot {
 public:
  // (width, height) of the image for these panels.
  static std::pair<int, int> imageSize(const std::vector<Heatmap>& panels, const HeatmapPlotParams& p);
  // Throws InvalidArgument for bad data (no panels, values not nx * ny, a negative or
  // non-finite value, an empty range) and loci::Error when the file cannot be written.
  static void writePng(const std::string& path, const std::vector<Heatmap>& panels, const HeatmapPlotParams& p = {});
};

}  // namespace loci::viz
