// Grid files as map_server and MovingAI read them: every pixel of the Nav2 depot and warehouse
// against map_server's rule applied to the raw bytes, their placement in the world, and one
// clear line for each kind of bad input.

#include "forage/io/grid_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <string_view>

#include "forage/geometry/shapes.hpp"
#include "forage/io/scenario_loader.hpp"
#include "forage/io/scenario_writer.hpp"
#include "test_support.hpp"

namespace forage::io {
namespace {

using test::shared_data;

struct RawPgm {
  int width = 0, height = 0;
  std::string pixels;  // row 0 = the first row of the file
};

// An independent, minimal reading of the Nav2 files (P5, maxval 255, at most one comment line).
RawPgm raw_pgm(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string magic;
  in >> magic >> std::ws;
  if (in.peek() == '#') {
    std::string comment;
    std::getline(in, comment);
  }
  RawPgm r;
  int maxval = 0;
  in >> r.width >> r.height >> maxval;
  in.get();
  r.pixels.resize(static_cast<std::size_t>(r.width) * r.height);
  in.read(r.pixels.data(), static_cast<std::streamsize>(r.pixels.size()));
  return r;
}

CellState map_server_state(unsigned char v, double occupied, double free) {
  const double p = (255.0 - v) / 255.0;
  return p > occupied ? CellState::Occupied : p < free ? CellState::Free : CellState::Unknown;
}

// The cell of the grid that holds world point q.
CellState state_at(const Grid& g, Vec2 q) {
  const auto i = static_cast<std::int32_t>(std::floor((q.x - g.origin.x) / g.data->resolution));
  const auto j = static_cast<std::int32_t>(std::floor((q.y - g.origin.y) / g.data->resolution));
  return g.data->state[g.data->index(i, j)];
}

void check_map_server(const std::string& name, Vec2 origin, double resolution, double occupied, double free) {
  const Grid g = read_grid_file(shared_data() / "maps" / (name + ".yaml"));
  const RawPgm raw = raw_pgm(shared_data() / "maps" / (name + ".pgm"));
  ASSERT_EQ(g.data->width, raw.width);
  ASSERT_EQ(g.data->height, raw.height);
  EXPECT_EQ(g.origin, origin);
  EXPECT_EQ(g.data->resolution, resolution);
  int occupied_pixels = 0;
  for (int row = 0; row < raw.height; ++row) {
    for (int col = 0; col < raw.width; ++col) {
      const auto v = static_cast<unsigned char>(raw.pixels[static_cast<std::size_t>(row) * raw.width + col]);
      // map_server: the first row is the top (largest y); origin is the lower-left pixel's corner,
      // so pixel (col, row) covers x from origin.x + col * res, y from origin.y + (H - 1 - row) * res.
      const Vec2 centre{origin.x + (col + 0.5) * resolution, origin.y + (raw.height - 1 - row + 0.5) * resolution};
      const CellState expected = map_server_state(v, occupied, free);
      ASSERT_EQ(state_at(g, centre), expected) << name << " pixel col " << col << " row " << row;
      occupied_pixels += expected == CellState::Occupied;
    }
  }
  EXPECT_GT(occupied_pixels, 1000);
  // The top-left pixel is at the top-left of the map's box.
  const Aabb box = bounding_box(g);
  EXPECT_EQ(box.min, origin);
  EXPECT_NEAR(box.max.x, origin.x + raw.width * resolution, 1e-9);
  EXPECT_NEAR(box.max.y, origin.y + raw.height * resolution, 1e-9);
}

TEST(GridReader, DepotPixelsAreWhereMapServerPutsThem) {
  check_map_server("depot", {0.0, 0.0}, 0.05, 0.65, 0.25);
}

TEST(GridReader, WarehousePixelsAreWhereMapServerPutsThem) {
  check_map_server("warehouse", {-15.1, -25.0}, 0.03, 0.65, 0.1);
}

TEST(GridReader, DepotKnownPixel) {
  // The first black pixel of depot.pgm in file order is on its top wall: row 0 is y = 15.35 m
  // down to 15.30 m. Found here from the raw bytes, then looked up in the world.
  const RawPgm raw = raw_pgm(shared_data() / "maps" / "depot.pgm");
  const std::size_t k = raw.pixels.find('\0');
  ASSERT_NE(k, std::string::npos);
  const int row = static_cast<int>(k) / raw.width, col = static_cast<int>(k) % raw.width;
  const Grid g = read_grid_file(shared_data() / "maps" / "depot.yaml");
  const Vec2 centre{(col + 0.5) * 0.05, (307 - 1 - row + 0.5) * 0.05};
  EXPECT_LT(signed_distance(g, centre), 0.0);
  EXPECT_GT(centre.y, 13.0) << "a pixel of the first rows is near the top of the map";
}

TEST(GridReader, MovingAiMapRowsFromTheTop) {
  const Grid g = read_grid_file(shared_data() / "movingai" / "random-32-32-20.map", {.resolution = 0.5, .origin = Vec2{1, 2}});
  EXPECT_EQ(g.data->width, 32);
  EXPECT_EQ(g.data->height, 32);
  EXPECT_EQ(g.origin, (Vec2{1, 2}));
  EXPECT_EQ(g.data->resolution, 0.5);
  std::ifstream in(shared_data() / "movingai" / "random-32-32-20.map");
  std::string line;
  for (int k = 0; k < 4; ++k) std::getline(in, line);
  for (int y = 0; y < 32; ++y) {
    std::getline(in, line);
    for (int x = 0; x < 32; ++x) {
      EXPECT_EQ(g.data->is_blocked(x, 31 - y), std::string_view("@OTW").find(line[static_cast<std::size_t>(x)]) != std::string_view::npos) << x << "," << y;
    }
  }
}

// --- bad input: one line naming the file and the field ------------------------------------------

class BadGrid : public ::testing::Test {
 protected:
  test::TempDir dir{"grid-reader"};
  std::filesystem::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  std::string error_of(const std::filesystem::path& p, const GridReadOptions& o = {}) {
    try {
      read_grid_file(p, o);
      return "accepted";
    } catch (const ScenarioError& e) {
      std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      const std::string prefix = dir.string() + "/";
      if (m.rfind(prefix, 0) == 0) m = m.substr(prefix.size());
      return m;
    }
  }
  std::string yaml(const std::string& image, const std::string& resolution = "0.05",
                   const std::string& origin = "[0, 0, 0]") {
    return "image: " + image + "\nresolution: " + resolution + "\norigin: " + origin +
           "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n";
  }
};

TEST_F(BadGrid, MissingFiles) {
  EXPECT_EQ(error_of(dir / "none.yaml"), "none.yaml: no such file");
  const auto y = write("m.yaml", yaml("gone.pgm"));
  EXPECT_EQ(error_of(y), "gone.pgm: no such file");
}

TEST_F(BadGrid, BadHeaderAndTruncatedImage) {
  EXPECT_EQ(error_of(write("a.yaml", yaml("a.pgm")), {}), "a.pgm: no such file");
  write("a.pgm", "P6\n2 2\n255\n");
  EXPECT_EQ(error_of(dir / "a.yaml"), "a.pgm: header: not a PGM image: it must start with P5 (binary) or P2 (plain)");
  write("a.pgm", std::string("P5\n4 4\n255\n") + std::string(10, '\xfe'));
  EXPECT_EQ(error_of(dir / "a.yaml"), "a.pgm: pixels: truncated: 4 x 4 pixels need 16 bytes, the file has 10");
  write("a.pgm", "P5\n100000 100000\n255\n");
  EXPECT_EQ(error_of(dir / "a.yaml"),
            "a.pgm: header: too large: 100000 x 100000 cells, the limit is 16384 a side and 67108864 cells");
  write("a.pgm", "P2\n2 1\n65535\n0 70000\n");
  EXPECT_EQ(error_of(dir / "a.yaml"), "a.pgm: pixels: pixel 1 is 70000, above maxval");
}

TEST_F(BadGrid, BadYamlFields) {
  write("ok.pgm", "P2\n2 1\n255\n0 254\n");
  EXPECT_EQ(error_of(write("n.yaml", yaml("ok.pgm", ".nan"))), "n.yaml:2:13: resolution: must be a finite number, got .nan");
  EXPECT_EQ(error_of(write("z.yaml", yaml("ok.pgm", "0"))), "z.yaml:2:13: resolution: must be > 0 and <= 1e6 m per pixel, got 0");
  EXPECT_EQ(error_of(write("r.yaml", yaml("ok.pgm", "0.05", "[0, 0, 0.5]"))),
            "r.yaml:3:16: origin[2]: a rotated map (yaw 0.5) is not supported: yaw must be 0");
  EXPECT_EQ(error_of(write("x.yaml", yaml("ok.bmp"))), "x.yaml:1:8: image: must be a .pgm or .png image, got 'ok.bmp'");
  EXPECT_EQ(error_of(write("k.yaml", yaml("ok.pgm") + "colour: 1\n")),
            "k.yaml:7:1: colour: unknown key (known: image, resolution, origin, negate, occupied_thresh, free_thresh, mode)");
  EXPECT_EQ(error_of(write("o.yaml", yaml("ok.pgm")), {.resolution = 2.0}),
            "o.yaml: resolution and origin of a map_server map come from its YAML, not from the scenario");
}

TEST_F(BadGrid, PlainPgmAndModes) {
  // 3 x 1: black, mid grey (p = 0.5: unknown), white.
  write("t.pgm", "P2\n# a comment\n3 1\n255\n0 127 255\n");
  const Grid g = read_grid_file(write("t.yaml", yaml("t.pgm")), {.unknown_occupied = false});
  EXPECT_EQ(g.data->state[0], CellState::Occupied);
  EXPECT_EQ(g.data->state[1], CellState::Unknown);
  EXPECT_EQ(g.data->state[2], CellState::Free);
  EXPECT_FALSE(g.data->is_blocked(1, 0));
  // negate: p = v / 255, so white is occupied and black free.
  std::string negated = yaml("t.pgm");
  negated.replace(negated.find("negate: 0"), 9, "negate: 1");
  const Grid n = read_grid_file(write("n.yaml", negated));
  EXPECT_EQ(n.data->state[0], CellState::Free);
  EXPECT_EQ(n.data->state[2], CellState::Occupied);
  // raw: the value is the occupancy in percent, above 100 unknown.
  write("raw.pgm", "P2\n3 1\n255\n0 100 255\n");
  const Grid r = read_grid_file(write("raw.yaml", yaml("raw.pgm") + "mode: raw\n"));
  EXPECT_EQ(r.data->state[0], CellState::Free);
  EXPECT_EQ(r.data->state[1], CellState::Occupied);
  EXPECT_EQ(r.data->state[2], CellState::Unknown);
}

TEST_F(BadGrid, MovingAiErrors) {
  EXPECT_EQ(error_of(write("a.map", "type octile\nheight 2\nwidth 2\nmap\n..\n.")), "a.map:6: map: row 1 has 1 cells, width is 2");
  EXPECT_EQ(error_of(write("b.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n")), "b.map: map: truncated: height 3 but 2 rows");
  EXPECT_EQ(error_of(write("c.map", "type octile\nheight 1\nwidth 2\nmap\n.x\n")),
            "c.map:5:2: map: unknown terrain 'x' in row 0, column 1");
  EXPECT_EQ(error_of(write("d.map", "type octile\nheight 1\nwidth 2\nmap\n..\n"), {.resolution = std::nan("")}),
            "d.map: resolution: must be > 0 and <= 1e6 m, got nan");
}

TEST_F(BadGrid, ScenarioNamesTheFileKey) {
  write("g.map", "type octile\nheight 2\nwidth 2\nmap\n..\n.Q\n");
  const std::string text = "name: a\nobstacles:\n  - {type: grid, file: g.map}\nrobots: [{name: r, start: [0.5, 1.5], goal: [1.5, 1.5]}]\n";
  try {
    parse_scenario(text, (dir / "s.yaml").string());
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("s.yaml:3:24: obstacles[0].file: "), std::string::npos) << m;
    EXPECT_NE(m.find("g.map:6:2: map: unknown terrain 'Q'"), std::string::npos) << m;
  }
}

TEST_F(BadGrid, ScenarioWithoutBoundsTakesTheGridsExtent) {
  write("g.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.@.\n");
  const Scenario s = parse_scenario(
      "name: a\nobstacles:\n  - {type: grid, file: g.map, resolution: 2, origin: [-1, 0]}\n"
      "robots: [{name: r, start: [0, 3], goal: [4, 3]}]\nrobot: {radius: 0.5}\n",
      (dir / "s.yaml").string());
  EXPECT_EQ(s.bounds.min, (Vec2{-1, 0}));
  EXPECT_EQ(s.bounds.max, (Vec2{5, 4}));
  // The blocked cell is column 1 of the bottom row: [1, 3] x [0, 2].
  EXPECT_NEAR(signed_distance(s.obstacles[0].shape, {2, 3}), 1.0, 1e-12);
  // A grid never moves.
  EXPECT_THROW(parse_scenario("name: a\nobstacles:\n  - {type: grid, file: g.map, velocity: [1, 0]}\n"
                              "robots: [{name: r, start: [0.5, 1.5], goal: [2.5, 1.5]}]\nrobot: {radius: 0.2}\n",
                              (dir / "s.yaml").string()),
               ScenarioError);
}

// A minimal PNG writer (stored deflate blocks, no compression), so the test needs no image
// library: 8-bit, colour type 0 (grey), 2 (RGB) or 6 (RGBA).
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}
std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}
std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}
std::string png(int w, int h, int colour_type, const std::vector<std::uint8_t>& samples) {
  const int channels = colour_type == 0 ? 1 : colour_type == 2 ? 3 : 4;
  std::string raw;
  for (int y = 0; y < h; ++y) {
    raw += '\0';  // filter: none
    for (int k = 0; k < w * channels; ++k) raw += static_cast<char>(samples[static_cast<std::size_t>(y * w * channels + k)]);
  }
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  std::string z = "\x78\x01";
  z += '\x01';  // one final stored block
  const auto n = static_cast<std::uint16_t>(raw.size());
  z += static_cast<char>(n & 0xFF);
  z += static_cast<char>(n >> 8);
  z += static_cast<char>(~n & 0xFF);
  z += static_cast<char>((~n >> 8) & 0xFF);
  z += raw + be32((b << 16) | a);
  const std::string ihdr = be32(static_cast<std::uint32_t>(w)) + be32(static_cast<std::uint32_t>(h)) + std::string{8, static_cast<char>(colour_type), 0, 0, 0};
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}

