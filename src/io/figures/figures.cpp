#include "forage/io/figures.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <tuple>
#include <variant>

#include "forage/error.hpp"
#include "forage/io/run_writers.hpp"
#include "forage/planning/memory_map.hpp"
#include "forage/sim/robot_step.hpp"
#include "figures/cairo_canvas.hpp"
#include "figures/grid_image.hpp"

namespace forage::io {

std::string_view to_string(Figure figure) {
  switch (figure) {
    case Figure::Map: return "map";
    case Figure::Heading: return "heading";
    case Figure::Distance: return "distance";
  }
  return "?";
}

std::optional<Figure> figure_from_string(std::string_view name) {
  for (Figure f : kAllFigures) {
    if (to_string(f) == name) return f;
  }
  return std::nullopt;
}

void FigureOptions::validate() const {
  if (width < 400 || width > 8000) {
    throw InputError("width", fmt::format("image width {} px is outside 400..8000", width));
  }
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// Dark2-like: no pure blue (virtual obstacles), green (goals) or red (failure markers).
constexpr std::array<std::string_view, 10> kPalette = {"#d95f02", "#7570b3", "#e7298a", "#1b9e77", "#a6761d",
                                                       "#e6ab02", "#66a61e", "#17becf", "#bc80bd", "#525252"};

}  // namespace

std::string_view robot_colour(std::size_t i) { return kPalette[i % kPalette.size()]; }

std::vector<double> unwrap_angles(std::span<const double> angles) {
  std::vector<double> out;
  out.reserve(angles.size());
  double turns = 0.0;  // whole turns added so far
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (i > 0) turns -= std::round((angles[i] - angles[i - 1]) / (2.0 * kPi));
    out.push_back(angles[i] + 2.0 * kPi * turns);
  }
  return out;
}

std::array<double, 5> swarm_percentiles(std::vector<double>& values) {
  std::array<double, 5> out;
  out.fill(std::numeric_limits<double>::quiet_NaN());
  constexpr std::array<double, 5> kShares = {0.10, 0.25, 0.50, 0.75, 0.90};
  const std::size_t n = values.size();
  if (n == 0) return out;
  for (std::size_t q = 0; q < kShares.size(); ++q) {
    // The nearest rank, ceil(share * n), less a hair: 0.1 * 30 is 3.0000000000000004.
    const auto rank = static_cast<std::size_t>(std::ceil(kShares[q] * static_cast<double>(n) - 1e-9));
    const auto k = static_cast<std::ptrdiff_t>(std::clamp<std::size_t>(rank, 1, n) - 1);
    std::nth_element(values.begin(), values.begin() + k, values.end());
    out[q] = values[static_cast<std::size_t>(k)];
  }
  return out;
}

namespace {

/// The round step (m x 10^e, m 1, 2 or 5) of at most about target steps over [lo, hi], hi > lo.
struct NiceStep {
  double step;
  long long m;
  int e;
  /// k steps, as one rounding (0.6, not 3 * 0.2), so that no error accumulates and 0 is 0.
  double times(long long k) const {
    const auto units = static_cast<double>(k * m);
    return e >= 0 ? units * std::pow(10.0, e) : units / std::pow(10.0, -e);
  }
};

NiceStep nice_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * magnitude;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw * (1.0 - 1e-9)) {
      step = m * magnitude;
      break;
    }
  }
  return {step, std::lround(step / magnitude), static_cast<int>(std::lround(std::log10(magnitude)))};
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const NiceStep s = nice_step(lo, hi, target);
  const auto first = static_cast<long long>(std::ceil(lo / s.step - 1e-9));
  const auto last = static_cast<long long>(std::floor(hi / s.step + 1e-9));
  std::vector<double> ticks;
  for (long long k = first; k <= last; ++k) ticks.push_back(s.times(k));
  return ticks;
}

TimeHistogram time_histogram(std::span<const double> times, double lo, double hi, int target) {
  TimeHistogram h;
  if (!(hi > lo)) {
    h.start = lo;
    h.counts.assign(1, static_cast<std::size_t>(std::count(times.begin(), times.end(), lo)));
    return h;
  }
  const NiceStep s = nice_step(lo, hi, target);
  // The multiples at or below lo and at or above hi, as times() gives them: the quotient's
  // guesses, then a step where rounding put them across.
  auto first = static_cast<long long>(std::floor(lo / s.step));
  if (s.times(first + 1) <= lo) ++first;
  if (s.times(first) > lo) --first;
  auto last = static_cast<long long>(std::ceil(hi / s.step));
  if (last - 1 > first && s.times(last - 1) >= hi) --last;
  if (s.times(last) < hi) ++last;
  last = std::max(last, first + 1);
  h.start = s.times(first);
  h.width = s.step;
  h.counts.assign(static_cast<std::size_t>(last - first), 0);
  for (const double t : times) {
    if (!(t >= lo && t <= hi)) continue;
    // The bin whose bounds, as times() gives them, hold t: the quotient's guess, then a step
    // either way where rounding put it across a bound.
    auto k = static_cast<long long>(std::floor(t / s.step)) - first;
    k = std::clamp<long long>(k, 0, last - first - 1);
    if (k > 0 && t < s.times(first + k)) --k;
    if (k + 1 < last - first && t >= s.times(first + k + 1)) ++k;
    ++h.counts[static_cast<std::size_t>(k)];
  }
  return h;
}

namespace {

struct Rgb {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
};

constexpr int hex_digit(char c) { return c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10; }

constexpr Rgb rgb(std::string_view hex) {
  auto byte = [&](std::size_t i) { return (hex_digit(hex[i]) * 16 + hex_digit(hex[i + 1])) / 255.0; };
  return {byte(1), byte(3), byte(5)};
}

constexpr Rgb kInk = rgb("#222222");
constexpr Rgb kGrid = rgb("#e8e8e8");
constexpr Rgb kOutside = rgb("#f3f3f3");
constexpr Rgb kObstacle = rgb("#4d4d4d");
constexpr Rgb kVirtualFill = rgb("#2f6fdf");
constexpr Rgb kVirtualEdge = rgb("#1f4fb4");
constexpr Rgb kVirtualText = rgb("#0b2a6f");
constexpr Rgb kGoal = rgb("#2ca02c");
constexpr Rgb kFail = rgb("#d62728");
constexpr Rgb kWhite = rgb("#ffffff");

/// A value as trajectory.csv stores it (fixed, 6 decimals), read back.
double as_csv(double v) {
  std::array<char, 64> buf{};
  const auto end = fmt::format_to_n(buf.data(), buf.size() - 1, "{:.6f}", v).out;
  double out = v;
  std::from_chars(buf.data(), end, out);
  return out;
}

/// A value as summary.json stores it, read back (run_writers' round6).
double as_json(double v) { return std::round(v * 1e6) / 1e6; }

struct RobotSeries {
  std::string name;
  std::size_t index = 0;
  Vec2 goal;
  RobotStatus status = RobotStatus::Running;
  double end_time = 0.0;
  std::vector<double> t;
  std::vector<Vec2> p;
  std::vector<double> heading;   // unwrapped [rad]
  std::vector<double> distance;  // to the goal [m]

