#include "forage/io/grid_reader.hpp"

#include <cairo.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "forage/io/scenario_loader.hpp"

namespace forage::io {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& field, const std::string& message,
                       int line = 0, int column = 0) {
  throw ScenarioError(file.string(), field, line, column, message);
}

[[noreturn]] void fail_at(const std::filesystem::path& file, const std::string& field, const YAML::Node& node,
                          const std::string& message) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) fail(file, field, message);
  fail(file, field, message, m.line + 1, m.column + 1);
}

std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void check_size(const std::filesystem::path& file, const std::string& field, std::int64_t w, std::int64_t h) {
  if (w <= 0 || h <= 0) fail(file, field, "the map must have at least one cell, got " + std::to_string(w) + " x " + std::to_string(h));
  if (w > kMaxGridSide || h > kMaxGridSide || w * h > kMaxGridCells) {
    fail(file, field,
         "too large: " + std::to_string(w) + " x " + std::to_string(h) + " cells, the limit is " +
             std::to_string(kMaxGridSide) + " a side and " + std::to_string(kMaxGridCells) + " cells");
  }
}

std::string read_bytes(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) fail(file, "", "no such file");
  if (std::filesystem::is_directory(file, ec)) fail(file, "", "is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "", "cannot open the file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) fail(file, "", "cannot read the file");
  return std::move(s).str();
}

// --- images -------------------------------------------------------------------------------

// An image as map_server sees it: per pixel the mean of the colour channels on 0..255 and
// whether it is opaque. Row 0 is the top.
struct Image {
  std::int32_t width = 0;
  std::int32_t height = 0;
  std::vector<std::uint8_t> value;
  std::vector<std::uint8_t> opaque;
};

// PGM (Netpbm): "P5" binary or "P2" plain; width, height, maxval (<= 65535) separated by
// whitespace, comments from '#' to the end of a line; then the pixels, two bytes each (most
// significant first) when maxval > 255. Values are scaled to 0..255 as an 8-bit reader would.
Image read_pgm(const std::filesystem::path& file, const std::string& bytes) {
  std::size_t pos = 0;
  auto skip_space = [&] {
    while (pos < bytes.size()) {
      if (bytes[pos] == '#') {
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(bytes[pos]))) {
        ++pos;
      } else {
        break;
      }
    }
  };
  auto integer = [&](const char* what) -> std::int64_t {
    skip_space();
    std::int64_t v = 0;
    const auto r = std::from_chars(bytes.data() + pos, bytes.data() + bytes.size(), v);
    if (r.ec != std::errc() || v < 0) fail(file, "header", std::string("expected the ") + what + " as a number");
    pos = static_cast<std::size_t>(r.ptr - bytes.data());
    return v;
  };
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    fail(file, "header", "not a PGM image: it must start with P5 (binary) or P2 (plain)");
  }
  const bool plain = bytes[1] == '2';
  pos = 2;
  const std::int64_t w = integer("width");
  const std::int64_t h = integer("height");
  const std::int64_t maxval = integer("maxval");
  check_size(file, "header", w, h);
  if (maxval < 1 || maxval > 65535) fail(file, "header", "maxval must be 1 to 65535, got " + std::to_string(maxval));
  Image img{static_cast<std::int32_t>(w), static_cast<std::int32_t>(h), {}, {}};
  const std::size_t n = static_cast<std::size_t>(w * h);
  img.value.resize(n);
  img.opaque.assign(n, 1);
  auto scale = [maxval](std::int64_t v) {
    return static_cast<std::uint8_t>(maxval == 255 ? v : std::lround(double(v) * 255.0 / double(maxval)));
  };
  if (plain) {
    for (std::size_t k = 0; k < n; ++k) {
      skip_space();
      if (pos >= bytes.size()) fail(file, "pixels", "truncated: " + std::to_string(k) + " of " + std::to_string(n) + " pixels");
      const std::int64_t v = integer("pixel");
      if (v > maxval) fail(file, "pixels", "pixel " + std::to_string(k) + " is " + std::to_string(v) + ", above maxval");
      img.value[k] = scale(v);
    }
    return img;
  }
  // Exactly one whitespace character ends the header of a binary PGM.
  if (pos >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[pos]))) {
    fail(file, "header", "expected one whitespace character after maxval");
  }
  ++pos;
  const std::size_t depth = maxval > 255 ? 2 : 1;
  if (bytes.size() - pos < n * depth) {
    fail(file, "pixels",
         "truncated: " + std::to_string(w) + " x " + std::to_string(h) + " pixels need " + std::to_string(n * depth) +
             " bytes, the file has " + std::to_string(bytes.size() - pos));
  }
  for (std::size_t k = 0; k < n; ++k) {
    std::int64_t v = static_cast<std::uint8_t>(bytes[pos + k * depth]);
    if (depth == 2) v = v * 256 + static_cast<std::uint8_t>(bytes[pos + k * depth + 1]);
    if (v > maxval) fail(file, "pixels", "pixel " + std::to_string(k) + " is " + std::to_string(v) + ", above maxval");
    img.value[k] = scale(v);
  }
  return img;
}

