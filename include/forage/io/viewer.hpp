#pragma once
// viewer.html: one self-contained page that animates a run, with all its data inline and no
// network access at all (no external script, style, font or image). It draws the robots with
// their heading and their trails, moving obstacles where they are, and the virtual obstacles
// from the moment they were created; play/pause, a time slider, a speed control and a readout
// of t. For tests and scripts the page exposes
//   window.forageViewer = {duration, time(), setTime(t), robotPositions() -> [{name, x, y, yaw}],
//                          play(), pause(), playing(), select(i), selected(),
//                          scan() -> {t, hits: [[ray, x, y]]} | null}
// and the slider is <input type="range" id="time">, in seconds. Under the lidar, the run's
// recorded scans (RobotTrace::scans) come inline too, at most kViewerRays rays each: the page
// draws the latest scan of the selected robot (a click on its legend row; the first robot at
// first) as it plays, a ray to each return.

#include <ostream>

#include "forage/sim/trace.hpp"
#include "forage/world/scenario.hpp"

namespace forage::io {

void write_viewer_html(std::ostream& out, const Scenario& scenario, const Trace& trace);

}  // namespace forage::io
