// `forage plot DIR` redraws the figures of a run directory: the same bytes as `forage run` drew,
// --only one figure, --width another size, and bad input exits 2 with one line.

#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "figure_checks.hpp"
#include "test_support.hpp"

#ifdef FORAGE_BINARY

namespace forage {
namespace {

const std::string kForage = FORAGE_BINARY;
const char* const kFigureFiles[] = {"map.svg", "map.png", "heading.svg", "heading.png", "distance.svg", "distance.png"};

using test::thesis_file;

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(PlotCli, RedrawsTheSameFiguresFromTheRunDirectory) {
  const auto root = test::temp_dir("plot-same");
  const auto out = root / "r";
  // --planner and --seed differ from the file's: the title must come from summary.json.
  const auto r = test::run_command(kForage + " run " + thesis_file("s2-l-shape") + " --planner swbfo --seed 5 --out " +
                                   out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::map<std::string, std::string> before;
  for (const char* f : kFigureFiles) {
    before[f] = test::slurp(out / f);
    std::filesystem::remove(out / f);
  }
  const auto p = test::run_command(kForage + " plot " + out.string());
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(count_lines(p.out), 1) << p.out;
  for (const char* f : kFigureFiles) EXPECT_TRUE(test::slurp(out / f) == before[f]) << f;
  // On one thread, as on every core (the default), the same bytes.
  for (const char* f : kFigureFiles) std::filesystem::remove(out / f);
  ASSERT_EQ(test::run_command(kForage + " plot " + out.string() + " --threads 1").status, 0);
  for (const char* f : kFigureFiles) EXPECT_TRUE(test::slurp(out / f) == before[f]) << f << ", --threads 1";
}

TEST(PlotCli, OnlyOneFigureAtAnotherWidth) {
  const auto root = test::temp_dir("plot-only");
  const auto out = root / "r";
  ASSERT_EQ(test::run_command(kForage + " run " + thesis_file("s1-three") + " --out " + out.string()).status, 0);
  const std::string heading = test::slurp(out / "heading.png");
  const auto p = test::run_command(kForage + " plot " + out.string() + " --only map --width 900");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(p.out, out.string() + ": map.svg map.png\n");
  const test::Png map = test::inspect_png(test::slurp(out / "map.png"));
  EXPECT_EQ(map.error, "");
  EXPECT_EQ(map.width, 900);
  EXPECT_EQ(test::slurp(out / "heading.png"), heading);
  EXPECT_NE(test::slurp(out / "map.svg").find("width=\"900px\""), std::string::npos);
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(PlotCli, BadInputExitsTwoWithOneLine) {
  const auto dir = test::temp_dir("plot-bad");
  const auto out = dir / "r";
  ASSERT_EQ(test::run_command(kForage + " run " + thesis_file("s1-one-static") + " --out " + out.string()).status, 0);
  for (const std::string& args : std::vector<std::string>{"plot", "plot " + (dir / "missing").string(),
                                                         "plot " + out.string() + " --only maps",
                                                         "plot " + out.string() + " --width 50",
                                                         "plot " + out.string() + " --threads 0",
                                                         "plot " + out.string() + " --threads 1.5"}) {
    const auto r = test::run_command(kForage + " " + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.out;
    EXPECT_EQ(count_lines(r.out), 1) << args << ": " << r.out;
  }
  std::ofstream(out / "trajectory.csv") << "robot,t,x,y,yaw,v_left,v_right,mode\nr1,0,oops,0,0,0,0,go\n";
  const auto r = test::run_command(kForage + " plot " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(r.out, (out / "trajectory.csv").string() + ":2: x: not a number: 'oops'\n");
}

}  // namespace
}  // namespace forage

#endif  // FORAGE_BINARY
