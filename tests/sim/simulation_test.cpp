#include "forage/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "forage/generators/generators.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/metrics/metrics.hpp"
#include "forage/planning/registry.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

std::string csv_of(const Trace& trace) {
  std::ostringstream s;
  io::write_trajectory_csv(s, trace);
  return s.str();
}

Scenario open_field(std::vector<RobotSpec> robots) {
  Scenario s;
  s.name = "open";
  s.bounds = {{-50.0, -50.0}, {50.0, 50.0}};
  s.goal = Vec2{0.0, 40.0};
  s.robots = std::move(robots);
  s.planner.name = "apf";
  validate(s);
  return s;
}

TEST(Simulation, SameSeedGivesByteIdenticalTrajectories) {
  const Scenario s = test::with_planner(test::thesis("s2-u-shape"), "apf", 3);
  Simulation a(s);
  Simulation b(s);
  EXPECT_EQ(csv_of(a.run()), csv_of(b.run()));
}

TEST(Simulation, ReachesAGoalInOpenSpaceAndDocks) {
  Simulation sim(open_field({{.name = "r1", .start = {0.0, -40.0}}}));
  const Trace& t = sim.run();
  ASSERT_EQ(t.robots.size(), 1u);
  EXPECT_EQ(t.robots[0].status, RobotStatus::Reached);
  EXPECT_LE(distance(t.robots[0].samples.back().pose.position, {0.0, 40.0}), 2.0);
  // 78 m at 2 m/s, plus 0.5 s to accelerate: about 39.5 s.
  EXPECT_NEAR(t.robots[0].end_time, 39.5, 0.5);
}

TEST(Simulation, ResultsDoNotDependOnRobotOrder) {
  // Two robots that sense each other on the way: each one's trajectory must be the same
  // whichever comes first in the file.
  const RobotSpec a{.name = "a", .start = {-3.0, -40.0}};
  const RobotSpec b{.name = "b", .start = {3.0, -40.0}};
  Simulation ab(open_field({a, b}));
  Simulation ba(open_field({b, a}));
  const Trace& t1 = ab.run();
  const Trace& t2 = ba.run();
  for (int k = 0; k < 2; ++k) {
    const RobotTrace& x = t1.robots[k];
    const RobotTrace& y = t2.robots[1 - k];
    ASSERT_EQ(x.name, y.name);
    ASSERT_EQ(x.samples.size(), y.samples.size());
    for (std::size_t i = 0; i < x.samples.size(); ++i) {
      ASSERT_EQ(x.samples[i].pose.position, y.samples[i].pose.position) << x.name << " sample " << i;
    }
  }
}

TEST(Simulation, RobotsSeeEachOtherAsMovingDiscs) {
  // Head-on: each is in the other's way; neither may collide.
  Scenario s = open_field({{.name = "up", .start = {0.0, -40.0}, .goal = Vec2{0.0, 40.0}},
                           {.name = "down", .start = {0.3, 40.0}, .goal = Vec2{0.3, -40.0}}});
  Simulation sim(s);
  const Trace& t = sim.run();
  for (const RobotTrace& r : t.robots) EXPECT_NE(r.status, RobotStatus::Collided) << r.name;
}

TEST(Simulation, MaxTimeEndsARunWithTimeout) {
  Scenario s = open_field({{.name = "r1", .start = {0.0, -40.0}}});
  s.sim.max_time = 5.0;
  Simulation sim(s);
  const Trace& t = sim.run();
  EXPECT_EQ(t.robots[0].status, RobotStatus::Timeout);
  EXPECT_NEAR(t.robots[0].end_time, 5.0, 1e-9);
  EXPECT_EQ(t.robots[0].samples.size(), 101u);  // t = 0, 0.05, ..., 5.0
}

