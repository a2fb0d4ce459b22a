#!/usr/bin/env python3
"""Sets a trained critic's values against the returns that followed them.

Usage: scripts/critic_check.py [--discount 0.99] [--plot q.png [--title T]] <trace.csv> ...

Each trace is one episode written by
`coder_sim_view --checkpoint <run>/checkpoint.pt --trace F.csv`, whose rows
carry the step's reward and q, the critic's min(Q1, Q2) of that step's
observation and (deterministic) action. For every step t of an episode of T
steps it takes the discounted return

    G_t = sum_{k=t..T} discount^(k-t) r_k + discount^(T-t+1) r_T / (1 - discount)

The second term continues the last step's reward forever: an episode ends
by its time limit, not by the task, so the critic's targets bootstrap past
the last step, and a task still complete at the end (reward 1) would stay
so. Prints per episode the return, q and G at the first step and the mean of
q - G over the steps, then the same averaged over successful and failed
episodes, and how many steps have q above 1 / (1 - discount), more than any
return with rewards of 0 and 1. A critic that has learned the policy's values has q - G near 0
(plus its entropy bonus, about alpha * entropy * discount / (1 - discount));
one that overestimates has it large and positive, most of all where the
episode failed and G is 0. --plot draws q over the steps of every episode,
green where it succeeded and red where it failed, with G dashed; --title
heads it.
"""
import csv
import sys

from script_args import refuse


def fail(message):
    sys.exit(f"critic_check.py: {message}")


def bad_option(message):
    refuse("critic_check.py", message, __doc__)


def episode(path, discount):
    try:
        rows = list(csv.DictReader(open(path)))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not rows or "q" not in rows[0] or "reward" not in rows[0]:
        fail(f"{path}: not a trace with rewards and critic values (no q or reward column; "
             "written by coder_sim_view --checkpoint ... --trace)")
    steps = rows[1:]  # rows[0] is the state after reset
    if not steps:
        fail(f"{path}: no steps")
    try:
        rewards = [float(r["reward"]) for r in steps]
        qs = [float(r["q"]) for r in steps]
    except ValueError:
        fail(f"{path}: empty or malformed q (was the trace written with --checkpoint?)")
    g = rewards[-1] / (1.0 - discount)  # the tail after the last step
    returns = []
    for r in reversed(rewards):
        g = r + discount * g
        returns.append(g)
    returns.reverse()
    bias = sum(q - g for q, g in zip(qs, returns)) / len(qs)
    success = any(r["success"] == "1" for r in steps)
    return {"path": path, "success": success, "return": sum(rewards), "q0": qs[0],
            "g0": returns[0], "bias": bias, "qs": qs, "returns": returns}


def mean(values):
    return sum(values) / len(values)


def plot(episodes, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for ok, colour, label in ((True, "tab:green", "success"), (False, "tab:red", "failure")):
        group = [e for e in episodes if e["success"] == ok]
        for i, e in enumerate(group):
            steps = range(1, len(e["qs"]) + 1)
            ax.plot(steps, e["qs"], color=colour, alpha=0.5, lw=0.9,
                    label=f"q, {label} ({len(group)})" if i == 0 else None)
            ax.plot(steps, e["returns"], color=colour, alpha=0.35, lw=0.8, ls="--",
                    label=f"G, {label}" if i == 0 else None)
    ax.set_xlabel("step")
    ax.set_ylabel("value")
    ax.legend(fontsize=8)
    ax.set_title(title or "critic value q of each step's action against the return G after it",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main(argv):
    discount = 0.99
    plot_path = None
    title = None
    paths = []
    i = 0
    while i < len(argv):
        if argv[i] == "--discount":
            if i + 1 >= len(argv):
                bad_option("--discount needs a value")
            try:
                discount = float(argv[i + 1])
            except ValueError:
                bad_option(f"--discount: '{argv[i + 1]}' is not a number")
            if not 0.0 <= discount < 1.0:
                bad_option(f"--discount: {discount} is outside [0, 1)")
            i += 2
        elif argv[i] == "--plot":
            if i + 1 >= len(argv):
                bad_option("--plot needs a file name")
            plot_path = argv[i + 1]
            i += 2
        elif argv[i] == "--title":
            if i + 1 >= len(argv):
                bad_option("--title needs a value")
            title = argv[i + 1]
            i += 2
        elif argv[i] in ("-h", "--help"):
            print(__doc__.strip())
            return
        elif argv[i].startswith("-"):
            bad_option(f"unknown option '{argv[i]}'")
        else:
            paths.append(argv[i])
            i += 1
    if not paths:
        bad_option("expected at least one trace")
    if title is not None and plot_path is None:
        bad_option("--title needs --plot")
    episodes = [episode(p, discount) for p in paths]
    print(f"{'episode':40s} success return      q0      G0  mean(q-G)")
    for e in episodes:
        print(f"{e['path'][-40:]:40s} {int(e['success']):7d} {e['return']:6.0f} "
              f"{e['q0']:7.2f} {e['g0']:7.2f} {e['bias']:10.2f}")
    for label, group in (("successful", [e for e in episodes if e["success"]]),
                         ("failed", [e for e in episodes if not e["success"]]),
                         ("all", episodes)):
        if group:
            print(f"{label}: {len(group)} episodes, mean q0 {mean([e['q0'] for e in group]):.2f}, "
                  f"mean G0 {mean([e['g0'] for e in group]):.2f}, "
                  f"mean q-G {mean([e['bias'] for e in group]):.2f}")
    # No return exceeds 1 / (1 - discount) (rewards are 0 or 1); a q above it,
    # beyond the entropy bonus, is a critic that has run away.
    top = 1.0 / (1.0 - discount)
    qs = [q for e in episodes for q in e["qs"]]
    print(f"q above the largest return 1/(1-discount) = {top:.2f}: "
          f"{sum(q > top for q in qs)} of {len(qs)} steps, max q {max(qs):.2f}")
    if plot_path:
        plot(episodes, plot_path, title)
        print(f"plot: {plot_path}")


if __name__ == "__main__":
    main(sys.argv[1:])
