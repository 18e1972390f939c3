#include "forage/io/run_writers.hpp"
#include "forage/io/scenario_loader.hpp"
#include "forage/planning/memory_map.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "forage/error.hpp"
#include "forage/io/csv.hpp"
#include "forage/io/scenario_writer.hpp"
#include "forage/planning/registry.hpp"
#include "forage/io/figures.hpp"
#include "forage/io/viewer.hpp"

namespace forage::io {

void write_trajectory_csv(std::ostream& out, const Trace& trace) {
  out << "robot,t,x,y,yaw,v_left,v_right,mode\n";
  std::size_t ticks = 0;
  for (const RobotTrace& r : trace.robots) ticks = std::max(ticks, r.samples.size());
  std::vector<std::string> names;  // as CSV fields: a robot named "r,1" is quoted
  for (const RobotTrace& r : trace.robots) names.push_back(csv_field(r.name));
  fmt::memory_buffer buf;
  // A mode is a planner's static string, as a CSV field: a plugin's might hold a comma too.
  // Consecutive rows mostly share it.
  std::string_view mode;
  std::string mode_field = csv_field(mode);
  for (std::size_t k = 0; k < ticks; ++k) {
    for (std::size_t i = 0; i < trace.robots.size(); ++i) {
      const RobotTrace& r = trace.robots[i];
      if (k >= r.samples.size()) continue;
      const Sample& s = r.samples[k];
      if (s.mode != mode) {
        mode = s.mode;
        mode_field = csv_field(mode);
      }
      // The format compiled: parsed once, not for each of the millions of rows of a swarm's run.
      fmt::format_to(std::back_inserter(buf), FMT_COMPILE("{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}\n"), names[i],
                     s.t, s.pose.position.x, s.pose.position.y, s.pose.yaw, s.v_left, s.v_right, mode_field);
    }
    if (buf.size() > (1u << 16)) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

void write_scans_csv(std::ostream& out, const Trace& trace) {
  std::string buf = "robot,t,x,y,yaw,ranges\n";
  for (const RobotTrace& r : trace.robots) {
    const std::string name = csv_field(r.name);
    for (const ScanRecord& s : r.scans) {
      fmt::format_to(std::back_inserter(buf), "{},{:.6f},{:.6f},{:.6f},{:.6f},", name, s.t, s.pose.position.x,
                     s.pose.position.y, s.pose.yaw);
      for (std::size_t k = 0; k < s.ranges.size(); ++k) {
        if (k > 0) buf += ' ';
        const double v = s.ranges[k];
        if (std::isinf(v)) buf += v > 0.0 ? "inf" : "-inf";
        else fmt::format_to(std::back_inserter(buf), "{:.3f}", v);
      }
      buf += '\n';
      if (buf.size() > (1u << 16)) {
        out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
        buf.clear();
      }
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

std::vector<MemoryRun> memory_runs(const RobotMemory& m) {
  std::vector<MemoryRun> out;
  // Runs join cells that the file could not tell apart: the same flags and the same log-odds
  // at its 2 decimals.
  const auto rounded = [](float v) { return std::round(static_cast<double>(v) * 100.0) / 100.0 + 0.0; };
  std::int32_t last_ix = 0, last_iy = 0;
  for (const MemoryCell& c : m.cells) {
    const double l = rounded(c.log_odds);
    if (!out.empty() && c.iy == last_iy && c.ix == last_ix + 1 && out.back().flags == c.flags && out.back().log_odds == l) {
      ++out.back().cells;
    } else {
      out.push_back({.corner = {m.origin.x + c.ix * m.resolution, m.origin.y + c.iy * m.resolution},
                     .cell = m.resolution,
                     .cells = 1,
                     .flags = c.flags,
                     .log_odds = l});
    }
    last_ix = c.ix;
    last_iy = c.iy;
  }
  return out;
}

std::string memory_flag_names(std::uint8_t flags) {
  static constexpr std::pair<std::uint8_t, std::string_view> kNames[] = {
      {kMapSeen, "seen"}, {kMapRoomy, "roomy"}, {kMapTight, "tight"}, {kMapSolid, "solid"}, {kMapClosed, "closed"}};
  std::string out;
  for (const auto& [bit, name] : kNames) {
    if ((flags & bit) == 0) continue;
    if (!out.empty()) out += '|';
    out += name;
  }
  return out;
}

void write_memory_csv(std::ostream& out, std::span<const RobotMemory> memories) {
  std::string buf = "robot,x,y,cell,cells,flags,log_odds\n";
  for (const RobotMemory& m : memories) {
    const std::string name = csv_field(m.robot);
    for (const MemoryRun& r : memory_runs(m)) {
      fmt::format_to(std::back_inserter(buf), "{},{:.6f},{:.6f},{:.6f},{},{},{:.2f}\n", name, r.corner.x, r.corner.y,
                     r.cell, r.cells, memory_flag_names(r.flags), r.log_odds);
      if (buf.size() > (1u << 16)) {
        out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
        buf.clear();
      }
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

namespace {

/// Rounds to 6 decimals, as the CSV does, so that JSON and CSV agree and stay byte-stable.
double round6(double v) { return std::round(v * 1e6) / 1e6; }

}  // namespace

void write_summary_json(std::ostream& out, const RunSummary& summary, const Scenario& scenario,
                        const Provenance& provenance) {
  nlohmann::ordered_json j;
  j["scenario"] = summary.scenario;
  j["planner"] = summary.planner;
  j["seed"] = summary.seed;
  j["dt"] = summary.dt;
  j["forage_version"] = provenance.version;
  j["command"] = provenance.command;
  // Exact, not rounded: they are inputs, and read back they must give the same run.
  auto& params = j["planner_params"] = nlohmann::ordered_json::object();
  for (const ParamInfo& p : planner_params(scenario.planner, scale_of(scenario))) params[p.key] = p.value;
  j["planner_params_hash"] = planner_params_hash(scenario.planner, scale_of(scenario));
  // The sensor as run, a --sensor override included; spec is what a bench's runs.csv records.
  const SensorParams& sensor = scenario.sensor;
  auto& sj = j["sensor"] = {{"model", std::string(to_string(sensor.model))}, {"range", sensor.range}};
  if (sensor.model == SensorModel::Lidar) {
    sj["fov"] = sensor.fov;
    sj["rays"] = sensor.rays;
    sj["range_min"] = sensor.range_min;
    sj["noise"] = sensor.noise;
    sj["dropout"] = sensor.dropout;
  }
  sj["spec"] = sensor_spec(sensor);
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
  if (summary.dds_dropped) {
    auto& d = j["dds_dropped"] = nlohmann::ordered_json::object();
    for (const auto& [reason, count] : *summary.dds_dropped) d[reason] = count;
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

namespace {

namespace fs = std::filesystem;

// "NAME.tmp.PID" (or ".NAME.old.PID"): the PID, when its process is gone.
bool is_stale(const std::string& file, std::string_view marker) {
  const std::size_t at = file.rfind(marker);
  if (at == std::string::npos) return false;
  const std::string digits = file.substr(at + marker.size());
  if (digits.empty() || digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  const auto pid = static_cast<pid_t>(std::stol(digits));
  return pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;
}

// What forage run writes into a run directory: only a directory holding nothing else (or
// stale temporaries of these) may be replaced by a new run.
bool is_run_file(const std::string& file) {
  static const std::string kFiles[] = {"trajectory.csv", "summary.json", "scenario.yaml", "scenario.given.yaml",
                                       "viewer.html",    "map.svg",      "map.png",       "heading.svg",
                                       "heading.png",    "distance.svg", "distance.png",  "scans.csv",
                                       "memory.csv"};
  for (const std::string& f : kFiles) {
    if (file == f || file.starts_with(f + ".tmp.")) return true;
  }
  // forage plot --memory ROBOT's figures.
  if (file.starts_with("memory-")) {
    for (const char* ext : {".svg", ".png"}) {
      const std::size_t at = file.find(ext, 7);
      if (at != std::string::npos && (at + 4 == file.size() || file.compare(at + 4, 5, ".tmp.") == 0)) return true;
    }
  }
  return false;
}

[[noreturn]] void bad_out(const fs::path& dir, const std::string& what) {
  throw InputError("--out", "--out " + dir.string() + ": " + what);
}

}  // namespace

namespace {

// Removes the entries of dir that keep(name) accepts and whose writer is gone. Only names
// forage makes are ever removed: a user's "notes.tmp.12" beside a run is left alone.
template <class Keep>
void remove_stale(const fs::path& dir, const Keep& keep) {
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string file = it->path().filename().string();
    if (keep(file)) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

}  // namespace

void remove_stale_temporaries(const fs::path& dir) {
  remove_stale(dir, [](const std::string& file) {
    return is_run_file(file) && file.find(".tmp.") != std::string::npos && is_stale(file, ".tmp.");
  });
}

namespace {

// Creates and removes a probe file in dir: the one sure test that it takes files.
bool can_write_in(const fs::path& dir) {
  const fs::path probe = dir / fmt::format(".forage-probe.tmp.{}", static_cast<long>(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return false;
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

}  // namespace

void require_writable_directory(const fs::path& dir) {
  if (dir.empty()) bad_out(dir, "must not be empty");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) bad_out(dir, "exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec)) bad_out(dir, "cannot create the directory" + (ec ? ": " + ec.message() : std::string()));
  if (!can_write_in(dir)) bad_out(dir, "cannot write in the directory: " + std::generic_category().message(errno));
}

void require_writable_file(const fs::path& path) {
  if (path.empty()) bad_out(path, "must not be empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) bad_out(path, "is a directory, not a file");
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) bad_out(path, "no such directory: " + parent.string());
  if (!can_write_in(parent)) bad_out(path, "cannot write in " + parent.string() + ": " + std::generic_category().message(errno));
}

std::string path_component(std::string_view name) {
  std::string out;
  for (char c : name.substr(0, 100)) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '_' || (c == '.' && !out.empty());
    out += safe ? c : '_';
  }
  return out.empty() ? "run" : out;
}

RunDirectory::RunDirectory(fs::path dir) : dir_(std::move(dir)) {
  if (dir_.empty()) bad_out(dir_, "must not be empty");
  // "out/run/" names the directory "run": drop the trailing separator, and resolve "." and ".."
  // so that the temporary goes beside the directory, not inside it.
  dir_ = fs::absolute(dir_).lexically_normal();
  if (!dir_.has_filename()) dir_ = dir_.parent_path();
  if (dir_ == dir_.root_path()) bad_out(dir_, "cannot replace the root directory");
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(dir_, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) bad_out(dir_, "exists and is not a directory");
    for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string file = it->path().filename().string();
      if (!is_run_file(file)) {
        bad_out(dir_, "holds '" + file + "', which no run writes: choose a new or empty directory, or a run's");
      }
    }
    if (ec) bad_out(dir_, "cannot read the directory: " + ec.message());
    if (::access(dir_.c_str(), W_OK) != 0) bad_out(dir_, "cannot be replaced: " + std::generic_category().message(errno));
  }
  const fs::path parent = dir_.parent_path();
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) made_.insert(made_.begin(), p);
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) {
    made_.clear();
    bad_out(dir_, "cannot create its parent directory" + (ec ? ": " + ec.message() : std::string()));
  }
  const std::string name = dir_.filename().string();
  remove_stale(parent, [&](const std::string& file) {
    return (file.starts_with("." + name + ".tmp.") && is_stale(file, ".tmp.")) ||
           (file.starts_with("." + name + ".old.") && is_stale(file, ".old."));
  });
  staging_ = parent / fmt::format(".{}.tmp.{}", dir_.filename().string(), static_cast<long>(::getpid()));
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec) {
    for (auto p = made_.rbegin(); p != made_.rend(); ++p) fs::remove(*p, ec);
    made_.clear();
    staging_.clear();
    bad_out(dir_, "cannot write in " + parent.string() + (ec ? ": " + ec.message() : std::string()));
  }
}

RunDirectory::~RunDirectory() {
  if (committed_) return;
  std::error_code ignored;
  if (!staging_.empty()) fs::remove_all(staging_, ignored);
  for (auto p = made_.rbegin(); p != made_.rend(); ++p) fs::remove(*p, ignored);  // only if empty
}

void RunDirectory::commit() {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir_, ec))) {
    // Swap the two directories in one step where the file system can (Linux renameat2); else
    // move the old one aside first, so that a kill in between leaves no mix, only no directory.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      fs::remove_all(staging_, ec);  // now the earlier run
      return;
    }
    const fs::path old = dir_.parent_path() / fmt::format(".{}.old.{}", dir_.filename().string(), static_cast<long>(::getpid()));
    fs::rename(dir_, old, ec);
    if (ec) throw std::runtime_error("cannot move " + dir_.string() + " aside: " + ec.message());
    fs::rename(staging_, dir_, ec);
    if (ec) throw std::runtime_error("cannot rename " + staging_.string() + " to " + dir_.string() + ": " + ec.message());
    committed_ = true;
    fs::remove_all(old, ec);
    return;
  }
  fs::rename(staging_, dir_, ec);
  if (ec) throw std::runtime_error("cannot rename " + staging_.string() + " to " + dir_.string() + ": " + ec.message());
  committed_ = true;
}

void write_files(std::span<const FileJob> jobs, Executor* executor) {
  std::vector<std::exception_ptr> errors(jobs.size());
  auto make = [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      try {
        write_file_atomic(jobs[k].path, jobs[k].bytes());
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  if (executor != nullptr) executor->parallel_for(jobs.size(), make);
  else make(0, jobs.size());
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

void write_run_directory(RunDirectory& run, std::string_view scenario_text, const Scenario& scenario,
                         const Trace& trace, const RunSummary& summary, const Provenance& provenance,
                         const RunExtras& extras) {
  const fs::path& dir = run.staging();
  auto streamed = [&](const char* name, auto writer) {
    return FileJob{dir / name, [writer] {
                     std::ostringstream s;
                     writer(s);
                     return std::move(s).str();
                   }};
  };
  // The largest first, so that the last to start are small: at 1,000 robots for 120 s the
  // trajectory is 170 MB and the viewer 73 MB.
  std::vector<FileJob> jobs;
  jobs.push_back(streamed("trajectory.csv", [&](std::ostream& s) { write_trajectory_csv(s, trace); }));
  jobs.push_back(streamed("viewer.html", [&](std::ostream& s) { write_viewer_html(s, scenario, trace); }));
  for (FileJob& f : figure_files(dir, kAllFigures, scenario, trace, {.scan_robot = extras.scan_robot})) {
    jobs.push_back(std::move(f));
  }
  const bool scans = std::any_of(trace.robots.begin(), trace.robots.end(), [](const RobotTrace& r) { return !r.scans.empty(); });
  if (scans) jobs.push_back(streamed("scans.csv", [&](std::ostream& s) { write_scans_csv(s, trace); }));
  if (!extras.memories.empty()) {
    jobs.push_back(streamed("memory.csv", [&](std::ostream& s) { write_memory_csv(s, extras.memories); }));
  }
  jobs.push_back({dir / "scenario.yaml", [&] { return scenario_yaml(resolved_scenario(scenario)); }});
  jobs.push_back({dir / "scenario.given.yaml", [&] { return with_absolute_grid_paths(scenario_text, scenario); }});
  write_files(jobs, extras.executor);
  // Last, though the directory appears whole: a summary.json present still means complete.
  write_files(std::array{streamed("summary.json", [&](std::ostream& s) { write_summary_json(s, summary, scenario, provenance); })});
  run.commit();
}

void write_run_directory(const fs::path& dir, std::string_view scenario_text, const Scenario& scenario,
                         const Trace& trace, const RunSummary& summary, const Provenance& provenance) {
  RunDirectory run(dir);
  write_run_directory(run, scenario_text, scenario, trace, summary, provenance);
}

}  // namespace forage::io
