#include "forage/io/run_writers.hpp"
#include "forage/io/scenario_loader.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "forage/io/figures.hpp"
#include "forage/io/viewer.hpp"

namespace forage::io {

void write_trajectory_csv(std::ostream& out, const Trace& trace) {
  out << "robot,t,x,y,yaw,v_left,v_right,mode\n";
  std::size_t ticks = 0;
  for (const RobotTrace& r : trace.robots) ticks = std::max(ticks, r.samples.size());
  fmt::memory_buffer buf;
  for (std::size_t k = 0; k < ticks; ++k) {
    for (const RobotTrace& r : trace.robots) {
      if (k >= r.samples.size()) continue;
      const Sample& s = r.samples[k];
      fmt::format_to(std::back_inserter(buf), "{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}\n", r.name, s.t,
                     s.pose.position.x, s.pose.position.y, s.pose.yaw, s.v_left, s.v_right, s.mode);
    }
    if (buf.size() > (1u << 16)) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

namespace {

/// Rounds to 6 decimals, as the CSV does, so that JSON and CSV agree and stay byte-stable.
double round6(double v) { return std::round(v * 1e6) / 1e6; }

}  // namespace

void write_summary_json(std::ostream& out, const RunSummary& summary) {
  nlohmann::ordered_json j;
  j["scenario"] = summary.scenario;
  j["planner"] = summary.planner;
  j["seed"] = summary.seed;
  j["dt"] = summary.dt;
  auto& robots = j["robots"] = nlohmann::ordered_json::array();
  for (const RobotSummary& r : summary.robots) {
    robots.push_back({{"name", r.name},
                      {"status", std::string(to_string(r.status))},
                      {"reached", r.status == RobotStatus::Reached},
                      {"time", round6(r.time)},
                      {"path_length", round6(r.path_length)},
                      {"min_clearance", round6(r.min_clearance)},
                      {"local_minima", r.local_minima},
                      {"virtual_obstacles", r.virtual_obstacles}});
  }
  auto& vos = j["virtual_obstacles"] = nlohmann::ordered_json::array();
  for (const VirtualObstacle& v : summary.virtual_obstacles) {
    vos.push_back({{"x", round6(v.center.x)},
                   {"y", round6(v.center.y)},
                   {"radius", round6(v.radius)},
                   {"robot", summary.robots.at(v.robot).name},
                   {"t", round6(v.t)}});
  }
  j["cpu_seconds"] = round6(summary.cpu_seconds);
  out << j.dump(2) << '\n';
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path tmp = path;
  tmp += fmt::format(".tmp.{}", static_cast<long>(::getpid()));
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    f.flush();
    if (!f) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

void write_run_directory(const std::filesystem::path& dir, std::string_view scenario_text, const Scenario& scenario,
                         const Trace& trace, const RunSummary& summary) {
  std::filesystem::create_directories(dir);
  auto write = [&](const char* name, auto&& writer) {
    std::ostringstream s;
    writer(s);
    write_file_atomic(dir / name, s.str());
  };
  write("trajectory.csv", [&](std::ostream& s) { write_trajectory_csv(s, trace); });
  write_figures(dir, kAllFigures, scenario, trace);
  write("viewer.html", [&](std::ostream& s) { write_viewer_html(s, scenario, trace); });
  write_file_atomic(dir / "scenario.yaml", with_absolute_grid_paths(scenario_text, scenario));
  // Last: a summary.json present means the run directory is complete.
  write("summary.json", [&](std::ostream& s) { write_summary_json(s, summary); });
}

}  // namespace forage::io
