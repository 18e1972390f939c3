"""forage.plot: the map of a run drawn with matplotlib, for notebooks. The CLI's figures
(map.svg/png) are drawn by the C++ side and stay as they are; this is the same content in
matplotlib's terms, so that it composes with the user's own axes."""

from __future__ import annotations

import math

import numpy as np

from . import _forage

_OBSTACLE = dict(facecolor="0.55", edgecolor="0.25", linewidth=0.8)


def _shape_patches(shape, mpatches, style):
    """The patches of a circle, a polygon or a wall (a thick polyline: a rectangle a segment and
    a disc at each point, its round joints)."""
    if isinstance(shape, _forage.Circle):
        return [mpatches.Circle(shape.center, shape.radius, **style)]
    if isinstance(shape, _forage.Polygon):
        return [mpatches.Polygon(np.asarray(shape.points), closed=True, **style)]
    if not isinstance(shape, _forage.Wall):
        return []
    half = 0.5 * shape.thickness
    pts = np.asarray(shape.points, dtype=float)
    out = []
    for a, b in zip(pts, pts[1:]):
        d = b - a
        n = np.array([-d[1], d[0]]) / max(np.hypot(*d), 1e-12) * half
        out.append(mpatches.Polygon([a + n, b + n, b - n, a - n], closed=True, **style))
    out.extend(mpatches.Circle(tuple(p), half, **style) for p in pts)
    return out


def _draw_obstacles(ax, scenario, mpatches):
    for o in scenario.obstacles:
        moving = o.velocity != (0.0, 0.0)
        style = dict(_OBSTACLE, alpha=0.5 if moving else 1.0, linestyle="--" if moving else "-")
        s = o.shape
        if isinstance(s, _forage.Grid):
            w, h = s.width * s.resolution, s.height * s.resolution
            ax.imshow(np.ma.masked_equal(s.blocked, 0), origin="lower", cmap="Greys", vmin=0, vmax=1.6,
                      extent=(s.origin[0], s.origin[0] + w, s.origin[1], s.origin[1] + h), interpolation="nearest")
        for p in _shape_patches(s, mpatches, style):
            ax.add_patch(p)
        if moving:
            c = _centre(s)
            ax.annotate("", xy=(c[0] + o.velocity[0], c[1] + o.velocity[1]), xytext=c,
                        arrowprops=dict(arrowstyle="->", color="0.25"))


def _centre(shape):
    if isinstance(shape, _forage.Circle):
        return shape.center
    pts = np.asarray(shape.points, dtype=float)
    return tuple(pts.mean(axis=0))


def plot_map(result, ax=None, show_virtual=True):
    import matplotlib.pyplot as plt
    from matplotlib import patches as mpatches

    from . import Result

    scenario = result.scenario if isinstance(result, Result) else result
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 6))
    (x0, y0), (x1, y1) = scenario.bounds
    ax.add_patch(mpatches.Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, edgecolor="black", linewidth=1.0))
    _draw_obstacles(ax, scenario, mpatches)

    tolerance = scenario.sim.goal_tolerance or 4.0 * scenario.robot.radius
    goals = []
    for robot in scenario.robots:
        goal = robot.goal or scenario.goal
        if goal is not None and goal not in goals:
            goals.append(goal)
    for g in goals:
        ax.add_patch(mpatches.Circle(g, tolerance, fill=False, edgecolor="tab:green", linestyle=":"))
        ax.plot(*g, marker="*", color="tab:green", markersize=12, linestyle="none")

    if isinstance(result, Result):
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        statuses = result.statuses
        for k, (name, traj) in enumerate(result.trajectories.items()):
            c = colours[k % len(colours)]
            ax.plot(traj["x"], traj["y"], color=c, linewidth=1.5, label=f"{name} ({statuses.get(name, '?')})")
            ax.plot(traj["x"][0], traj["y"][0], marker="o", color=c, linestyle="none")
            end = traj[-1]
            ax.add_patch(mpatches.Circle((end["x"], end["y"]), scenario.robot.radius, fill=False, edgecolor=c))
            ax.plot([end["x"], end["x"] + scenario.robot.radius * math.cos(end["yaw"])],
                    [end["y"], end["y"] + scenario.robot.radius * math.sin(end["yaw"])], color=c, linewidth=1.0)
        if show_virtual:
            for v in result.virtual_obstacles:
                ax.add_patch(mpatches.Circle((v["x"], v["y"]), v["radius"], fill=False, edgecolor="tab:red",
                                             linestyle="--", linewidth=0.8))
        s = result.summary
        ax.set_title(f"{s['scenario']} [{s['planner']} seed {s['seed']}]")
        ax.legend(loc="best", fontsize="small")
    else:
        for robot in scenario.robots:
            ax.plot(*robot.start, marker="o", color="tab:blue", linestyle="none")
        ax.set_title(scenario.name)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return ax
