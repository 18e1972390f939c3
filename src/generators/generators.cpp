#include "forage/generators/generators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "forage/error.hpp"
#include "forage/metrics/optimal_path.hpp"
#include "forage/validation/validate.hpp"

namespace forage {

namespace {

constexpr int kMaxDraws = 50;

/// SplitMix64 (Steele, Lea & Flood 2014): a fresh, decorrelated seed per draw.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// std::uniform_*_distribution differ between standard libraries; mt19937_64's output does not.
class Random {
 public:
  explicit Random(std::uint64_t seed) : gen_(seed) {}
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(gen_() >> 11) * 0x1.0p-53;
  }
  /// Uniform in [0, n), n > 0; the modulo bias is below 2^-40 for our n.
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(gen_() % n); }

 private:
  std::mt19937_64 gen_;
};

double cm(double v) { return std::round(v * 100.0) / 100.0; }
Vec2 cm(Vec2 p) { return {cm(p.x), cm(p.y)}; }

void require_size(int size, int lo, int hi, std::string_view kind) {
  if (size < lo || size > hi) {
    throw InputError("size", std::string(kind) + " size must be in [" + std::to_string(lo) + ", " +
                                 std::to_string(hi) + "], got " + std::to_string(size));
  }
}

std::string scenario_name(std::string_view kind, std::uint64_t seed, int size, int default_size) {
  std::string name = std::string(kind) + "-" + std::to_string(seed);
  if (size != default_size) name += "-size" + std::to_string(size);
  return name;
}

Scenario base(std::string name, std::string description, Aabb bounds, Vec2 start, Vec2 goal) {
  Scenario s;
  s.name = std::move(name);
  s.description = std::move(description);
  s.bounds = bounds;
  s.goal = cm(goal);
  s.robots.push_back({.name = "r1", .start = cm(start), .yaw = std::nullopt, .goal = std::nullopt});
  return s;
}

bool acceptable(const Scenario& s) {
  try {
    validate(s);
  } catch (const InputError&) {
    return false;
  }
  return optimal_length(s, 0).has_value();
}

template <class Draw>
Scenario first_acceptable(std::uint64_t seed, std::string_view kind, Draw draw) {
  for (int attempt = 0; attempt < kMaxDraws; ++attempt) {
    Random rng(mix_seed(seed, static_cast<std::uint64_t>(attempt)));
    Scenario s = draw(rng);
    if (acceptable(s)) return s;
  }
  throw std::runtime_error(std::string(kind) + " generator: no solvable scenario in " + std::to_string(kMaxDraws) +
                           " draws for seed " + std::to_string(seed));
}

Obstacle wall(std::vector<Vec2> points) {
  for (Vec2& p : points) p = cm(p);
  return {Wall{std::move(points), 1.0}, {}};
}

}  // namespace

std::string_view to_string(GeneratorKind kind) {
  switch (kind) {
    case GeneratorKind::Forest: return "forest";
    case GeneratorKind::Traps: return "traps";
    case GeneratorKind::Maze: return "maze";
    case GeneratorKind::Rooms: return "rooms";
    case GeneratorKind::Swarm: return "swarm";
  }
  return "unknown";
}

std::optional<GeneratorKind> generator_from_string(std::string_view name) {
  for (GeneratorKind k : {GeneratorKind::Forest, GeneratorKind::Traps, GeneratorKind::Maze, GeneratorKind::Rooms,
                          GeneratorKind::Swarm}) {
    if (to_string(k) == name) return k;
  }
  return std::nullopt;
}

Scenario generate_forest(std::uint64_t seed, int size) {
  require_size(size, 1, 400, "forest");
  constexpr double kMinGap = 2.0;       // [m] between disc surfaces: twice the default body
  constexpr double kStartClear = 3.0;   // [m] from the start and goal to any disc surface
  const double side = std::round(std::max(40.0, 16.0 * std::sqrt(static_cast<double>(size))));
  const double h = 0.5 * side;
  const std::string description = "Generated: forage generate forest --seed " + std::to_string(seed) + " --size " +
                                  std::to_string(size) + ". Random discs of radius 1-4 m, at least " +
                                  "2 m apart, between a start at the bottom and a goal at the top.";
  return first_acceptable(seed, "forest", [&](Random& rng) {
    const Vec2 start{rng.uniform(-0.5 * h, 0.5 * h), -h + 5.0};
    const Vec2 goal{rng.uniform(-0.5 * h, 0.5 * h), h - 5.0};
    Scenario s = base(scenario_name("forest", seed, size, kDefaultForestSize), description,
                      {{-h, -h}, {h, h}}, start, goal);
    std::vector<Circle> discs;
    for (int tries = 0; tries < 200 * size && static_cast<int>(discs.size()) < size; ++tries) {
      const Circle c{cm(Vec2{rng.uniform(-h, h), rng.uniform(-h + 8.0, h - 8.0)}), cm(rng.uniform(1.0, 4.0))};
      bool ok = distance(c.center, *s.goal) >= c.radius + kStartClear &&
                distance(c.center, s.robots[0].start) >= c.radius + kStartClear;
      for (const Circle& d : discs) ok = ok && distance(c.center, d.center) >= c.radius + d.radius + kMinGap;
      if (ok) discs.push_back(c);
    }
    for (const Circle& c : discs) s.obstacles.push_back({c, {}});
    return s;
  });
}

