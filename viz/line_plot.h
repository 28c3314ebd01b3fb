// A PNG line plot: one or more named series of (x, y) points on shared axes, each with a
// marker per point, optional error bars (y +- spread) and a legend; e.g. the expected
// search cost against look-ahead depth per policy (the object-search paper's Fig. 1,
// loci search simulate --png), ROC curves per fold and feature weights with their
// spread (loci physics evaluate --png-dir). Colours from category_palette.h. Takes plain data.
#pragma once

#include <string>
#include <vector>

namespace loci::viz {

struct LineSeries {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> spread;  // empty, or one half-height of an error bar per point (>= 0)
};

struct LinePlotParams {
  int width = 760;
  int height = 500;
  int legendWidth = 150;  // to the right of the plot area
  std::string title;
  std::string xLabel = "x";
  std::string yLabel = "y";
  bool integerX = false;  // ticks at whole numbers only (depths, counts)
  bool lines = true;      // join each series' points (off: a scatter, e.g. weights per feature)
  bool markers = true;    // a dot per point (off for dense curves such as ROC curves)
  int legendRows = 20;    // legend entries for the first this many series only
};

class LinePlot {
 public:
  // Throws InvalidArgument for bad data (no series, x and y of different lengths, a
  // non-finite value, a negative spread) and loci::Error when the file cannot be written.
  static void writePng(const std::string& path, const std::vector<LineSeries>& series, const LinePlotParams& p = {});
};

}  // namespace loci::viz
