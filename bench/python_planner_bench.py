#!/usr/bin/env python3
"""The cost of a planner written in Python: a trivial one (straight at the goal) against the
simulator with a C++ planner, in planner calls (robot steps) per second. `make bench` runs it
after the Google Benchmark microbenchmarks; docs/PERFORMANCE.md records its output.

A script rather than an embedded interpreter in bench/: what a Python planner costs is what its
user pays, through the interpreter they run, the installed module and pybind11's dispatch; a
script measures exactly that path, and needs no second build linked against libpython.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_planner_bench.py [--out FILE.json]

The world is an open field with a row of robots, each driving straight to its own goal, so
that sensing sees nothing and planning is the only work that differs between the planners.
Each figure is the best of --repetitions runs (as Google Benchmark's min), in wall time of
the run on the C++ side (Result.started to Result.finished: the simulation and its summary,
not the conversion of the trace into numpy arrays afterwards).
"""

import argparse
import json
import threading

import forage

FIELD = """
name: python-planner-bench
bounds: [-10, -110, {right}, 110]
robots:
{robots}
sensor: {{range: 2}}
sim: {{max_time: 200}}
"""


class Trivial(forage.Planner):
    """the least a planner can do: the goal as the target"""

    def step(self, obs):
        return obs.goal


def scenario(robots):
    # Robots 5 m apart, each 200 m from its goal: 100 s at 2 m/s, 2000 ticks each; beyond the
    # 2 m sensor range of each other, so the sensor sees nothing.
    rows = "\n".join(f"  - {{name: r{i}, start: [{5 * i}, -100], goal: [{5 * i}, 100]}}" for i in range(robots))
    return forage.Scenario.from_yaml(FIELD.format(robots=rows, right=5 * robots + 10))


def measure(s, planner, repetitions):
    best = float("inf")
    calls = 0
    for _ in range(repetitions):
        r = forage.run(s, planner=planner)
        best = min(best, r.finished - r.started)  # the C++ run's, without building the arrays
        calls = sum(len(t) - 1 for t in r.trajectories.values())  # a sample a tick, after the start
        assert set(r.statuses.values()) == {"reached"}, r.statuses
    return {"planner": planner, "calls": calls, "seconds": best, "calls_per_second": calls / best,
            "us_per_call": 1e6 * best / calls}


def measure_pair(s, planner, repetitions):
    """Two runs at once from two Python threads: the GIL is released by run(), and taken by each
    call of a Python planner's step(), so C++ planners scale with the cores and Python ones by
    what their step leaves of the tick outside the GIL."""
    best = float("inf")
    calls = 0
    for _ in range(repetitions):
        out = [None, None]
        threads = [threading.Thread(target=lambda k=k: out.__setitem__(k, forage.run(s, planner=planner)))
                   for k in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        best = min(best, max(r.finished for r in out) - min(r.started for r in out))
        calls = sum(len(t) - 1 for r in out for t in r.trajectories.values())
    return {"planner": planner, "calls": calls, "seconds": best, "calls_per_second": calls / best,
            "us_per_call": 1e6 * best / calls}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--robots", type=int, default=100)
    ap.add_argument("--repetitions", type=int, default=5)
    ap.add_argument("--out", help="write the results as JSON here too")
    args = ap.parse_args()
    forage.register_planner("bench-trivial-py", Trivial)
    s = scenario(args.robots)
    results = [measure(s, p, args.repetitions) for p in ("bench-trivial-py", "apf")]
    py, cpp = results
    overhead = py["us_per_call"] - cpp["us_per_call"]
    for r in results:
        print(f"{r['planner']:>18}: {r['calls']} planner calls in {r['seconds']:.3f} s = "
              f"{r['calls_per_second']:,.0f} steps/s ({r['us_per_call']:.2f} us a step)")
    print(f"python planner overhead over apf: {overhead:.2f} us a call")
    pairs = [measure_pair(s, p, args.repetitions) for p in ("bench-trivial-py", "apf")]
    for r in pairs:
        print(f"{r['planner']:>18}, two runs in two threads: {r['calls_per_second']:,.0f} steps/s together")
    if args.out:
        with open(args.out, "w") as f:
            json.dump({"robots": args.robots, "results": results, "two_threads": pairs,
                       "overhead_us_per_call": overhead}, f, indent=1)


if __name__ == "__main__":
    main()
