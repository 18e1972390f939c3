// runs.csv rows, their order, and the combinations of a bench.

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <string>
#include <system_error>
#include <unordered_map>

#include "forage/io/bench.hpp"
#include "forage/io/csv.hpp"
#include "forage/io/scenario_loader.hpp"

namespace forage::io {

namespace {

constexpr std::size_t kColumns = 19;
constexpr std::size_t kColumnsV3 = 18;  // without sensor
constexpr std::size_t kColumnsV2 = 17;  // without params_hash and sensor
constexpr std::size_t kColumnsV1 = 14;  // without time_ratio, score, scen_optimal_length, params_hash and sensor

void put_text(std::string& out, const std::string& s) { append_csv_field(out, s); }

void put_real(std::string& out, double v) { fmt::format_to(std::back_inserter(out), "{:.6f}", v); }

void put_optional(std::string& out, const std::optional<double>& v) {
  if (v) put_real(out, *v);
}

// Every column but cpu_seconds, each followed by a comma.
std::string result_part(const BenchRow& r) {
  std::string out;
  put_text(out, r.scenario);
  out += ',';
  put_text(out, r.planner);
  out += ',' + std::to_string(r.seed) + ',';
  put_text(out, r.robot);
  out += ',';
  put_text(out, r.status);
  out += ',';
  put_real(out, r.time);
  out += ',';
  put_real(out, r.path_length);
  out += ',';
  put_optional(out, r.optimal_length);
  out += ',';
  put_optional(out, r.length_ratio);
  out += ',';
  put_optional(out, r.time_ratio);
  out += ',';
  put_optional(out, r.score);
  out += ',' + std::to_string(r.local_minima) + ',' + std::to_string(r.virtual_obstacles) + ',';
  put_real(out, r.min_clearance);
  out += ',' + std::to_string(r.steps) + ',';
  return out;
}

template <class T>
bool parse_number(std::string_view s, T& out) {
  if (s.empty()) return false;
  const auto result = std::from_chars(s.data(), s.data() + s.size(), out);
  return result.ec == std::errc() && result.ptr == s.data() + s.size();
}

}  // namespace

std::string format_row(const BenchRow& r) {
  std::string out = result_part(r);
  put_real(out, r.cpu_seconds);
  out += ',';
  put_optional(out, r.scen_optimal_length);
  out += ',';
  put_text(out, r.params_hash);
  out += ',';
  put_text(out, r.sensor);
  out += '\n';
  return out;
}

std::string row_result(const BenchRow& r) {
  std::string out = result_part(r);
  put_optional(out, r.scen_optimal_length);
  out += ',';
  put_text(out, r.sensor);
  return out;
}

std::string run_label(const BenchRow& row) { return row.sensor == "omni" ? row.planner : row.planner + " @" + row.sensor; }

RunsFile parse_runs_csv(std::string_view text, const std::string& file) {
  RunsFile out;
  if (text.empty()) return out;
  CsvReader reader(text);
  std::vector<std::string> f;
  reader.next(f);
  if (!reader.complete()) {
    out.torn = true;  // killed while writing the header: as good as empty
    return out;
  }
  std::string joined;
  for (std::size_t k = 0; k < f.size(); ++k) joined += (k ? "," : "") + f[k];
  const bool v1 = joined == kRunsHeaderV1;
  const bool v2 = joined == kRunsHeaderV2;
  const bool v3 = joined == kRunsHeaderV3;
  const std::size_t columns = v1 ? kColumnsV1 : v2 ? kColumnsV2 : v3 ? kColumnsV3 : kColumns;
  if (joined != kRunsHeader && !v1 && !v2 && !v3) {
    throw ScenarioError(file, "", 1, 0, "not a forage runs.csv: the header should be " + std::string(kRunsHeader));
  }
  out.header_end = reader.end();
  out.old_header = v1 || v2 || v3;
  std::unordered_map<std::string, int> first_line;
  while (reader.next(f)) {
    const int line = static_cast<int>(reader.line());
    if (!reader.complete()) {
      out.torn = true;
      break;
    }
    const auto bad = [&](const std::string& what) { throw ScenarioError(file, "", line, 0, what); };
    if (f.size() != columns) {
      bad("a row needs " + std::to_string(columns) + " fields, got " + std::to_string(f.size()));
    }
    BenchRow r;
    r.scenario = f[0];
    r.planner = f[1];
    r.robot = f[3];
    r.status = f[4];
    double v = 0.0;
    if (!parse_number(f[2], r.seed)) bad("seed: not a non-negative integer: '" + f[2] + "'");
    const auto real = [&](std::size_t k, const char* name, double& to) {
      if (!parse_number(f[k], to) || !std::isfinite(to)) {
        bad(std::string(name) + ": not a finite number: '" + f[k].substr(0, 40) + "'");
      }
    };
    const auto optional_real = [&](std::size_t k, const char* name, std::optional<double>& to) {
      if (f[k].empty()) return;
      real(k, name, v);
      to = v;
    };
    real(5, "time", r.time);
    real(6, "path_length", r.path_length);
    optional_real(7, "optimal_length", r.optimal_length);
    optional_real(8, "length_ratio", r.length_ratio);
    // A V1 file lacks time_ratio and score after length_ratio: its later columns sit two left.
    const std::size_t o = v1 ? 0 : 2;
    if (!v1) {
      optional_real(9, "time_ratio", r.time_ratio);
      optional_real(10, "score", r.score);
    }
    if (!parse_number(f[9 + o], r.local_minima)) bad("local_minima: not a count: '" + f[9 + o] + "'");
    if (!parse_number(f[10 + o], r.virtual_obstacles)) bad("virtual_obstacles: not a count: '" + f[10 + o] + "'");
    real(11 + o, "min_clearance", r.min_clearance);
    if (!parse_number(f[12 + o], r.steps)) bad("steps: not a count: '" + f[12 + o] + "'");
    real(13 + o, "cpu_seconds", r.cpu_seconds);
    if (!v1) optional_real(16, "scen_optimal_length", r.scen_optimal_length);
    if (!v1 && !v2) r.params_hash = f[17];
    if (!v1 && !v2 && !v3) {
      if (f[18].empty()) bad("sensor: empty");
      r.sensor = f[18];
    }
    // A run's robot once: a repeated row would count twice in every rate and interval.
    std::string key = r.scenario + '\0' + run_label(r) + '\0' + f[2] + '\0' + r.robot;
    if (const auto [it, fresh] = first_line.try_emplace(std::move(key), line); !fresh) {
      bad("duplicate row: scenario " + r.scenario.substr(0, 60) + ", planner " + r.planner.substr(0, 20) + ", seed " +
          f[2] + ", robot " + r.robot.substr(0, 60) + " is also at line " + std::to_string(it->second));
    }
    out.rows.push_back(std::move(r));
    out.ends.push_back(reader.end());
  }
  return out;
}

RunsFile read_runs_csv(const std::filesystem::path& path) {
  return parse_runs_csv(read_text_file(path), path.string());
}

void sort_rows(std::vector<BenchRow>& rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const BenchRow& a, const BenchRow& b) {
    if (a.scenario != b.scenario) return a.scenario < b.scenario;
    if (a.planner != b.planner) return a.planner < b.planner;
    if (a.sensor != b.sensor) return a.sensor < b.sensor;
    return a.seed < b.seed;
  });
}

