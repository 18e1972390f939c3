#pragma once
// io-internal: one way to turn a cairo drawing into the bytes of an SVG or PNG file, shared by
// the run figures and the bench chart, so that both get the same font settings and the same
// byte-stable SVG.

#include <cairo.h>

#include <functional>
#include <string>
#include <string_view>

namespace forage::io::detail {

/// Draws draw(cr) on a width x height px canvas and returns the file's bytes: SVG 1.1 in px
/// units, its cairo surface ids renumbered so that the same drawing is the same bytes whatever
/// was drawn before in the process; or PNG (RGB24). Fonts are unhinted, so SVG and PNG share one
/// layout. Throws std::runtime_error naming `what` when cairo fails.
std::string render_canvas(bool svg, int width, int height, const std::function<void(cairo_t*)>& draw,
                          std::string_view what);

}  // namespace forage::io::detail
