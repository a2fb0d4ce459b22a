#!/usr/bin/env bash
# Replays a finished run's final-evaluation scenes with coder_sim_view and
# writes one trace per scene (step, action, gripper, objects, success,
# reward and the critic's q), for scripts/critic_check.py and
# scripts/move_traces.py. Each scene's return is checked against the one the
# run logged in episodes.csv, so the traces are known to be the episodes the
# run's final success rate counted. With --expert the simulator's scripted
# expert acts in the same scenes instead, and the run's critic scores its
# actions: set against the run's own traces, it tells a critic that knows a
# better episode than its actor finds from one that does not.
#
# Usage: scripts/trace_final_eval.sh <run dir> <out dir> [--episodes N] [--config F] [--expert]
#   <run dir>    a coder_experiment run directory with summary.yaml,
#                episodes.csv and checkpoint.pt (runs/<name>; the copies in
#                docs/results/runs have no checkpoint)
#   <out dir>    receives t00.csv, t01.csv, ... and frames/ (coder_sim_view's
#                contact sheets and videos)
#   --episodes N trace only the first N scenes (default: all final_episodes)
#   --config F   the configuration the run was trained with, when it was not
#                config/coder.yaml (coder_experiment --config F)
#   --expert     the expert acts, the checkpoint's critic gives q; returns
#                are the expert's, so they are not checked against the log
# Exit status: 0 when every traced return matches the run's (with --expert:
# when every scene was traced), 1 when one does not, 2 on bad arguments or a
# run directory that lacks a file.
# CODER_SIM_VIEW=<binary> replaces the workspace's coder_sim_view.
set -uo pipefail
case ${1:-} in -h | --help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
view=${CODER_SIM_VIEW:-$root/catkin_ws/devel/lib/coder/coder_sim_view}
usage="usage: trace_final_eval.sh <run dir> <out dir> [--episodes N] [--config F] [--expert]"
die() {
  echo "trace_final_eval.sh: $1" >&2
  [ "${2:-}" = usage ] && echo "$usage" >&2
  exit 2
}

[[ ${1:-} != -* ]] || die "unknown option '$1'" usage
[ $# -ge 2 ] || die "expected a run directory and an output directory" usage
run=${1%/}
out=${2%/}
shift 2
limit=
config=()
actor=()
while [ $# -gt 0 ]; do
  case $1 in
    --episodes)
      [ $# -ge 2 ] || die "--episodes needs a value" usage
      [[ $2 =~ ^[1-9][0-9]*$ ]] || die "--episodes '$2' is not a whole number >= 1" usage
      limit=$2
      shift 2
      ;;
    --config)
      [ $# -ge 2 ] || die "--config needs a file" usage
      [ -f "$2" ] || die "--config: no file $2"
      config=(--config "$2")
      shift 2
      ;;
    --expert)
      actor=(--policy expert)
      shift
      ;;
    *) die "unknown option '$1'" usage ;;
  esac
done
for f in summary.yaml episodes.csv checkpoint.pt; do
  [ -f "$run/$f" ] || die "no $run/$f (a finished coder_experiment run directory has it)"
done
[ -x "$view" ] || die "no coder_sim_view at $view (build it first)"

field() {
  sed -n "s/^$1: *//p" "$run/summary.yaml" | head -n 1
}
task=$(field task)
seed=$(field seed)
final=$(field final_episodes)
updates=$(field updates)
[ -n "$task" ] || die "$run/summary.yaml has no task"
[[ $seed =~ ^[0-9]+$ ]] || die "$run/summary.yaml: seed '$seed' is not a whole number"
[[ $final =~ ^[0-9]+$ ]] || die "$run/summary.yaml: final_episodes '$final' is not a whole number"
[[ $updates =~ ^[0-9]+$ ]] || die "$run/summary.yaml: updates '$updates' is not a whole number"
[ "$final" -ge 1 ] || die "$run/summary.yaml: the run has no final evaluation (final_episodes 0)"
# The scene revision the run was measured on (summaries before revision 3 do
# not name it) against the one coder_sim_view replays (as the scene its
# libcoder_sim builds records it: LD_LIBRARY_PATH may name another build's).
run_revision=$(field sim_revision)
here_revision=$("$view" --sim-revision --task "$task" 2>&1) ||
  die "coder_sim_view --sim-revision: $here_revision"
here_revision=${here_revision#simulator revision }
case $here_revision in 2\ or\ earlier*) here_revision=2 ;; esac
if [ "${run_revision:-2}" != "$here_revision" ]; then
  echo "trace_final_eval.sh: warning: $run ran on simulator revision ${run_revision:-2 or earlier}," \
    "coder_sim_view replays revision $here_revision: the replays need not match its log" >&2
fi
count=${limit:-$final}
[ "$count" -le "$final" ] || die "--episodes $count: the run's final evaluation has only $final scenes"

# The final evaluation is the last $final eval rows, all at the run's last
# update count; their returns in scene order.
mapfile -t logged < <(awk -F, -v u="$updates" '$1 == "eval" && $8 == u { print $4 }' "$run/episodes.csv" |
  tail -n "$final")
[ "${#logged[@]}" -eq "$final" ] ||
  die "$run/episodes.csv has ${#logged[@]} evaluation rows at update $updates, not the $final of the final evaluation"

mkdir -p "$out/frames" || die "cannot create $out"
mismatches=0
successes=0
for ((e = 0; e < count; e++)); do
  name=$(printf 't%02d' "$e")
  if ! "$view" --task "$task" --run-seed "$seed" --final-scene "$e" \
    --checkpoint "$run/checkpoint.pt" "${actor[@]}" "${config[@]}" --out "$out/frames/$name" --every 50 \
    --trace "$out/$name.csv" > "$out/frames/$name.log" 2>&1; then
    echo "trace_final_eval.sh: coder_sim_view failed on scene $e (see $out/frames/$name.log)" >&2
    exit 1
  fi
  read -r ret ok < <(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    $c["reward"] != "" { r += $c["reward"] } $c["success"] == 1 { s = 1 }
    END { printf "%d %d\n", r, s }' "$out/$name.csv")
  successes=$((successes + ok))
  if [ ${#actor[@]} -gt 0 ]; then
    echo "scene $e: success $ok, return $ret (expert; the run logged ${logged[$e]})"
  elif [ "$ret" = "${logged[$e]}" ]; then
    echo "scene $e: success $ok, return $ret"
  else
    echo "scene $e: success $ok, return $ret, but the run logged ${logged[$e]}"
    mismatches=$((mismatches + 1))
  fi
done
echo "$task seed $seed: $successes of $count scenes succeeded; traces in $out"
if [ "$mismatches" -gt 0 ]; then
  echo "trace_final_eval.sh: $mismatches of $count returns differ from the run's; was it trained" \
    "with another --config, another precision (summary.yaml) than the config gives here, or on" \
    "another simulator revision?" >&2
  exit 1
fi
