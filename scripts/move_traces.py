#!/usr/bin/env python3
"""Sums up move episodes traced by `coder_sim_view --task move --trace F.csv`.

Usage: scripts/move_traces.py [--plot goals.png] <trace.csv> ...

Per episode (the seed is read from a number in the file name): whether it
succeeded and at which step, when the block was first lifted (centre more
than 1.5 cm above its resting height), the block-to-goal distance in the
table plane then, the closest it came after, at the end, the median height
of the block while lifted, whether it was still lifted at the end, and the
lowest its centre went (resting: 0.02 m; lower means pushed into the table),
where the block started and where the goal was. Then the failures by kind
(never lifted, lifted and lost, lifted and held), and the successes by where
the goal was across the tray (y) and along it (x), and by how far the block
had to go, and how many episodes stalled: held the block between the
fingers at the bottom of the workspace box, on the table, for STALL_STEPS
steps or more in a row (`stall_steps`: the longest such run), and how
many of the failures that never lifted the block never even came down over
it (`reached`: the tcp within 3 cm of it in the table plane, under 5 cm
high). For traces
made with --checkpoint (a q column with values), each
episode's mean q over its steps and the mean of those by outcome (succeeded,
lifted and failed, never lifted), which tells whether the critic ranks the
outcomes. --plot draws each episode's goal and block start on the tray,
successes and failures apart.
"""
import math
import re
import statistics
import sys

from script_args import answer_help, positional, refuse
from trace_table import bands, print_table, read_rows

LIFTED = 0.035  # [m] block centre height: 1.5 cm above resting (0.02)
# Holding the block at the bottom: aperture of a 4 cm block between the
# fingers, the tcp within 6 mm of the box's floor (z 0.014) and over the
# block, the block on the table.
HELD_APERTURE = (0.036, 0.047)  # [m]
BOTTOM_Z = 0.02  # [m] tcp height
OVER_BLOCK = 0.03  # [m] tcp to block centre in the table plane
STALL_STEPS = 10
# Reaching the block: the tcp over it (OVER_BLOCK) and low enough for the
# fingers to close on it.
REACH_Z = 0.05  # [m] tcp height


def over_block(r):
    """Whether a step's tcp is over the block's centre in the table plane (OVER_BLOCK)."""
    v = lambda key: float(r[key])
    return math.hypot(v("tcp_x") - v("block_x"), v("tcp_y") - v("block_y")) < OVER_BLOCK


def stall_steps(rows):
    """Longest run of steps holding the block at the bottom, or None without the columns."""
    if not {"aperture", "tcp_x", "tcp_y", "tcp_z"} <= set(rows[0]):
        return None
    longest = run = 0
    for r in rows:
        v = lambda key: float(r[key])
        held = (HELD_APERTURE[0] <= v("aperture") <= HELD_APERTURE[1] and v("tcp_z") < BOTTOM_Z
                and v("block_z") < LIFTED and over_block(r))
        run = run + 1 if held else 0
        longest = max(longest, run)
    return longest


def reached(rows):
    """Whether the tcp ever came down over the block, or None without the tcp columns."""
    if not {"tcp_x", "tcp_y", "tcp_z"} <= set(rows[0]):
        return None
    return any(float(r["tcp_z"]) < REACH_Z and over_block(r) for r in rows)


def episode(path):
    rows = read_rows(path, ("step", "block_x", "block_y", "block_z", "goal_x", "goal_y", "success"), "move")
    v = lambda row, key: float(row[key])
    dist = [math.hypot(v(r, "block_x") - v(r, "goal_x"), v(r, "block_y") - v(r, "goal_y")) for r in rows]
    lifted = [i for i, r in enumerate(rows) if v(r, "block_z") > LIFTED]
    success = [int(r["step"]) for r in rows if r["success"] == "1"]
    seed = re.findall(r"\d+", path.rsplit("/", 1)[-1])
    start = lifted[0] if lifted else 0
    qs = [float(r["q"]) for r in rows if r.get("q")]
    return {
        "seed": seed[-1] if seed else path,
        "success": bool(success),
        "first_success": success[0] if success else None,
        "lift_step": int(rows[lifted[0]]["step"]) if lifted else None,
        "dist_at_lift": dist[start],
        "closest": min(dist[start:]),
        "final_dist": dist[-1],
        "carry_z": statistics.median(v(rows[i], "block_z") for i in lifted) if lifted else None,
        "lifted_steps": len(lifted),
        "held_at_end": v(rows[-1], "block_z") > LIFTED,
        "lowest_z": min(v(r, "block_z") for r in rows),
        "block_x0": v(rows[0], "block_x"),
        "block_y0": v(rows[0], "block_y"),
        "goal_x": v(rows[0], "goal_x"),
        "goal_y": v(rows[0], "goal_y"),
        "start_dist": dist[0],
        "reached": reached(rows),
        "stall_steps": stall_steps(rows),
        "mean_q": statistics.mean(qs) if qs else None,
    }


