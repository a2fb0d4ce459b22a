"""What move_traces.py and switch_traces.py share: reading a trace, and the
per-episode table and the success bands they print for traced episodes
(dicts of one episode's figures, with a boolean "success")."""
import csv


def read_rows(path, needed, kind):
    """The rows of the trace CSV at path, which must hold the columns in needed;
    a file that cannot be read, is empty or lacks one ends the program with a
    message naming the file (kind: "move", "switch")."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise SystemExit(f"{path}: cannot read: {err}")
    if not rows:
        raise SystemExit(f"{path}: no rows")
    missing = set(needed) - set(rows[0])
    if missing:
        raise SystemExit(f"{path}: not a {kind} trace (no {', '.join(sorted(missing))})")
    return rows


def cell(x):
    """One table cell: - for none, 0/1 for a flag, 3 decimals for a float."""
    if x is None:
        return "-"
    if isinstance(x, bool):
        return str(int(x))
    return f"{x:.3f}" if isinstance(x, float) else str(x)


def print_table(eps):
    """A header of the episodes' keys, then one row per episode."""
    keys = list(eps[0])
    print(" ".join(keys))
    for e in eps:
        print(" ".join(cell(e[k]) for k in keys))


def bands(eps, key, edges):
    """Successes of the episodes in each band [low, high) of key between edges
    (the last band closed), and of those outside every band, if any."""
    cells = []
    for i, (low, high) in enumerate(zip(edges, edges[1:])):
        last = i == len(edges) - 2
        inside = [e for e in eps if low <= e[key] < high or (last and e[key] == high)]
        cells.append(f"[{low:.2f}, {high:.2f}{']' if last else ')'} "
                     f"{sum(e['success'] for e in inside)}/{len(inside)}")
    outside = [e for e in eps if not edges[0] <= e[key] <= edges[-1]]
    if outside:
        cells.append(f"outside {sum(e['success'] for e in outside)}/{len(outside)}")
    return ", ".join(cells)
