// The figures of a run: every thesis scenario gives the three, each PNG decodes, is at least
// 800x600 and not blank, each SVG is well-formed; the drawing is deterministic; what the map
// shows (virtual obstacles, failure markers) is there; and the helpers' maths, exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "figure_checks.hpp"
#include "forage/io/figures.hpp"
#include "forage/io/parallel_executor.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/metrics/metrics.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

using io::Figure;
using io::ImageFormat;

constexpr double kPi = std::numbers::pi;

TEST(NiceTicks, RoundStepsCoveringTheRange) {
  EXPECT_EQ(io::nice_ticks(-100, 100, 10), (std::vector<double>{-100, -80, -60, -40, -20, 0, 20, 40, 60, 80, 100}));
  EXPECT_EQ(io::nice_ticks(-100, 100, 5), (std::vector<double>{-100, -50, 0, 50, 100}));
  EXPECT_EQ(io::nice_ticks(0, 83.1, 9), (std::vector<double>{0, 10, 20, 30, 40, 50, 60, 70, 80}));
  EXPECT_EQ(io::nice_ticks(0.3, 1.25, 5), (std::vector<double>{0.4, 0.6, 0.8, 1.0, 1.2}));
  EXPECT_EQ(io::nice_ticks(-3.5, 17.9, 4), (std::vector<double>{0, 10}));
  EXPECT_EQ(io::nice_ticks(5, 5, 4), (std::vector<double>{5}));
}

TEST(UnwrapAngles, RemovesTwoPiJumps) {
  const std::vector<double> wrapped = {3.0, -3.0, -2.5, 3.1, 0.0};
  const auto u = io::unwrap_angles(wrapped);
  ASSERT_EQ(u.size(), wrapped.size());
  EXPECT_DOUBLE_EQ(u[0], 3.0);
  EXPECT_DOUBLE_EQ(u[1], -3.0 + 2 * kPi);
  EXPECT_DOUBLE_EQ(u[2], -2.5 + 2 * kPi);
  EXPECT_DOUBLE_EQ(u[3], 3.1);  // back across the cut
  EXPECT_DOUBLE_EQ(u[4], 0.0);
  // Many turns one way: the unwrapped angle keeps growing.
  std::vector<double> spin;
  for (int k = 0; k <= 100; ++k) spin.push_back(wrap_angle(0.3 * k));
  const auto s = io::unwrap_angles(spin);
  for (int k = 0; k <= 100; ++k) EXPECT_NEAR(s[k], 0.3 * k, 1e-9) << k;
  EXPECT_TRUE(io::unwrap_angles(std::vector<double>{}).empty());
}

TEST(FigureNames, RoundTrip) {
  for (Figure f : io::kAllFigures) EXPECT_EQ(io::figure_from_string(io::to_string(f)), f);
  EXPECT_FALSE(io::figure_from_string("maps").has_value());
}

struct Checked {
  int width = 0;
  int height = 0;
  double drawn = 0.0;
};

Checked check_png(const std::string& bytes, const std::string& what) {
  const test::Png png = test::inspect_png(bytes);
  EXPECT_EQ(png.error, "") << what;
  EXPECT_GE(png.width, 800) << what;
  EXPECT_GE(png.height, 600) << what;
  EXPECT_GE(png.drawn, 0.01) << what;
  return {png.width, png.height, png.drawn};
}

void check_svg(const std::string& text, const std::string& what) {
  const test::Xml xml = test::parse_xml(text);
  EXPECT_EQ(xml.error, "") << what;
  EXPECT_EQ(xml.root, "svg") << what;
}

// The "done when", through the run's own writer: each thesis scenario, its own planner.
TEST(Figures, EveryThesisScenarioGivesTheThreeFigures) {
  const auto root = test::temp_dir("figures-thesis");
  for (const auto& file : test::thesis_scenarios()) {
    const Scenario s = io::load_scenario(file);
    Simulation sim(s);
    const Trace& trace = sim.run();
    const auto dir = root / s.name;
    io::write_run_directory(dir, test::slurp(file), s, trace, summarize(s, trace, 0.0));
    for (Figure f : io::kAllFigures) {
      const std::string stem(io::to_string(f));
      const auto c = check_png(test::slurp(dir / (stem + ".png")), s.name + " " + stem + ".png");
      check_svg(test::slurp(dir / (stem + ".svg")), s.name + " " + stem + ".svg");
      std::printf("%-16s %-8s %4d x %4d, %5.1f%% drawn\n", s.name.c_str(), stem.c_str(), c.width, c.height,
                  100.0 * c.drawn);
    }
    EXPECT_TRUE(std::filesystem::exists(dir / "viewer.html")) << s.name;
  }
}