Scenario generate_traps(std::uint64_t seed, int size) {
  require_size(size, 1, 20, "traps");
  constexpr double kBand = 50.0;  // [m] along the way per pocket
  const double half_width = 50.0;
  const double height = 40.0 + kBand * size;
  const double h = 0.5 * height;
  const std::string description = "Generated: forage generate traps --seed " + std::to_string(seed) + " --size " +
                                  std::to_string(size) + ". L-, U- and comb-shaped pockets of walls across " +
                                  "the straight line from start to goal, each open towards the robot.";
  return first_acceptable(seed, "traps", [&](Random& rng) {
    const Vec2 start{rng.uniform(-10.0, 10.0), -h + 5.0};
    const Vec2 goal{rng.uniform(-10.0, 10.0), h - 5.0};
    Scenario s = base(scenario_name("traps", seed, size, kDefaultTrapsSize), description,
                      {{-half_width, -h}, {half_width, h}}, start, goal);
    const Vec2 a = s.robots[0].start;
    const Vec2 b = *s.goal;
    for (int k = 0; k < size; ++k) {
      const double depth = rng.uniform(10.0, 25.0);
      const double width = rng.uniform(15.0, 40.0);
      const double centre_y = -h + 20.0 + kBand * (k + 0.5);
      const double back = centre_y + 0.5 * depth;   // the closed side, away from the robot
      const double mouth = back - depth;             // the open side, facing it
      // Where the straight line crosses the pocket's middle; the pocket straddles it.
      const double line_x = a.x + (b.x - a.x) * ((centre_y - a.y) / (b.y - a.y));
      const double cx = std::clamp(line_x + rng.uniform(-0.25 * width, 0.25 * width), -half_width + 10.0 + 0.5 * width,
                                   half_width - 10.0 - 0.5 * width);
      const double x0 = cx - 0.5 * width;
      const double x1 = cx + 0.5 * width;
      switch (rng.below(3)) {
        case 0:  // L: the back and one arm
          if (rng.below(2) == 0) {
            s.obstacles.push_back(wall({{x0, mouth}, {x0, back}, {x1, back}}));
          } else {
            s.obstacles.push_back(wall({{x0, back}, {x1, back}, {x1, mouth}}));
          }
          break;
        case 1:  // U
          s.obstacles.push_back(wall({{x0, mouth}, {x0, back}, {x1, back}, {x1, mouth}}));
          break;
        default: {  // comb: a U with inner teeth at least 5 m apart
          s.obstacles.push_back(wall({{x0, mouth}, {x0, back}, {x1, back}, {x1, mouth}}));
          const int teeth = std::clamp(static_cast<int>(width / 5.0) - 1, 1, 3);
          for (int t = 1; t <= teeth; ++t) {
            const double x = x0 + width * t / (teeth + 1);
            s.obstacles.push_back(wall({{x, back}, {x, back - rng.uniform(0.5, 1.0) * depth}}));
          }
          break;
        }
      }
    }
    return s;
  });
}