std::vector<std::uint64_t> parse_seeds(std::string_view text) {
  constexpr std::uint64_t kMaxSeeds = 1'000'000;
  const auto bad = [&](const std::string& what) { throw InputError("--seeds", "--seeds " + std::string(text) + ": " + what); };
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string_view item = text.substr(pos, comma - pos);
    const std::size_t dash = item.find('-');
    std::uint64_t lo = 0;
    std::uint64_t hi = 0;
    if (dash == std::string_view::npos) {
      if (!parse_number(item, lo)) bad("'" + std::string(item) + "' is not a seed (N or A-B)");
      hi = lo;
    } else if (!parse_number(item.substr(0, dash), lo) || !parse_number(item.substr(dash + 1), hi)) {
      bad("'" + std::string(item) + "' is not a range A-B of non-negative integers");
    }
    if (lo > hi) bad("the range " + std::string(item) + " is empty: its start is after its end");
    if (hi - lo >= kMaxSeeds || seeds.size() + (hi - lo + 1) > kMaxSeeds) bad("more than a million seeds");
    for (std::uint64_t s = lo;; ++s) {
      if (!seen.insert(s).second) bad("seed " + std::to_string(s) + " is listed twice");
      seeds.push_back(s);
      if (s == hi) break;
    }
    if (comma == text.size()) break;
    pos = comma + 1;
  }
  return seeds;
}

Shard parse_shard(std::string_view text) {
  const auto bad = [&](const std::string& what) { throw InputError("--shard", "--shard " + std::string(text) + ": " + what); };
  const std::size_t slash = text.find('/');
  Shard s;
  if (slash == std::string_view::npos || !parse_number(text.substr(0, slash), s.index) ||
      !parse_number(text.substr(slash + 1), s.count)) {
    bad("expected I/K, two non-negative integers");
  }
  if (s.count == 0) bad("K must be >= 1");
  if (s.index >= s.count) bad("I must be < K (shards are numbered 0 to K-1)");
  return s;
}

std::vector<BenchJob> bench_jobs(std::size_t scenarios, std::size_t planners, std::span<const std::uint64_t> seeds,
                                 Shard shard) {
  std::vector<BenchJob> jobs;
  std::size_t index = 0;
  for (std::size_t s = 0; s < scenarios; ++s) {
    for (std::size_t p = 0; p < planners; ++p) {
      for (const std::uint64_t seed : seeds) {
        if (index % shard.count == shard.index) jobs.push_back({index, s, p, seed});
        ++index;
      }
    }
  }
  return jobs;
}

}  // namespace forage::io
