// Every planner on every thesis scenario over several seeds, against a table of expected
// outcomes (OMPL's 2-D planner tests). A known trap is expected to end `stuck` for a planner
// that cannot escape it. Every trajectory must also be physically valid. Then the installed
// conformance suite on every built-in planner.

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <map>

#include "forage/metrics/metrics.hpp"
#include "forage/planning/registry.hpp"
#include "forage/testing/conformance.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

struct Expectation {
  std::string scenario;
  std::string planner;
  RobotStatus outcome;
};

// The thesis's findings (its chapter 5). The classical potential field passes a disc off its
// line, balances in front of a disc on its line, and is caught by L and U walls. BFO passes
// discs, on its line or not, static or moving, and is caught by two close discs and by L and U
// walls. SWBFO reaches the goal everywhere, and so do Bug2 and TangentBug, the complete references. (Rates over 20 seeds: thesis_claims_test.cpp.)
const std::vector<Expectation> kExpected = {
    {"s1-one-static", "apf", RobotStatus::Reached},
    {"s1-on-line", "apf", RobotStatus::Stuck},
    {"s2-l-shape", "apf", RobotStatus::Stuck},
    {"s2-u-shape", "apf", RobotStatus::Stuck},
    {"s1-one-static", "bfo", RobotStatus::Reached},
    {"s1-one-moving", "bfo", RobotStatus::Reached},
    {"s1-three", "bfo", RobotStatus::Reached},
    {"s1-on-line", "bfo", RobotStatus::Reached},
    {"s2-two-circles", "bfo", RobotStatus::Stuck},
    {"s2-l-shape", "bfo", RobotStatus::Stuck},
    {"s2-u-shape", "bfo", RobotStatus::Stuck},
    {"s1-one-static", "swbfo", RobotStatus::Reached},
    {"s1-one-moving", "swbfo", RobotStatus::Reached},
    {"s1-three", "swbfo", RobotStatus::Reached},
    {"s1-on-line", "swbfo", RobotStatus::Reached},
    {"s2-two-circles", "swbfo", RobotStatus::Reached},
    {"s2-l-shape", "swbfo", RobotStatus::Reached},
    {"s2-u-shape", "swbfo", RobotStatus::Reached},
    {"swarm-sharing", "swbfo", RobotStatus::Reached},
    {"s1-one-static", "bug2", RobotStatus::Reached},
    {"s1-one-moving", "bug2", RobotStatus::Reached},
    {"s1-three", "bug2", RobotStatus::Reached},
    {"s1-on-line", "bug2", RobotStatus::Reached},
    {"s2-two-circles", "bug2", RobotStatus::Reached},
    {"s2-l-shape", "bug2", RobotStatus::Reached},
    {"s2-u-shape", "bug2", RobotStatus::Reached},
    {"swarm-sharing", "bug2", RobotStatus::Reached},
    {"s1-one-static", "tangentbug", RobotStatus::Reached},
    {"s1-one-moving", "tangentbug", RobotStatus::Reached},
    {"s1-three", "tangentbug", RobotStatus::Reached},
    {"s1-on-line", "tangentbug", RobotStatus::Reached},
    {"s2-two-circles", "tangentbug", RobotStatus::Reached},
    {"s2-l-shape", "tangentbug", RobotStatus::Reached},
    {"s2-u-shape", "tangentbug", RobotStatus::Reached},
    {"swarm-sharing", "tangentbug", RobotStatus::Reached},
};

constexpr std::uint64_t kSeeds[] = {1, 2, 3};

class Conformance : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(Conformance, OutcomeAndPhysicalValidity) {
  const auto& [scenario_file, planner] = GetParam();
  for (std::uint64_t seed : kSeeds) {
    const Scenario s = test::with_planner(io::load_scenario(scenario_file), planner, seed);
    Simulation sim(s);
    const Trace& trace = sim.run();
    conformance::expect_physically_valid(s, sim.world(), trace);
    for (const RobotTrace& r : trace.robots) {
      for (const Expectation& e : kExpected) {
        if (e.scenario != s.name || e.planner != planner) continue;
        EXPECT_EQ(to_string(r.status), to_string(e.outcome)) << s.name << " " << planner << " seed " << seed;
        if (e.outcome == RobotStatus::Stuck) {
          // Stuck must be declared, not run into the timeout.
          EXPECT_LT(r.end_time, 0.5 * s.sim.max_time) << s.name << " " << planner << " seed " << seed;
        }
      }
    }
  }
}

std::vector<std::tuple<std::string, std::string>> all_cases() {
  std::vector<std::tuple<std::string, std::string>> cases;
  for (const auto& f : test::thesis_scenarios()) {
    for (std::string_view p : planner_names()) cases.emplace_back(f.string(), std::string(p));
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(ThesisScenarios, Conformance, ::testing::ValuesIn(all_cases()),
                         [](const auto& param_info) {
                           std::string n = std::filesystem::path(std::get<0>(param_info.param)).stem().string() + "_" +
                                           std::get<1>(param_info.param);
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

// A planner whose robots share state: each tick, the robots count off in the order they step,
// and each aims a metre to one side of its goal or the other by its number. Serially the robots
// step in one order every tick, so two serial runs agree (the suite's test before this one
// passed it); the suite must still find it out.
struct NoParams {};

struct CountOff {
  double t = -1.0;
  int next = 0;
};
CountOff count_off;  // every robot's: the fault

class CountsOff final : public LocalPlanner {
 public:
  CountsOff(NoParams, const PlannerContext& ctx) : speed_(0.5 * ctx.scale.max_speed) {}
  std::string_view name() const override { return "test-counts-off"; }
  PlanStep step(const Observation& obs) override {
    if (obs.t != count_off.t) count_off = {.t = obs.t, .next = 0};
    const int number = count_off.next++;
    PlanStep out;
    out.target = obs.goal + Vec2{0.0, number == 0 ? 1.0 : -1.0};
    out.max_speed = speed_;
    return out;
  }

 private:
  double speed_;
};

TEST(ConformanceSuite, FindsAPlannerWhoseRobotsShareState) {
  static const bool registered = [] {
    register_planner(planner_registration<NoParams, CountsOff>("test-counts-off", "robots that count off",
                                                               std::span<const ParamSpec<NoParams>>{}));
    return true;
  }();
  ASSERT_TRUE(registered);
  const Scenario s = conformance::open_field("test-counts-off", 7);
  Simulation a(s);
  Simulation b(s);
  const Trace& ta = a.run();
  const Trace& tb = b.run();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(ta.robots[i].samples.back().pose.position, tb.robots[i].samples.back().pose.position) << i;
  }
  EXPECT_NONFATAL_FAILURE(conformance::expect_deterministic(s), "do they share state?");
  // The trap world has one robot, which counts off alone.
  conformance::expect_deterministic(conformance::trap("test-counts-off", 7));
}

// The installed suite (forage/testing/conformance.hpp), which out-of-tree planners run too.
FORAGE_PLANNER_CONFORMANCE(Installed, "apf", "bfo", "swbfo", "bug2", "tangentbug", "swbfo[memory=0]");

}  // namespace
}  // namespace forage