  bool failed() const { return status == RobotStatus::Stuck || status == RobotStatus::Collided; }
};

/// A scan to draw: its robot, the pose, and each ray's direction and return as scans.csv has them.
struct ScanView {
  std::size_t robot = 0;
  double t = 0.0;
  Vec2 origin;
  std::vector<Vec2> directions;
  std::vector<double> ranges;  // +inf none, -inf too near
  double range_max = 0.0;
  double radius = 0.0;  // the body's [m]
};

struct RunView {
  const Scenario& scenario;
  std::vector<RobotSeries> robots;
  std::vector<VirtualObstacle> virtuals;
  double t_end = 0.0;  // the last sample's time [s]
  std::optional<ScanView> scan;
};

/// A range as scans.csv stores it (3 decimals), read back.
double as_scan_csv(double v) {
  if (std::isinf(v)) return v;
  std::array<char, 64> buf{};
  const auto end = fmt::format_to_n(buf.data(), buf.size() - 1, "{:.3f}", v).out;
  double out = v;
  std::from_chars(buf.data(), end, out);
  return out;
}

/// The last scan of robot `name`, or InputError naming what is missing.
ScanView last_scan(const Scenario& scenario, const Trace& trace, const std::string& name) {
  const auto it = std::find_if(trace.robots.begin(), trace.robots.end(), [&](const RobotTrace& r) { return r.name == name; });
  if (it == trace.robots.end()) throw InputError("--scan", "--scan: no robot named '" + name.substr(0, 60) + "' in the run");
  if (it->scans.empty()) {
    throw InputError("--scan", "--scan " + name.substr(0, 60) + ": the run recorded no scans (they are kept under the lidar)");
  }
  const ScanRecord& s = it->scans.back();
  const LaserScan geometry = lidar_geometry(scenario.sensor);
  ScanView v{.robot = static_cast<std::size_t>(it - trace.robots.begin()),
             .t = as_csv(s.t),
             .origin = {as_csv(s.pose.position.x), as_csv(s.pose.position.y)},
             .range_max = geometry.range_max,
             .radius = scenario.robot.radius};
  const double yaw = as_csv(s.pose.yaw);
  for (std::size_t k = 0; k < s.ranges.size(); ++k) {
    v.directions.push_back(from_angle(yaw + geometry.angle(k)));
    v.ranges.push_back(as_scan_csv(s.ranges[k]));
  }
  return v;
}

RunView prepare(const Scenario& scenario, const Trace& trace, const std::string& scan_robot = "") {
  RunView run{.scenario = scenario};
  if (!scan_robot.empty()) run.scan = last_scan(scenario, trace, scan_robot);
  for (std::size_t i = 0; i < trace.robots.size(); ++i) {
    const RobotTrace& r = trace.robots[i];
    RobotSeries s{.name = r.name, .index = i, .goal = r.goal, .status = r.status, .end_time = as_json(r.end_time)};
    std::vector<double> yaw;
    for (const Sample& sample : r.samples) {
      s.t.push_back(as_csv(sample.t));
      s.p.push_back({as_csv(sample.pose.position.x), as_csv(sample.pose.position.y)});
      yaw.push_back(as_csv(sample.pose.yaw));
      s.distance.push_back(distance(s.p.back(), s.goal));
    }
    s.heading = unwrap_angles(yaw);
    if (!s.t.empty()) run.t_end = std::max(run.t_end, s.t.back());
    run.robots.push_back(std::move(s));
  }
  for (const VirtualObstacle& v : trace.virtual_obstacles) {
    run.virtuals.push_back({.center = {as_json(v.center.x), as_json(v.center.y)},
                            .radius = as_json(v.radius),
                            .robot = v.robot,
                            .t = as_json(v.t)});
  }
  return run;
}

/// A plot area [px] and the data range it shows; y points up in the data, down on the page.
struct Axes {
  double left = 0.0;
  double top = 0.0;
  double width = 1.0;
  double height = 1.0;
  double x0 = 0.0;
  double x1 = 1.0;
  double y0 = 0.0;
  double y1 = 1.0;

