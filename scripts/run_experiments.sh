#!/usr/bin/env bash
# Runs a queue of coder_experiment runs, each into runs/<name> with its log in
# runs/<name>.log. Finished runs are skipped and interrupted ones resume, so
# the script can simply be started again; a run another queue is running
# (its runs/<name>.lock held) is skipped too.
#
# Usage: scripts/run_experiments.sh [--jobs N] <queue file>
#        scripts/run_experiments.sh --status <queue file>
#   --status  prints where each run of the queue stands (done with its final
#             and best-policy success, running or stopped at a checkpoint
#             with its last evaluation, not started) and starts nothing
#   --jobs N  N runs at a time (default 1, with the config's threads); with
#             N > 1 each gets --threads max(1, cores / N) unless its line sets
#             --threads. On the 2-core
#             development machine two 1-thread runs do 1.14x the SAC updates
#             of one 2-thread run (docs/PERFORMANCE.md); each run's wall time
#             is then about 1.75x its time alone.
# Queue file: one run per line, the coder_experiment arguments without
# --run-dir; '#' starts a comment. The run's name is made of its arguments
# (--threads left out: it changes the speed, not the experiment).
# SIGTERM stops the queue: the runs going on stop at the end of their
# current training episode, at a checkpoint (coder_experiment's own stop),
# no new one starts, and the script exits 143 once they have; the same
# command resumes them. Ctrl-C does the same (the terminal sends SIGINT to
# the runs itself; exit 130); a second Ctrl-C ends the runs at once.
# CODER_EXPERIMENT=<binary> replaces the workspace's coder_experiment and
# CODER_RUNS=<dir> the runs/ directory (the tests use both).
set -uo pipefail
# LibTorch's OpenMP threads sleep while they wait instead of spinning, which
# costs a run sharing the cores with anything else up to 10x (PERFORMANCE.md).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
root=$(cd "$(dirname "$0")/.." && pwd)
exe=${CODER_EXPERIMENT:-$root/catkin_ws/devel/lib/coder/coder_experiment}
runs=${CODER_RUNS:-$root/runs}
usage="usage: run_experiments.sh [--jobs N] <queue file> | --status <queue file>"
jobs=1
status_only=0
case ${1:-} in -h | --help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
if [ "${1:-}" = "--status" ]; then
  status_only=1
  shift
elif [ "${1:-}" = "--jobs" ]; then
  jobs=${2:-}
  shift 2 || true
