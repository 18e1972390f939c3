// The bench's statistics, report.md and success chart, all from runs.csv rows only.

#include <cairo.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <thread>

#include "forage/io/bench.hpp"
#include "forage/io/run_writers.hpp"
#include "figures/cairo_canvas.hpp"

namespace forage::io {

Interval wilson_interval(std::size_t k, std::size_t n, double z) {
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1.0) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

std::string suite_of(const std::string& scenario) {
  const auto dash = scenario.find_last_of('-');
  if (dash == std::string::npos || dash == 0 || dash + 1 == scenario.size()) return scenario;
  for (std::size_t k = dash + 1; k < scenario.size(); ++k) {
    if (scenario[k] < '0' || scenario[k] > '9') return scenario;
  }
  return scenario.substr(0, dash);
}

std::vector<BenchCell> bench_cells(std::span<const BenchRow> rows, bool by_suite) {
  struct Acc {
    BenchCell cell;
    std::set<std::pair<std::string, std::uint64_t>> runs;
    std::set<std::string> scenarios;
    std::vector<double> ratios;
    std::vector<double> times;
    std::vector<double> time_ratios;
    double score_sum = 0.0;
    std::size_t scored = 0;
  };
  std::map<std::string, std::set<std::string>> suites;  // suite -> its scenarios in rows
  if (by_suite) {
    for (const BenchRow& r : rows) suites[suite_of(r.scenario)].insert(r.scenario);
  }
  std::map<std::pair<std::string, std::string>, Acc> acc;  // ordered: the canonical order
  for (const BenchRow& r : rows) {
    std::string key = r.scenario;
    if (by_suite) {
      const std::string suite = suite_of(r.scenario);
      if (suites[suite].size() > 1) key = suite;
    }
    Acc& a = acc[{key, run_label(r)}];
    a.runs.insert({r.scenario, r.seed});
    a.scenarios.insert(r.scenario);
    ++a.cell.robots;
    if (r.score) {
      a.score_sum += *r.score;
      ++a.scored;
    }
    if (r.time_ratio) a.time_ratios.push_back(*r.time_ratio);
    if (r.status == "reached") {
      ++a.cell.reached;
      a.times.push_back(r.time);
      if (r.length_ratio) a.ratios.push_back(*r.length_ratio);
    } else if (r.status == "collided") {
      ++a.cell.collided;
    } else if (r.status == "stuck") {
      ++a.cell.stuck;
    } else if (r.status == "timeout") {
      ++a.cell.timeout;
    } else if (r.status == "unreachable") {
      ++a.cell.unreachable;
    }
  }
  std::vector<BenchCell> out;
  for (auto& [key, a] : acc) {
    BenchCell c = a.cell;
    c.scenario = key.first;
    c.planner = key.second;
    c.runs = a.runs.size();
    c.scenarios = a.scenarios.size();
    if (!a.ratios.empty()) {
      c.ratio_median = quantile(a.ratios, 0.5);
      c.ratio_p95 = quantile(a.ratios, 0.95);
    }
    if (!a.times.empty()) c.time_median = quantile(a.times, 0.5);
    if (!a.time_ratios.empty()) c.time_ratio_median = quantile(a.time_ratios, 0.5);
    if (a.scored > 0) c.score_mean = a.score_sum / static_cast<double>(a.scored);
    out.push_back(std::move(c));
  }
  return out;
}

namespace {

std::string md_cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

std::string rate(std::size_t k, std::size_t n) {
  const Interval ci = wilson_interval(k, n);
  return fmt::format("{:.1f}% [{:.1f}, {:.1f}]", 100.0 * static_cast<double>(k) / static_cast<double>(n),
                     100.0 * ci.lo, 100.0 * ci.hi);
}

std::string maybe(const std::optional<double>& v, const char* format) {
  return v ? fmt::format(fmt::runtime(format), *v) : std::string("–");
}

// 1,2,3,5,7,8 -> "1-3, 5, 7-8".
std::string ranges(const std::set<std::uint64_t>& values) {
  std::string out;
  for (auto it = values.begin(); it != values.end();) {
    const std::uint64_t lo = *it;
    std::uint64_t hi = lo;
    for (++it; it != values.end() && *it == hi + 1; ++it) hi = *it;
    out += (out.empty() ? "" : ", ") + (lo == hi ? std::to_string(lo) : fmt::format("{}-{}", lo, hi));
  }
  return out;
}

}  // namespace

std::string bench_report(std::span<const BenchRow> rows, const Provenance& provenance) {
  const std::vector<BenchCell> cells = bench_cells(rows, true);
  std::set<std::uint64_t> seeds;
  std::set<std::string> scenarios;
  std::set<std::string> planners;
  std::set<std::tuple<std::string, std::string, std::uint64_t>> runs;
  for (const BenchRow& r : rows) {
    seeds.insert(r.seed);
    scenarios.insert(r.scenario);
    planners.insert(run_label(r));
    runs.insert({r.scenario, run_label(r), r.seed});
  }
  std::string out = "# Bench report\n\n";
  out += fmt::format("- Command: `{}`\n", provenance.command);
  out += fmt::format("- Machine: {}\n", provenance.machine);
  out += fmt::format("- forage: {}\n", provenance.version);
  const auto count = [](std::size_t n, const char* one) { return fmt::format("{} {}{}", n, one, n == 1 ? "" : "s"); };
  out += fmt::format("- From runs.csv: {} in {}; {} x {}; seeds {}\n\n", count(rows.size(), "robot"),
                     count(runs.size(), "run"), count(scenarios.size(), "scenario"), count(planners.size(), "planner"),
                     seeds.empty() ? "none" : ranges(seeds));
  out +=
      "| scenario | planner | runs | robots | success | collision | stuck | timeout | unreachable "
      "| length ratio median | length ratio p95 | median time to goal [s] | median time / T_opt | mean BARN score |\n"
      "|---|---|--:|--:|---|---|---|---|---|--:|--:|--:|--:|--:|\n";
  for (const BenchCell& c : cells) {
    const std::string name = c.scenarios > 1 ? fmt::format("{} (suite of {})", c.scenario, c.scenarios) : c.scenario;
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(name),
                       md_cell(c.planner), c.runs, c.robots, rate(c.reached, c.robots), rate(c.collided, c.robots),
                       rate(c.stuck, c.robots), rate(c.timeout, c.robots), rate(c.unreachable, c.robots),
                       maybe(c.ratio_median, "{:.3f}"), maybe(c.ratio_p95, "{:.3f}"), maybe(c.time_median, "{:.1f}"),
                       maybe(c.time_ratio_median, "{:.2f}"), maybe(c.score_mean, "{:.4f}"));
  }
  out +=
      "\nEach rate is the share of robots (rows of runs.csv) that ended so: success = `reached`, "
      "collision = `collided`, and `stuck`, `timeout`, `unreachable` as the status says; in brackets "
      "its Wilson 95% score interval [%]. length ratio = path_length / optimal_length, the path "
      "driven over the shortest collision-free path with the map known, over the robots that "
      "reached their goal; p95 is its 95th percentile (linear interpolation, R's type 7). The "
      "median time to goal is over the robots that reached it, and so is the median of time / T_opt, with "
      "T_opt = optimal_length / max_wheel_speed, BARN's optimal time. The BARN score of a run is "
      "T_opt / clip(time, 4 T_opt, 8 T_opt) if the robot reached its goal, else 0 (the BARN "
      "Challenge's 2022-2023 rule; at most 0.25), averaged over every robot with an optimal length. – where there is nothing to take "
      "it over. A suite is the scenarios whose names differ only in a trailing number (as `forage "
      "generate` names them), pooled: its runs are its (scenario, seed) pairs. Definitions: docs/bench.md.\n\n"
      "![Success rate per scenario and planner](success.svg)\n";
  return out;
}

