#include "figures/cairo_canvas.hpp"

#include <cairo-svg.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <stdexcept>
#include <vector>

namespace forage::io::detail {

namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
struct FontOptionsDeleter {
  void operator()(cairo_font_options_t* o) const { cairo_font_options_destroy(o); }
};

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, std::string_view what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot draw the " + std::string(what) + ": " + cairo_status_to_string(status));
  }
}

/// cairo names the SVG's page group and its images after process-wide counters ("surface1076",
/// "image7"), which count what other figures drew before, on any thread: the ids of each kind
/// are renumbered in order of appearance.
void stable_ids(std::string& svg, std::string_view kind) {
  std::vector<std::string> seen;
  std::string out;
  out.reserve(svg.size());
  std::size_t from = 0;
  for (std::size_t at; (at = svg.find(kind, from)) != std::string::npos;) {
    std::size_t end = at + kind.size();
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    out.append(svg, from, end - from);
    if (end > at + kind.size() && at > 0 && (svg[at - 1] == '"' || svg[at - 1] == '#')) {
      const std::string number = svg.substr(at + kind.size(), end - at - kind.size());
      auto it = std::find(seen.begin(), seen.end(), number);
      if (it == seen.end()) it = seen.insert(seen.end(), number);
      out.resize(out.size() - number.size());
      out += std::to_string(it - seen.begin() + 1);
    }
    from = end;
  }
  out.append(svg, from, std::string::npos);
  svg = std::move(out);
}

}  // namespace

std::string render_canvas(bool svg, int width, int height, const std::function<void(cairo_t*)>& draw,
                          std::string_view what) {
  std::string bytes;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      svg ? cairo_svg_surface_create_for_stream(append_bytes, &bytes, width, height)
          : cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  check(cairo_surface_status(surface.get()), what);
  if (svg) {
    cairo_svg_surface_restrict_to_version(surface.get(), CAIRO_SVG_VERSION_1_1);
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
  }
  {
    std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
    // Unhinted outlines and metrics: the same layout in the SVG and the PNG, at any width.
    std::unique_ptr<cairo_font_options_t, FontOptionsDeleter> fo(cairo_font_options_create());
    cairo_font_options_set_hint_style(fo.get(), CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo.get(), CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_antialias(fo.get(), CAIRO_ANTIALIAS_GRAY);
    cairo_set_font_options(cr.get(), fo.get());
    draw(cr.get());
    check(cairo_status(cr.get()), what);
  }
  if (!svg) {
    cairo_surface_flush(surface.get());
    check(cairo_surface_write_to_png_stream(surface.get(), append_bytes, &bytes), what);
  }
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), what);
  if (svg) {
    stable_ids(bytes, "surface");
    stable_ids(bytes, "image");
  }
  return bytes;
}

}  // namespace forage::io::detail