Image read_png(const std::filesystem::path& file) {
  // cairo reports a file that is no PNG at all as "out of memory": look at the signature first.
  const std::string head = read_bytes(file).substr(0, 8);
  if (head != std::string("\x89PNG\r\n\x1a\n", 8)) fail(file, "", "not a PNG image: the file lacks the PNG signature");
  cairo_surface_t* s = cairo_image_surface_create_from_png(file.c_str());
  const cairo_status_t status = cairo_surface_status(s);
  if (status != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    fail(file, "", std::string("cannot read the PNG image: ") + cairo_status_to_string(status));
  }
  const std::int64_t w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const cairo_format_t format = cairo_image_surface_get_format(s);
  try {
    check_size(file, "", w, h);
  } catch (...) {
    cairo_surface_destroy(s);
    throw;
  }
  Image img{static_cast<std::int32_t>(w), static_cast<std::int32_t>(h), {}, {}};
  img.value.resize(static_cast<std::size_t>(w * h));
  img.opaque.resize(img.value.size());
  cairo_surface_flush(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (std::int64_t y = 0; y < h; ++y) {
    const unsigned char* line = data + y * stride;
    for (std::int64_t x = 0; x < w; ++x) {
      const std::size_t k = static_cast<std::size_t>(y * w + x);
      if (format == CAIRO_FORMAT_A8) {
        img.value[k] = 0;
        img.opaque[k] = line[x] == 255;
        continue;
      }
      const std::uint32_t p = reinterpret_cast<const std::uint32_t*>(line)[x];
      const std::uint32_t a = format == CAIRO_FORMAT_ARGB32 ? p >> 24 : 255;
      std::uint32_t r = (p >> 16) & 0xFF, g = (p >> 8) & 0xFF, b = p & 0xFF;
      if (a > 0 && a < 255) {  // cairo premultiplies; map_server reads the stored colour
        r = (r * 255 + a / 2) / a;
        g = (g * 255 + a / 2) / a;
        b = (b * 255 + a / 2) / a;
      }
      img.value[k] = static_cast<std::uint8_t>((r + g + b) / 3);  // map_server's integer mean
      img.opaque[k] = a == 255;
    }
  }
  cairo_surface_destroy(s);
  return img;
}

// --- map_server YAML --------------------------------------------------------------------------

enum class Mode { Trinary, Scale, Raw };

double yaml_number(const std::filesystem::path& file, const YAML::Node& m, const std::string& key) {
  const YAML::Node n = m[key];
  if (!n) fail_at(file, key, m, "required key is missing");
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail_at(file, key, n, "must be a number");
  if (!std::isfinite(v)) fail_at(file, key, n, "must be a finite number, got " + n.Scalar());
  return v;
}

Grid read_map_server(const std::filesystem::path& file, const GridReadOptions& options) {
  if (options.resolution || options.origin) {
    fail(file, "", "resolution and origin of a map_server map come from its YAML, not from the scenario");
  }
  const std::string text = read_bytes(file);
  YAML::Node m;
  try {
    m = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(file, "", "invalid yaml: " + e.msg, e.mark.is_null() ? 0 : e.mark.line + 1, e.mark.is_null() ? 0 : e.mark.column + 1);
  }
  if (!m.IsMap()) fail(file, "", "must be a map_server map (image, resolution, origin, ...)");
  static const char* kKeys[] = {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"};
  for (auto it = m.begin(); it != m.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "";
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
      fail_at(file, key, it->first,
              "unknown key (known: image, resolution, origin, negate, occupied_thresh, free_thresh, mode)");
    }
  }
  const YAML::Node image = m["image"];
  if (!image) fail_at(file, "image", m, "required key is missing");
  if (!image.IsScalar() || image.Scalar().empty()) fail_at(file, "image", image, "must be a file name");
  const double resolution = yaml_number(file, m, "resolution");
  if (!(resolution > 0.0) || resolution > kMaxCoordinate) {
    fail_at(file, "resolution", m["resolution"], "must be > 0 and <= 1e6 m per pixel, got " + num(resolution));
  }
  const YAML::Node origin = m["origin"];
  if (!origin) fail_at(file, "origin", m, "required key is missing");
  if (!origin.IsSequence() || origin.size() != 3) fail_at(file, "origin", origin, "must be [x, y, yaw]");
  double o[3];
  for (std::size_t k = 0; k < 3; ++k) {
    if (!origin[k].IsScalar() || !YAML::convert<double>::decode(origin[k], o[k]) || !std::isfinite(o[k])) {
      fail_at(file, "origin[" + std::to_string(k) + "]", origin[k], "must be a finite number");
    }
  }
  if (o[2] != 0.0) {
    fail_at(file, "origin[2]", origin[2], "a rotated map (yaw " + num(o[2]) + ") is not supported: yaw must be 0");
  }
  bool negate = false;
  if (const YAML::Node n = m["negate"]) {
    int i = 0;
    if (n.IsScalar() && YAML::convert<int>::decode(n, i) && (i == 0 || i == 1)) {
      negate = i == 1;
    } else if (!(n.IsScalar() && YAML::convert<bool>::decode(n, negate))) {
      fail_at(file, "negate", n, "must be 0 or 1");
    }
  } else {
    fail_at(file, "negate", m, "required key is missing");
  }
  const double occupied = yaml_number(file, m, "occupied_thresh");
  const double free = yaml_number(file, m, "free_thresh");
  if (occupied < 0.0 || occupied > 1.0) fail_at(file, "occupied_thresh", m["occupied_thresh"], "must be in [0, 1], got " + num(occupied));
  if (free < 0.0 || free > 1.0) fail_at(file, "free_thresh", m["free_thresh"], "must be in [0, 1], got " + num(free));
  if (free > occupied) fail_at(file, "free_thresh", m["free_thresh"], "must be <= occupied_thresh (" + num(occupied) + ")");
  Mode mode = Mode::Trinary;
  if (const YAML::Node n = m["mode"]) {
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    if (s == "trinary") mode = Mode::Trinary;
    else if (s == "scale") mode = Mode::Scale;
    else if (s == "raw") mode = Mode::Raw;
    else fail_at(file, "mode", n, "must be trinary, scale or raw, got '" + s + "'");
  }

  std::filesystem::path image_path = image.Scalar();
  if (image_path.is_relative()) image_path = file.parent_path() / image_path;
  const std::string ext = image_path.extension().string();
  Image img;
  if (ext == ".png" || ext == ".PNG") {
    if (!std::filesystem::exists(image_path)) fail(image_path, "", "no such file (the image of " + file.string() + ")");
    img = read_png(image_path);
  } else if (ext == ".pgm" || ext == ".PGM") {
    img = read_pgm(image_path, read_bytes(image_path));
  } else {
    fail_at(file, "image", image, "must be a .pgm or .png image, got '" + image.Scalar() + "'");
  }

  std::vector<CellState> cells(img.value.size());
  for (std::int32_t row = 0; row < img.height; ++row) {
    const std::int32_t j = img.height - 1 - row;  // the first row is the top of the map
    for (std::int32_t i = 0; i < img.width; ++i) {
      const std::size_t k = static_cast<std::size_t>(row) * img.width + i;
      const double v = negate ? 255.0 - img.value[k] : img.value[k];
      CellState c = CellState::Unknown;
      if (mode == Mode::Raw) {
        // The value is the occupancy in percent; above 100 (255 is -1) unknown.
        const double percent = v;
        if (percent <= 100.0) {
          const double p = percent / 100.0;
          c = p > occupied ? CellState::Occupied : p < free ? CellState::Free : CellState::Unknown;
        }
      } else {
        const double p = (255.0 - v) / 255.0;
        c = p > occupied ? CellState::Occupied : p < free ? CellState::Free : CellState::Unknown;
        // scale gives partial occupancy between the thresholds; forage has none and keeps them
        // unknown. A transparent pixel is unknown in scale mode, whatever its colour (Nav2).
        if (mode == Mode::Scale && !img.opaque[k]) c = CellState::Unknown;
      }
      cells[static_cast<std::size_t>(j) * img.width + i] = c;
    }
  }
  return Grid{make_grid_data(img.width, img.height, resolution, std::move(cells), options.unknown_occupied, file.string()),
              {o[0], o[1]}};
}

// --- MovingAI -----------------------------------------------------------------------------------

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

Grid read_movingai_map(const std::filesystem::path& file, const GridReadOptions& options) {
  const std::vector<std::string> lines = lines_of(read_bytes(file));
  std::int64_t w = -1, h = -1;
  std::size_t k = 0;
  for (; k < lines.size(); ++k) {
    std::istringstream in(lines[k]);
    std::string key;
    in >> key;
    const int line = static_cast<int>(k) + 1;
    if (key == "map") break;
    if (key == "type") continue;
    if (key == "height" || key == "width") {
      std::int64_t v = -1;
      if (!(in >> v)) fail(file, key, "must be a whole number", line);
      (key == "height" ? h : w) = v;
    } else if (!key.empty()) {
      fail(file, key, "unknown header line (known: type, height, width, map)", line);
    }
  }
  if (k == lines.size()) fail(file, "map", "no 'map' line: the header must end with it");
  if (w < 0) fail(file, "width", "required line is missing");
  if (h < 0) fail(file, "height", "required line is missing");
  check_size(file, "height", w, h);
  if (lines.size() - k - 1 < static_cast<std::size_t>(h)) {
    fail(file, "map", "truncated: height " + std::to_string(h) + " but " + std::to_string(lines.size() - k - 1) + " rows");
  }
  std::vector<CellState> cells(static_cast<std::size_t>(w * h));
  for (std::int64_t y = 0; y < h; ++y) {
    const std::string& row = lines[k + 1 + static_cast<std::size_t>(y)];
    const int line = static_cast<int>(k + 2 + y);
    if (static_cast<std::int64_t>(row.size()) != w) {
      fail(file, "map", "row " + std::to_string(y) + " has " + std::to_string(row.size()) + " cells, width is " + std::to_string(w), line);
    }
    const std::int64_t j = h - 1 - y;  // the first row is the top
    for (std::int64_t x = 0; x < w; ++x) {
      const char c = row[static_cast<std::size_t>(x)];
      CellState s = CellState::Free;
      if (c == '@' || c == 'O' || c == 'T' || c == 'W') s = CellState::Occupied;
      else if (c != '.' && c != 'G' && c != 'S') {
        fail(file, "map", std::string("unknown terrain '") + c + "' in row " + std::to_string(y) + ", column " + std::to_string(x), line, static_cast<int>(x) + 1);
      }
      cells[static_cast<std::size_t>(j * w + x)] = s;
    }
  }
  const double resolution = options.resolution.value_or(1.0);
  return Grid{make_grid_data(static_cast<std::int32_t>(w), static_cast<std::int32_t>(h), resolution, std::move(cells),
                             options.unknown_occupied, file.string()),
              options.origin.value_or(Vec2{})};
}

}  // namespace