Scenario generate_maze(std::uint64_t seed, int size) {
  require_size(size, 2, 30, "maze");
  constexpr double kCell = 6.0;  // [m]
  const int n = size;
  const double half = 0.5 * kCell * n;
  const std::string description = "Generated: forage generate maze --seed " + std::to_string(seed) + " --size " +
                                  std::to_string(size) + ". A maze of 6 m corridors with loops, from the " +
                                  "bottom-left cell to the top-right one.";
  return first_acceptable(seed, "maze", [&](Random& rng) {
    auto centre = [&](int i, int j) { return Vec2{-half + kCell * (i + 0.5), -half + kCell * (j + 0.5)}; };
    Scenario s = base(scenario_name("maze", seed, size, kDefaultMazeSize), description,
                      {{-half - 2.0, -half - 2.0}, {half + 2.0, half + 2.0}}, centre(0, 0), centre(n - 1, n - 1));
    // open_east[i][j]: no wall between (i, j) and (i + 1, j); open_north likewise to (i, j + 1).
    std::vector<std::vector<bool>> open_east(n, std::vector<bool>(n, false));
    std::vector<std::vector<bool>> open_north(n, std::vector<bool>(n, false));
    std::vector<std::vector<bool>> seen(n, std::vector<bool>(n, false));
    std::vector<std::pair<int, int>> stack = {{0, 0}};
    seen[0][0] = true;
    while (!stack.empty()) {
      const auto [i, j] = stack.back();
      std::vector<int> dirs;  // 0 east, 1 north, 2 west, 3 south
      if (i + 1 < n && !seen[i + 1][j]) dirs.push_back(0);
      if (j + 1 < n && !seen[i][j + 1]) dirs.push_back(1);
      if (i > 0 && !seen[i - 1][j]) dirs.push_back(2);
      if (j > 0 && !seen[i][j - 1]) dirs.push_back(3);
      if (dirs.empty()) {
        stack.pop_back();
        continue;
      }
      switch (dirs[rng.below(dirs.size())]) {
        case 0: open_east[i][j] = true; stack.push_back({i + 1, j}); break;
        case 1: open_north[i][j] = true; stack.push_back({i, j + 1}); break;
        case 2: open_east[i - 1][j] = true; stack.push_back({i - 1, j}); break;
        default: open_north[i][j - 1] = true; stack.push_back({i, j - 1}); break;
      }
      seen[stack.back().first][stack.back().second] = true;
    }
    // Loops: knock out a tenth of the inner walls, so that there is more than one way.
    const int inner_walls = 2 * n * (n - 1) - (n * n - 1);
    for (int k = 0; k < inner_walls / 10; ++k) {
      const int i = static_cast<int>(rng.below(static_cast<std::size_t>(n)));
      const int j = static_cast<int>(rng.below(static_cast<std::size_t>(n - 1)));
      if (rng.below(2) == 0) {
        open_north[i][j] = true;
      } else {
        open_east[j][i] = true;
      }
    }
    const double x0 = -half;
    s.obstacles.push_back(wall({{x0, x0}, {half, x0}, {half, half}, {x0, half}, {x0, x0}}));
    // Runs of closed edges along each inner grid line become one straight wall.
    for (int j = 1; j < n; ++j) {
      for (int i = 0; i < n;) {
        if (open_north[i][j - 1]) {
          ++i;
          continue;
        }
        int e = i;
        while (e < n && !open_north[e][j - 1]) ++e;
        s.obstacles.push_back(wall({{x0 + kCell * i, x0 + kCell * j}, {x0 + kCell * e, x0 + kCell * j}}));
        i = e;
      }
    }
    for (int i = 1; i < n; ++i) {
      for (int j = 0; j < n;) {
        if (open_east[i - 1][j]) {
          ++j;
          continue;
        }
        int e = j;
        while (e < n && !open_east[i - 1][e]) ++e;
        s.obstacles.push_back(wall({{x0 + kCell * i, x0 + kCell * j}, {x0 + kCell * i, x0 + kCell * e}}));
        j = e;
      }
    }
    return s;
  });
}