TEST_F(BadGrid, PngImagesAsMapServerReadsThem) {
  // Grey, 3 x 2: top row black, grey 127, white; bottom row white, white, black.
  std::ofstream(dir / "g.png", std::ios::binary) << png(3, 2, 0, {0, 127, 255, 255, 255, 0});
  const Grid g = read_grid_file(write("g.yaml", yaml("g.png")));
  ASSERT_EQ(g.data->width, 3);
  ASSERT_EQ(g.data->height, 2);
  // The first row of the image is the top row of the grid (row 1).
  EXPECT_EQ(g.data->state[g.data->index(0, 1)], CellState::Occupied);
  EXPECT_EQ(g.data->state[g.data->index(1, 1)], CellState::Unknown);
  EXPECT_EQ(g.data->state[g.data->index(2, 1)], CellState::Free);
  EXPECT_EQ(g.data->state[g.data->index(2, 0)], CellState::Occupied);
  // RGB: the mean of the channels, (0 + 0 + 255) / 3 = 85, p = 0.667 > 0.65: occupied.
  std::ofstream(dir / "c.png", std::ios::binary) << png(2, 1, 2, {0, 0, 255, 250, 250, 250});
  const Grid c = read_grid_file(write("c.yaml", yaml("c.png")));
  EXPECT_EQ(c.data->state[0], CellState::Occupied);
  EXPECT_EQ(c.data->state[1], CellState::Free);
  // RGBA in scale mode: a transparent white pixel is unknown; opaque white free.
  std::ofstream(dir / "a.png", std::ios::binary) << png(2, 1, 6, {255, 255, 255, 0, 255, 255, 255, 255});
  const Grid t = read_grid_file(write("a.yaml", yaml("a.png") + "mode: scale\n"));
  EXPECT_EQ(t.data->state[0], CellState::Unknown);
  EXPECT_EQ(t.data->state[1], CellState::Free);
  // Not a PNG.
  std::ofstream(dir / "bad.png", std::ios::binary) << "not an image";
  EXPECT_EQ(error_of(write("bad.yaml", yaml("bad.png"))), "bad.png: not a PNG image: the file lacks the PNG signature");
}