// --- the chart ----------------------------------------------------------------------------

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Rgb {
  double r, g, b;
};

// Okabe & Ito's colour-blind safe palette.
constexpr std::array<Rgb, 8> kColours = {{{0.0, 0.447, 0.698},
                                          {0.835, 0.369, 0.0},
                                          {0.0, 0.620, 0.451},
                                          {0.800, 0.475, 0.655},
                                          {0.337, 0.706, 0.914},
                                          {0.902, 0.624, 0.0},
                                          {0.941, 0.894, 0.259},
                                          {0.0, 0.0, 0.0}}};

struct Layout {
  std::vector<std::string> scenarios;
  std::vector<std::string> planners;
  double width = 0.0;
  double height = 460.0;
  double left = 70.0;
  double top = 56.0;
  double bottom = 110.0;  // rotated scenario names
  double bar = 22.0;
  double group_gap = 28.0;
  double legend = 150.0;

  double plot_height() const { return height - top - bottom; }
  double group_width() const { return static_cast<double>(planners.size()) * (bar + 4.0); }
  double y_of(double share) const { return top + (1.0 - share) * plot_height(); }
};

Layout layout_of(std::span<const BenchCell> cells) {
  Layout l;
  std::set<std::string> planners;
  for (const BenchCell& c : cells) {
    if (l.scenarios.empty() || l.scenarios.back() != c.scenario) l.scenarios.push_back(c.scenario);
    planners.insert(c.planner);
  }
  l.planners.assign(planners.begin(), planners.end());
  const double groups = static_cast<double>(std::max<std::size_t>(1, l.scenarios.size()));
  l.width = std::max(640.0, l.left + groups * (l.group_width() + l.group_gap) + l.group_gap + l.legend);
  return l;
}

