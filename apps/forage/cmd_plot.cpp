#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "forage/io/figures.hpp"
#include "forage/io/run_reader.hpp"
#include "forage/io/run_writers.hpp"

namespace forage::cli {

namespace {

struct PlotOptions {
  std::string dir;
  std::string only;
  int width = io::FigureOptions{}.width;
  std::vector<std::string> plugins;  // a run of a plugin's planner names it in scenario.yaml
};

int plot(const PlotOptions& opt) {
  load_plugins(opt.plugins);
  const io::RunRecord run = io::read_run_directory(opt.dir);
  std::vector<io::Figure> figures(io::kAllFigures.begin(), io::kAllFigures.end());
  if (!opt.only.empty()) figures = {*io::figure_from_string(opt.only)};
  io::remove_stale_temporaries(opt.dir);  // a killed plot's half-written figures
  io::write_figures(opt.dir, figures, run.scenario, run.trace, {.width = opt.width});
  std::string written;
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
  add_plugin_option(cmd, opt->plugins);
  return [cmd, opt]() { return *cmd ? plot(*opt) : -1; };
}

}  // namespace forage::cli
