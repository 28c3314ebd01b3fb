// One cairo image to draw a plot on: owns the surface and context, draws text, writes
// the PNG. Shared by the PNG plots (belief_plot.h, heatmap_plot.h, line_plot.h), with the small
// axis helpers they have in common. Internal to viz/ (it includes cairo's header, which
// only loci_viz compiles against).
#pragma once

#include <cairo.h>

#include <string>

#include "viz/category_palette.h"

namespace loci::viz {

class CairoCanvas {
 public:
  // A white RGB image; `what` names the plot in error messages.
  CairoCanvas(int width, int height, std::string what);
  ~CairoCanvas();
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  cairo_t* cr() const { return cr_; }
  int width() const { return width_; }
  int height() const { return height_; }

  void colour(const Rgb& c) const;
  void colour(double r, double g, double b) const;
  // Text with its baseline at y; alignX 0 = starts at x, 0.5 = centred, 1 = ends at x.
  void text(double x, double y, const std::string& s, double size, double alignX = 0, bool bold = false) const;
  // Text rotated a quarter turn anticlockwise (a y-axis label), centred on (x, y).
  void verticalText(double x, double y, const std::string& s, double size) const;
  // Throws loci::Error when the file cannot be written.
  void writePng(const std::string& path) const;

 private:
  int width_, height_;
  std::string what_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

// A "nice" tick spacing (1, 2 or 5 times a power of ten) giving about `n` ticks.
double tickStep(double range, int n);
// A tick label: %g.
std::string tickLabel(double v);

}  // namespace loci::viz