  double px(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double py(double y) const { return top + (y1 - y) / (y1 - y0) * height; }
  Vec2 at(Vec2 p) const { return {px(p.x), py(p.y)}; }
  double right() const { return left + width; }
  double bottom() const { return top + height; }
};

/// A page: its size [px], one unit of line width and text size [px] (1 at 1200 px wide), the
/// plot area and its ticks.
struct Page {
  int width = 0;
  int height = 0;
  double u = 1.0;
  Axes axes;
  std::vector<double> x_ticks;
  std::vector<double> y_ticks;
};

/// About one tick per 80 u on each axis; with equal_steps (the map, whose scales are equal) the
/// y axis takes the x axis's step.
void place_ticks(Page& page, bool equal_steps) {
  const Axes& a = page.axes;
  const double spacing = 80.0 * page.u;
  page.x_ticks = nice_ticks(a.x0, a.x1, static_cast<int>(a.width / spacing));
  page.y_ticks = nice_ticks(a.y0, a.y1, static_cast<int>(a.height / spacing));
  if (equal_steps && page.x_ticks.size() > 1) {
    const double step = page.x_ticks[1] - page.x_ticks[0];
    page.y_ticks.clear();
    const auto first = static_cast<long long>(std::ceil(a.y0 / step - 1e-9));
    const auto last = static_cast<long long>(std::floor(a.y1 / step + 1e-9));
    for (long long k = first; k <= last; ++k) page.y_ticks.push_back(static_cast<double>(k) * step);
  }
}

// Margins around the plot area, in units u; the legend takes the right one.
constexpr double kLeft = 84.0;
constexpr double kRight = 260.0;
constexpr double kTop = 56.0;
constexpr double kBottom = 64.0;

void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

/// Fills the current path (fill at alpha), then outlines it with edge, width [px]: every marker
/// and disc of the figures is drawn so.
void fill_and_outline(cairo_t* cr, Rgb fill, double alpha, Rgb edge, double width) {
  set_colour(cr, fill, alpha);
  cairo_fill_preserve(cr);
  set_colour(cr, edge);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

enum class Align : std::uint8_t { Start, Middle, End };

/// Text at (x, y): h aligns it left/centre/right of x, v top/middle/bottom of y. vertical turns
/// it a quarter turn counter-clockwise about (x, y), for a y-axis label.
void draw_text(cairo_t* cr, double x, double y, const std::string& s, double size, Align h, Align v,
               bool bold = false, bool vertical = false) {
  cairo_save(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t te;
  cairo_text_extents(cr, s.c_str(), &te);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  cairo_translate(cr, x, y);
  if (vertical) cairo_rotate(cr, -kPi / 2.0);
  const double dx = h == Align::Start ? 0.0 : h == Align::Middle ? -te.x_advance / 2.0 : -te.x_advance;
  // Cap height is about 0.72 em in common sans faces: middle alignment centres capitals and digits.
  const double cap = 0.72 * size;
  const double dy = v == Align::Start ? cap : v == Align::Middle ? cap / 2.0 : -fe.descent;
  cairo_move_to(cr, dx, dy);
  cairo_show_text(cr, s.c_str());
  cairo_new_path(cr);  // show_text leaves a current point; the next arc must not join it
  cairo_restore(cr);
}

double text_width(cairo_t* cr, const std::string& s, double size, bool bold = false) {
  cairo_save(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t te;
  cairo_text_extents(cr, s.c_str(), &te);
  cairo_restore(cr);
  return te.x_advance;
}

/// A polyline through device points, thinned to points at least half a pixel apart (the image
/// cannot show more), always ending at the last point.
void polyline_path(cairo_t* cr, const std::vector<Vec2>& pts) {
  if (pts.empty()) return;
  cairo_move_to(cr, pts[0].x, pts[0].y);
  Vec2 last = pts[0];
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (i + 1 < pts.size() && distance2(pts[i], last) < 0.25) continue;
    cairo_line_to(cr, pts[i].x, pts[i].y);
    last = pts[i];
  }
}

std::string tick_label(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(v) < step * 1e-6) v = 0.0;  // no "-0"
  return fmt::format("{:.{}f}", v, decimals);
}

double tick_step(const std::vector<double>& ticks) { return ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0; }

/// Light grid lines at the ticks, inside the plot area.
void draw_grid(cairo_t* cr, const Page& page) {
  const Axes& a = page.axes;
  set_colour(cr, kGrid);
  cairo_set_line_width(cr, page.u);
  for (double x : page.x_ticks) {
    cairo_move_to(cr, a.px(x), a.top);
    cairo_line_to(cr, a.px(x), a.bottom());
  }
  for (double y : page.y_ticks) {
    cairo_move_to(cr, a.left, a.py(y));
    cairo_line_to(cr, a.right(), a.py(y));
  }
  cairo_stroke(cr);
}

/// The frame, outward ticks with their labels, the axis labels and the title.
void draw_frame(cairo_t* cr, const Page& page, const std::string& x_label, const std::string& y_label,
                const std::string& title) {
  const Axes& a = page.axes;
  const double u = page.u;
  set_colour(cr, kInk);
  cairo_set_line_width(cr, 1.2 * u);
  cairo_rectangle(cr, a.left, a.top, a.width, a.height);
  cairo_stroke(cr);
  const auto& xt = page.x_ticks;
  const auto& yt = page.y_ticks;
  cairo_set_line_width(cr, 1.0 * u);
  for (double x : xt) {
    cairo_move_to(cr, a.px(x), a.bottom());
    cairo_line_to(cr, a.px(x), a.bottom() + 6.0 * u);
  }
  for (double y : yt) {
    cairo_move_to(cr, a.left, a.py(y));
    cairo_line_to(cr, a.left - 6.0 * u, a.py(y));
  }
  cairo_stroke(cr);
  for (double x : xt) {
    draw_text(cr, a.px(x), a.bottom() + 10.0 * u, tick_label(x, tick_step(xt)), 13.0 * u, Align::Middle,
              Align::Start);
  }
  for (double y : yt) {
    draw_text(cr, a.left - 10.0 * u, a.py(y), tick_label(y, tick_step(yt)), 13.0 * u, Align::End, Align::Middle);
  }
  draw_text(cr, a.left + a.width / 2.0, a.bottom() + 44.0 * u, x_label, 15.0 * u, Align::Middle, Align::Middle);
  draw_text(cr, 20.0 * u, a.top + a.height / 2.0, y_label, 15.0 * u, Align::Middle, Align::Middle, false, true);
  draw_text(cr, page.width / 2.0, 28.0 * u, title, 20.0 * u, Align::Middle, Align::Middle, true);
}

std::string title_of(const Scenario& s) {
  return fmt::format("{} \u00b7 {} \u00b7 seed {}", s.name, s.planner.name, s.sim.seed);
}

void page_background(cairo_t* cr) {
  set_colour(cr, kWhite);
  cairo_paint(cr);
}

void clip_to_axes(cairo_t* cr, const Axes& a) {
  cairo_rectangle(cr, a.left, a.top, a.width, a.height);
  cairo_clip(cr);
}

void goal_marker(cairo_t* cr, Vec2 c, double u) {
  const double s = 9.0 * u;  // centroid to vertex
  cairo_move_to(cr, c.x, c.y - s);
  cairo_line_to(cr, c.x + 0.866 * s, c.y + 0.5 * s);
  cairo_line_to(cr, c.x - 0.866 * s, c.y + 0.5 * s);
  cairo_close_path(cr);
  fill_and_outline(cr, kGoal, 1.0, kInk, 1.0 * u);
}

void start_marker(cairo_t* cr, Vec2 c, Rgb colour, double u) {
  cairo_new_path(cr);
  cairo_arc(cr, c.x, c.y, 5.0 * u, 0.0, 2.0 * kPi);
  fill_and_outline(cr, colour, 1.0, kInk, 1.0 * u);
}

/// A red X where a robot ended stuck; ringed where it collided. A white halo keeps it readable
/// over a trajectory or an obstacle.
void failure_marker(cairo_t* cr, Vec2 c, RobotStatus status, double u) {
  const double s = 7.0 * u;
  for (int pass = 0; pass < 2; ++pass) {
    set_colour(cr, pass == 0 ? kWhite : kFail);
    cairo_set_line_width(cr, (pass == 0 ? 5.5 : 3.0) * u);
    cairo_move_to(cr, c.x - s, c.y - s);
    cairo_line_to(cr, c.x + s, c.y + s);
    cairo_move_to(cr, c.x + s, c.y - s);
    cairo_line_to(cr, c.x - s, c.y + s);
    if (status == RobotStatus::Collided) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, c.x, c.y, 11.0 * u, 0.0, 2.0 * kPi);
    }
    cairo_stroke(cr);
  }
}

void virtual_disc(cairo_t* cr, Vec2 c, double r, double u) {
  cairo_new_path(cr);
  cairo_arc(cr, c.x, c.y, r, 0.0, 2.0 * kPi);
  fill_and_outline(cr, kVirtualFill, 0.35, kVirtualEdge, 1.2 * u);
}

struct LegendRow {
  std::string text;
  std::function<void(cairo_t*, Vec2 centre)> symbol;  // draws the key centred there
};

/// The text, or if wider than max_width its start and end around an ellipsis (cut between UTF-8
/// characters: cairo refuses a broken one).
std::string fit_text(cairo_t* cr, const std::string& text, double size, bool bold, double max_width) {
  if (text_width(cr, text, size, bold) <= max_width) return text;
  std::vector<std::string> chars;
  for (std::size_t i = 0; i < text.size();) {
    std::size_t n = 1;
    while (i + n < text.size() && (static_cast<unsigned char>(text[i + n]) & 0xc0) == 0x80) ++n;
    chars.push_back(text.substr(i, n));
    i += n;
  }
  auto cut = [&](std::size_t keep) {
    std::string s;
    for (std::size_t i = 0; i < (keep + 1) / 2; ++i) s += chars[i];
    s += "\u2026";
    for (std::size_t i = chars.size() - keep / 2; i < chars.size(); ++i) s += chars[i];
    return s;
  };
  // The most characters kept that fit, by bisection (the width grows with what is kept): a
  // 100 KB name costs a few dozen measurements, not one per character.
  std::size_t lo = 1, hi = chars.size() - 1;  // cut(lo) is the fallback; cut(hi + 1) is the text
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo + 1) / 2;
    if (text_width(cr, cut(mid), size, bold) <= max_width) lo = mid;
    else hi = mid - 1;
  }
  return lo > 1 ? cut(lo) : chars.front() + "\u2026";
}

/// The failures among the robots, each status once, in the order the legends key them.
std::vector<RobotStatus> failures_present(const RunView& run) {
  std::vector<RobotStatus> out;
  for (RobotStatus st : {RobotStatus::Stuck, RobotStatus::Collided}) {
    if (std::any_of(run.robots.begin(), run.robots.end(), [st](const RobotSeries& r) { return r.status == st; })) {
      out.push_back(st);
    }
  }
  return out;
}

/// A legend key for each failure among the robots: its marker and its status.
void add_failure_keys(std::vector<LegendRow>& keys, const RunView& run, double u) {
  for (RobotStatus st : failures_present(run)) {
    keys.push_back({std::string(to_string(st)), [u, st](cairo_t* c, Vec2 p) { failure_marker(c, p, st, 0.8 * u); }});
  }
}

/// How many of `robots` robots the legend lists above `keys` other rows: all when every row fits,
/// else as many as leave room for the keys and the line that counts the rest, at least one.
std::size_t legend_robots(const Page& page, std::size_t robots, std::size_t keys) {
  const double u = page.u;
  const double row = 24.0 * u;
  const double y = page.axes.top + 12.0 * u;
  const double y_max = page.height - 12.0 * u;
  const auto rows = static_cast<std::size_t>(std::max(0.0, std::floor((y_max - y) / row)));
  if (robots + keys + 1 <= rows) return robots;
  return std::min(robots, std::max<std::size_t>(1, rows > keys + 2 ? rows - keys - 2 : 1));
}

