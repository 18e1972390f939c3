#pragma once
// io-internal: an occupancy grid as a cairo image, for the figures and the viewer: occupied
// cells dark grey (the obstacle colour), unknown ones light grey (obstacles or not, as the scenario
// says), free ones transparent;
// the image's first row is the grid's top row.

#include <cairo.h>

#include <string>

#include "forage/geometry/grid.hpp"

namespace forage::io::detail {

/// A new ARGB32 surface of width x height px (the caller destroys it), or nullptr when cairo
/// cannot make one. alpha scales every pixel's opacity.
cairo_surface_t* occupancy_surface(const GridData& grid, double alpha = 1.0);

/// The occupancy image as PNG bytes ("" when cairo fails).
std::string occupancy_png(const GridData& grid);

/// RFC 4648 base64 of bytes.
std::string base64(const std::string& bytes);

}  // namespace forage::io::detail