TEST(Simulation, SummaryAgreesWithTheSamples) {
  const Scenario s = test::with_planner(test::thesis("s1-one-static"), "apf", 1);
  Simulation sim(s);
  const Trace& t = sim.run();
  const RunSummary sum = summarize(s, t, 0.0);
  ASSERT_EQ(sum.robots.size(), 1u);
  const auto& samples = t.robots[0].samples;
  double length = 0.0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    length += distance(samples[k].pose.position, samples[k - 1].pose.position);
  }
  EXPECT_NEAR(sum.robots[0].path_length, length, 1e-9);
  EXPECT_EQ(sum.robots[0].status == RobotStatus::Reached,
            distance(samples.back().pose.position, t.robots[0].goal) <= s.goal_tolerance());
  EXPECT_GT(sum.robots[0].min_clearance, 0.0);
}

// A large swarm's trace is kept within a budget, so that forage run cannot fill the memory: every
// tick for every shipped scenario, fewer for a swarm, and a sparse trace is still one the body
// could drive, checked against the limits of the ticks between its samples.
TEST(Simulation, DefaultRecordEveryKeepsATraceWithinItsBudget) {
  EXPECT_EQ(default_record_every(io::load_scenario(test::source_dir() / "scenarios" / "maps" / "warehouse-fleet.yaml")), 1u);
  EXPECT_EQ(default_record_every(test::thesis("swarm-sharing")), 1u);
  const Scenario big = generate_swarm(5, 10000);
  EXPECT_EQ(default_record_every(big), 97u);  // 10,000 robots for 38,591 ticks in 4 M samples
  EXPECT_EQ(default_record_every(big, 20000), 0u);  // not even the ends: only those
  // It is the simulation's default: a library caller's swarm is bounded as forage run's is.
  EXPECT_EQ(Simulation(big).record_every(), 97u);
  EXPECT_EQ(Simulation(big, nullptr, {.record_every = 1}).record_every(), 1u);
  // A budget of 600 samples for swarm-sharing's 6 robots and 12,000 ticks: 98 samples a robot
  // besides its start and end, every 123rd tick.
  const Scenario s = test::with_planner(test::thesis("swarm-sharing"), "swbfo", 1);
  const std::size_t every = default_record_every(s, 600);
  EXPECT_EQ(every, 123u);
  Simulation full(s);
  EXPECT_EQ(full.record_every(), 1u);
  Simulation thin(s, nullptr, {.record_every = every});
  const Trace& a = full.run();
  const Trace& b = thin.run();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < b.robots.size(); ++i) {
    kept += b.robots[i].samples.size();
    // The counts are over every tick, recorded or not.
    EXPECT_EQ(b.robots[i].path_length, a.robots[i].path_length);
    EXPECT_EQ(b.robots[i].samples.back().pose.position, a.robots[i].samples.back().pose.position);
  }
  EXPECT_LE(kept, 600u);
  EXPECT_TRUE(check_physical_validity(s, make_world(s), a).empty());
  const auto v = check_physical_validity(s, make_world(s), b);
  EXPECT_TRUE(v.empty()) << v.front().robot << " at " << v.front().t << ": " << v.front().what;
}

/// The test planners have no parameters.
struct NoParams {};

/// Registers planner P (built from NoParams and its context) under name: once, however many
/// tests ask.
template <class P>
void register_test_planner(const std::string& name, const std::string& summary) {
  static const bool registered = [&] {
    register_planner(planner_registration<NoParams, P>(name, summary, std::span<const ParamSpec<NoParams>>()));
    return true;
  }();
  (void)registered;
}

/// Heads straight for its goal, and logs when it was stepped and when told its run ended.
struct FinishLog {
  std::vector<double> last_step;    // by robot: the time of its last step
  std::vector<double> finished_at;  // by robot: the last step's time when finished() came
  std::vector<int> finished;        // by robot: the calls of finished()
  std::vector<int> steps_after;     // by robot: steps after finished()
};
FinishLog* g_finish_log = nullptr;