/// The robots (in their colours, with their outcome) then the other keys, in the right margin.
/// Robots that do not fit are counted in a last line, "+ N <more>"; with list_robots false,
/// none is listed.
void draw_legend(cairo_t* cr, const Page& page, const RunView& run, const std::vector<LegendRow>& keys,
                 bool list_robots = true, std::string_view more = "more robots") {
  const double u = page.u;
  const double row = 24.0 * u;
  const double x = page.axes.right() + 22.0 * u;
  double y = page.axes.top + 12.0 * u;
  const std::size_t robots_shown = list_robots ? legend_robots(page, run.robots.size(), keys.size()) : 0;
  for (std::size_t i = 0; i < robots_shown; ++i) {
    const RobotSeries& r = run.robots[i];
    const Rgb colour = rgb(robot_colour(r.index));
    set_colour(cr, colour);
    cairo_set_line_width(cr, 3.0 * u);
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x + 26.0 * u, y);
    cairo_stroke(cr);
    if (r.failed()) {
      failure_marker(cr, {x + 13.0 * u, y}, r.status, 0.6 * u);
    }
    // The outcome whole, the name in what room is left.
    const std::string outcome = fmt::format("{} {:.1f} s", to_string(r.status), r.end_time);
    const double outcome_w = text_width(cr, outcome, 14.0 * u);
    const double room = page.width - (x + 34.0 * u) - 8.0 * u - outcome_w - 6.0 * u;
    const std::string name = fit_text(cr, r.name, 14.0 * u, true, std::max(room, 30.0 * u));
    set_colour(cr, kInk);
    draw_text(cr, x + 34.0 * u, y, name, 14.0 * u, Align::Start, Align::Middle, true);
    const double name_w = std::max(text_width(cr, name, 14.0 * u, true), 28.0 * u);
    draw_text(cr, x + 34.0 * u + name_w + 8.0 * u, y, outcome, 14.0 * u, Align::Start, Align::Middle);
    y += row;
  }
  if (list_robots && robots_shown < run.robots.size()) {
    set_colour(cr, kInk);
    draw_text(cr, x, y, fmt::format("+ {} {}", run.robots.size() - robots_shown, more), 14.0 * u, Align::Start,
              Align::Middle);
    y += row;
  }
  if (list_robots) y += 0.5 * row;
  for (const LegendRow& k : keys) {
    k.symbol(cr, {x + 13.0 * u, y});
    set_colour(cr, kInk);
    draw_text(cr, x + 34.0 * u, y, k.text, 14.0 * u, Align::Start, Align::Middle);
    y += row;
  }
}

Page map_page(const RunView& run, int width) {
  const Aabb& b = run.scenario.bounds;
  Page page{.width = width, .u = width / 1200.0};
  const double u = page.u;
  Axes& a = page.axes;
  a.left = std::round(kLeft * u);
  a.top = std::round(kTop * u);
  a.width = width - a.left - std::round(kRight * u);
  const double bottom = std::round(kBottom * u);
  const double bw = b.max.x - b.min.x;
  const double bh = b.max.y - b.min.y;
  double scale = a.width / bw;  // [px/m], the same on both axes
  const double min_h = 0.5 * width - a.top - bottom;
  const double max_h = 2.0 * width - a.top - bottom;
  const double natural_h = scale * bh;
  if (natural_h > max_h) scale = max_h / bh;  // a tall world: wider x range instead
  page.height = static_cast<int>(std::round(a.top + std::clamp(natural_h, min_h, max_h) + bottom));
  a.height = page.height - a.top - bottom;
  // Centre the bounds in the plot area; the view is wider or taller than the bounds when the
  // aspect had to be clamped, or by under a pixel from rounding.
  const Vec2 c = (b.min + b.max) * 0.5;
  a.x0 = c.x - a.width / scale / 2.0;
  a.x1 = c.x + a.width / scale / 2.0;
  a.y0 = c.y - a.height / scale / 2.0;
  a.y1 = c.y + a.height / scale / 2.0;
  place_ticks(page, true);
  return page;
}

/// The shape's path on the page: a wall is its centre line, to be stroked at its thickness.
void shape_path(cairo_t* cr, const Axes& a, const Shape& shape, Vec2 offset) {
  const double scale = a.width / (a.x1 - a.x0);
  if (const auto* c = std::get_if<Circle>(&shape)) {
    const Vec2 p = a.at(c->center + offset);
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.x, p.y, c->radius * scale, 0.0, 2.0 * kPi);
    return;
  }
  const std::vector<Vec2>& pts = std::holds_alternative<Wall>(shape) ? std::get<Wall>(shape).points
                                                                      : std::get<Polygon>(shape).points;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec2 p = a.at(pts[i] + offset);
    if (i == 0) {
      cairo_move_to(cr, p.x, p.y);
    } else {
      cairo_line_to(cr, p.x, p.y);
    }
  }
  if (std::holds_alternative<Polygon>(shape)) cairo_close_path(cr);
}

/// An occupancy grid as an image under everything else: occupied cells dark grey (the obstacle
/// colour), unknown ones light grey, free ones left transparent. Cells of a pixel or more
/// are sampled nearest-neighbour, so each is a crisp square; smaller ones are filtered, so a wall
/// one cell thick does not vanish between samples.
void draw_occupancy(cairo_t* cr, const Page& page, const Grid& grid, Vec2 offset, double alpha) {
  const GridData& d = *grid.data;
  cairo_surface_t* image = detail::occupancy_surface(d, alpha);
  if (image == nullptr) return;
  const Axes& a = page.axes;
  const double scale = a.width / (a.x1 - a.x0);
  const double cell = d.resolution * scale;  // [px]
  const Vec2 top_left = a.at(grid.origin + offset + Vec2{0.0, d.height * d.resolution});
  cairo_save(cr);
  cairo_translate(cr, top_left.x, top_left.y);
  cairo_scale(cr, cell, cell);
  cairo_set_source_surface(cr, image, 0.0, 0.0);
  cairo_pattern_set_filter(cairo_get_source(cr), cell >= 1.0 ? CAIRO_FILTER_NEAREST : CAIRO_FILTER_GOOD);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(image);
}

void draw_shape(cairo_t* cr, const Page& page, const Shape& shape, Vec2 offset, double alpha) {
  if (const auto* g = std::get_if<Grid>(&shape)) {
    draw_occupancy(cr, page, *g, offset, alpha);
    return;
  }
  const Axes& a = page.axes;
  set_colour(cr, kObstacle, alpha);
  shape_path(cr, a, shape, offset);
  if (const auto* w = std::get_if<Wall>(&shape)) {
    const double scale = a.width / (a.x1 - a.x0);
    cairo_set_line_width(cr, std::max(w->thickness * scale, 1.5 * page.u));
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
  } else {
    cairo_fill(cr);
  }
}

