// Issue 11.7: a very long robot name is cut to fit the legend by bisection, not one measurement
// per character (a 10 KB name once took 7 s, 100 KB more than 120 s).
#include <gtest/gtest.h>

#include "forage/io/figures.hpp"
#include "forage/sim/simulation.hpp"
#include "forage/validation/validate.hpp"

namespace forage::io {
namespace {

TEST(LegendLimits, AHugeRobotNameIsCutAndDrawn) {
  Scenario s;
  s.name = "long-name";
  s.bounds = {{-20.0, -20.0}, {20.0, 20.0}};
  s.goal = Vec2{0.0, 15.0};
  s.robots = {{.name = std::string(50'000, 'n') + "\xc3\xa9", .start = {0.0, -15.0}}};
  s.planner.name = "apf";
  s.sim.max_time = 1.0;
  validate(s);
  Simulation sim(s);
  const Trace& trace = sim.run();
  const std::string svg = render_figure(Figure::Map, ImageFormat::Svg, s, trace, {.width = 400});
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_LT(svg.size(), 2'000'000u);
}

}  // namespace
}  // namespace forage::io
