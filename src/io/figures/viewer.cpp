#include "forage/io/viewer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <variant>

#include "forage/io/figures.hpp"
#include "forage/sim/robot_step.hpp"
#include "figures/grid_image.hpp"

namespace forage::io {

namespace {

/// The most rays of a scan the viewer is given: a 720-ray scan every 0.5 s of a 600 s run is
/// 1200 scans, 0.9 MB at 180 rays.
constexpr std::size_t kViewerRays = 180;

// The page. @TITLE@ is replaced by the HTML-escaped title, @DATA@ by the run as JSON.
constexpr std::string_view kPage = R"html(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="icon" href="data:,">
<title>@TITLE@</title>
<style>
  html, body { margin: 0; height: 100%; background: #fff; color: #222; font-family: sans-serif; }
  body { display: flex; flex-direction: column; }
  header { padding: 8px 12px; font-weight: bold; font-size: 16px; }
  #stage { flex: 1; position: relative; min-height: 300px; }
  #canvas { position: absolute; left: 0; top: 0; width: 100%; height: 100%; }
  #legend { position: absolute; top: 8px; right: 8px; padding: 6px 10px; font-size: 13px; line-height: 1.6;
            background: rgba(255, 255, 255, 0.88); border: 1px solid #ccc; border-radius: 4px; }
  #legend div { cursor: pointer; }
  #legend div.selected { font-weight: bold; }
  .swatch { display: inline-block; width: 18px; height: 4px; margin-right: 6px; vertical-align: middle; }
  #controls { display: flex; align-items: center; gap: 12px; padding: 8px 12px; border-top: 1px solid #ddd; }
  #time { flex: 1; }
  #play { min-width: 5em; }
  #readout { min-width: 12em; text-align: right; font-variant-numeric: tabular-nums; }
</style>
</head>
<body>
<header id="title">@TITLE@</header>
<div id="stage"><canvas id="canvas"></canvas><div id="legend"></div></div>
<div id="controls">
  <button id="play" type="button">Play</button>
  <input id="time" type="range" min="0" max="1" step="any" value="0" aria-label="time [s]">
  <label for="speed">speed</label>
  <select id="speed">
    <option value="0.5">0.5&times;</option><option value="1">1&times;</option><option value="2">2&times;</option>
    <option value="5" selected>5&times;</option><option value="10">10&times;</option>
    <option value="20">20&times;</option><option value="50">50&times;</option>
  </select>
  <span id="readout">t = 0.00 s</span>
</div>
<script id="forage-data" type="application/json">@DATA@</script>
<script>
"use strict";
(() => {
  const data = JSON.parse(document.getElementById("forage-data").textContent);
  const robots = data.robots;
  const duration = data.duration;
  const canvas = document.getElementById("canvas");
  const ctx = canvas.getContext("2d");
  const stage = document.getElementById("stage");
  const slider = document.getElementById("time");
  const playButton = document.getElementById("play");
  const speedSelect = document.getElementById("speed");
  const readout = document.getElementById("readout");
  const legend = document.getElementById("legend");
  const TAU = 2 * Math.PI;
  const OBSTACLE = "#4d4d4d", VIRTUAL_FILL = "rgba(47, 111, 223, 0.35)", VIRTUAL_EDGE = "#1f4fb4";
  const VIRTUAL_TEXT = "#0b2a6f", GOAL = "#2ca02c", FAIL = "#d62728";

  let t = 0;
  let playing = false;
  let selected = 0;  // the robot whose lidar scan is drawn (a click on its legend row)
  let lastFrame = null;

  slider.max = String(duration > 0 ? duration : data.dt);

  // Where robot r is at time x: its samples interpolated; before the first and after the last
  // (the robot has ended) it stays there. k is the last sample at or before x.
  function stateAt(r, x) {
    const ts = r.t, n = ts.length;
    if (n === 0) return null;
    if (x <= ts[0]) return {x: r.x[0], y: r.y[0], yaw: r.yaw[0], k: 0};
    if (x >= ts[n - 1]) return {x: r.x[n - 1], y: r.y[n - 1], yaw: r.yaw[n - 1], k: n - 1};
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (ts[mid] <= x) lo = mid; else hi = mid;
    }
    const f = (x - ts[lo]) / (ts[hi] - ts[lo]);
    const turn = Math.atan2(Math.sin(r.yaw[hi] - r.yaw[lo]), Math.cos(r.yaw[hi] - r.yaw[lo]));
    const yaw = r.yaw[lo] + f * turn;
    return {x: r.x[lo] + f * (r.x[hi] - r.x[lo]), y: r.y[lo] + f * (r.y[hi] - r.y[lo]),
            yaw: Math.atan2(Math.sin(yaw), Math.cos(yaw)), k: lo};
  }

  // The latest scan of r cast at or before x, or null (none yet, or no lidar).
  function scanAt(r, x) {
    const s = r.scan;
    if (!s || s.t.length === 0 || x < s.t[0]) return null;
    let lo = 0, hi = s.t.length;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (s.t[mid] <= x) lo = mid; else hi = mid;
    }
    return {t: s.t[lo], x: s.x[lo], y: s.y[lo], yaw: s.yaw[lo], r: s.r[lo]};
  }

  // The rays of a scan that returned: [ray index in the file, x, y] in the world.
  function scanHits(r, sc) {
    const s = r.scan, out = [];
    sc.r.forEach((range, i) => {
      if (range <= 0) return;  // no return, or too near
      const a = sc.yaw + s.a0 + s.da * i * s.step;
      out.push([i * s.step, sc.x + range * Math.cos(a), sc.y + range * Math.sin(a)]);
    });
    return out;
  }

  function drawScan(v, r) {
    const sc = scanAt(r, t);
    if (sc === null) return;
    const hits = scanHits(r, sc);
    const ox = v.X(sc.x), oy = v.Y(sc.y);
    ctx.strokeStyle = r.colour;
    ctx.globalAlpha = 0.35;
    ctx.lineWidth = 0.8 * v.dpr;
    ctx.beginPath();
    for (const [, x, y] of hits) { ctx.moveTo(ox, oy); ctx.lineTo(v.X(x), v.Y(y)); }
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.fillStyle = r.colour;
    for (const [, x, y] of hits) ctx.fillRect(v.X(x) - 1.5 * v.dpr, v.Y(y) - 1.5 * v.dpr, 3 * v.dpr, 3 * v.dpr);
  }

  function statusAt(r, x) {
    const n = r.t.length;
    return n > 0 && x >= r.t[n - 1] && r.status !== "running" ? r.status : "running";
  }

  function view() {
    const [x0, y0, x1, y1] = data.bounds;
    const dpr = window.devicePixelRatio || 1;
    const m = 16 * dpr;
    const s = Math.min((canvas.width - 2 * m) / (x1 - x0), (canvas.height - 2 * m) / (y1 - y0));
    const ox = (canvas.width - s * (x1 - x0)) / 2, oy = (canvas.height - s * (y1 - y0)) / 2;
    return {s, dpr, X: (x) => ox + (x - x0) * s, Y: (y) => oy + (y1 - y) * s};
  }

  function shapePath(v, o, dx, dy) {
    ctx.beginPath();
    if (o.type === "circle") {
      ctx.arc(v.X(o.c[0] + dx), v.Y(o.c[1] + dy), o.r * v.s, 0, TAU);
      return;
    }
    o.p.forEach(([x, y], i) => {
      if (i === 0) ctx.moveTo(v.X(x + dx), v.Y(y + dy)); else ctx.lineTo(v.X(x + dx), v.Y(y + dy));
    });
    if (o.type === "polygon") ctx.closePath();
  }

  // Occupancy grids arrive as PNG data URLs; the page redraws once each is decoded.
  for (const o of data.obstacles) {
    if (o.type !== "grid") continue;
    o.img = new Image();
    o.img.onload = () => draw();
    o.img.src = o.png;
  }

  function drawObstacle(v, o, dx, dy, alpha) {
    if (o.type === "grid") {
      if (!o.img || !o.img.complete) return;
      ctx.globalAlpha = alpha;
      ctx.imageSmoothingEnabled = o.h * v.s < 1;
      ctx.drawImage(o.img, v.X(o.o[0] + dx), v.Y(o.o[1] + o.n[1] * o.h + dy), o.n[0] * o.h * v.s, o.n[1] * o.h * v.s);
      ctx.imageSmoothingEnabled = true;
      ctx.globalAlpha = 1;
      return;
    }
    ctx.globalAlpha = alpha;
    shapePath(v, o, dx, dy);
    if (o.type === "wall") {
      ctx.strokeStyle = OBSTACLE;
      ctx.lineWidth = Math.max(o.w * v.s, 1.5 * v.dpr);
      ctx.lineCap = "round";
      ctx.lineJoin = "round";
      ctx.stroke();
    } else {
      ctx.fillStyle = OBSTACLE;
      ctx.fill();
    }
    ctx.globalAlpha = 1;
  }

  function cross(v, x, y, ringed) {
    const s = 7 * v.dpr;
    for (const [colour, width] of [["#fff", 5.5], [FAIL, 3]]) {
      ctx.strokeStyle = colour;
      ctx.lineWidth = width * v.dpr;
      ctx.beginPath();
      ctx.moveTo(x - s, y - s); ctx.lineTo(x + s, y + s);
      ctx.moveTo(x + s, y - s); ctx.lineTo(x - s, y + s);
      if (ringed) { ctx.moveTo(x + 11 * v.dpr, y); ctx.arc(x, y, 11 * v.dpr, 0, TAU); }
      ctx.stroke();
    }
  }

  function draw() {
    const v = view();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    const [x0, y0, x1, y1] = data.bounds;
    ctx.strokeStyle = "#999";
    ctx.lineWidth = v.dpr;
    ctx.strokeRect(v.X(x0), v.Y(y1), (x1 - x0) * v.s, (y1 - y0) * v.s);
    // The world only: a moving obstacle may leave it.
    ctx.save();
    ctx.beginPath();
    ctx.rect(v.X(x0), v.Y(y1), (x1 - x0) * v.s, (y1 - y0) * v.s);
    ctx.clip();

    for (const o of data.obstacles) {
      if (o.v[0] === 0 && o.v[1] === 0) { drawObstacle(v, o, 0, 0, 1); continue; }
      // A moving obstacle: faint where it started, its track dashed, solid where it is now.
      drawObstacle(v, o, 0, 0, 0.25);
      ctx.setLineDash([6 * v.dpr, 4 * v.dpr]);
      ctx.strokeStyle = "rgba(77, 77, 77, 0.6)";
      ctx.lineWidth = 1.5 * v.dpr;
      ctx.beginPath();
      ctx.moveTo(v.X(o.m[0]), v.Y(o.m[1]));
      ctx.lineTo(v.X(o.m[0] + o.v[0] * duration), v.Y(o.m[1] + o.v[1] * duration));
      ctx.stroke();
      ctx.setLineDash([]);
      drawObstacle(v, o, o.v[0] * t, o.v[1] * t, 1);
    }

    data.virtual.forEach((o, i) => {
      if (o.t > t) return;
      ctx.beginPath();
      ctx.arc(v.X(o.c[0]), v.Y(o.c[1]), o.r * v.s, 0, TAU);
      ctx.fillStyle = VIRTUAL_FILL;
      ctx.fill();
      ctx.strokeStyle = VIRTUAL_EDGE;
      ctx.lineWidth = 1.2 * v.dpr;
      ctx.stroke();
      ctx.fillStyle = VIRTUAL_TEXT;
      ctx.font = `bold ${Math.round(11 * v.dpr)}px sans-serif`;
      ctx.textAlign = "center";
      ctx.textBaseline = "middle";
      ctx.fillText(String(i + 1), v.X(o.c[0]), v.Y(o.c[1]));
    });

    const goals = new Set();
    for (const r of robots) {
      const key = r.goal.join(",");
      if (goals.has(key)) continue;
      goals.add(key);
      const gx = v.X(r.goal[0]), gy = v.Y(r.goal[1]), g = 9 * v.dpr;
      ctx.beginPath();
      ctx.moveTo(gx, gy - g); ctx.lineTo(gx + 0.866 * g, gy + 0.5 * g); ctx.lineTo(gx - 0.866 * g, gy + 0.5 * g);
      ctx.closePath();
      ctx.fillStyle = GOAL;
      ctx.fill();
      ctx.strokeStyle = "#222";
      ctx.lineWidth = v.dpr;
      ctx.stroke();
    }

    for (const r of robots) {
      const s = stateAt(r, t);
      if (s === null) continue;
      ctx.strokeStyle = r.colour;
      ctx.lineWidth = 2 * v.dpr;
      ctx.lineJoin = "round";
      ctx.beginPath();
      ctx.moveTo(v.X(r.x[0]), v.Y(r.y[0]));
      for (let k = 1; k <= s.k; ++k) ctx.lineTo(v.X(r.x[k]), v.Y(r.y[k]));
      ctx.lineTo(v.X(s.x), v.Y(s.y));
      ctx.stroke();
    }
    if (robots[selected]) drawScan(v, robots[selected]);
    for (const r of robots) {
      if (r.t.length === 0) continue;
      ctx.beginPath();
      ctx.arc(v.X(r.x[0]), v.Y(r.y[0]), 4 * v.dpr, 0, TAU);
      ctx.fillStyle = r.colour;
      ctx.fill();
      ctx.strokeStyle = "#222";
      ctx.lineWidth = v.dpr;
      ctx.stroke();
    }
    for (const r of robots) {
      const s = stateAt(r, t);
      if (s === null) continue;
      const cx = v.X(s.x), cy = v.Y(s.y);
      const body = Math.max(data.robot_radius * v.s, 6 * v.dpr);
      ctx.beginPath();
      ctx.arc(cx, cy, body, 0, TAU);
      ctx.fillStyle = r.colour;
      ctx.fill();
      ctx.strokeStyle = "#222";
      ctx.lineWidth = 1.2 * v.dpr;
      ctx.stroke();
      // The heading: y is up in the world and down on the canvas.
      ctx.beginPath();
      ctx.moveTo(cx, cy);
      ctx.lineTo(cx + 2 * body * Math.cos(s.yaw), cy - 2 * body * Math.sin(s.yaw));
      ctx.lineWidth = 2.5 * v.dpr;
      ctx.stroke();
      const status = statusAt(r, t);
      if (status === "stuck" || status === "collided") cross(v, cx, cy, status === "collided");
    }
    ctx.restore();

    readout.textContent = `t = ${t.toFixed(2)} s / ${duration.toFixed(2)} s`;
    legend.replaceChildren(...robots.map((r, i) => {
      const row = document.createElement("div");
      if (i === selected) row.className = "selected";
      row.addEventListener("click", () => select(i));
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.background = r.colour;
      row.append(swatch, `${r.name}: ${statusAt(r, t)}`);
      return row;
    }));
  }

  function select(i) {
    if (Number.isInteger(i) && i >= 0 && i < robots.length) selected = i;
    draw();
    return selected;
  }

  function resize() {
    const dpr = window.devicePixelRatio || 1;
    const rect = stage.getBoundingClientRect();
    canvas.width = Math.max(1, Math.round(rect.width * dpr));
    canvas.height = Math.max(1, Math.round(rect.height * dpr));
    draw();
  }

  function setTime(x) {
    const value = Number(x);
    t = Number.isFinite(value) ? Math.min(Math.max(value, 0), duration) : 0;
    if (Number(slider.value) !== t) slider.value = String(t);
    draw();
    return t;
  }

  function frame(now) {
    if (!playing) return;
    if (lastFrame !== null) setTime(t + (now - lastFrame) / 1000 * Number(speedSelect.value));
    lastFrame = now;
    if (t >= duration) { pause(); return; }
    requestAnimationFrame(frame);
  }

  function play() {
    if (playing) return;
    if (t >= duration) setTime(0);
    playing = true;
    lastFrame = null;
    playButton.textContent = "Pause";
    requestAnimationFrame(frame);
  }

  function pause() {
    playing = false;
    playButton.textContent = "Play";
  }

  slider.addEventListener("input", () => { setTime(slider.value); });
  playButton.addEventListener("click", () => { if (playing) pause(); else play(); });
  document.addEventListener("keydown", (e) => {
    if (e.code === "Space" && e.target === document.body) { e.preventDefault(); if (playing) pause(); else play(); }
  });
  window.addEventListener("resize", resize);

  window.forageViewer = {
    duration,
    time: () => t,
    setTime,
    robotPositions: () => robots.map((r) => {
      const s = stateAt(r, t);
      return s === null ? {name: r.name, x: NaN, y: NaN, yaw: NaN} : {name: r.name, x: s.x, y: s.y, yaw: s.yaw};
    }),
    play,
    pause,
    playing: () => playing,
    select,
    selected: () => selected,
    // The selected robot's scan as drawn now: when it was cast and where each return is.
    scan: () => {
      const r = robots[selected], sc = r ? scanAt(r, t) : null;
      return sc === null ? null : {t: sc.t, hits: scanHits(r, sc)};
    },
  };
  resize();
})();
</script>
</body>
</html>
)html";