class FinishLoggingPlanner : public LocalPlanner {
 public:
  FinishLoggingPlanner(NoParams, const PlannerContext& c) : robot_(c.robot_index) {}
  std::string_view name() const override { return "test-finish-log"; }
  PlanStep step(const Observation& obs) override {
    g_finish_log->last_step[robot_] = obs.t;
    if (g_finish_log->finished[robot_] > 0) ++g_finish_log->steps_after[robot_];
    PlanStep out;
    out.target = obs.goal;
    out.mode = "go";
    return out;
  }
  void finished() override {
    ++g_finish_log->finished[robot_];
    g_finish_log->finished_at[robot_] = g_finish_log->last_step[robot_];
  }

 private:
  std::uint32_t robot_;
};

// A planner is told once that its robot's run has ended, whether it reached or not, and is not
// stepped again: what lets swbfo free its field while the swarm runs on.
TEST(Simulation, APlannerIsToldOnceWhenItsRobotsRunEnds) {
  register_test_planner<FinishLoggingPlanner>("test-finish-log", "heads for its goal, logging finished()");
  // Three robots reach at different times; the fourth drives into a wall; the fifth, far from
  // its goal, is still driving at max_time.
  Scenario s = open_field({{.name = "a", .start = {0.0, 30.0}},
                           {.name = "b", .start = {0.0, 0.0}},
                           {.name = "c", .start = {20.0, -30.0}},
                           {.name = "d", .start = {-40.0, -40.0}, .goal = Vec2{-40.0, -20.0}},
                           {.name = "e", .start = {45.0, -45.0}, .goal = Vec2{-45.0, 45.0}}});
  s.obstacles.push_back({.shape = Wall{{{-48.0, -30.0}, {-32.0, -30.0}}, 1.0}, .velocity = {}});
  s.planner.name = "test-finish-log";
  s.sim.max_time = 50.0;  // c reaches at 35.7 s, e would at 62.9 s
  validate(s);
  constexpr std::size_t n = 5;
  FinishLog log{.last_step = std::vector<double>(n, -1.0),
                .finished_at = std::vector<double>(n, -1.0),
                .finished = std::vector<int>(n, 0),
                .steps_after = std::vector<int>(n, 0)};
  g_finish_log = &log;
  Simulation sim(s);
  const Trace& trace = sim.run();
  g_finish_log = nullptr;
  std::vector<RobotStatus> statuses;
  for (std::size_t i = 0; i < n; ++i) {
    const RobotTrace& r = trace.robots[i];
    statuses.push_back(r.status);
    EXPECT_EQ(log.finished[i], 1) << r.name;
    EXPECT_EQ(log.steps_after[i], 0) << r.name;
    // Told in the tick that ended it: its last step was planned one tick before its end.
    EXPECT_NEAR(log.finished_at[i], r.end_time - s.sim.dt, 1e-9) << r.name;
  }
  EXPECT_EQ(statuses, (std::vector<RobotStatus>{RobotStatus::Reached, RobotStatus::Reached, RobotStatus::Reached,
                                                RobotStatus::Collided, RobotStatus::Timeout}));
  EXPECT_LT(trace.robots[0].end_time, trace.robots[1].end_time);
  EXPECT_LT(trace.robots[1].end_time, trace.robots[2].end_time);
}

/// Stands still; robot 0 drops a virtual obstacle at its first step. Every robot logs the most
/// virtual obstacles it was given in a step, by their creator.
std::vector<std::set<std::uint32_t>>* g_vo_log = nullptr;

class DropsAVirtualObstacle : public LocalPlanner {
 public:
  DropsAVirtualObstacle(NoParams, const PlannerContext& c) : robot_(c.robot_index) {}
  std::string_view name() const override { return "test-drops-vo"; }
  PlanStep step(const Observation& obs) override {
    for (const VirtualObstacle& v : obs.virtual_obstacles) (*g_vo_log)[robot_].insert(v.robot);
    PlanStep out;
    out.target = obs.pose.position;
    out.mode = "stand";
    if (robot_ == 0 && !dropped_) {
      out.proposed.push_back({.center = obs.pose.position + Vec2{3.0, 0.0}, .radius = 1.0});
      dropped_ = true;
    }
    return out;
  }