Scenario generate_rooms(std::uint64_t seed, double scale) {
  if (!(scale >= 0.01 && scale <= 100.0)) {
    throw InputError("scale", "rooms scale must be in [0.01, 100], got " + std::to_string(scale));
  }
  const double S = scale;
  char scale_text[32];
  std::snprintf(scale_text, sizeof scale_text, "%g", S);
  const double body = 0.4 * S;
  const double wall = 0.1 * S;
  const std::string description = "Generated: forage generate rooms --seed " + std::to_string(seed) + " --scale " +
                                  scale_text + ". A 10 x 8 room of scale " + scale_text +
                                  " m, a partition with one door 2.5-4 body diameters wide, boxes.";
  // Centimetres at scale 1, proportionally finer or coarser at others.
  const auto q = [&](double v) { return std::round(std::round(v / (0.01 * S)) * S * 1e4) / 1e6; };
  const auto qp = [&](Vec2 p) { return Vec2{q(p.x), q(p.y)}; };
  return first_acceptable(seed, "rooms", [&](Random& rng) {
    const double w = 10.0 * S, h = 8.0 * S;
    const double xp = q(rng.uniform(4.0, 6.0) * S);                 // the partition's centre line
    const double door = q(rng.uniform(2.5, 4.0) * body);            // free width between its ends
    const double yd = q(rng.uniform(1.5 * S + 0.5 * door, 6.5 * S - 0.5 * door));  // the door's centre
    const bool left_to_right = rng.below(2) == 0;
    const auto in_half = [&](bool left) {
      return qp(Vec2{left ? rng.uniform(0.8 * S, xp - 1.0 * S) : rng.uniform(xp + 1.0 * S, w - 0.8 * S),
                     rng.uniform(0.8 * S, h - 0.8 * S)});
    };
    const Vec2 start = in_half(left_to_right);
    const Vec2 goal = in_half(!left_to_right);
    Scenario s = base("rooms-s" + std::string(scale_text) + "-" + std::to_string(seed), description,
                      {{0.0, 0.0}, {w, h}}, start, goal);
    s.goal = goal;
    s.robots[0].start = start;
    s.robot = {.radius = 0.2 * S, .wheel_base = 0.32 * S, .max_wheel_speed = 1.0 * S, .max_wheel_accel = 2.0 * S};
    s.sensor.range = 5.0 * S;
    s.sim.max_time = 120.0;
    // The wall's ends are round: its centre line stops half a thickness short of the door.
    const double half = 0.5 * wall;
    s.obstacles.push_back({Wall{{{xp, 0.0}, {xp, yd - 0.5 * door - half}}, wall}, {}});
    s.obstacles.push_back({Wall{{{xp, yd + 0.5 * door + half}, {xp, h}}, wall}, {}});
    const int boxes = 3 + static_cast<int>(rng.below(4));
    std::vector<Aabb> placed;
    for (int tries = 0; tries < 200 && static_cast<int>(placed.size()) < boxes; ++tries) {
      const double side = q(rng.uniform(0.4, 1.2) * S);
      const Vec2 c = qp(Vec2{rng.uniform(0.5 * S, w - 0.5 * S), rng.uniform(0.5 * S, h - 0.5 * S)});
      const Aabb box{c - Vec2{0.5 * side, 0.5 * side}, c + Vec2{0.5 * side, 0.5 * side}};
      // Clear of the partition and its door by two bodies, of the start and goal by one and a
      // half, and of the other boxes by two, so that no box closes the door.
      bool ok = box.min.x > xp + half + 2.0 * body || box.max.x < xp - half - 2.0 * body;
      ok = ok && !overlaps(inflated(box, 1.5 * body), Aabb{start, start}) &&
           !overlaps(inflated(box, 1.5 * body), Aabb{goal, goal});
      for (const Aabb& b : placed) ok = ok && !overlaps(inflated(box, 2.0 * body), b);
      if (!ok) continue;
      placed.push_back(box);
      s.obstacles.push_back(
          {Polygon{{box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}}}, {}});
    }
    return s;
  });
}

std::vector<Obstacle> random_discs(std::size_t n, double side, std::uint64_t seed) {
  Random rng(seed);
  std::vector<Obstacle> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rng.uniform(0.0, side);
    const double y = rng.uniform(0.0, side);
    out.push_back({Circle{{x, y}, rng.uniform(1.0, 4.0)}, {}});
  }
  return out;
}

