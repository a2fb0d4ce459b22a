#!/usr/bin/env python3
"""The figures docs/RESULTS.md reports for coder_experiment run directories.

Usage: scripts/run_figures.py RUN_DIR [RUN_DIR ...]

Per run (a directory under runs/ or a published copy under
docs/results/runs/): the final success over the final evaluation's scenes and
the best policy's; the periodic evaluations in order; the training episodes
that succeeded and the first of them (with its wall time, from
summary.yaml); the share of each SAC batch the
cloning term cloned (train.csv's actor_bc_share), averaged over each eighth
of the run's updates; and the last logged update's mean Q, largest TD target
and critic loss. A run without summary.yaml is still running or was stopped:
its figures so far, marked "running". Lines whose columns an older run did
not log are left out. Exit status 1 when a directory is not a run.
"""
import csv
import math
import os
import sys

from script_args import answer_help, positional


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_summary(path):
    summary = {}
    with open(path) as f:
        for line in f:
            key, sep, value = line.partition(":")
            if sep:
                summary[key.strip()] = value.strip().strip('"')
    return summary


def number(text):
    """A CSV cell as a float, or None when it is empty or nan."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return None if math.isnan(value) else value


def eighths(rows, key):
    """Mean of a train.csv column over each eighth of the run's updates."""
    last = int(rows[-1]["updates"])
    size = last / 8
    sums, counts = [0.0] * 8, [0] * 8
    for r in rows:
        value = number(r.get(key))
        if value is None:
            continue
        b = min(7, int((int(r["updates"]) - 1) // size))
        sums[b] += value
        counts[b] += 1
    if not all(counts):
        return None
    return last, [s / n for s, n in zip(sums, counts)]


def figures(run):
    name = os.path.basename(run.rstrip("/"))
    if not os.path.isfile(os.path.join(run, "episodes.csv")):
        raise ValueError(f"{run}: no episodes.csv, not a coder_experiment run directory")
    lines = []
    summary_path = os.path.join(run, "summary.yaml")
    s = {}
    if os.path.isfile(summary_path):
        s = read_summary(summary_path)
        line = f"final {s['final_successes']}/{s['final_episodes']}"
        if int(s.get("best_policy_episode", "-1")) >= 0:  # -1: no periodic evaluation chose one
            line += (f"; best policy after {s['best_policy_episode']} episodes"
                     f" ({s['best_policy_validation_successes']}/"
                     f"{s['best_policy_validation_episodes']}):"
                     f" {s['best_policy_final_successes']}/{s['final_episodes']}")
        line += f"; {float(s['wall_time']):.0f} s"
        lines.append(f"{name}: {line}")
    else:
        lines.append(f"{name}: running (no summary.yaml)")

    evals_path = os.path.join(run, "evals.csv")
    periodic = [e for e in read_csv(evals_path) if e["final"] == "0"] if os.path.isfile(evals_path) else []
    if periodic:
        sizes = {e["episodes"] for e in periodic}
        of = f" (of {sizes.pop()})" if len(sizes) == 1 else ""
        after = periodic[0]["after_episode"]
        if len(periodic) > 1:
            after += f"-{periodic[-1]['after_episode']}"
        lines.append(f"evaluations after {after}{of}: " + ", ".join(e["successes"] for e in periodic))

    train = [e for e in read_csv(os.path.join(run, "episodes.csv")) if e["kind"] == "train"]
    if train:
        won = [int(e["index"]) for e in train if e["success"] == "1"]
        first = f", first at episode {won[0]}" if won else ", none"
        if won and number(s.get("first_success_wall_time")) is not None:
            first += f" ({float(s['first_success_wall_time']):.0f} s)"
        lines.append(f"training successes: {len(won)} of {len(train)}{first}")

    train_csv = os.path.join(run, "train.csv")
    updates = read_csv(train_csv) if os.path.isfile(train_csv) else []
    if updates and "actor_bc_share" in updates[0]:
        share = eighths(updates, "actor_bc_share")
        if share:
            last, means = share
            lines.append(f"share cloned by eighths of {last} updates: "
                         + ", ".join(f"{m:.2f}" for m in means))
    if updates and number(updates[-1].get("mean_q")) is not None:
        end = updates[-1]
        line = f"at update {end['updates']}: mean Q {float(end['mean_q']):.1f}"
        if number(end.get("max_target")) is not None:
            line += f", largest TD target {float(end['max_target']):.1f}"
        line += f", critic loss {float(end['critic_loss']):.2f}"
        lines.append(line)
    return lines


def main():
    answer_help(sys.argv[1:], __doc__)
    runs = positional(sys.argv[1:], "run_figures.py", __doc__, 1, "at least one run directory")
    status = 0
    for i, run in enumerate(runs):
        try:
            lines = figures(run)
        except (ValueError, KeyError, OSError) as e:
            message = f"missing {e} in {run}" if isinstance(e, KeyError) else str(e)
            print(f"run_figures.py: {message}", file=sys.stderr)
            status = 1
            continue
        print(("\n" if i else "") + "\n".join(lines))
    sys.exit(status)


if __name__ == "__main__":
    main()