 private:
  std::uint32_t robot_;
  bool dropped_ = false;
};

// A virtual obstacle marks a local minimum towards its robot's goal: it is shared with the
// robots whose goal is the same (within the goal tolerance), not with one heading elsewhere,
// and with no one when sharing is off.
TEST(Simulation, VirtualObstaclesAreSharedWithTheRobotsOfTheSameGoal) {
  register_test_planner<DropsAVirtualObstacle>("test-drops-vo", "stands; robot 0 drops a virtual obstacle");
  for (const bool share : {true, false}) {
    // a's goal; b's, a metre off it (within the 2 m tolerance); c's, across the field.
    Scenario s = open_field({{.name = "a", .start = {0.0, 0.0}},
                             {.name = "b", .start = {0.0, 4.0}, .goal = Vec2{1.0, 40.0}},
                             {.name = "c", .start = {4.0, 0.0}, .goal = Vec2{0.0, -40.0}}});
    s.planner.name = "test-drops-vo";
    s.swarm.share = share;
    s.sim.max_time = 1.0;
    validate(s);
    std::vector<std::set<std::uint32_t>> seen(3);
    g_vo_log = &seen;
    Simulation sim(s);
    const Trace& trace = sim.run();
    g_vo_log = nullptr;
    ASSERT_EQ(trace.virtual_obstacles.size(), 1u);
    EXPECT_EQ(seen[0], (std::set<std::uint32_t>{0})) << "share " << share;
    EXPECT_EQ(seen[1], share ? std::set<std::uint32_t>{0} : std::set<std::uint32_t>{}) << "share " << share;
    EXPECT_EQ(seen[2], std::set<std::uint32_t>{}) << "share " << share;
  }
}

// In the generated swarm world every robot has a goal of its own, so with memory 0 the robots
// place virtual obstacles, but sharing them changes nothing: share on and off drive the same
// trajectories (before, on a 100-robot world, 19 robots reached sharing, 59 not).
TEST(Simulation, RobotsOfDifferentGoalsShareNoVirtualObstacle) {
  Scenario s = generate_swarm(5, 100);
  s.robots.resize(10);  // its planner is swbfo, memory 0
  s.sim.max_time = 40.0;
  validate(s);
  std::string csv[2];
  for (const bool share : {true, false}) {
    s.swarm.share = share;
    Simulation sim(s);
    const Trace& trace = sim.run();
    if (share) {
      EXPECT_GE(trace.virtual_obstacles.size(), 5u);
    }
    csv[share ? 0 : 1] = csv_of(trace);
  }
  EXPECT_TRUE(csv[0] == csv[1]);
}

TEST(PhysicalValidity, FlagsAnImpossibleTrace) {
  const Scenario s = test::thesis("s1-one-static");
  const World w = make_world(s);
  Trace t;
  t.dt = 0.05;
  RobotTrace r;
  r.name = "r1";
  r.samples.push_back({0.0, {{50.0, -90.0}, 0.0}});
  r.samples.push_back({0.05, {{50.5, -90.0}, 0.0}});      // 0.5 m in 0.05 s: too fast
  r.samples.push_back({0.10, {{50.55, -89.95}, 0.0}});    // moves sideways
  r.samples.push_back({0.15, {{0.0, 50.0}, 0.0}});        // teleports into the disc
  t.robots.push_back(r);
  const auto v = check_physical_validity(s, w, t);
  ASSERT_GE(v.size(), 3u);
  std::string all;
  for (const auto& x : v) all += x.what + "\n";
  EXPECT_NE(all.find("exceeds max_wheel_speed*dt"), std::string::npos) << all;
  EXPECT_NE(all.find("sideways slip"), std::string::npos) << all;
  EXPECT_NE(all.find("overlaps an obstacle"), std::string::npos) << all;
}

}  // namespace
}  // namespace forage