TEST(Figures, SameInputSameBytes) {
  const Scenario s = test::thesis("s1-one-moving");
  Simulation sim(s);
  const Trace& trace = sim.run();
  for (Figure f : io::kAllFigures) {
    for (ImageFormat format : {ImageFormat::Svg, ImageFormat::Png}) {
      EXPECT_EQ(io::render_figure(f, format, s, trace), io::render_figure(f, format, s, trace)) << io::to_string(f);
    }
  }
}

// The files of a run are made on several threads at once (forage run --threads): a swarm's run
// with memories, written serially and on three threads, gives the same files, byte for byte.
TEST(Figures, ARunDirectoryWrittenOnManyThreadsHoldsTheSameBytes) {
  const auto file = test::source_dir() / "scenarios" / "thesis" / "swarm-sharing.yaml";
  const Scenario s = io::load_scenario(file);
  Simulation sim(s);
  const Trace& trace = sim.run();
  const std::vector<RobotMemory> memories = sim.memories();
  ASSERT_FALSE(memories.empty());
  const RunSummary summary = summarize(s, trace, 0.0);
  const auto root = test::temp_dir("figures-threads");
  const auto executor = io::make_parallel_executor(3);
  for (const char* name : {"serial", "threads"}) {
    io::RunDirectory run(root / name);
    io::write_run_directory(run, test::slurp(file), s, trace, summary, {},
                            {.memories = memories, .executor = name == std::string("threads") ? executor.get() : nullptr});
  }
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root / "serial")) {
    const auto other = root / "threads" / entry.path().filename();
    ASSERT_TRUE(std::filesystem::exists(other)) << other;
    EXPECT_TRUE(test::slurp(entry.path()) == test::slurp(other)) << entry.path().filename();
    ++files;
  }
  // trajectory, viewer, three figures twice, memory, two scenarios, summary.
  EXPECT_EQ(files, 12u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(root / "threads"), std::filesystem::directory_iterator()),
            static_cast<std::ptrdiff_t>(files));
}

// A job that fails does not stop the others, and the error reported is the first job's in order,
// however the jobs were spread over threads.
TEST(Figures, WriteFilesReportsTheFirstFailureInOrder) {
  const auto executor = io::make_parallel_executor(2);
  for (Executor* e : {static_cast<Executor*>(nullptr), executor.get()}) {
    const auto dir = test::temp_dir(e == nullptr ? "write-files-serial" : "write-files-threads");
    std::vector<io::FileJob> jobs;
    for (int k = 0; k < 8; ++k) {
      jobs.push_back({dir / ("f" + std::to_string(k) + ".txt"), [k]() -> std::string {
                        if (k == 3 || k == 6) throw std::runtime_error("job " + std::to_string(k) + " failed");
                        return "file " + std::to_string(k) + "\n";
                      }});
    }
    try {
      io::write_files(jobs, e);
      ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& error) {
      EXPECT_STREQ(error.what(), "job 3 failed");
    }
    for (int k = 0; k < 8; ++k) {
      const auto f = dir / ("f" + std::to_string(k) + ".txt");
      if (k == 3 || k == 6) EXPECT_FALSE(std::filesystem::exists(f)) << f;
      else EXPECT_EQ(test::slurp(f), "file " + std::to_string(k) + "\n") << f;
    }
  }
}

// A hand-made run: two robots, one stuck and one collided, a moving obstacle, virtual obstacles.
struct HandRun {
  Scenario scenario;
  Trace trace;
};