Grid read_grid_file(const std::filesystem::path& path, const GridReadOptions& options) {
  const std::string ext = path.extension().string();
  if (options.resolution && !(*options.resolution > 0.0 && *options.resolution <= kMaxCoordinate)) {
    fail(path, "resolution", "must be > 0 and <= 1e6 m, got " + num(*options.resolution));
  }
  if (ext == ".yaml" || ext == ".yml") return read_map_server(path, options);
  if (ext == ".map") return read_movingai_map(path, options);
  fail(path, "", "unknown grid format: expected a map_server .yaml or a MovingAI .map");
}

std::vector<ScenTask> read_movingai_scen(const std::filesystem::path& path) {
  const std::vector<std::string> lines = lines_of(read_bytes(path));
  if (lines.empty() || lines[0].rfind("version", 0) != 0) fail(path, "version", "the first line must be 'version 1'", 1);
  std::vector<ScenTask> tasks;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    if (lines[k].empty()) continue;
    std::vector<std::string> f;
    std::string cell;
    std::istringstream in(lines[k]);
    while (std::getline(in, cell, '\t')) f.push_back(cell);
    const int line = static_cast<int>(k) + 1;
    if (f.size() != 9) fail(path, "task", "expected 9 tab-separated fields, got " + std::to_string(f.size()), line);
    auto integer = [&](std::size_t i, const char* what) {
      std::int64_t v = 0;
      const auto r = std::from_chars(f[i].data(), f[i].data() + f[i].size(), v);
      if (r.ec != std::errc() || r.ptr != f[i].data() + f[i].size() || v < 0 || v > kMaxGridSide) {
        fail(path, what, "must be a whole number 0 to " + std::to_string(kMaxGridSide) + ", got '" + f[i] + "'", line);
      }
      return static_cast<std::int32_t>(v);
    };
    ScenTask t;
    t.bucket = integer(0, "bucket");
    t.map = f[1];
    t.map_width = integer(2, "map width");
    t.map_height = integer(3, "map height");
    t.start = {integer(4, "start x"), integer(5, "start y")};
    t.goal = {integer(6, "goal x"), integer(7, "goal y")};
    double opt = 0.0;
    const auto r = std::from_chars(f[8].data(), f[8].data() + f[8].size(), opt);
    if (r.ec != std::errc() || !std::isfinite(opt) || opt < 0.0) fail(path, "optimal length", "must be a number >= 0, got '" + f[8] + "'", line);
    t.optimal_length = opt;
    for (const Cell c : {t.start, t.goal}) {
      if (c.x >= t.map_width || c.y >= t.map_height) fail(path, "task", "a cell lies outside the map's " + f[2] + " x " + f[3], line);
    }
    tasks.push_back(t);
  }
  return tasks;
}

}  // namespace forage::io