/// The scan's rays in its robot's colour: to each return, with a dot there; the rays without
/// one, faint, to the range; the body where it was cast, outlined.
void draw_scan(cairo_t* cr, const Page& page, const ScanView& s) {
  const Axes& a = page.axes;
  const double u = page.u;
  const Rgb colour = rgb(robot_colour(s.robot));
  const Vec2 o = a.at(s.origin);
  cairo_set_line_width(cr, 0.6 * u);
  for (int pass = 0; pass < 2; ++pass) {
    const bool hits = pass == 1;
    for (std::size_t k = 0; k < s.ranges.size(); ++k) {
      const double r = s.ranges[k];
      if (r == -std::numeric_limits<double>::infinity() || std::isfinite(r) != hits) continue;
      const Vec2 end = a.at(s.origin + s.directions[k] * (hits ? r : s.range_max));
      cairo_move_to(cr, o.x, o.y);
      cairo_line_to(cr, end.x, end.y);
    }
    set_colour(cr, hits ? colour : kInk, hits ? 0.35 : 0.06);
    cairo_stroke(cr);
  }
  set_colour(cr, colour);
  for (std::size_t k = 0; k < s.ranges.size(); ++k) {
    if (!std::isfinite(s.ranges[k])) continue;
    const Vec2 p = a.at(s.origin + s.directions[k] * s.ranges[k]);
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.x, p.y, 1.6 * u, 0.0, 2.0 * kPi);
  }
  cairo_fill(cr);
  const double scale = a.width / (a.x1 - a.x0);
  cairo_new_path(cr);
  cairo_arc(cr, o.x, o.y, std::max(s.radius * scale, 3.0 * u), 0.0, 2.0 * kPi);
  set_colour(cr, kInk);
  cairo_set_line_width(cr, 1.2 * u);
  cairo_stroke(cr);
}

/// A world figure's ground: the page, a faint grey outside the world's bounds (where the aspect
/// was clamped) and the grid, clipped to the axes. Leaves one cairo_save() to restore.
void begin_world(cairo_t* cr, const Page& page, const Aabb& b) {
  const Axes& a = page.axes;
  page_background(cr);
  const Vec2 lo = a.at({b.min.x, b.max.y});
  const Vec2 hi = a.at({b.max.x, b.min.y});
  cairo_save(cr);
  clip_to_axes(cr, a);
  set_colour(cr, kOutside);
  cairo_rectangle(cr, a.left, a.top, a.width, a.height);
  cairo_rectangle(cr, lo.x, lo.y, hi.x - lo.x, hi.y - lo.y);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  cairo_fill(cr);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  draw_grid(cr, page);
}

/// Ends what begin_world() began: the restore, the bounds' outline, the axes and the title.
void end_world(cairo_t* cr, const Page& page, const Aabb& b, const std::string& title) {
  cairo_restore(cr);
  const Vec2 lo = page.axes.at({b.min.x, b.max.y});
  const Vec2 hi = page.axes.at({b.max.x, b.min.y});
  set_colour(cr, rgb("#999999"));
  cairo_set_line_width(cr, 1.0 * page.u);
  cairo_rectangle(cr, lo.x, lo.y, hi.x - lo.x, hi.y - lo.y);
  cairo_stroke(cr);
  draw_frame(cr, page, "x [m]", "y [m]", title);
}

void draw_map(cairo_t* cr, const Page& page, const RunView& run) {
  const Axes& a = page.axes;
  const double u = page.u;
  const double scale = a.width / (a.x1 - a.x0);
  begin_world(cr, page, run.scenario.bounds);

  bool any_moving = false;
  for (const Obstacle& o : run.scenario.obstacles) {
    if (!o.is_moving()) {
      draw_shape(cr, page, o.shape, {}, 1.0);
      continue;
    }
    // A moving obstacle: faint where it started, its track dashed, solid where the run ended.
    any_moving = true;
    const Vec2 end = o.velocity * run.t_end;
    draw_shape(cr, page, o.shape, {}, 0.25);
    const Aabb ob = bounding_box(o.shape);
    const Vec2 c0 = a.at((ob.min + ob.max) * 0.5);
    const Vec2 c1 = a.at((ob.min + ob.max) * 0.5 + end);
    const std::array<double, 2> dash = {6.0 * u, 4.0 * u};
    cairo_set_dash(cr, dash.data(), 2, 0.0);
    set_colour(cr, kObstacle, 0.8);
    cairo_set_line_width(cr, 1.5 * u);
    cairo_move_to(cr, c0.x, c0.y);
    cairo_line_to(cr, c1.x, c1.y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    draw_shape(cr, page, o.shape, end, 1.0);
  }

  for (const VirtualObstacle& v : run.virtuals) virtual_disc(cr, a.at(v.center), v.radius * scale, u);

  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const RobotSeries& r : run.robots) {
    std::vector<Vec2> pts;
    pts.reserve(r.p.size());
    for (Vec2 p : r.p) pts.push_back(a.at(p));
    set_colour(cr, rgb(robot_colour(r.index)));
    cairo_set_line_width(cr, 2.0 * u);
    polyline_path(cr, pts);
    cairo_stroke(cr);
  }
  if (run.scan) draw_scan(cr, page, *run.scan);
  for (const RobotSeries& r : run.robots) {
    if (!r.p.empty()) start_marker(cr, a.at(r.p.front()), rgb(robot_colour(r.index)), u);
  }
  std::vector<Vec2> goals_drawn;
  for (const RobotSeries& r : run.robots) {
    if (std::find(goals_drawn.begin(), goals_drawn.end(), r.goal) != goals_drawn.end()) continue;
    goals_drawn.push_back(r.goal);
    goal_marker(cr, a.at(r.goal), u);
  }
  for (const RobotSeries& r : run.robots) {
    if (r.failed() && !r.p.empty()) failure_marker(cr, a.at(r.p.back()), r.status, u);
  }
  // Creation numbers last, over the trajectories: inside a disc big enough, else beside it.
  for (std::size_t k = 0; k < run.virtuals.size(); ++k) {
    const VirtualObstacle& v = run.virtuals[k];
    const Vec2 c = a.at(v.center);
    const double r = v.radius * scale;
    const std::string n = std::to_string(k + 1);
    if (r >= 8.0 * u) {
      set_colour(cr, kVirtualText);
      draw_text(cr, c.x, c.y, n, 12.0 * u, Align::Middle, Align::Middle, true);
    } else {
      set_colour(cr, kVirtualText);
      draw_text(cr, c.x + 0.7 * r + 2.0 * u, c.y - 0.7 * r - 2.0 * u, n, 11.0 * u, Align::Start, Align::End, true);
    }
  }
  end_world(cr, page, run.scenario.bounds, title_of(run.scenario));

  std::vector<LegendRow> keys;
  keys.push_back({"start", [u](cairo_t* c, Vec2 p) { start_marker(c, p, rgb("#bbbbbb"), u); }});
  keys.push_back({"goal", [u](cairo_t* c, Vec2 p) { goal_marker(c, p, u); }});
  keys.push_back({"obstacle", [u](cairo_t* c, Vec2 p) {
                    set_colour(c, kObstacle);
                    cairo_rectangle(c, p.x - 8.0 * u, p.y - 7.0 * u, 16.0 * u, 14.0 * u);
                    cairo_fill(c);
                  }});
  bool any_unknown = false;
  for (const Obstacle& o : run.scenario.obstacles) {
    if (const auto* g = std::get_if<Grid>(&o.shape)) {
      any_unknown = any_unknown || std::find(g->data->state.begin(), g->data->state.end(), CellState::Unknown) !=
                                       g->data->state.end();
    }
  }
  if (any_unknown) {
    const bool blocked = [&] {
      for (const Obstacle& o : run.scenario.obstacles) {
        if (const auto* g = std::get_if<Grid>(&o.shape)) return g->data->unknown_occupied;
      }
      return true;
    }();
    keys.push_back({blocked ? "unknown (occupied)" : "unknown (free)", [u](cairo_t* c, Vec2 p) {
                      set_colour(c, rgb("#c8c8c8"));
                      cairo_rectangle(c, p.x - 8.0 * u, p.y - 7.0 * u, 16.0 * u, 14.0 * u);
                      cairo_fill(c);
                    }});
  }
  if (any_moving) {
    keys.push_back({"moving: start, end", [u](cairo_t* c, Vec2 p) {
                      set_colour(c, kObstacle, 0.25);
                      cairo_rectangle(c, p.x - 13.0 * u, p.y - 6.0 * u, 11.0 * u, 12.0 * u);
                      cairo_fill(c);
                      set_colour(c, kObstacle);
                      cairo_rectangle(c, p.x + 2.0 * u, p.y - 6.0 * u, 11.0 * u, 12.0 * u);
                      cairo_fill(c);
                    }});
  }
  if (run.scan) {
    const Rgb colour = rgb(robot_colour(run.scan->robot));
    keys.push_back({fmt::format("scan at {:.1f} s", run.scan->t), [u, colour](cairo_t* c, Vec2 p) {
                      set_colour(c, colour, 0.6);
                      cairo_set_line_width(c, 0.8 * u);
                      for (const double dy : {-6.0, 0.0, 6.0}) {
                        cairo_move_to(c, p.x - 12.0 * u, p.y);
                        cairo_line_to(c, p.x + 10.0 * u, p.y + dy * u);
                      }
                      cairo_stroke(c);
                    }});
  }
  if (!run.virtuals.empty()) {
    keys.push_back({"virtual obstacle", [u](cairo_t* c, Vec2 p) {
                      virtual_disc(c, p, 9.0 * u, u);
                      set_colour(c, kVirtualText);
                      draw_text(c, p.x, p.y, "1", 11.0 * u, Align::Middle, Align::Middle, true);
                    }});
  }
  add_failure_keys(keys, run, u);
  draw_legend(cr, page, run, keys);
}

