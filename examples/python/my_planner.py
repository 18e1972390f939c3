#!/usr/bin/env python3
"""A planner written in Python, run against swbfo on the thesis scenarios.

MarkedField is a potential field (attraction to the goal, repulsion from what the sensor sees)
that marks where it stalls: when the distance to the goal has not improved for a while, it
drops a virtual obstacle on the spot, which repels it (and, shared, the rest of the swarm)
from then on: SWBFO's idea in forty lines, without its bacterial search.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/my_planner.py --seeds 1-5 --out out/my_planner

prints one row per scenario and planner (reached / runs, median path length) and writes
paths.png: the two planners' paths on each scenario, seed 1.
"""

import argparse
import math
import os
import pathlib

import matplotlib

matplotlib.use("Agg")  # headless: CI and batch runs
import matplotlib.pyplot as plt  # noqa: E402

import forage  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


class MarkedField(forage.Planner):
    """potential field that marks where it stalls with virtual obstacles (examples/python/my_planner.py)"""

    def __init__(self, params, context):
        super().__init__(params, context)
        scale = context.scale
        self.influence = params["influence"] * scale.radius    # repulsion reaches this far past the body [m]
        self.lookahead = 2.0 * scale.radius                     # target distance [m]
        self.patience = params["patience"] * scale.body_time()  # time without progress before a mark [s]
        self.best = math.inf
        self.best_t = 0.0

    def step(self, obs):
        x, y = obs.position
        gx, gy = obs.goal
        to_goal = math.hypot(gx - x, gy - y)
        fx, fy = (gx - x) / to_goal, (gy - y) / to_goal
        k = self.params["repulsion"]
        r = obs.robot_radius
        nearest = math.inf  # the least gap between the body and what the sensor sees [m]
        for o in obs.obstacles:
            gap = o.distance - r
            nearest = min(nearest, gap)
            if gap < self.influence:
                push = k * (1.0 / max(gap, 0.05) - 1.0 / self.influence)
                dx, dy = x - o.point[0], y - o.point[1]
                n = math.hypot(dx, dy) or 1.0
                fx, fy = fx + push * dx / n, fy + push * dy / n
        for v in obs.virtual_obstacles:
            dx, dy = x - v.center[0], y - v.center[1]
            n = math.hypot(dx, dy) or 1.0
            gap = n - v.radius - r
            if gap < self.influence:
                push = k * (1.0 / max(gap, 0.05) - 1.0 / self.influence)
                fx, fy = fx + push * dx / n, fy + push * dy / n

        marks = []
        if to_goal < self.best - 0.5 * r:
            self.best, self.best_t = to_goal, obs.t
        elif obs.t - self.best_t > self.patience:
            # Stalled: mark the spot, and give the mark time to push us out.
            marks.append((x - 0.5 * fx * r, y - 0.5 * fy * r, 2.0 * r))
            self.best_t = obs.t
        n = math.hypot(fx, fy) or 1.0
        target = (x + fx / n * self.lookahead, y + fy / n * self.lookahead)
        # Slow down near obstacles: at the top speed only where the repulsion does not reach, so
        # that the robot can still brake and turn when the field turns it round.
        speed = self.context.scale.max_speed * min(1.0, max(0.1, nearest / self.influence))
        return forage.PlanStep(target=target, max_speed=speed, mode="mark" if marks else "field",
                               local_minimum=bool(marks), virtual_obstacles=marks)


forage.register_planner("marked-field", MarkedField, params={
    "repulsion": forage.Param(1.0, 0.0, lo_open=True, doc="repulsion gain, against a unit attraction"),
    "influence": forage.Param(4.0, 0.0, lo_open=True, unit="radius", doc="how far past the body repulsion reaches"),
    "patience": forage.Param(20.0, 0.0, lo_open=True, unit="body time", doc="time without progress before a mark"),
})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenarios", default=str(ROOT / "scenarios" / "thesis"))
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--out", default="out/my_planner")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    runs = forage.bench(args.scenarios, planners=["marked-field", "swbfo"], seeds=args.seeds)
    runs["reached"] = runs["status"] == "reached"
    table = runs.groupby(["scenario", "planner"]).agg(reached=("reached", "sum"), robots=("reached", "size"),
                                                     median_length=("path_length", "median"),
                                                     outcomes=("status", lambda s: ",".join(sorted(set(s)))))
    print(table.to_string())

    scenarios = sorted(pathlib.Path(args.scenarios).glob("*.yaml"))
    cols = 4
    rows = -(-len(scenarios) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 4 * rows), squeeze=False)
    for ax, path in zip(axes.flat, scenarios):
        s = forage.load_scenario(path)
        forage.plot(forage.run(s, planner="swbfo", seed=1), ax=ax, show_virtual=False)
        mine = forage.run(s, planner="marked-field", seed=1)
        for name, traj in mine.trajectories.items():
            ax.plot(traj["x"], traj["y"], color="black", linestyle="--", linewidth=1.0)
        ax.set_title(f"{s.name}: swbfo (colour), marked-field (dashed)", fontsize="small")
        ax.get_legend().remove()
    for ax in list(axes.flat)[len(scenarios):]:
        ax.axis("off")
    fig.tight_layout()
    png = os.path.join(args.out, "paths.png")
    fig.savefig(png, dpi=80)
    print(f"-> {png}")
    # The planner is a real one: it must reach the goal where a plain field does, off the line.
    assert table.loc[("s1-one-static", "marked-field"), "reached"] > 0, "marked-field failed s1-one-static"


if __name__ == "__main__":
    main()