/// A number with at most `decimals` decimals, trailing zeros dropped: compact and exact enough
/// (1e-4 m against the 0.1 m a viewer can show).
void number(std::string& out, double v, int decimals) {
  const std::size_t at = out.size();
  fmt::format_to(std::back_inserter(out), "{:.{}f}", v, decimals);
  if (out.find('.', at) != std::string::npos) {
    while (out.back() == '0') out.pop_back();
    if (out.back() == '.') out.pop_back();
  }
  if (out.size() == at + 2 && out[at] == '-' && out[at + 1] == '0') out.erase(at, 1);
}

void point(std::string& out, Vec2 p) {
  out += '[';
  number(out, p.x, 4);
  out += ',';
  number(out, p.y, 4);
  out += ']';
}

/// A JSON string that is also safe inside a <script> element: no '<', '>' or '&' as such.
void string(std::string& out, std::string_view s) {
  for (char c : nlohmann::json(std::string(s)).dump()) {
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else {
      out += c;
    }
  }
}

std::string html_escaped(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string run_json(const Scenario& scenario, const Trace& trace) {
  double duration = 0.0;
  for (const RobotTrace& r : trace.robots) {
    if (!r.samples.empty()) duration = std::max(duration, r.samples.back().t);
  }
  std::string j = "{\"dt\":";
  number(j, trace.dt > 0.0 ? trace.dt : scenario.sim.dt, 6);
  j += ",\"duration\":";
  number(j, duration, 6);
  j += ",\"robot_radius\":";
  number(j, scenario.robot.radius, 4);
  j += ",\"bounds\":[";
  number(j, scenario.bounds.min.x, 4);
  j += ',';
  number(j, scenario.bounds.min.y, 4);
  j += ',';
  number(j, scenario.bounds.max.x, 4);
  j += ',';
  number(j, scenario.bounds.max.y, 4);
  j += "],\"obstacles\":[";
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const Obstacle& o = scenario.obstacles[i];
    if (i > 0) j += ',';
    if (const auto* g = std::get_if<Grid>(&o.shape)) {
      // The cells as a PNG data URL: compact, offline, drawn by the browser in one call.
      j += "{\"type\":\"grid\",\"o\":";
      point(j, g->origin);
      j += ",\"h\":";
      number(j, g->data->resolution, 6);
      j += ",\"n\":[" + std::to_string(g->data->width) + "," + std::to_string(g->data->height) + "]";
      j += ",\"png\":\"data:image/png;base64," + detail::base64(detail::occupancy_png(*g->data)) + "\"";
    } else if (const auto* c = std::get_if<Circle>(&o.shape)) {
      j += "{\"type\":\"circle\",\"c\":";
      point(j, c->center);
      j += ",\"r\":";
      number(j, c->radius, 4);
    } else {
      const bool wall = std::holds_alternative<Wall>(o.shape);
      const auto& pts = wall ? std::get<Wall>(o.shape).points : std::get<Polygon>(o.shape).points;
      j += wall ? "{\"type\":\"wall\",\"p\":[" : "{\"type\":\"polygon\",\"p\":[";
      for (std::size_t k = 0; k < pts.size(); ++k) {
        if (k > 0) j += ',';
        point(j, pts[k]);
      }
      j += ']';
      if (wall) {
        j += ",\"w\":";
        number(j, std::get<Wall>(o.shape).thickness, 4);
      }
    }
    const Aabb box = bounding_box(o.shape);
    j += ",\"m\":";
    point(j, (box.min + box.max) * 0.5);
    j += ",\"v\":";
    point(j, o.velocity);
    j += '}';
  }
  j += "],\"robots\":[";
  for (std::size_t i = 0; i < trace.robots.size(); ++i) {
    const RobotTrace& r = trace.robots[i];
    if (i > 0) j += ',';
    j += "{\"name\":";
    string(j, r.name);
    j += ",\"colour\":";
    string(j, robot_colour(i));
    j += ",\"status\":";
    string(j, to_string(r.status));
    j += ",\"end\":";
    number(j, r.end_time, 4);
    j += ",\"goal\":";
    point(j, r.goal);
    // One key's array: value() of each of items, to decimals.
    auto column = [&](const char* key, const auto& items, auto&& value, int decimals) {
      j += ",\"";
      j += key;
      j += "\":[";
      for (std::size_t k = 0; k < items.size(); ++k) {
        if (k > 0) j += ',';
        number(j, value(items[k]), decimals);
      }
      j += ']';
    };
    column("t", r.samples, [](const Sample& s) { return s.t; }, 6);
    column("x", r.samples, [](const Sample& s) { return s.pose.position.x; }, 4);
    column("y", r.samples, [](const Sample& s) { return s.pose.position.y; }, 4);
    column("yaw", r.samples, [](const Sample& s) { return s.pose.yaw; }, 4);
    if (!r.scans.empty()) {
      // Under the lidar, the recorded scans, each ray a `step`-th of the sensor's so a scan
      // stays under kViewerRays numbers; a return to 2 decimals, 0 for none or too near.
      const LaserScan geometry = lidar_geometry(scenario.sensor);
      const std::size_t rays = r.scans.front().ranges.size();
      const std::size_t step = std::max<std::size_t>(1, (rays + kViewerRays - 1) / kViewerRays);
      j += ",\"scan\":{\"a0\":";
      number(j, geometry.angle_min, 6);
      j += ",\"da\":";
      number(j, geometry.angle_increment, 8);
      j += ",\"step\":" + std::to_string(step);
      column("t", r.scans, [](const ScanRecord& s) { return s.t; }, 6);
      column("x", r.scans, [](const ScanRecord& s) { return s.pose.position.x; }, 4);
      column("y", r.scans, [](const ScanRecord& s) { return s.pose.position.y; }, 4);
      column("yaw", r.scans, [](const ScanRecord& s) { return s.pose.yaw; }, 4);
      j += ",\"r\":[";
      for (std::size_t k = 0; k < r.scans.size(); ++k) {
        if (k > 0) j += ',';
        j += '[';
        const auto& ranges = r.scans[k].ranges;
        for (std::size_t ray = 0; ray < ranges.size(); ray += step) {
          if (ray > 0) j += ',';
          const double v = ranges[ray];
          if (std::isfinite(v)) number(j, v, 2);
          else j += '0';
        }
        j += ']';
      }
      j += "]}";
    }
    j += '}';
  }
  j += "],\"virtual\":[";
  for (std::size_t i = 0; i < trace.virtual_obstacles.size(); ++i) {
    const VirtualObstacle& v = trace.virtual_obstacles[i];
    if (i > 0) j += ',';
    j += "{\"c\":";
    point(j, v.center);
    j += ",\"r\":";
    number(j, v.radius, 4);
    j += ",\"robot\":";
    j += std::to_string(v.robot);
    j += ",\"t\":";
    number(j, v.t, 6);
    j += '}';
  }
  j += "]}";
  return j;
}

}  // namespace

void write_viewer_html(std::ostream& out, const Scenario& scenario, const Trace& trace) {
  const std::string title =
      html_escaped(fmt::format("{} \u00b7 {} \u00b7 seed {}", scenario.name, scenario.planner.name, scenario.sim.seed));
  const std::string data = run_json(scenario, trace);
  // Placeholders are looked for in the template only, never in what replaced them.
  std::size_t from = 0;
  while (true) {
    const std::size_t at = kPage.find('@', from);
    out << kPage.substr(from, at == std::string_view::npos ? std::string_view::npos : at - from);
    if (at == std::string_view::npos) break;
    const std::string_view rest = kPage.substr(at);
    if (rest.starts_with("@TITLE@")) {
      out << title;
      from = at + 7;
    } else if (rest.starts_with("@DATA@")) {
      out << data;
      from = at + 6;
    } else {
      out << '@';
      from = at + 1;
    }
  }
}

}  // namespace forage::io