/// The robots a heading plot draws one by one, the first of run.robots: all of them, or for a
/// swarm those its legend lists beside its keys.
std::size_t headings_drawn(const Page& page, const RunView& run) {
  if (run.robots.size() <= kSwarmReportRobots) return run.robots.size();
  return legend_robots(page, run.robots.size(), failures_present(run).size());
}

Page series_page(Figure figure, const RunView& run, int width) {
  Page page{.width = width, .height = static_cast<int>(std::round(0.6 * width)), .u = width / 1200.0};
  const double u = page.u;
  Axes& a = page.axes;
  a.left = std::round(kLeft * u);
  a.top = std::round(kTop * u);
  a.width = width - a.left - std::round(kRight * u);
  a.height = page.height - a.top - std::round(kBottom * u);
  a.x0 = 0.0;
  a.x1 = run.t_end > 0.0 ? run.t_end : 1.0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  // The range of what is drawn: a swarm's headings are those of the robots its legend lists.
  const std::size_t robots = figure == Figure::Heading ? headings_drawn(page, run) : run.robots.size();
  for (std::size_t i = 0; i < robots; ++i) {
    const RobotSeries& r = run.robots[i];
    const auto& v = figure == Figure::Heading ? r.heading : r.distance;
    for (double x : v) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  if (figure == Figure::Distance) {
    lo = 0.0;
    hi = std::isfinite(hi) && hi > 0.0 ? 1.05 * hi : 1.0;
  } else if (!std::isfinite(lo)) {
    lo = -kPi;
    hi = kPi;
  } else {
    const double pad = std::max(0.05 * (hi - lo), 0.25);
    lo -= pad;
    hi += pad;
  }
  a.y0 = lo;
  a.y1 = hi;
  place_ticks(page, false);
  return page;
}

/// The value of series v at time t: the sample at or just before t.
double value_at(const RobotSeries& r, const std::vector<double>& v, double t) {
  if (r.t.empty()) return 0.0;
  const auto it = std::upper_bound(r.t.begin(), r.t.end(), t + 1e-9);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - r.t.begin() - 1));
  return v[k];
}

/// The spread of the swarm's distances to their goals over the plot's width: at each of about
/// two pixels' times, swarm_percentiles() of every robot's distance then (a robot whose run has
/// ended keeps its last); empty without samples.
std::vector<std::pair<double, std::array<double, 5>>> distance_spread(const RunView& run, const Axes& a) {
  std::vector<std::pair<double, std::array<double, 5>>> out;
  const auto steps = static_cast<std::size_t>(std::max(2.0, std::round(a.width / 2.0)));
  std::vector<double> values;
  for (std::size_t j = 0; j <= steps; ++j) {
    const double t = a.x0 + (a.x1 - a.x0) * static_cast<double>(j) / static_cast<double>(steps);
    values.clear();
    for (const RobotSeries& r : run.robots) {
      if (!r.t.empty()) values.push_back(value_at(r, r.distance, t));
    }
    if (values.empty()) return {};
    out.emplace_back(t, swarm_percentiles(values));
  }
  return out;
}

constexpr Rgb kSpread = rgb("#7570b3");

void series_line(cairo_t* cr, double width, Rgb colour, const std::function<void()>& path) {
  set_colour(cr, colour);
  cairo_set_line_width(cr, width);
  path();
  cairo_stroke(cr);
}