Scenario swarm_world(std::uint64_t seed, std::size_t robots, std::size_t discs, double side, double memory) {
  if (!(side >= 20.0 && side <= kMaxCoordinate)) {
    throw InputError("side", "swarm side must be in [20, " + std::to_string(kMaxCoordinate) + "] m, got " +
                                 std::to_string(side));
  }
  if (robots > kMaxSwarmRobots || discs > kMaxSwarmRobots) {
    throw InputError("size", "swarm robots and discs must be at most " + std::to_string(kMaxSwarmRobots) + ", got " +
                                 std::to_string(robots) + " and " + std::to_string(discs));
  }
  Scenario s;
  s.name = "swarm";
  s.bounds = {{0.0, 0.0}, {side, side}};
  s.obstacles = random_discs(discs, side, seed);
  // The goal's Gaussian has a scale: its pull peaks at D = 1/sqrt(2 w_goal), 100 diameters with
  // the defaults, and vanishes beyond a few times that. Goals here are side/3 to side*sqrt(2)
  // away, so the Gaussian is widened with the world to peak at side/2 (500 m in the 1 km world),
  // and its depth grows with that width, which keeps h_goal * sqrt(w_goal), its pull at the
  // peak, at the defaults' (10 * sqrt(5e-5) for this 1 m body). So a robot's task looks the same
  // in every world at constant density. (A fixed width, tuned to 1 km, left the goals of the
  // 3.2 km world out of reach: its robots retreated four times as often.)
  s.planner = PlannerConfig{.name = "swbfo",
                            .params = {{"bacteria", 100},
                                       {"w_goal", 2.0 / (side * side)},
                                       {"h_goal", 0.05 * side},
                                       {"memory", memory}}};
  const World world = make_world(s);
  Random rng(seed + 1);
  // Bounded: a world too dense to hold the robots fails rather than hangs.
  constexpr int kMaxPointDraws = 1000000;
  int draws = 0;
  auto free_point = [&](double margin) {
    while (draws++ < kMaxPointDraws) {
      const double x = rng.uniform(5.0, side - 5.0);
      const Vec2 p{x, rng.uniform(5.0, side - 5.0)};
      if (world.clearance(p, margin, 0.0) >= margin) return p;
    }
    throw std::runtime_error("swarm generator: no free point in " + std::to_string(kMaxPointDraws) +
                             " draws for seed " + std::to_string(seed));
  };
  // Starts already taken, by 4 m cell, so that each new one is checked against its neighbours only.
  std::unordered_map<std::int64_t, std::vector<Vec2>> taken;
  auto cell_of = [](Vec2 p, int dx, int dy) {
    return (static_cast<std::int64_t>(std::floor(p.x / 4.0)) + dx) * 1000003 +
           static_cast<std::int64_t>(std::floor(p.y / 4.0)) + dy;
  };
  double longest = 0.0;
  for (std::size_t i = 0; i < robots; ++i) {
    draws = 0;
    Vec2 start;
    bool clear = false;
    while (!clear) {
      start = free_point(2.0);
      clear = true;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          const auto it = taken.find(cell_of(start, dx, dy));
          if (it == taken.end()) continue;
          for (Vec2 q : it->second) clear = clear && distance(q, start) > 3.0;
        }
      }
    }
    taken[cell_of(start, 0, 0)].push_back(start);
    draws = 0;
    Vec2 goal = free_point(3.0);
    while (distance(goal, start) < side / 3.0) goal = free_point(3.0);
    longest = std::max(longest, distance(goal, start));
    s.robots.push_back({.name = "r" + std::to_string(i), .start = start, .goal = goal});
  }
  s.sim.max_time = std::max(s.sim.dt, 3.0 * longest / s.robot.max_wheel_speed);
  validate(s);
  return s;
}

Scenario generate_swarm(std::uint64_t seed, int size) {
  require_size(size, 100, static_cast<int>(kMaxSwarmRobots), "swarm");
  const double side = 1000.0 * std::sqrt(static_cast<double>(size) / 10000.0);
  Scenario s = swarm_world(seed, static_cast<std::size_t>(size), static_cast<std::size_t>(size) / 2, side);
  s.name = scenario_name("swarm", seed, size, kDefaultSwarmSize);
  s.description = "Generated: forage generate swarm --seed " + std::to_string(seed) + " --size " +
                  std::to_string(size) + ". The swarm benchmark's world: " + std::to_string(size) +
                  " robots among random discs of radius 1-4 m, 5,000 a km^2, each goal at least a third of the side away. "
                  "Its planner is the benchmark's, swbfo memory 0 (the thesis's method), under which some robots of "
                  "so dense a swarm meet traps they cannot leave and time out (seed 5: 13 of 100, 105 of 1,000); "
                  "--param memory=1, swbfo's default, maps its way and reaches every goal of seed 5 at 100 and "
                  "1,000 robots.";
  return s;
}

Scenario generate(GeneratorKind kind, std::uint64_t seed, std::optional<int> size) {
  switch (kind) {
    case GeneratorKind::Forest: return generate_forest(seed, size.value_or(kDefaultForestSize));
    case GeneratorKind::Traps: return generate_traps(seed, size.value_or(kDefaultTrapsSize));
    case GeneratorKind::Maze: return generate_maze(seed, size.value_or(kDefaultMazeSize));
    case GeneratorKind::Rooms: return generate_rooms(seed);
    case GeneratorKind::Swarm: return generate_swarm(seed, size.value_or(kDefaultSwarmSize));
  }
  throw std::logic_error("unknown generator kind");
}

}  // namespace forage
