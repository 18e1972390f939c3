#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "forage/io/figures.hpp"
#include "forage/io/parallel_executor.hpp"
#include "forage/io/run_reader.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/io/scenario_loader.hpp"

namespace forage::cli {

namespace {

struct PlotOptions {
  std::string dir;
  std::string only;
  int width = io::FigureOptions{}.width;
  std::string scan;    ///< --scan ROBOT
  std::string memory;  ///< --memory ROBOT
  std::vector<std::string> plugins;  // a run of a plugin's planner names it in scenario.yaml
  int threads = 0;                   ///< --threads N; 0 = one per core
};

int plot(const PlotOptions& opt) {
  load_plugins(opt.plugins);
  const io::RunRecord run = io::read_run_directory(opt.dir);
  const io::FigureOptions options{.width = opt.width, .scan_robot = opt.scan};
  std::string written;
  if (!opt.memory.empty()) {
    // The memory figure alone: the others are the run's own, redrawn without --memory.
    const auto& robots = run.trace.robots;
    const auto robot = std::find_if(robots.begin(), robots.end(), [&](const RobotTrace& r) { return r.name == opt.memory; });
    if (robot == robots.end()) throw UsageError("--memory: no robot named '" + opt.memory.substr(0, 60) + "' in the run");
    const std::filesystem::path file = std::filesystem::path(opt.dir) / "memory.csv";
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
      throw UsageError("--memory: " + file.string() + " is missing: the run's planner kept no memory (swbfo, memory 1)");
    }
    const std::vector<io::MemoryRecord> memories = io::parse_memory_csv(io::read_text_file(file), file.string());
    const auto mine = std::find_if(memories.begin(), memories.end(), [&](const io::MemoryRecord& m) { return m.robot == opt.memory; });
    if (mine == memories.end()) throw UsageError("--memory " + opt.memory.substr(0, 60) + ": not in " + file.string());
    io::remove_stale_temporaries(opt.dir);
    const std::string stem = io::write_memory_figure(opt.dir, run.scenario, run.trace,
                                                     static_cast<std::size_t>(robot - robots.begin()), mine->runs, options);
    fmt::print("{}: {}.svg {}.png\n", opt.dir, stem, stem);
    return kExitOk;
  }
  std::vector<io::Figure> figures(io::kAllFigures.begin(), io::kAllFigures.end());
  if (!opt.only.empty()) figures = {*io::figure_from_string(opt.only)};
  io::remove_stale_temporaries(opt.dir);  // a killed plot's half-written figures
  const auto executor = io::make_parallel_executor(opt.threads);
  io::write_figures(opt.dir, figures, run.scenario, run.trace, options, executor.get());
  for (io::Figure f : figures) written += fmt::format(" {0}.svg {0}.png", io::to_string(f));
  fmt::print("{}:{}\n", opt.dir, written);
  return kExitOk;
}

}  // namespace

Action add_plot_command(CLI::App& app) {
  auto opt = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand("plot", "Redraw the figures of a run directory from its files");
  cmd->add_option("dir", opt->dir, "Run directory, as forage run --out wrote it")->required();
  cmd->add_option("--only", opt->only, "Only this figure: map|heading|distance")
      ->check(CLI::IsMember({"map", "heading", "distance"}));
  cmd->add_option("--width", opt->width, "Image width [px], 400 to 8000 (default 1200)")->check(CLI::Range(400, 8000));
  cmd->add_option("--scan", opt->scan, "ROBOT: the map shows that robot's last lidar scan (a lidar run's scans.csv)");
  cmd->add_option("--memory", opt->memory,
                  "ROBOT: draw only memory-ROBOT.svg/.png, what that robot believed at the end (memory.csv)")
      ->excludes("--only");
  cmd->add_option("--threads", opt->threads, "Worker threads drawing the figures (default one per core); the same bytes for any N")
      ->check(CLI::Range(1, 1024));
  add_plugin_option(cmd, opt->plugins);
  return [cmd, opt]() { return *cmd ? plot(*opt) : -1; };
}

}  // namespace forage::cli