HandRun hand_run(bool with_virtuals) {
  HandRun h;
  Scenario& s = h.scenario;
  s.name = "hand";
  s.bounds = {{-50, -50}, {50, 50}};
  s.goal = Vec2{0, 40};
  s.obstacles.push_back({.shape = Circle{{20, 0}, 4}, .velocity = {-0.5, 0}});
  s.obstacles.push_back({.shape = Wall{{{-10, 10}, {-10, 20}, {10, 20}, {10, 10}}, 1.0}, .velocity = {}});
  s.robots = {{.name = "r1", .start = {0, -40}}, {.name = "r2", .start = {-20, -40}}};
  h.trace.dt = 0.5;
  for (std::size_t i = 0; i < 2; ++i) {
    RobotTrace r{.name = s.robots[i].name, .goal = {0, 40}, .status = i == 0 ? RobotStatus::Stuck : RobotStatus::Collided};
    for (int k = 0; k <= 100; ++k) {
      const double t = 0.5 * k;
      const Vec2 p = s.robots[i].start + Vec2{std::sin(0.1 * k) * 3.0, 0.45 * k};
      r.samples.push_back({.t = t, .pose = {p, wrap_angle(0.2 * k)}, .v_left = 1, .v_right = 1, .mode = "go"});
    }
    r.end_time = r.samples.back().t;
    h.trace.robots.push_back(std::move(r));
  }
  if (with_virtuals) {
    h.trace.virtual_obstacles = {{.center = {-30, 20}, .radius = 5, .robot = 0, .t = 10},
                                 {.center = {30, 30}, .radius = 3, .robot = 1, .t = 30}};
  }
  return h;
}

// The virtual obstacles' blue, fill and edge; not the robots' purple (#7570b3), whose green is
// below its red.
bool bluish(int r, int g, int b) { return b > r + 40 && g > r + 10 && b > g + 20; }
bool red(int r, int g, int b) { return r > 180 && g < 90 && b < 90; }  // the failure markers

TEST(Figures, MapShowsVirtualObstaclesAndFailures) {
  const HandRun with = hand_run(true);
  const HandRun without = hand_run(false);
  const auto png_with = io::render_figure(Figure::Map, ImageFormat::Png, with.scenario, with.trace);
  const auto png_without = io::render_figure(Figure::Map, ImageFormat::Png, without.scenario, without.trace);
  // Two discs of radius 5 m and 3 m at about 4.3 px/m: hundreds of blue pixels, none without them
  // (the legend's key is drawn only when there are virtual obstacles).
  EXPECT_GT(test::inspect_png(png_with, bluish).matching, 500u);
  EXPECT_EQ(test::inspect_png(png_without, bluish).matching, 0u);
  EXPECT_GT(test::inspect_png(png_without, red).matching, 100u);
  check_svg(io::render_figure(Figure::Map, ImageFormat::Svg, with.scenario, with.trace), "hand map");
  for (Figure f : {Figure::Heading, Figure::Distance}) {
    check_png(io::render_figure(f, ImageFormat::Png, with.scenario, with.trace), "hand");
    check_svg(io::render_figure(f, ImageFormat::Svg, with.scenario, with.trace), "hand");
  }
}

TEST(Figures, MapAspectFollowsTheBoundsWithinLimits) {
  HandRun h = hand_run(true);
  auto size = [&](int width) {
    const auto p = test::inspect_png(io::render_figure(Figure::Map, ImageFormat::Png, h.scenario, h.trace,
                                                       {.width = width}));
    return std::pair{p.width, p.height};
  };
  // 100 x 100 m: the plot area is square (1200 - 84 - 260 = 856 px), plus 56 + 64 px of margins.
  EXPECT_EQ(size(1200), (std::pair{1200, 976}));
  EXPECT_EQ(size(2400), (std::pair{2400, 1952}));
  h.scenario.bounds = {{-50, -5}, {50, 5}};  // flat: the height is at least half the width
  EXPECT_EQ(size(1200), (std::pair{1200, 600}));
  h.scenario.bounds = {{-5, -50}, {5, 50}};  // tall: at most twice the width
  EXPECT_EQ(size(1200), (std::pair{1200, 2400}));
  // The time plots are 0.6 x the width high.
  const auto p = test::inspect_png(io::render_figure(Figure::Distance, ImageFormat::Png, h.scenario, h.trace,
                                                     {.width = 1000}));
  EXPECT_EQ(p.width, 1000);
  EXPECT_EQ(p.height, 600);
}

TEST(Figures, SvgIsInPixelsWithTheSameSizeAsThePng) {
  const HandRun h = hand_run(true);
  const std::string svg = io::render_figure(Figure::Map, ImageFormat::Svg, h.scenario, h.trace);
  EXPECT_NE(svg.find("width=\"1200px\" height=\"976px\""), std::string::npos) << svg.substr(0, 300);
}

