// A PNG table of values in [0, 1]: one row per item, one column per quantity, each cell
// shaded from white (0) to dark green (1) with its value written in it; e.g. every pair
// of a novel scene with the outputs of the learned relation models, the reference's
// Fig. 4 (loci physics describe --png). Takes plain data.
#pragma once

#include <string>
#include <vector>

namespace loci::viz {

struct ValueTable {
  std::string title;
  std::vector<std::string> columns;         // quantity names
  std::vector<std::string> rows;            // item names
  std::vector<std::vector<double>> values;  // values[row][column], in [0, 1]
};

struct ValueTablePlotParams {
  int rowHeight = 24;
  int columnWidth = 70;
  int labelWidth = 260;  // the row names
  int margin = 16;
  int headerHeight = 64;  // title and column names
};

class ValueTablePlot {
 public:
  // Throws InvalidArgument for bad data (no rows or columns, a row of the wrong length,
  // a value outside [0, 1] or NaN) and loci::Error when the file cannot be written.
  static void writePng(const std::string& path, const ValueTable& table, const ValueTablePlotParams& p = {});
};

}  // namespace loci::viz