void draw_series(cairo_t* cr, const Page& page, const RunView& run, Figure figure) {
  const Axes& a = page.axes;
  const double u = page.u;
  const bool heading = figure == Figure::Heading;
  // A swarm's distances as their spread; its headings, those of the robots the legend lists.
  const bool swarm = run.robots.size() > kSwarmReportRobots;
  const bool spread = swarm && !heading;
  // A swarm may create thousands of virtual obstacles: its distance plot draws how many in each
  // bin of about 8 px of time.
  std::optional<TimeHistogram> rate;
  std::size_t most_in_a_bin = 0;
  if (spread && !run.virtuals.empty()) {
    std::vector<double> times;
    times.reserve(run.virtuals.size());
    for (const VirtualObstacle& v : run.virtuals) times.push_back(v.t);
    rate = time_histogram(times, a.x0, a.x1, std::max(1, static_cast<int>(std::lround(a.width / (8.0 * u)))));
    most_in_a_bin = *std::max_element(rate->counts.begin(), rate->counts.end());
  }

  std::vector<LegendRow> keys;
  if (spread) {
    keys.push_back({"median robot", [u](cairo_t* c, Vec2 p) {
                      series_line(c, 2.5 * u, kSpread, [&] {
                        cairo_move_to(c, p.x - 13.0 * u, p.y);
                        cairo_line_to(c, p.x + 13.0 * u, p.y);
                      });
                    }});
    for (const auto& [text, alpha] : {std::pair{"middle half (25-75%)", 0.45}, std::pair{"10-90% of robots", 0.2}}) {
      keys.push_back({text, [u, alpha](cairo_t* c, Vec2 p) {
                        cairo_rectangle(c, p.x - 13.0 * u, p.y - 7.0 * u, 26.0 * u, 14.0 * u);
                        set_colour(c, kSpread, alpha);
                        cairo_fill(c);
                      }});
    }
    // What the spread cannot show: how many ended how.
    for (RobotStatus st : kStatusReportOrder) {
      const auto n = std::count_if(run.robots.begin(), run.robots.end(), [st](const RobotSeries& r) { return r.status == st; });
      if (n > 0) keys.push_back({fmt::format("{} {}", n, to_string(st)), [](cairo_t*, Vec2) {}});
    }
  }
  if (!heading) {
    keys.push_back({fmt::format("goal tolerance {:g} m", run.scenario.goal_tolerance()), [u](cairo_t* c, Vec2 p) {
                      const std::array<double, 2> dash = {8.0 * u, 5.0 * u};
                      cairo_set_dash(c, dash.data(), 2, 0.0);
                      set_colour(c, kGoal);
                      cairo_set_line_width(c, 1.5 * u);
                      cairo_move_to(c, p.x - 13.0 * u, p.y);
                      cairo_line_to(c, p.x + 13.0 * u, p.y);
                      cairo_stroke(c);
                      cairo_set_dash(c, nullptr, 0, 0.0);
                    }});
    if (rate) {
      // A swarm's as bars hanging from the top, how many were created in each bin of time.
      keys.push_back({"virtual obstacles created", [u](cairo_t* c, Vec2 p) {
                        for (const auto& [dx, h] : {std::pair{-9.0, 12.0}, std::pair{-3.0, 6.0}, std::pair{3.0, 14.0}}) {
                          cairo_rectangle(c, p.x + dx * u, p.y - 7.0 * u, 6.0 * u, h * u);
                        }
                        set_colour(c, kVirtualFill, 0.55);
                        cairo_fill(c);
                      }});
      keys.push_back({fmt::format("per {} s, at most {}", tick_label(rate->width, rate->width), most_in_a_bin),
                      [](cairo_t*, Vec2) {}});
    } else if (!run.virtuals.empty()) {
      // As the plot draws them: a dotted line with a dot.
      keys.push_back({"virtual obstacle created", [u](cairo_t* c, Vec2 p) {
                        const std::array<double, 2> dots = {3.0 * u, 3.0 * u};
                        cairo_set_dash(c, dots.data(), 2, 0.0);
                        set_colour(c, kVirtualEdge, 0.6);
                        cairo_set_line_width(c, 1.2 * u);
                        cairo_move_to(c, p.x, p.y - 10.0 * u);
                        cairo_line_to(c, p.x, p.y + 10.0 * u);
                        cairo_stroke(c);
                        cairo_set_dash(c, nullptr, 0, 0.0);
                        cairo_new_path(c);
                        cairo_arc(c, p.x, p.y, 4.5 * u, 0.0, 2.0 * kPi);
                        set_colour(c, kVirtualFill);
                        cairo_fill(c);
                      }});
    }
  }
  add_failure_keys(keys, run, u);
  // The robots drawn one by one: every one, or for a swarm's headings those the legend lists.
  const std::size_t drawn = spread ? 0 : heading ? headings_drawn(page, run) : run.robots.size();

  page_background(cr);
  cairo_save(cr);
  clip_to_axes(cr, a);
  draw_grid(cr, page);

  if (!heading) {
    // The goal tolerance: below it a run ends reached.
    const std::array<double, 2> dash = {8.0 * u, 5.0 * u};
    cairo_set_dash(cr, dash.data(), 2, 0.0);
    set_colour(cr, kGoal);
    cairo_set_line_width(cr, 1.5 * u);
    cairo_move_to(cr, a.left, a.py(run.scenario.goal_tolerance()));
    cairo_line_to(cr, a.right(), a.py(run.scenario.goal_tolerance()));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    if (rate) {
      // For a swarm, how many were created in each bin: bars from the top, the tallest 36 u.
      const auto most = static_cast<double>(most_in_a_bin);
      for (std::size_t k = 0; k < rate->counts.size(); ++k) {
        if (rate->counts[k] == 0) continue;
        const double x0 = a.px(rate->start + static_cast<double>(k) * rate->width);
        const double x1 = a.px(rate->start + static_cast<double>(k + 1) * rate->width);
        cairo_rectangle(cr, x0, a.top, x1 - x0, 36.0 * u * static_cast<double>(rate->counts[k]) / most);
      }
      set_colour(cr, kVirtualFill, 0.55);
      cairo_fill(cr);
    } else {
      // Otherwise, the moment each was created: a dotted line across.
      const std::array<double, 2> dots = {3.0 * u, 3.0 * u};
      cairo_set_dash(cr, dots.data(), 2, 0.0);
      set_colour(cr, kVirtualEdge, 0.6);
      cairo_set_line_width(cr, 1.2 * u);
      for (const VirtualObstacle& v : run.virtuals) {
        cairo_move_to(cr, a.px(v.t), a.top);
        cairo_line_to(cr, a.px(v.t), a.bottom());
      }
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
  }

  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (spread) {
    const auto bands = distance_spread(run, a);
    // The outer band (10-90%), the middle half over it, then the median.
    for (const auto& [lo, hi, alpha] : {std::tuple{0, 4, 0.2}, std::tuple{1, 3, 0.45}}) {
      if (bands.empty()) break;
      cairo_new_path(cr);
      for (const auto& [t, q] : bands) cairo_line_to(cr, a.px(t), a.py(q[static_cast<std::size_t>(hi)]));
      for (auto it = bands.rbegin(); it != bands.rend(); ++it) {
        cairo_line_to(cr, a.px(it->first), a.py(it->second[static_cast<std::size_t>(lo)]));
      }
      cairo_close_path(cr);
      set_colour(cr, kSpread, alpha);
      cairo_fill(cr);
    }
    series_line(cr, 2.5 * u, kSpread, [&] {
      cairo_new_path(cr);
      for (const auto& [t, q] : bands) cairo_line_to(cr, a.px(t), a.py(q[2]));
    });
  }
  for (std::size_t i = 0; i < drawn; ++i) {
    const RobotSeries& r = run.robots[i];
    const auto& v = heading ? r.heading : r.distance;
    std::vector<Vec2> pts;
    pts.reserve(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) pts.push_back({a.px(r.t[k]), a.py(v[k])});
    series_line(cr, 2.0 * u, rgb(robot_colour(r.index)), [&] { polyline_path(cr, pts); });
  }
  if (!heading && !spread) {
    double last_label = -1e300;
    for (std::size_t k = 0; k < run.virtuals.size(); ++k) {
      const VirtualObstacle& v = run.virtuals[k];
      if (v.robot < run.robots.size()) {
        const RobotSeries& r = run.robots[v.robot];
        const Vec2 p{a.px(v.t), a.py(value_at(r, r.distance, v.t))};
        cairo_new_path(cr);
        cairo_arc(cr, p.x, p.y, 4.5 * u, 0.0, 2.0 * kPi);
        fill_and_outline(cr, kVirtualFill, 1.0, kWhite, 1.2 * u);
      }
      // Numbers where there is room for them; a burst of creations keeps its first.
      if (a.px(v.t) - last_label >= 16.0 * u) {
        set_colour(cr, kVirtualText);
        draw_text(cr, a.px(v.t) + 3.0 * u, a.top + 4.0 * u, std::to_string(k + 1), 11.0 * u, Align::Start,
                  Align::Start, true);
        last_label = a.px(v.t);
      }
    }
  }
  cairo_restore(cr);
  // Unclipped: a run that ended last ends on the right edge. On a swarm's spread every failure
  // is marked; on its headings, those of the robots drawn.
  for (const RobotSeries& r : run.robots) {
    const auto& v = heading ? r.heading : r.distance;
    if (r.failed() && !v.empty() && (!heading || r.index < drawn)) {
      failure_marker(cr, {a.px(r.t.back()), a.py(v.back())}, r.status, 0.8 * u);
    }
  }

  draw_frame(cr, page, "t [s]", heading ? "heading, yaw unwrapped [rad]" : "distance to goal [m]",
             title_of(run.scenario));
  draw_legend(cr, page, run, keys, !spread, swarm ? "more robots, not drawn" : "more robots");
}

/// What a memory cell is to its robot, most telling first, with its colour and legend text.
struct MemoryKind {
  std::string_view text;
  Rgb colour;
};
// The legend's words are short (its column is 260 px); docs/algorithms/swbfo-memory.md and
// README's "Read the figures" say what each means.
constexpr std::array<MemoryKind, 6> kMemoryKinds = {{{"solid", rgb("#1a1a1a")},
                                                     {"occupied (lidar)", rgb("#7a4a2a")},
                                                     {"tight", rgb("#8c8c8c")},
                                                     {"closed", rgb("#e6ab02")},
                                                     {"roomy", rgb("#c9c9c9")},
                                                     {"seen, free", rgb("#e3eedd")}}};

std::size_t memory_kind(const MemoryRun& r) {
  if (r.flags & kMapSolid) return 0;
  if (r.log_odds >= MemoryMap::kLogOddsOccupied) return 1;
  if (r.flags & kMapTight) return 2;
  if (r.flags & kMapClosed) return 3;
  if (r.flags & kMapRoomy) return 4;
  return 5;
}

/// A legend's swatch for a memory cell of colour c: a filled square, outlined grey.
std::function<void(cairo_t*, Vec2)> cell_swatch(Rgb c, double u) {
  return [u, c](cairo_t* cx, Vec2 p) {
    set_colour(cx, c);
    cairo_rectangle(cx, p.x - 8.0 * u, p.y - 7.0 * u, 16.0 * u, 14.0 * u);
    cairo_fill_preserve(cx);
    set_colour(cx, rgb("#999999"));
    cairo_set_line_width(cx, 0.8 * u);
    cairo_stroke(cx);
  };
}

void draw_memory(cairo_t* cr, const Page& page, const RunView& run, std::size_t robot, std::span<const MemoryRun> runs) {
  const Axes& a = page.axes;
  const double u = page.u;
  begin_world(cr, page, run.scenario.bounds);
  // One path a kind, lightest first, so the telling cells stay on top where they touch.
  std::array<bool, kMemoryKinds.size()> present{};
  for (std::size_t kind = kMemoryKinds.size(); kind-- > 0;) {
    for (const MemoryRun& r : runs) {
      if (memory_kind(r) != kind) continue;
      present[kind] = true;
      const Vec2 p0 = a.at(r.corner + Vec2{0.0, r.cell});
      const Vec2 p1 = a.at(r.corner + Vec2{r.cell * r.cells, 0.0});
      cairo_rectangle(cr, p0.x, p0.y, p1.x - p0.x, p1.y - p0.y);
    }
    set_colour(cr, kMemoryKinds[kind].colour);
    cairo_fill(cr);
  }
  // The truth, outlined over the belief.
  for (const Obstacle& o : run.scenario.obstacles) {
    if (std::holds_alternative<Grid>(o.shape)) {
      draw_occupancy(cr, page, std::get<Grid>(o.shape), {}, 0.35);
      continue;
    }
    shape_path(cr, a, o.shape, {});
    set_colour(cr, kFail, 0.8);
    cairo_set_line_width(cr, 1.2 * u);
    cairo_stroke(cr);
  }
  const RobotSeries& r = run.robots[robot];
  std::vector<Vec2> pts;
  for (Vec2 p : r.p) pts.push_back(a.at(p));
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  set_colour(cr, rgb(robot_colour(r.index)));
  cairo_set_line_width(cr, 2.0 * u);
  polyline_path(cr, pts);
  cairo_stroke(cr);
  if (!r.p.empty()) start_marker(cr, a.at(r.p.front()), rgb(robot_colour(r.index)), u);
  goal_marker(cr, a.at(r.goal), u);
  if (r.failed() && !r.p.empty()) failure_marker(cr, a.at(r.p.back()), r.status, u);
  end_world(cr, page, run.scenario.bounds, "memory of " + r.name + " \u00b7 " + title_of(run.scenario));

  std::vector<LegendRow> keys;
  for (std::size_t kind = 0; kind < kMemoryKinds.size(); ++kind) {
    if (!present[kind]) continue;
    const Rgb c = kMemoryKinds[kind].colour;
    keys.push_back({std::string(kMemoryKinds[kind].text), cell_swatch(c, u)});
  }
  keys.push_back({"unknown (free to it)", cell_swatch(kWhite, u)});
  keys.push_back({"true obstacle", [u](cairo_t* cx, Vec2 p) {
                    set_colour(cx, kFail, 0.8);
                    cairo_set_line_width(cx, 1.2 * u);
                    cairo_rectangle(cx, p.x - 8.0 * u, p.y - 7.0 * u, 16.0 * u, 14.0 * u);
                    cairo_stroke(cx);
                  }});
  keys.push_back({"start", [u](cairo_t* cx, Vec2 p) { start_marker(cx, p, rgb("#bbbbbb"), u); }});
  keys.push_back({"goal", [u](cairo_t* cx, Vec2 p) { goal_marker(cx, p, u); }});
  RunView one{.scenario = run.scenario, .robots = {r}, .virtuals = {}, .t_end = run.t_end};
  draw_legend(cr, page, one, keys);
}

std::string render(const RunView& run, Figure figure, ImageFormat format, const FigureOptions& options) {
  options.validate();
  const Page page = figure == Figure::Map ? map_page(run, options.width) : series_page(figure, run, options.width);
  return detail::render_canvas(
      format == ImageFormat::Svg, page.width, page.height,
      [&](cairo_t* cr) {
        if (figure == Figure::Map) {
          draw_map(cr, page, run);
        } else {
          draw_series(cr, page, run, figure);
        }
      },
      std::string(to_string(figure)) + " figure");
}

}  // namespace