TEST(Figures, WidthOutOfRangeIsBadInput) {
  const HandRun h = hand_run(true);
  EXPECT_THROW(io::render_figure(Figure::Map, ImageFormat::Png, h.scenario, h.trace, {.width = 100}), InputError);
  EXPECT_THROW(io::render_figure(Figure::Map, ImageFormat::Png, h.scenario, h.trace, {.width = 9000}), InputError);
}

TEST(Figures, EmptyTraceStillDraws) {
  HandRun h = hand_run(false);
  for (RobotTrace& r : h.trace.robots) r.samples.clear();
  for (Figure f : io::kAllFigures) {
    const auto p = test::inspect_png(io::render_figure(f, ImageFormat::Png, h.scenario, h.trace));
    EXPECT_EQ(p.error, "");
    check_svg(io::render_figure(f, ImageFormat::Svg, h.scenario, h.trace), "empty");
  }
}

// More robots than the legend has rows for, with long names cut between UTF-8 characters.
TEST(Figures, ManyRobotsAndLongNames) {
  HandRun h = hand_run(true);
  const RobotTrace model = h.trace.robots[0];
  h.trace.robots.clear();
  for (int i = 0; i < 60; ++i) {
    RobotTrace r = model;
    r.name = "r\u00f6b\u00f6t-\u00e9\u00e9\u00e9\u00e9\u00e9-" + std::to_string(i);
    h.trace.robots.push_back(r);
  }
  for (Figure f : io::kAllFigures) {
    check_png(io::render_figure(f, ImageFormat::Png, h.scenario, h.trace), "many robots");
    check_svg(io::render_figure(f, ImageFormat::Svg, h.scenario, h.trace), "many robots");
  }
}

// Past kSwarmReportRobots robots the distance plot draws the spread of the robots' distances and
// the heading plot the robots its legend lists, so ten times the robots make about the same
// file; up to it each robot is a line of its own, and the file grows with them.
TEST(Figures, ASwarmsTimePlotsDrawItsSpreadNotEachRobot) {
  auto svg_bytes = [](std::size_t robots, Figure f) {
    HandRun h = hand_run(true);
    h.trace.robots.clear();
    for (std::size_t i = 0; i < robots; ++i) {
      // 2,000 samples a robot, each its own way: its line outweighs the legend's text.
      RobotTrace r{.name = "r" + std::to_string(i), .goal = {0, 40}, .status = RobotStatus::Timeout};
      for (int k = 0; k <= 2000; ++k) {
        const Vec2 p{std::sin(0.01 * k) * 3.0 + 0.5 * static_cast<double>(i), -40.0 + 0.0225 * k};
        r.samples.push_back({.t = 0.025 * k, .pose = {p, wrap_angle(0.01 * k * static_cast<double>(i % 7))}});
      }
      r.end_time = r.samples.back().t;
      h.trace.robots.push_back(r);
    }
    return static_cast<double>(io::render_figure(f, ImageFormat::Svg, h.scenario, h.trace).size());
  };
  // 30 robots: more than the legend lists, as 300 are.
  constexpr std::size_t kSwarm = 30;
  static_assert(kSwarm > kSwarmReportRobots);
  for (Figure f : {Figure::Distance, Figure::Heading}) {
    EXPECT_LT(svg_bytes(10 * kSwarm, f), 1.1 * svg_bytes(kSwarm, f)) << to_string(f);
    EXPECT_GT(svg_bytes(kSwarmReportRobots, f), 1.5 * svg_bytes(kSwarmReportRobots / 2, f)) << to_string(f);
  }
}

