#!/usr/bin/env bash
# Runs a queue of coder_experiment runs, each into runs/<name> with its log in
# runs/<name>.log. Finished runs are skipped and interrupted ones resume, so
# the script can simply be started again; a run another queue is running
# (its runs/<name>.lock held) is skipped too.
#
# Usage: scripts/run_experiments.sh [--jobs N] <queue file>
#   --jobs N  N runs at a time (default 1, with the config's threads); with
#             N > 1 each gets --threads max(1, cores / N) unless its line sets
#             --threads. On the 2-core
#             development machine two 1-thread runs do 1.14x the SAC updates
#             of one 2-thread run (docs/PERFORMANCE.md); each run's wall time
#             is then about 1.75x its time alone.
# Queue file: one run per line, the coder_experiment arguments without
# --run-dir; '#' starts a comment. The run's name is made of its arguments
# (--threads left out: it changes the speed, not the experiment).
# CODER_EXPERIMENT=<binary> replaces the workspace's coder_experiment and
# CODER_RUNS=<dir> the runs/ directory (the tests use both).
set -uo pipefail
# LibTorch's OpenMP threads sleep while they wait instead of spinning, which
# costs a run sharing the cores with anything else up to 10x (PERFORMANCE.md).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
root=$(cd "$(dirname "$0")/.." && pwd)
exe=${CODER_EXPERIMENT:-$root/catkin_ws/devel/lib/coder/coder_experiment}
runs=${CODER_RUNS:-$root/runs}
usage="usage: run_experiments.sh [--jobs N] <queue file>"
jobs=1
if [ "${1:-}" = "--jobs" ]; then
  jobs=${2:-}
  shift 2 || true
fi
[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "run_experiments.sh: --jobs '$jobs' is not a whole number >= 1" >&2; echo "$usage" >&2; exit 2; }
queue=${1:-}
if [ -z "$queue" ] || [ $# -ne 1 ]; then echo "$usage" >&2; exit 2; fi
[ -f "$queue" ] || { echo "run_experiments.sh: no queue file $queue" >&2; exit 2; }
[ -x "$exe" ] || { echo "run_experiments.sh: no coder_experiment at $exe (build it first)" >&2; exit 2; }
cores=$(nproc)
threads=$((cores / jobs))
[ "$threads" -ge 1 ] || threads=1
mkdir -p "$runs"

# One run, holding runs/<name>.lock while it goes.
run_one() {
  local name=$1 dir=$2
  shift 2
  exec 9> "$dir.lock"
  if ! flock -n 9; then
    echo "skip $name (running in another queue)"
    return 0
  fi
  echo "run $name"
  "$exe" "$@" --run-dir "$dir" < /dev/null >> "$dir.log" 2>&1 || echo "FAILED: $name (see $dir.log)"
}

while read -r line; do
  line=${line%%#*}
  [ -n "${line// }" ] || continue
  # shellcheck disable=SC2086
  set -- $line
  name=$(echo "$line" | sed -e 's/--threads \+[0-9]\+//' -e 's/--//g' -e 's/^ \+//' -e 's/ \+$//' -e 's/ \+/_/g')
  dir=$runs/$name
  if [ -f "$dir/summary.yaml" ]; then
    echo "skip $name (finished)"
    continue
  fi
  if [ "$jobs" -gt 1 ]; then
    case " $line " in
      *" --threads "*) ;;
      *) set -- "$@" --threads "$threads" ;;
    esac
  fi
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do
    wait -n
  done
  run_one "$name" "$dir" "$@" &
done < "$queue"
wait
