#!/usr/bin/env python3
"""Sums up move episodes traced by `coder_sim_view --task move --trace F.csv`.

Usage: scripts/move_traces.py <trace.csv> ...

Per episode (the seed is read from a number in the file name): whether it
succeeded and at which step, when the block was first lifted (centre more
than 1.5 cm above its resting height), the block-to-goal distance in the
table plane then, the closest it came after, at the end, the median height
of the block while lifted, whether it was still lifted at the end, and the
lowest its centre went (resting: 0.02 m; lower means pushed into the table).
Then the failures by kind: never lifted, lifted and lost, lifted and held.
"""
import csv
import math
import re
import statistics
import sys

LIFTED = 0.035  # [m] block centre height: 1.5 cm above resting (0.02)


def episode(path):
    rows = list(csv.DictReader(open(path)))
    if not rows:
        raise SystemExit(f"{path}: no rows")
    missing = {"step", "block_x", "block_y", "block_z", "goal_x", "goal_y", "success"} - set(rows[0])
    if missing:
        raise SystemExit(f"{path}: not a move trace (no {', '.join(sorted(missing))})")
    v = lambda row, key: float(row[key])
    dist = [math.hypot(v(r, "block_x") - v(r, "goal_x"), v(r, "block_y") - v(r, "goal_y")) for r in rows]
    lifted = [i for i, r in enumerate(rows) if v(r, "block_z") > LIFTED]
    success = [int(r["step"]) for r in rows if r["success"] == "1"]
    seed = re.findall(r"\d+", path.rsplit("/", 1)[-1])
    start = lifted[0] if lifted else 0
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
    }


def cell(x):
    if x is None:
        return "-"
    if isinstance(x, bool):
        return str(int(x))
    return f"{x:.3f}" if isinstance(x, float) else str(x)


def main(paths):
    if not paths:
        raise SystemExit(__doc__.strip().splitlines()[2])
    eps = [episode(p) for p in paths]
    keys = list(eps[0])
    print(" ".join(keys))
    for e in eps:
        print(" ".join(cell(e[k]) for k in keys))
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


if __name__ == "__main__":
    main(sys.argv[1:])