TEST(Figures, ASwarmsDistancePlotCountsItsVirtualObstaclesPerBinOfTime) {
  // 30 robots (a swarm) and n virtual obstacles created at the times `at` gives.
  auto swarm_run = [](int n, auto at) {
    HandRun h = hand_run(false);
    for (std::size_t i = 2; i < 30; ++i) {
      RobotTrace r = h.trace.robots[i % 2];
      r.name = "r" + std::to_string(i);
      h.trace.robots.push_back(r);
    }
    for (int k = 0; k < n; ++k) {
      h.trace.virtual_obstacles.push_back({.center = {0, 0}, .radius = 1, .robot = static_cast<std::uint32_t>(k % 30), .t = at(k)});
    }
    return h;
  };
  auto render = [](const HandRun& h, ImageFormat f) { return io::render_figure(Figure::Distance, f, h.scenario, h.trace); };
  auto spread_over_run = [](int n) { return [n](int k) { return 50.0 * (k + 0.5) / n; }; };
  // Bars, one per bin of time: ten times the virtual obstacles draw no more (a mark each would add
  // tens of bytes apiece: 1,800 of them, far more than 5% of the file).
  const double some = static_cast<double>(render(swarm_run(200, spread_over_run(200)), ImageFormat::Svg).size());
  const double many = static_cast<double>(render(swarm_run(2000, spread_over_run(2000)), ImageFormat::Svg).size());
  EXPECT_LT(many, 1.05 * some);
  // Heights by count, the tallest bin full: one burst draws one full bar, as many created one by
  // one across the run draw them all full, and none draw none.
  auto blue = [&](int n, auto at) { return test::inspect_png(render(swarm_run(n, at), ImageFormat::Png), bluish).matching; };
  const std::size_t none = blue(0, spread_over_run(1));
  const std::size_t burst = blue(100, [](int) { return 20.0; });
  const std::size_t spread = blue(100, spread_over_run(100));
  EXPECT_EQ(none, 0u);
  EXPECT_GT(burst, 100u);
  EXPECT_GT(spread, 20 * burst);
}

TEST(TimeHistogram, RoundBinsFromAMultiple) {
  const std::vector<double> t = {0.0, 0.4, 1.0, 1.99, 2.0, 9.5, 10.0, -1.0, 10.5, std::nan("")};
  const io::TimeHistogram h = io::time_histogram(t, 0.0, 10.0, 5);
  EXPECT_EQ(h.start, 0.0);
  EXPECT_EQ(h.width, 2.0);
  EXPECT_EQ(h.counts, (std::vector<std::size_t>{4, 1, 0, 0, 2}));  // 10.0 in the last; -1, 10.5, NaN out
  // Over [3.3, 17.1] at most about 6 bins: 5 s wide, from 0 to 20.
  const io::TimeHistogram g = io::time_histogram(std::vector<double>{3.3, 5.0, 17.1}, 3.3, 17.1, 6);
  EXPECT_EQ(g.start, 0.0);
  EXPECT_EQ(g.width, 5.0);
  EXPECT_EQ(g.counts, (std::vector<std::size_t>{1, 1, 0, 1}));
  // A time on a bound counts in the bin the bound begins, though 0.3 / 0.1 and 0.7 / 0.1 round
  // below 3 and 7; over [0.3, 0.7] the bins are from 0.3 to 0.7.
  const io::TimeHistogram f = io::time_histogram(std::vector<double>{0.3, 0.7}, 0.0, 1.0, 10);
  EXPECT_EQ(f.width, 0.1);
  EXPECT_EQ(f.counts, (std::vector<std::size_t>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0}));
  const io::TimeHistogram b = io::time_histogram(std::vector<double>{0.3, 0.7}, 0.3, 0.7, 4);
  EXPECT_EQ(b.start, 0.3);
  EXPECT_EQ(b.counts, (std::vector<std::size_t>{1, 0, 0, 1}));
  // An empty span of time: one bin.
  const io::TimeHistogram e = io::time_histogram(std::vector<double>{4.0, 4.0, 5.0}, 4.0, 4.0, 10);
  EXPECT_EQ(e.counts, (std::vector<std::size_t>{2}));
}

TEST(SwarmPercentiles, NearestRank) {
  std::vector<double> v;
  for (int k = 10; k >= 1; --k) v.push_back(k);
  EXPECT_EQ(io::swarm_percentiles(v), (std::array<double, 5>{1, 3, 5, 8, 9}));
  v.clear();
  for (int k = 1; k <= 30; ++k) v.push_back(k);  // 0.1 x 30 is 3.0000000000000004: still the 3rd
  EXPECT_EQ(io::swarm_percentiles(v), (std::array<double, 5>{3, 8, 15, 23, 27}));
  v = {4.5};
  EXPECT_EQ(io::swarm_percentiles(v), (std::array<double, 5>{4.5, 4.5, 4.5, 4.5, 4.5}));
  v.clear();
  for (double q : io::swarm_percentiles(v)) EXPECT_TRUE(std::isnan(q));
}

TEST(RobotColour, DistinctAndCycling) {
  for (std::size_t i = 0; i < 10; ++i) {
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(io::robot_colour(i), io::robot_colour(j));
  }
  EXPECT_EQ(io::robot_colour(10), io::robot_colour(0));
  EXPECT_EQ(io::robot_colour(3).size(), 7u);
}

}  // namespace
}  // namespace forage
