// ValueTablePlot (Fig. 4 of the functional-relations paper) and LinePlot without lines
// or markers (ROC curves, weights per feature): valid PNGs, bad data rejected.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/base/error.h"
#include "tests/support/png_inspect.h"
#include "tests/support/temp_dir.h"
#include "viz/line_plot.h"
#include "viz/value_table_plot.h"

namespace {

using namespace loci;

TEST(ValueTablePlot, WritesATableSizedByItsRowsAndColumns) {
  const loci::testing::TempDir dir("loci-value-table");
  viz::ValueTable t{"pairs", {"FOR", "CON"}, {"cup / book", "book / table"}, {{1.0, 0.2}, {0.0, 0.5}}};
  const std::string path = (dir.path() / "t.png").string();
  viz::ValueTablePlot::writePng(path, t);
  const auto info = loci::testing::inspectPng(path);
  ASSERT_TRUE(info.valid);
  const viz::ValueTablePlotParams p;
  EXPECT_EQ(info.width, static_cast<std::uint32_t>(2 * p.margin + p.labelWidth + 2 * p.columnWidth));
  EXPECT_EQ(info.height, static_cast<std::uint32_t>(p.margin + p.headerHeight + 2 * p.rowHeight));
  t.values[1][0] = 1.5;
  EXPECT_THROW(viz::ValueTablePlot::writePng(path, t), InvalidArgument);
  t.values[1][0] = std::nan("");
  EXPECT_THROW(viz::ValueTablePlot::writePng(path, t), InvalidArgument);
  t.values[1] = {0.1};
  EXPECT_THROW(viz::ValueTablePlot::writePng(path, t), InvalidArgument);
}

TEST(LinePlot, CurvesWithoutMarkersAndScattersWithoutLines) {
  const loci::testing::TempDir dir("loci-line-plot-flags");
  viz::LinePlotParams p;
  p.markers = false;
  const std::string roc = (dir.path() / "roc.png").string();
  viz::LinePlot::writePng(roc, {{"fold 1", {0, 0, 0.5, 1}, {0, 0.6, 1, 1}, {}}}, p);
  EXPECT_TRUE(loci::testing::inspectPng(roc).valid);
  p.markers = true;
  p.lines = false;
  const std::string w = (dir.path() / "w.png").string();
  viz::LinePlot::writePng(w, {{"weights", {0, 1, 2}, {0.5, -1, 0}, {0.1, 0.2, 0}}}, p);
  EXPECT_TRUE(loci::testing::inspectPng(w).valid);
}

}  // namespace