std::string render_figure(Figure figure, ImageFormat format, const Scenario& scenario, const Trace& trace,
                          const FigureOptions& options) {
  return render(prepare(scenario, trace, options.scan_robot), figure, format, options);
}

std::string render_memory_figure(ImageFormat format, const Scenario& scenario, const Trace& trace, std::size_t robot,
                                 std::span<const MemoryRun> runs, const FigureOptions& options) {
  options.validate();
  if (robot >= trace.robots.size()) throw InputError("--memory", "--memory: no such robot in the run");
  const RunView run = prepare(scenario, trace);
  const Page page = map_page(run, options.width);
  return detail::render_canvas(
      format == ImageFormat::Svg, page.width, page.height, [&](cairo_t* cr) { draw_memory(cr, page, run, robot, runs); },
      "memory figure");
}

std::string write_memory_figure(const std::filesystem::path& dir, const Scenario& scenario, const Trace& trace,
                                std::size_t robot, std::span<const MemoryRun> runs, const FigureOptions& options) {
  const std::string stem = "memory-" + path_component(trace.robots.at(robot).name);
  write_file_atomic(dir / (stem + ".svg"), render_memory_figure(ImageFormat::Svg, scenario, trace, robot, runs, options));
  write_file_atomic(dir / (stem + ".png"), render_memory_figure(ImageFormat::Png, scenario, trace, robot, runs, options));
  return stem;
}

std::vector<FileJob> figure_files(const std::filesystem::path& dir, std::span<const Figure> figures,
                                  const Scenario& scenario, const Trace& trace, const FigureOptions& options) {
  // One view for every file: it is read, never written, by the jobs at once.
  const auto run = std::make_shared<const RunView>(prepare(scenario, trace, options.scan_robot));
  std::vector<FileJob> jobs;
  for (Figure f : figures) {
    const std::string stem(to_string(f));
    for (ImageFormat format : {ImageFormat::Svg, ImageFormat::Png}) {
      jobs.push_back({dir / (stem + (format == ImageFormat::Svg ? ".svg" : ".png")),
                      [run, f, format, options] { return render(*run, f, format, options); }});
    }
  }
  return jobs;
}

void write_figures(const std::filesystem::path& dir, std::span<const Figure> figures, const Scenario& scenario,
                   const Trace& trace, const FigureOptions& options, Executor* executor) {
  write_files(figure_files(dir, figures, scenario, trace, options), executor);
}

}  // namespace forage::io
