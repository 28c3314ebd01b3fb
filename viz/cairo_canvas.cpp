#include "viz/cairo_canvas.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/base/error.h"

namespace loci::viz {

CairoCanvas::CairoCanvas(int width, int height, std::string what)
    : width_(width), height_(height), what_(std::move(what)) {
  LOCI_REQUIRE(width > 0 && height > 0 && width <= 20000 && height <= 20000, what_ + ": bad image size");
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface_);
    throw Error(what_ + ": cannot create the image");
  }
  cr_ = cairo_create(surface_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

CairoCanvas::~CairoCanvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void CairoCanvas::colour(const Rgb& c) const { cairo_set_source_rgb(cr_, c.r, c.g, c.b); }
void CairoCanvas::colour(double r, double g, double b) const { cairo_set_source_rgb(cr_, r, g, b); }

void CairoCanvas::text(double x, double y, const std::string& s, double size, double alignX, bool bold) const {
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr_, s.c_str(), &e);
  cairo_move_to(cr_, x - alignX * e.x_advance, y);
  cairo_show_text(cr_, s.c_str());
}

void CairoCanvas::verticalText(double x, double y, const std::string& s, double size) const {
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_rotate(cr_, -std::numbers::pi / 2);
  text(0, 0, s, size, 0.5);
  cairo_restore(cr_);
}

void CairoCanvas::writePng(const std::string& path) const {
  cairo_surface_flush(surface_);
  if (cairo_surface_write_to_png(surface_, path.c_str()) != CAIRO_STATUS_SUCCESS)
    throw Error(what_ + ": cannot write " + path);
}

double tickStep(double range, int n) {
  if (!(range > 0)) return 1;
  const double raw = range / n, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

std::string tickLabel(double v) {
  if (std::abs(v) < 1e-12) v = 0;  // no "-0" or "1e-17" on an axis
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace loci::viz