# Bands of the summary by goal position and distance [m]; move's goal range is
# config/tasks/move.yaml's goal_x, goal_y.
BANDS = {
    "goal_y": [-0.16, -0.10, -0.05, 0.0, 0.05, 0.10, 0.16],
    "goal_x": [0.28, 0.34, 0.40, 0.46, 0.52],
    "start_dist": [0.10, 0.15, 0.20, 0.25, 0.50],
}


def plot(eps, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 4.5))
    # The tray (config/sim.yaml's box_min, box_max), y across and x up the page.
    ax.add_patch(plt.Rectangle((-0.20, 0.23), 0.40, 0.34, fill=False, color="0.5"))
    for ok, colour, label in ((True, "tab:green", "success"), (False, "tab:red", "failure")):
        sel = [e for e in eps if e["success"] == ok]
        ax.scatter([e["goal_y"] for e in sel], [e["goal_x"] for e in sel], c=colour,
                   label=f"goal, {label} ({len(sel)})")
        for e in sel:
            ax.plot([e["block_y0"], e["goal_y"]], [e["block_x0"], e["goal_x"]], color=colour,
                    alpha=0.25, lw=0.8)
    ax.set_xlabel("y [m] (the shoulder camera is at y = -0.45)")
    ax.set_ylabel("x [m] (away from the robot)")
    ax.set_xlim(0.22, -0.22)
    ax.set_ylim(0.21, 0.66)
    ax.set_aspect("equal")
    ax.legend(loc="upper center", fontsize=8, ncol=2)
    ax.set_title("move: goals (dots) and block starts (line ends), tray outlined", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main(args):
    answer_help(args, __doc__)
    plot_path = None
    if args[:1] == ["--plot"]:
        if len(args) < 2:
            refuse("move_traces.py", "--plot needs a file name", __doc__)
        plot_path, args = args[1], args[2:]
    eps = [episode(p) for p in positional(args, "move_traces.py", __doc__, 1, "at least one trace")]
    print_table(eps)
    fails = [e for e in eps if not e["success"]]
    never = [e for e in fails if e["lift_step"] is None]
    lost = [e for e in fails if e["lift_step"] is not None and not e["held_at_end"]]
    held = [e for e in fails if e["lift_step"] is not None and e["held_at_end"]]
    print(f"episodes {len(eps)}, successes {len(eps) - len(fails)} "
          f"({sum(e['success'] and e['lift_step'] is None for e in eps)} without lifting the block)")
    print(f"failures {len(fails)}: never lifted {len(never)}, lifted and lost {len(lost)}, "
          f"lifted and held {len(held)}")
    sunk = [e for e in eps if e["lowest_z"] < 0.015]
    print(f"block pushed more than 5 mm into the table in {len(sunk)} "
          f"({sum(not e['success'] for e in sunk)} of them failures)")
    if all(e["stall_steps"] is not None for e in eps):
        stalled = [e for e in eps if e["stall_steps"] >= STALL_STEPS]
        print(f"held the block at the bottom for {STALL_STEPS}+ steps in a row: "
              f"{sum(not e['success'] for e in stalled)} failures, "
              f"{sum(e['success'] for e in stalled)} successes")
    if all(e["reached"] is not None for e in eps):
        print(f"never came down over the block: {sum(not e['reached'] for e in never)} of the "
              f"{len(never)} failures that never lifted it")
    for key in BANDS:
        print(f"successes by {key}: {bands(eps, key, BANDS[key])}")
    if all(e["mean_q"] is not None for e in eps):
        groups = (("succeeded", [e for e in eps if e["success"]]), ("lifted and failed", lost + held),
                  ("never lifted", never))
        print("mean q by outcome: " + "; ".join(
            f"{name} {len(g)} episodes" + (f", {statistics.mean(e['mean_q'] for e in g):.1f}" if g else "")
            for name, g in groups))
    if plot_path:
        plot(eps, plot_path)
        print(f"plot: {plot_path}")


if __name__ == "__main__":
    main(sys.argv[1:])
