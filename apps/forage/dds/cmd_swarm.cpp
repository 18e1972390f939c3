// forage swarm: one agent process per robot and a recorder that writes the usual run directory
// (docs/dds.md). With --record-only it records agents started elsewhere (docs/distributed.md).

#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <filesystem>
#include <memory>

#include "dds/dds_options.hpp"
#include "forage/io/cpu_time.hpp"
#include "forage/io/parallel_executor.hpp"
#include "forage/io/provenance.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/io/scenario_loader.hpp"

namespace forage::cli {

namespace {

struct SwarmOptions {
  DdsCliOptions common;
  bool processes = false;
  bool record_only = false;
  std::string out;
};

/// The agents this command started. Whatever ends the run, none outlives it: each also dies with
/// its parent (PR_SET_PDEATHSIG), and the destructor kills those still running.
class Children {
 public:
  ~Children() {
    for (const pid_t pid : pids_) kill(pid, SIGKILL);
    reap(0.0);
  }

  void spawn(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(fmt::format("fork: {}", std::strerror(errno)));
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(1);  // the parent died before prctl
      execv("/proc/self/exe", argv.data());
      _exit(127);
    }
    pids_.push_back(pid);
  }

  /// Waits up to `seconds` for the children to exit; returns how many exited with a failure.
  int reap(double seconds) {
    int failed = 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (!pids_.empty()) {
      for (std::size_t k = 0; k < pids_.size();) {
        int status = 0;
        rusage usage{};
        const pid_t r = wait4(pids_[k], &status, WNOHANG, &usage);
        if (r == pids_[k] || (r < 0 && errno == ECHILD)) {
          if (r == pids_[k]) {
            cpu_.push_back(static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                           1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec));
            if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed;
          }
          pids_.erase(pids_.begin() + static_cast<std::ptrdiff_t>(k));
        } else {
          ++k;
        }
      }
      if (pids_.empty() || std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > seconds) break;
      usleep(10'000);
    }
    return failed;
  }

  /// CPU time [s] of every child reaped.
  const std::vector<double>& cpu() const { return cpu_; }

 private:
  std::vector<pid_t> pids_;
  std::vector<double> cpu_;
};

/// The command line of robot `name`'s agent: the same file, overrides and DDS options as ours.
std::vector<std::string> agent_args(const DdsCliOptions& o, const std::string& name) {
  std::vector<std::string> a = {"forage", "agent", o.scenario, "--robot", name, "--domain",
                                std::to_string(o.dds.domain), "--clock", o.clock, "--lost-timeout",
                                fmt::format("{}", o.dds.lost_timeout)};
  if (!o.overrides.planner.empty()) a.insert(a.end(), {"--planner", o.overrides.planner});
  if (o.overrides.seed) a.insert(a.end(), {"--seed", std::to_string(*o.overrides.seed)});
  if (!o.overrides.share.empty()) a.insert(a.end(), {"--share", o.overrides.share});
  if (!o.overrides.sensor.empty()) a.insert(a.end(), {"--sensor", o.overrides.sensor});
  for (const std::string& p : o.overrides.params) a.insert(a.end(), {"--param", p});
  if (o.latency) a.insert(a.end(), {"--latency", fmt::format("{}", *o.latency)});
  return a;
}

int run_swarm(SwarmOptions& opt) {
  if (opt.processes == opt.record_only) throw UsageError("give one of --processes and --record-only");
  std::string text;
  const Scenario scenario = load_dds_scenario(opt.common, text);
  const std::filesystem::path out =
      opt.out.empty() ? std::filesystem::path("out") / io::path_component(scenario.name) : std::filesystem::path(opt.out);
  io::RunDirectory run_dir(out);

  Children children;
  if (opt.processes) {
    for (const RobotSpec& r : scenario.robots) children.spawn(agent_args(opt.common, r.name));
  }
  const double cpu0 = io::process_cpu_seconds();
  dds::Recording rec = dds::run_recorder(scenario, opt.common.dds);
  RunSummary summary = summarize(scenario, rec.trace, io::process_cpu_seconds() - cpu0);
  summary.dds_dropped = rec.dropped;
  // Agents leave once they read the stop; one that does not is killed with the rest.
  const int failed = children.reap(10.0);
  // As forage run writes its directory: the command and machine in summary.json, and the files
  // made on every core (the same bytes as one after another).
  const auto executor = io::make_parallel_executor(0);
  io::write_run_directory(run_dir, text, scenario, rec.trace, summary,
                          {.command = io::command_line(), .machine = io::machine_description()},
                          {.executor = executor.get()});
  print_outcome(scenario, summary, out.string());
  if (!children.cpu().empty()) {
    double total = 0.0, most = 0.0;
    for (double c : children.cpu()) {
      total += c;
      most = std::max(most, c);
    }
    fmt::print("agents: {} processes, CPU per agent mean {:.3f}s max {:.3f}s; recorder {:.3f}s\n",
               children.cpu().size(), total / static_cast<double>(children.cpu().size()), most, summary.cpu_seconds);
  }
  std::uint64_t dropped = 0;
  for (const auto& [reason, n] : rec.dropped) dropped += n;
  if (dropped > 0 || !rec.lost.empty() || failed > 0) {
    fmt::print(stderr, "forage swarm: {} samples dropped, {} robots lost, {} agents failed\n", dropped,
               rec.lost.size(), failed);
  }
  return kExitOk;
}

}  // namespace

Action add_swarm_command(CLI::App& app) {
  auto opt = std::make_shared<SwarmOptions>();
  CLI::App* cmd = app.add_subcommand("swarm", "Run a scenario as a swarm of processes over DDS, and record it");
  add_dds_options(cmd, opt->common);
  cmd->add_flag("--processes", opt->processes, "Start one agent process per robot here");
  cmd->add_flag("--record-only", opt->record_only, "Start no agent: record agents started elsewhere");
  cmd->add_option("--out", opt->out, "Output directory (default out/<scenario name>)");
  return [cmd, opt]() {
    if (!*cmd) return -1;
    return run_swarm(*opt);
  };
}

}  // namespace forage::cli
