#include "figures/grid_image.hpp"

#include <cmath>
#include <cstdint>

namespace forage::io::detail {

namespace {

// Premultiplied ARGB, as cairo's ARGB32 stores it.
std::uint32_t argb(std::uint32_t rgb, double alpha) {
  auto ch = [alpha](std::uint32_t v) { return static_cast<std::uint32_t>(std::lround(v * alpha)); };
  return (static_cast<std::uint32_t>(std::lround(alpha * 255.0)) << 24) | (ch((rgb >> 16) & 0xFF) << 16) |
         (ch((rgb >> 8) & 0xFF) << 8) | ch(rgb & 0xFF);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

cairo_surface_t* occupancy_surface(const GridData& d, double alpha) {
  cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, d.width, d.height);
  if (cairo_surface_status(image) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(image);
    return nullptr;
  }
  cairo_surface_flush(image);
  unsigned char* pixels = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  const std::uint32_t blocked = argb(0x4d4d4d, alpha);  // the figures' kObstacle
  const std::uint32_t unknown = argb(0xc8c8c8, alpha);
  for (std::int32_t row = 0; row < d.height; ++row) {
    auto* line = reinterpret_cast<std::uint32_t*>(pixels + static_cast<std::ptrdiff_t>(row) * stride);
    const std::int32_t j = d.height - 1 - row;
    for (std::int32_t i = 0; i < d.width; ++i) {
      const std::size_t k = d.index(i, j);
      line[i] = d.state[k] == CellState::Occupied ? blocked : d.state[k] == CellState::Unknown ? unknown : 0u;
    }
  }
  cairo_surface_mark_dirty(image);
  return image;
}

std::string occupancy_png(const GridData& d) {
  cairo_surface_t* image = occupancy_surface(d);
  if (image == nullptr) return {};
  std::string out;
  if (cairo_surface_write_to_png_stream(image, append, &out) != CAIRO_STATUS_SUCCESS) out.clear();
  cairo_surface_destroy(image);
  return out;
}

std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t(std::uint8_t(bytes[i])) << 16) | (std::uint32_t(std::uint8_t(bytes[i + 1])) << 8) |
                            std::uint8_t(bytes[i + 2]);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += kDigits[(v >> 6) & 63];
    out += kDigits[v & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace forage::io::detail