void text_at(cairo_t* cr, double x, double y, const std::string& s, double size, double align, double angle = 0.0) {
  cairo_save(cr);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t te;
  cairo_text_extents(cr, s.c_str(), &te);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -align * te.x_advance, 0.36 * size);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

void draw_chart(cairo_t* cr, const Layout& l, std::span<const BenchCell> cells) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const double x0 = l.left;
  const double x1 = l.width - l.legend;
  cairo_set_source_rgb(cr, 0, 0, 0);
  text_at(cr, x0, 24.0, "Success rate per scenario and planner, with Wilson 95% intervals", 15.0, 0.0);
  // Grid and axis.
  cairo_set_line_width(cr, 1.0);
  for (int k = 0; k <= 5; ++k) {
    const double y = l.y_of(k / 5.0);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x1, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text_at(cr, x0 - 8.0, y, fmt::format("{}%", 20 * k), 12.0, 1.0);
  }
  cairo_save(cr);
  cairo_translate(cr, 18.0, l.top + 0.5 * l.plot_height());
  cairo_rotate(cr, -0.5 * kPi);
  text_at(cr, 0.0, 0.0, "success", 13.0, 0.5);
  cairo_restore(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, x0, l.top);
  cairo_line_to(cr, x0, l.y_of(0.0));
  cairo_line_to(cr, x1, l.y_of(0.0));
  cairo_stroke(cr);

  for (std::size_t g = 0; g < l.scenarios.size(); ++g) {
    const double gx = x0 + l.group_gap + static_cast<double>(g) * (l.group_width() + l.group_gap);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, gx + 0.5 * l.group_width(), l.y_of(0.0) + 14.0, l.scenarios[g], 12.0, 1.0, -kPi / 5.0);
    for (const BenchCell& c : cells) {
      if (c.scenario != l.scenarios[g] || c.robots == 0) continue;
      const std::size_t p = static_cast<std::size_t>(
          std::find(l.planners.begin(), l.planners.end(), c.planner) - l.planners.begin());
      const Rgb colour = kColours[p % kColours.size()];
      const double bx = gx + static_cast<double>(p) * (l.bar + 4.0);
      const double share = static_cast<double>(c.reached) / static_cast<double>(c.robots);
      cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
      cairo_rectangle(cr, bx, l.y_of(share), l.bar, l.y_of(0.0) - l.y_of(share));
      cairo_fill(cr);
      const Interval ci = wilson_interval(c.reached, c.robots);
      const double cx = bx + 0.5 * l.bar;
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 1.5);
      cairo_move_to(cr, cx, l.y_of(ci.lo));
      cairo_line_to(cr, cx, l.y_of(ci.hi));
      for (double share_end : {ci.lo, ci.hi}) {
        cairo_move_to(cr, cx - 5.0, l.y_of(share_end));
        cairo_line_to(cr, cx + 5.0, l.y_of(share_end));
      }
      cairo_stroke(cr);
    }
  }
  // Legend.
  for (std::size_t p = 0; p < l.planners.size(); ++p) {
    const Rgb colour = kColours[p % kColours.size()];
    const double y = l.top + 8.0 + 22.0 * static_cast<double>(p);
    cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
    cairo_rectangle(cr, x1 + 20.0, y - 7.0, 14.0, 14.0);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, x1 + 42.0, y, l.planners[p], 13.0, 0.0);
  }
}

std::string render_chart(std::span<const BenchCell> cells, bool png) {
  const Layout l = layout_of(cells);
  return detail::render_canvas(
      !png, static_cast<int>(std::ceil(l.width)), static_cast<int>(l.height),
      [&](cairo_t* cr) { draw_chart(cr, l, cells); }, "success chart");
}

}  // namespace

std::string success_chart_svg(std::span<const BenchCell> cells) { return render_chart(cells, false); }
std::string success_chart_png(std::span<const BenchCell> cells) { return render_chart(cells, true); }

void write_bench_outputs(const std::filesystem::path& dir, std::span<const BenchRow> rows,
                         const Provenance& provenance) {
  const std::vector<BenchCell> cells = bench_cells(rows, true);
  write_file_atomic(dir / "report.md", bench_report(rows, provenance));
  write_file_atomic(dir / "success.svg", success_chart_svg(cells));
  write_file_atomic(dir / "success.png", success_chart_png(cells));
}

}  // namespace forage::io
