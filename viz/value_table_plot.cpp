#include "viz/value_table_plot.h"

#include <cairo.h>

#include <algorithm>
#include <cstdio>

#include "engine/base/error.h"
#include "viz/cairo_canvas.h"

namespace loci::viz {

void ValueTablePlot::writePng(const std::string& path, const ValueTable& t, const ValueTablePlotParams& p) {
  LOCI_REQUIRE(!t.rows.empty() && !t.columns.empty(), "value table: no rows or no columns");
  LOCI_REQUIRE(t.values.size() == t.rows.size(), "value table: one value row per row name");
  for (const auto& row : t.values) {
    LOCI_REQUIRE(row.size() == t.columns.size(), "value table: a row of the wrong length");
    for (double v : row) LOCI_REQUIRE(v >= 0.0 && v <= 1.0, "value table: a value outside [0, 1]");
  }
  LOCI_REQUIRE(p.rowHeight > 8 && p.columnWidth > 20 && p.labelWidth >= 0 && p.margin >= 0 && p.headerHeight > 20,
               "value table: bad layout parameters");
  const int cols = static_cast<int>(t.columns.size()), rows = static_cast<int>(t.rows.size());
  // Wide enough for the title too (about 9 pixels a character at its size).
  const int width = std::max(2 * p.margin + p.labelWidth + cols * p.columnWidth,
                             2 * p.margin + 9 * static_cast<int>(t.title.size()));
  const CairoCanvas canvas(width, p.margin + p.headerHeight + rows * p.rowHeight, "value table");
  cairo_t* cr = canvas.cr();
  const double x0 = p.margin + p.labelWidth, y0 = p.margin + p.headerHeight;
  canvas.colour(0, 0, 0);
  canvas.text(p.margin, p.margin + 18, t.title, 15, 0, true);
  for (int c = 0; c < cols; ++c)
    canvas.text(x0 + (c + 0.5) * p.columnWidth, y0 - 8, t.columns[static_cast<std::size_t>(c)], 13, 0.5, true);
  for (int r = 0; r < rows; ++r) {
    const double y = y0 + r * p.rowHeight;
    canvas.colour(0, 0, 0);
    canvas.text(x0 - 8, y + 0.7 * p.rowHeight, t.rows[static_cast<std::size_t>(r)], 12, 1.0);
    for (int c = 0; c < cols; ++c) {
      const double v = t.values[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      // White to dark green; the text turns white where the cell is dark.
      canvas.colour(1.0 - 0.9 * v, 1.0 - 0.55 * v, 1.0 - 0.8 * v);
      cairo_rectangle(cr, x0 + c * p.columnWidth, y, p.columnWidth, p.rowHeight);
      cairo_fill(cr);
      char buf[16];
      std::snprintf(buf, sizeof buf, "%.2f", v);
      canvas.colour(v > 0.6 ? 1.0 : 0.0, v > 0.6 ? 1.0 : 0.0, v > 0.6 ? 1.0 : 0.0);
      canvas.text(x0 + (c + 0.5) * p.columnWidth, y + 0.7 * p.rowHeight, buf, 12, 0.5);
    }
  }
  canvas.colour(0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1);
  for (int r = 0; r <= rows; ++r) {
    cairo_move_to(cr, p.margin, y0 + r * p.rowHeight);
    cairo_line_to(cr, x0 + cols * p.columnWidth, y0 + r * p.rowHeight);
  }
  for (int c = 0; c <= cols; ++c) {
    cairo_move_to(cr, x0 + c * p.columnWidth, y0);
    cairo_line_to(cr, x0 + c * p.columnWidth, y0 + rows * p.rowHeight);
  }
  cairo_stroke(cr);
  canvas.writePng(path);
}

}  // namespace loci::viz
