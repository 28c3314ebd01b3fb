// A PNG line plot of category beliefs over time, one panel per room, in the spirit of
// the reference's Fig. 5: each panel shows P(category) of one room (one line per
// category, colours from category_palette.h) against the exploration step; the true
// category's line is drawn thick and named in the panel title, the final MAP category
// is marked with a dot at the right end. A shared legend lists the categories.
//
// Takes plain data (no inference types), so any producer of belief series can use it.
// Layout (pixels), all from the parameters:
//   width  = 2 * margin + columns * panelWidth
//   height = headerHeight + rows * panelHeight + legendHeight + margin,
//   rows   = ceil(#series / columns).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace loci::viz {

struct BeliefSeries {
  std::string title;                         // e.g. "R3 (area 4)"
  std::optional<std::size_t> truth;          // index of the true category
  std::vector<double> steps;                 // x of each belief, increasing
  std::vector<std::vector<double>> beliefs;  // beliefs[i][c] = P(category c) at steps[i]
};

struct BeliefPlotParams {
  int panelWidth = 330;
  int panelHeight = 190;
  int columns = 4;
  int margin = 20;
  int headerHeight = 50;
  int legendHeight = 70;
  std::string title = "Category beliefs per room";
  std::string xLabel = "exploration step";
  std::string yLabel = "P(category)";
  // PerPanel: each panel spans its own steps (rooms are explored at different times);
  // Shared: all panels span one range, xRange or else the smallest to the largest step.
  enum class XAxis { PerPanel, Shared };
  XAxis xAxis = XAxis::PerPanel;
  std::optional<std::pair<double, double>> xRange;
};

class BeliefPlot {
 public:
  // The image size the parameters give for `numSeries` panels: (width, height).
  static std::pair<int, int> imageSize(std::size_t numSeries, const BeliefPlotParams& p);
  // Throws InvalidArgument for inconsistent data (belief vectors not of categories.size(),
  // steps and beliefs of different lengths, values outside [0, 1] or NaN) and
  // loci::Error when the PNG cannot be written.
  static void writePng(const std::string& path, const std::vector<std::string>& categories,
                       const std::vector<BeliefSeries>& series, const BeliefPlotParams& p = {});
};

}  // namespace loci::viz
