#!/usr/bin/env python3
"""Sums up switch episodes traced by `coder_sim_view --task switch --trace F.csv`.

Usage: scripts/switch_traces.py <trace.csv> ...

Per episode (the scene is read from a number in the file name): where the
switch stood (goal_x out from the robot, goal_y across), whether the episode
succeeded and at which step, the tcp's closest approach to the switch in the
table plane over the steps the policy acted (from step 1), and where the tcp
ended. Then the successes by where the switch stood, and the failures by
where the tcp ended: at the near edge of the workspace box (config/sim.yaml's
box_min x, within 1 cm), short of the switch elsewhere (more than 3 cm nearer
the robot than it), or past that.
"""
import math
import os
import re
import sys

from script_args import answer_help, positional
from trace_table import bands, print_table, read_rows

# Bands of the summary [m]; the switch's range is config/tasks/switch.yaml's
# object_x, object_y.
BANDS = {
    "goal_x": [0.33, 0.36, 0.40, 0.44, 0.47],
    "goal_y": [-0.12, -0.06, 0.0, 0.06, 0.12],
}
EDGE = 0.01  # [m] the tcp this close to the box's near face ended "at the near edge"
SHORT = 0.03  # [m] the tcp this much nearer the robot than the switch ended "short"


def box_min_x():
    """The workspace box's near face (x) from config/sim.yaml, the box the tcp is clamped to."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "sim.yaml")
    with open(path) as f:
        found = re.search(r"^box_min:\s*\[\s*([-0-9.eE+]+)", f.read(), re.M)
    if not found:
        raise SystemExit(f"{path}: no box_min")
    return float(found.group(1))


def episode(path):
    rows = read_rows(path, ("step", "tcp_x", "tcp_y", "tcp_z", "goal_x", "goal_y", "success"), "switch")
    v = lambda row, key: float(row[key])
    success = [int(r["step"]) for r in rows if r["success"] == "1"]
    scene = re.findall(r"\d+", os.path.basename(path))
    return {
        "scene": scene[-1] if scene else path,
        "goal_x": v(rows[0], "goal_x"),
        "goal_y": v(rows[0], "goal_y"),
        "success": bool(success),
        "first_success": success[0] if success else None,
        # Over the steps the policy acted, not the start pose (step 0).
        "closest_xy": min(math.hypot(v(r, "tcp_x") - v(r, "goal_x"), v(r, "tcp_y") - v(r, "goal_y"))
                          for r in rows[1:] or rows),
        "end_tcp_x": v(rows[-1], "tcp_x"),
        "end_tcp_y": v(rows[-1], "tcp_y"),
        "end_tcp_z": v(rows[-1], "tcp_z"),
    }


def main(args):
    answer_help(args, __doc__)
    eps = [episode(p) for p in positional(args, "switch_traces.py", __doc__, 1, "at least one trace")]
    print_table(eps)
    fails = [e for e in eps if not e["success"]]
    near = box_min_x()
    edge = [e for e in fails if e["end_tcp_x"] < near + EDGE]
    short = [e for e in fails if e not in edge and e["end_tcp_x"] < e["goal_x"] - SHORT]
    print(f"episodes {len(eps)}, successes {len(eps) - len(fails)}")
    rest = len(fails) - len(edge) - len(short)
    print(f"failures {len(fails)}: ended at the box's near edge (x < {near + EDGE:.2f}) "
          f"{len(edge)}, short of the switch elsewhere {len(short)}, at or past it {rest}")
    for key in BANDS:
        print(f"successes by {key}: {bands(eps, key, BANDS[key])}")


if __name__ == "__main__":
    main(sys.argv[1:])