fi
[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "run_experiments.sh: --jobs '$jobs' is not a whole number >= 1" >&2; echo "$usage" >&2; exit 2; }
queue=${1:-}
[[ $queue != -* ]] || { echo "run_experiments.sh: unknown option '$queue'" >&2; echo "$usage" >&2; exit 2; }
if [ -z "$queue" ] || [ $# -ne 1 ]; then echo "$usage" >&2; exit 2; fi
[ -f "$queue" ] || { echo "run_experiments.sh: no queue file $queue" >&2; exit 2; }

# A queue line's run name: its arguments without --threads (it changes the
# speed, not the experiment), joined by '_'.
run_name() {
  echo "$1" | sed -e 's/--threads \+[0-9]\+//' -e 's/--//g' -e 's/^ \+//' -e 's/ \+$//' -e 's/ \+/_/g'
}

# The queue's runs, one argument list a line: comments and blank lines gone.
queue_lines() {
  local line
  while read -r line; do
    line=${line%%#*}
    [ -z "${line// }" ] || echo "$line"
  done < "$queue"
}

# The value of `key: value` in summary.yaml text $1 ("?" when it is not there).
field() {
  local v
  v=$(sed -n "s/^$2: //p" <<<"$1" | head -1)
  echo "${v:-?}"
}

# One line per run of the queue: where it stands.
print_status() {
  local line dir episodes state last at summary best
  while read -r line; do
    dir=$runs/$(run_name "$line")
    episodes=$(sed -n 's/.*--episodes \+\([0-9]\+\).*/\1/p' <<<"$line")
    if [ -f "$dir/summary.yaml" ]; then
      summary=$(cat "$dir/summary.yaml")
      state="done: $(field "$summary" final_successes)/$(field "$summary" final_episodes) final"
      best=$(field "$summary" best_policy_final_successes)
      if [ "$best" != "?" ] && [ "$best" -ge 0 ]; then
        state+=", best policy (after $(field "$summary" best_policy_episode) episodes) $best/$(field "$summary" final_episodes)"
      fi
      state+=", $(field "$summary" wall_time | cut -d. -f1) s"
    elif [ -f "$dir/loop_state.txt" ]; then
      if (exec 8>> "$dir.lock" && flock -n 8); then
        state="stopped"
      else
        state="running"
      fi
      at=$(awk -F, '$1 == "train" { n = $2 } END { print n + 0 }' "$dir/episodes.csv" 2>/dev/null)
      state+=", training episode ${at:-0} of ${episodes:-?} logged, checkpoint after $(sed -n 's/^episode //p' "$dir/loop_state.txt")"
      last=$(awk -F, 'NR > 1 && $5 == 0 { row = $1 " " $2 "/" $3 } END { print row }' "$dir/evals.csv" 2>/dev/null)
      [ -z "$last" ] || state+=", last evaluation after ${last% *} episodes ${last#* }"
    elif [ -d "$dir" ]; then
      state="started, no checkpoint yet"
    else
      state="not started"
    fi
    echo "$(basename "$dir"): $state"
  done < <(queue_lines)
}
if [ "$status_only" -eq 1 ]; then
  print_status
  exit 0
fi
[ -x "$exe" ] || { echo "run_experiments.sh: no coder_experiment at $exe (build it first)" >&2; exit 2; }
cores=$(nproc)
threads=$((cores / jobs))
[ "$threads" -ge 1 ] || threads=1
mkdir -p "$runs"

# SIGTERM goes on to each run; SIGINT from a terminal reaches them already.
stop_signal=0
on_stop() {
  stop_signal=$1
  echo "stopping: the runs going on stop at their next checkpoint; no new run starts"
  if [ "$1" -eq 15 ]; then
    local pid
    for pid in $(jobs -pr); do
      kill -TERM "$pid" 2>/dev/null
    done
  fi
}
trap 'on_stop 15' TERM
trap 'on_stop 2' INT

# One run, holding runs/<name>.lock while it goes; a SIGTERM to it goes on to
# the run, and it waits for the run to stop.
run_one() {
  local name=$1 dir=$2 child="" stop=0 status=0
  shift 2
  # Once only: a second signal would end the run at once, and this shell can
  # get SIGTERM twice (from the queue and from a `pkill -f` that matches it).
  trap '[ "$stop" -eq 1 ] || { stop=1; [ -z "$child" ] || kill -TERM "$child" 2>/dev/null; }' TERM
  exec 9> "$dir.lock"
  if ! flock -n 9; then
    echo "skip $name (running in another queue)"
    return 0
  fi
  echo "run $name"
  "$exe" "$@" --run-dir "$dir" < /dev/null >> "$dir.log" 2>&1 &
  child=$!
  [ "$stop" -eq 0 ] || kill -TERM "$child" 2>/dev/null
  wait "$child" || status=$?
  while kill -0 "$child" 2>/dev/null; do  # the wait was cut short by the trap
    status=0
    wait "$child" || status=$?
  done
  case $status in
    0) ;;
    130 | 143) echo "stopped: $name, at a checkpoint (the queue again resumes it)" ;;
    *) echo "FAILED: $name (status $status, see $dir.log)" ;;
  esac
}

while read -r line; do
  [ "$stop_signal" -eq 0 ] || break
  # shellcheck disable=SC2086
  set -- $line
  name=$(run_name "$line")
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
  while [ "$stop_signal" -eq 0 ] && [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do
    wait -n
  done
  [ "$stop_signal" -eq 0 ] || break
  run_one "$name" "$dir" "$@" &
done < <(queue_lines)
while [ -n "$(jobs -rp)" ]; do  # a wait cut short by a signal is waited again
  wait
done
if [ "$stop_signal" -ne 0 ]; then
  echo "stopped by signal $stop_signal; the same command resumes the queue"
  exit $((128 + stop_signal))
fi
