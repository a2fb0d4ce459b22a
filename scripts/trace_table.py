"""The per-episode table and the success bands that move_traces.py and
switch_traces.py print for traced episodes (dicts of one episode's figures,
with a boolean "success")."""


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
