// The swarm of processes over Cyclone DDS: forage swarm and forage agent as processes on the
// loopback interface only (config/cyclonedds-loopback.xml), each test in a domain of its own.
// Every process a test starts runs in its own process group, killed when the test ends however
// it ends, and every wait has a deadline: a broken run fails, it does not hang.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <thread>

#include <dds/dds.h>
#include "forage_msgs.h"
#include "test_support.hpp"

namespace forage {
namespace {

using namespace std::chrono_literals;

const std::string kTrio = FORAGE_SOURCE_DIR "/tests/dds/pocket-trio.yaml";

/// A domain for each test, apart from any other run of this suite on the machine.
std::uint32_t domain_for(std::uint32_t test) { return 40 + 4 * static_cast<std::uint32_t>(::getpid() % 40) + test; }

void use_loopback_config() {
  ::setenv("CYCLONEDDS_URI", "file://" FORAGE_SOURCE_DIR "/config/cyclonedds-loopback.xml", 1);
}

/// A child process in a process group of its own; the group is killed when this goes.
class Process {
 public:
  explicit Process(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::setpgid(pid_, pid_);
  }
  ~Process() {
    if (pid_ > 0) {
      ::kill(-pid_, SIGKILL);
      if (!done_) ::waitpid(pid_, nullptr, 0);
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  pid_t pid() const { return pid_; }
  /// The exit status, or -1 when it did not exit normally within the deadline (then killed).
  int wait(std::chrono::seconds deadline) {
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        done_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(20ms);
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  bool done_ = false;
};

/// Waits until a robot's state of tick `tick` or later is on the bus; false at the deadline.
bool wait_for_tick(dds_entity_t p, const char* robot, std::uint64_t tick, std::chrono::seconds deadline) {
  const dds_entity_t topic =
      dds_create_topic(p, &forage_msgs_msg_dds__RobotState__desc, "rt/forage/robot_state", nullptr, nullptr);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 64);
  const dds_entity_t reader = dds_create_reader(p, topic, qos, nullptr);
  dds_delete_qos(qos);
  bool seen = false;
  const auto t0 = std::chrono::steady_clock::now();
  while (!seen && std::chrono::steady_clock::now() - t0 < deadline) {
    void* buf[64] = {};
    dds_sample_info_t info[64];
    const dds_return_t n = dds_take(reader, buf, info, 64, 64);
    for (dds_return_t k = 0; k < n; ++k) {
      const auto* s = static_cast<const forage_msgs_msg_dds__RobotState_*>(buf[k]);
      if (info[k].valid_data && std::string(s->robot) == robot && s->tick >= tick) seen = true;
    }
    if (n > 0) dds_return_loan(reader, buf, n);
    std::this_thread::sleep_for(1ms);
  }
  dds_delete(reader);
  return seen;
}

bool wait_for_tick(std::uint32_t domain, const char* robot, std::uint64_t tick, std::chrono::seconds deadline) {
  const dds_entity_t p = dds_create_participant(domain, nullptr, nullptr);
  if (p < 0) return false;
  const bool seen = wait_for_tick(p, robot, tick, deadline);
  dds_delete(p);
  return seen;
}

std::vector<std::string> swarm_args(const std::filesystem::path& out, std::uint32_t domain,
                                    std::vector<std::string> more = {}) {
  std::vector<std::string> a = {FORAGE_BINARY, "swarm", kTrio, "--domain", std::to_string(domain), "--out", out.string()};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

std::string in_process_trajectory(const std::filesystem::path& dir) {
  const auto r = test::run_command(std::string(FORAGE_BINARY) + " run " + kTrio + " --out " + (dir / "in").string());
  EXPECT_EQ(r.status, 0) << r.out;
  return test::slurp(dir / "in" / "trajectory.csv");
}

TEST(DdsSwarm, LockstepTrajectoriesEqualTheInProcessRun) {
  use_loopback_config();
  const auto dir = test::temp_dir("dds-lockstep");
  Process swarm(swarm_args(dir / "dds", domain_for(0), {"--processes"}));
  ASSERT_EQ(swarm.wait(120s), 0);
  EXPECT_EQ(test::slurp(dir / "dds" / "trajectory.csv"), in_process_trajectory(dir));
  const std::string summary = test::slurp(dir / "dds" / "summary.json");
  EXPECT_NE(summary.find("\"dds_dropped\": {}"), std::string::npos) << summary;
  // The sharing the test scenario is made for: r1 fills the pocket, so r2 is not trapped there.
  EXPECT_NE(summary.find("\"virtual_obstacles\": 1"), std::string::npos) << summary;
  // Its provenance, as forage run's: the command that made it.
  const auto command = summary.find("\"command\": \"");
  ASSERT_NE(command, std::string::npos) << summary;
  EXPECT_NE(summary.substr(command, summary.find('\n', command) - command).find(" swarm "), std::string::npos) << summary;
}

TEST(DdsSwarm, LockstepWithLatencyEqualsTheInProcessRunWithIt) {
  use_loopback_config();
  const auto dir = test::temp_dir("dds-latency");
  Process swarm(swarm_args(dir / "dds", domain_for(1), {"--processes", "--latency", "2"}));
  ASSERT_EQ(swarm.wait(120s), 0);
  // The same scenario with swarm.latency 2, in one process.
  const auto scenario = dir / "latency.yaml";
  {
    std::ofstream f(scenario);
    f << test::slurp(kTrio) << "swarm: {latency: 2}\n";
  }
  const auto r = test::run_command(std::string(FORAGE_BINARY) + " run " + scenario.string() + " --out " +
                                   (dir / "in-latency").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(test::slurp(dir / "dds" / "trajectory.csv"), test::slurp(dir / "in-latency" / "trajectory.csv"));
  // Two seconds of latency reach r2 after it has met the pocket: not the run without it.
  EXPECT_NE(test::slurp(dir / "dds" / "trajectory.csv"), in_process_trajectory(dir));
}

TEST(DdsSwarm, LockstepUnderTheLidarEqualsTheInProcessRun) {
  // Each agent casts its scan in its own copy of the world, against the others' bodies as the
  // bus tells them, with noise and dropouts from its own stream: the run in one process again.
  use_loopback_config();
  const auto dir = test::temp_dir("dds-lidar");
  const std::string sensor = "lidar[fov=4.71,rays=180,noise=0.02,dropout=0.05]";
  Process swarm(swarm_args(dir / "dds", domain_for(5), {"--processes", "--sensor", sensor}));
  ASSERT_EQ(swarm.wait(180s), 0);
  const auto r = test::run_command(std::string(FORAGE_BINARY) + " run " + kTrio + " --sensor '" + sensor + "' --out " +
                                   (dir / "in-lidar").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(test::slurp(dir / "dds" / "trajectory.csv"), test::slurp(dir / "in-lidar" / "trajectory.csv"));
  // Not the omni run: the sensor reached the agents.
  EXPECT_NE(test::slurp(dir / "dds" / "trajectory.csv"), in_process_trajectory(dir));
  EXPECT_NE(test::slurp(dir / "dds" / "summary.json").find("\"spec\": \"" + sensor + "\""), std::string::npos);
}

TEST(DdsSwarm, RealtimeRobotsReachTheirGoals) {
  use_loopback_config();
  const auto dir = test::temp_dir("dds-realtime");
  const std::string pair = FORAGE_SOURCE_DIR "/tests/dds/dash-pair.yaml";
  Process swarm({FORAGE_BINARY, "swarm", pair, "--processes", "--clock", "realtime", "--domain",
                 std::to_string(domain_for(4)), "--out", (dir / "dds").string()});
  ASSERT_EQ(swarm.wait(60s), 0);
  const std::string summary = test::slurp(dir / "dds" / "summary.json");
  EXPECT_NE(summary.find("\"name\": \"a\",\n      \"status\": \"reached\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"name\": \"b\",\n      \"status\": \"reached\""), std::string::npos) << summary;
  // About 4.4 s at 20 ticks a second: one row a tick and robot, less the odd lost pose.
  const std::string csv = test::slurp(dir / "dds" / "trajectory.csv");
  const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_GT(rows, 150);
  EXPECT_LE(rows, 2 * 89 + 2);
}

TEST(DdsSwarm, AKilledAgentIsLostAndTheOthersGoOn) {
  use_loopback_config();
  const auto dir = test::temp_dir("dds-kill");
  const std::uint32_t domain = domain_for(2);
  Process recorder(swarm_args(dir / "dds", domain, {"--record-only", "--lost-timeout", "1"}));
  std::vector<std::unique_ptr<Process>> agents;
  for (const char* name : {"r1", "r2", "r3"}) {
    agents.push_back(std::make_unique<Process>(std::vector<std::string>{
        FORAGE_BINARY, "agent", kTrio, "--robot", name, "--domain", std::to_string(domain), "--lost-timeout", "1"}));
  }
  // r2 dies at its tick 100 (5 s), as the test sees it on the bus, 20 ticks before it would end.
  ASSERT_TRUE(wait_for_tick(domain, "r2", 100, 60s));
  ::kill(agents[1]->pid(), SIGKILL);
  ASSERT_EQ(recorder.wait(120s), 0);
  EXPECT_EQ(agents[0]->wait(30s), 0);
  EXPECT_EQ(agents[2]->wait(30s), 0);
  const std::string summary = test::slurp(dir / "dds" / "summary.json");
  const std::string r2_lost = "\"name\": \"r2\",\n      \"status\": \"lost\",\n      \"reached\": false,\n      \"time\": ";
  const auto r2 = summary.find(r2_lost);
  ASSERT_NE(r2, std::string::npos) << summary;
  const double lost_at = std::stod(summary.substr(r2 + r2_lost.size(), 12));
  EXPECT_GE(lost_at, 5.0);
  EXPECT_LT(lost_at, 26.7);  // when it reaches its goal in the whole run
  EXPECT_NE(summary.find("\"name\": \"r1\",\n      \"status\": \"reached\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"name\": \"r3\",\n      \"status\": \"reached\""), std::string::npos) << summary;
}

/// A participant of its own that writes raw samples as a hostile one would: names nobody has,
/// names others own, numbers that are not, and far more items than anyone should accept. Its
/// writers wait at most 10 ms for a reader. Returns the virtual obstacles it sent.
std::size_t play_rogue(std::uint32_t domain) {
  const dds_entity_t p = dds_create_participant(domain, nullptr, nullptr);
  if (p < 0) return 0;
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(10));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t state_topic =
      dds_create_topic(p, &forage_msgs_msg_dds__RobotState__desc, "rt/forage/robot_state", nullptr, nullptr);
  const dds_entity_t vo_topic =
      dds_create_topic(p, &forage_msgs_msg_dds__VirtualObstacles__desc, "rt/forage/virtual_obstacles", nullptr, nullptr);
  const dds_entity_t state_writer = dds_create_writer(p, state_topic, qos, nullptr);
  const dds_entity_t vo_writer = dds_create_writer(p, vo_topic, qos, nullptr);
  dds_delete_qos(qos);
  // Speaks once the robots have claimed their names: r1 computes its tick 2 only when every
  // process has had every robot's first state.
  if (!wait_for_tick(p, "r1", 2, 60s)) {
    dds_delete(p);
    return 0;
  }
  forage_msgs_msg_dds__RobotState_ pose{};
  std::snprintf(pose.header.frame_id, sizeof pose.header.frame_id, "map");
  forage_msgs_msg_dds__VirtualObstacle_ items[64];
  for (auto& v : items) v = {0.0, -10.0, 3.0};  // squarely in r2's way, were it believed
  forage_msgs_msg_dds__VirtualObstacles_ vos{};
  std::snprintf(vos.header.frame_id, sizeof vos.header.frame_id, "map");
  vos.items._length = vos.items._maximum = 64;
  vos.items._buffer = items;
  std::size_t sent = 0;
  for (std::uint64_t k = 0; sent < 1'000'000; ++k) {
    for (const char* name : {"r1", "r2", "intruder"}) {
      std::snprintf(pose.robot, sizeof pose.robot, "%s", name);
      pose.tick = k % 50;
      pose.x = std::numeric_limits<double>::quiet_NaN();
      pose.y = 0.0;
      dds_write(state_writer, &pose);
      pose.x = 1.0;  // a plausible pose under a name that is someone else's, or nobody's
      dds_write(state_writer, &pose);
      std::snprintf(vos.robot, sizeof vos.robot, "%s", name);
      vos.tick = k % 50;
      dds_write(vo_writer, &vos);
      sent += 64;
    }
  }
  dds_delete(p);
  return sent;
}

TEST(DdsSwarm, ARogueParticipantChangesNothing) {
  use_loopback_config();
  const auto dir = test::temp_dir("dds-rogue");
  const std::uint32_t domain = domain_for(3);
  std::size_t sent = 0;
  std::thread rogue([&] { sent = play_rogue(domain); });
  Process swarm(swarm_args(dir / "dds", domain, {"--processes"}));
  const int status = swarm.wait(120s);
  rogue.join();
  ASSERT_EQ(status, 0);
  EXPECT_GE(sent, 1'000'000u);
  EXPECT_EQ(test::slurp(dir / "dds" / "trajectory.csv"), in_process_trajectory(dir));
  const std::string summary = test::slurp(dir / "dds" / "summary.json");
  for (const char* reason : {"\"unknown_robot\"", "\"impostor\"", "\"not_finite\""}) {
    EXPECT_NE(summary.find(reason), std::string::npos) << reason << "\n" << summary;
  }
}

TEST(DdsSwarm, RejectsAnUnknownRobotAndAMissingMode) {
  const auto agent = test::run_command(std::string(FORAGE_BINARY) + " agent " + kTrio + " --robot nobody --domain 3");
  EXPECT_EQ(agent.status, 2);
  EXPECT_EQ(agent.out, "forage: --robot: no robot named 'nobody' in " + kTrio + "\n");
  const auto swarm = test::run_command(std::string(FORAGE_BINARY) + " swarm " + kTrio + " --domain 3");
  EXPECT_EQ(swarm.status, 2);
  EXPECT_EQ(swarm.out, "forage: give one of --processes and --record-only\n");
}

}  // namespace
}  // namespace forage
