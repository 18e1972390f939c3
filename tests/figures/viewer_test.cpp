// viewer.html as text: self-contained (no URL of any kind to fetch), the controls the browser
// test drives, and the run inline as JSON that matches the trace. The page's behaviour in a real
// browser is tests/browser/.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "forage/io/viewer.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

std::string viewer_of(const Scenario& s, const Trace& t) {
  std::ostringstream out;
  io::write_viewer_html(out, s, t);
  return out.str();
}

nlohmann::json data_of(const std::string& html) {
  const std::string open = "<script id=\"forage-data\" type=\"application/json\">";
  const auto from = html.find(open);
  EXPECT_NE(from, std::string::npos);
  const auto to = html.find("</script>", from);
  return nlohmann::json::parse(html.substr(from + open.size(), to - from - open.size()));
}

TEST(Viewer, SelfContainedWithItsControls) {
  const Scenario s = test::thesis("s1-one-moving");
  Simulation sim(s);
  const std::string html = viewer_of(s, sim.run());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  for (const char* url : {"http:", "https:", "//cdn", "src=", "@import", "url("}) {
    EXPECT_EQ(html.find(url), std::string::npos) << url;
  }
  for (const char* part : {"<input id=\"time\" type=\"range\"", "id=\"play\"", "id=\"speed\"", "id=\"readout\"",
                           "window.forageViewer", "robotPositions"}) {
    EXPECT_NE(html.find(part), std::string::npos) << part;
  }
  EXPECT_NE(html.find("<title>s1-one-moving \u00b7 " + s.planner.name + " \u00b7 seed 1</title>"), std::string::npos);
}

TEST(Viewer, DataMatchesTheTrace) {
  const Scenario s = test::with_planner(test::thesis("s2-u-shape"), "swbfo", 3);
  Simulation sim(s);
  const Trace& trace = sim.run();
  const auto data = data_of(viewer_of(s, trace));
  ASSERT_EQ(data["robots"].size(), trace.robots.size());
  const auto& r = data["robots"][0];
  const auto& samples = trace.robots[0].samples;
  ASSERT_EQ(r["t"].size(), samples.size());
  for (std::size_t k = 0; k < samples.size(); k += 97) {
    EXPECT_NEAR(r["t"][k].get<double>(), samples[k].t, 1e-6);
    EXPECT_NEAR(r["x"][k].get<double>(), samples[k].pose.position.x, 1e-4);
    EXPECT_NEAR(r["y"][k].get<double>(), samples[k].pose.position.y, 1e-4);
    EXPECT_NEAR(r["yaw"][k].get<double>(), samples[k].pose.yaw, 1e-4);
  }
  EXPECT_NEAR(data["duration"].get<double>(), samples.back().t, 1e-6);
  EXPECT_EQ(r["status"], std::string(to_string(trace.robots[0].status)));
  EXPECT_EQ(data["virtual"].size(), trace.virtual_obstacles.size());
  EXPECT_EQ(data["obstacles"].size(), s.obstacles.size());
  EXPECT_EQ(data["obstacles"][0]["type"], "wall");
}

// A name cannot end the data's <script> element, nor the page's title, early.
TEST(Viewer, NamesAreEscaped) {
  Scenario s = test::thesis("s1-one-static");
  s.name = "a</title><b>&";
  Trace trace;
  trace.dt = 0.05;
  trace.robots.push_back({.name = "</script><script>alert(1)</script>", .goal = {0, 0}, .status = RobotStatus::Reached,
                          .end_time = 0, .local_minima = 0, .virtual_obstacles = 0,
                          .samples = {{.t = 0, .pose = {}, .v_left = 0, .v_right = 0, .mode = "go"}}});
  const std::string html = viewer_of(s, trace);
  std::size_t scripts = 0;
  for (std::size_t at = 0; (at = html.find("</script>", at)) != std::string::npos; ++at) ++scripts;
  EXPECT_EQ(scripts, 2u);
  EXPECT_NE(html.find("<title>a&lt;/title&gt;&lt;b&gt;&amp; \u00b7"), std::string::npos);
  EXPECT_EQ(data_of(html)["robots"][0]["name"], "</script><script>alert(1)</script>");
}

TEST(Viewer, ALidarRunCarriesItsScansDecimated) {
  Scenario s = test::thesis("s2-u-shape");
  s.sensor.model = SensorModel::Lidar;  // 720 rays over 270 degrees, the default lidar
  Simulation sim(s, nullptr, {.scan_every = 10});
  const Trace& trace = sim.run();
  const auto& scans = trace.robots[0].scans;
  const auto data = data_of(viewer_of(s, trace));
  const auto& scan = data["robots"][0]["scan"];
  EXPECT_EQ(scan["step"].get<int>(), 4);  // 720 rays, at most 180 in the page
  EXPECT_NEAR(scan["a0"].get<double>(), -0.5 * s.sensor.fov, 1e-6);
  EXPECT_NEAR(scan["da"].get<double>(), s.sensor.fov / 719.0, 1e-8);
  ASSERT_EQ(scan["r"].size(), scans.size());
  ASSERT_EQ(scan["t"].size(), scans.size());
  std::size_t hits = 0;
  for (std::size_t k = 0; k < scans.size(); k += 7) {
    EXPECT_NEAR(scan["t"][k].get<double>(), scans[k].t, 1e-6);
    EXPECT_NEAR(scan["x"][k].get<double>(), scans[k].pose.position.x, 1e-4);
    ASSERT_EQ(scan["r"][k].size(), 180u);
    for (std::size_t i = 0; i < 180; ++i) {
      const double want = scans[k].ranges[4 * i];
      const double got = scan["r"][k][i].get<double>();
      if (std::isfinite(want)) {
        EXPECT_NEAR(got, want, 0.005);
        ++hits;
      } else {
        EXPECT_EQ(got, 0.0);
      }
    }
  }
  EXPECT_GT(hits, 0u);
  // An omni run's page has no scan at all.
  Simulation omni(test::thesis("s2-u-shape"), nullptr, {.scan_every = 10});
  EXPECT_FALSE(data_of(viewer_of(test::thesis("s2-u-shape"), omni.run()))["robots"][0].contains("scan"));
}

}  // namespace
}  // namespace forage
