#!/usr/bin/env bash
# Runs a queue of coder_experiment runs one after another (2 cores: one run at
# a time), each into runs/<name> with its log in runs/<name>.log. Finished runs
# are skipped and interrupted ones resume, so the script can simply be started
# again. Usage: scripts/run_experiments.sh <queue file>
# Queue file: one run per line, the coder_experiment arguments without
# --run-dir; '#' starts a comment.
set -uo pipefail
# LibTorch's OpenMP threads sleep while they wait instead of spinning, which
# costs a run sharing the cores with anything else up to 10x (PERFORMANCE.md).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
root=$(cd "$(dirname "$0")/.." && pwd)
exe=$root/catkin_ws/devel/lib/coder/coder_experiment
queue=${1:?usage: run_experiments.sh <queue file>}
mkdir -p "$root/runs"
while read -r line; do
  line=${line%%#*}
  [ -n "${line// }" ] || continue
  # shellcheck disable=SC2086
  set -- $line
  name=$(echo "$line" | sed -e 's/--//g' -e 's/ \+/_/g')
  dir=$root/runs/$name
  if [ -f "$dir/summary.yaml" ]; then
    echo "skip $name (finished)"
    continue
  fi
  echo "run $name"
  "$exe" "$@" --run-dir "$dir" >> "$dir.log" 2>&1 || echo "FAILED: $name (see $dir.log)"
done < "$queue"