TEST(GridWriter, AScenarioWithAGridWritesAndReadsBack) {
  const auto dir = test::temp_dir("grid-writer");
  std::ofstream(dir / "g.map") << "type octile\nheight 2\nwidth 3\nmap\n...\n.@.\n";
  const Scenario s = parse_scenario(
      "name: a\nobstacles:\n  - {type: grid, file: g.map, resolution: 2, origin: [-1, 0], unknown: free}\n"
      "robots: [{name: r, start: [0, 3], goal: [4, 3]}]\nrobot: {radius: 0.5}\n",
      (dir / "s.yaml").string());
  const std::string text = scenario_yaml(s);
  EXPECT_NE(text.find("type: grid"), std::string::npos) << text;
  // Read back from elsewhere: the path written is the one the reader resolved.
  const Scenario back = parse_scenario(text, "/elsewhere/t.yaml");
  const auto& g = std::get<Grid>(back.obstacles[0].shape);
  EXPECT_EQ(g.origin, (Vec2{-1, 0}));
  EXPECT_EQ(g.data->resolution, 2.0);
  EXPECT_FALSE(g.data->unknown_occupied);
  EXPECT_EQ(g.data->blocked, std::get<Grid>(s.obstacles[0].shape).data->blocked);
  EXPECT_EQ(back.bounds.min, s.bounds.min);
  EXPECT_EQ(back.bounds.max, s.bounds.max);
}

}  // namespace
}  // namespace forage::io
