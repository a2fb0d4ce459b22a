#!/usr/bin/env python3
"""Learning curves from coder_experiment run directories.

Usage: scripts/plot_runs.py OUT.png RUN_DIR [RUN_DIR ...]

Top: success rate of the deterministic evaluations against training episodes.
Bottom: success of each training episode (moving average over 5 episodes).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from script_args import answer_help, positional  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    answer_help(sys.argv[1:], __doc__)
    out, *runs = positional(sys.argv[1:], "plot_runs.py", __doc__, 2,
                            "an output file and at least one run directory")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    # The default cycle has 10 colours; more runs than that get 20, so that no
    # two curves share one.
    colours = plt.get_cmap("tab20").colors if len(runs) > 10 else None
    for i, run in enumerate(runs):
        colour = colours[i % len(colours)] if colours else None
        label = os.path.basename(run.rstrip("/"))
        evals = read(os.path.join(run, "evals.csv"))
        # The last training episode has a periodic evaluation and the final
        # one; the curve shows the final one there, as for older runs.
        finals = {e["after_episode"] for e in evals if e["final"] == "1"}
        evals = [e for e in evals if e["final"] == "1" or e["after_episode"] not in finals]
        top.plot([int(e["after_episode"]) for e in evals], [float(e["rate"]) for e in evals],
                 marker="o", label=label, color=colour)
        # A resumed run logs again the episodes after its last checkpoint:
        # the later row of an index is the one the run kept.
        train = {int(e["index"]): int(e["success"])
                 for e in read(os.path.join(run, "episodes.csv")) if e["kind"] == "train"}
        xs = sorted(train)
        ys = [train[x] for x in xs]
        smooth = [sum(ys[max(0, i - 4):i + 1]) / len(ys[max(0, i - 4):i + 1]) for i in range(len(ys))]
        bottom.plot(xs, smooth, label=label, color=colour)
    top.set_ylabel("evaluation success rate")
    top.set_ylim(-0.05, 1.05)
    top.grid(alpha=0.3)
    top.legend(fontsize=7)
    bottom.set_ylabel("training success (avg of 5)")
    bottom.set_xlabel("training episode")
    bottom.set_ylim(-0.05, 1.05)
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print("wrote", out)


if __name__ == "__main__":
    main()
