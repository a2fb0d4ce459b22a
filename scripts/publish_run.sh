#!/usr/bin/env bash
# Copies the logs of a coder_experiment run directory (not its checkpoints or
# replay buffer) into docs/results/runs/<name>, and prints the figures
# docs/RESULTS.md tables are made from (scripts/run_figures.py on the copy).
# A run without summary.yaml is still running or was interrupted: its logs
# are copied as <name>_partial. CODER_PUBLISHED=<dir> replaces
# docs/results/runs (the tests use it).
# Usage: scripts/publish_run.sh <run dir> <name, e.g. pickup_coder_bf16_ups4_s0>
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
[[ ${1:-} != -* ]] || { echo "publish_run.sh: unknown option '$1'" >&2; echo "usage: publish_run.sh <run dir> <name>" >&2; exit 2; }
run=${1:?usage: publish_run.sh <run dir> <name>}
name=${2:?usage: publish_run.sh <run dir> <name>}
root=$(cd "$(dirname "$0")/.." && pwd)
[[ $name =~ ^[A-Za-z0-9_.-]+$ ]] || { echo "publish_run.sh: name '$name' may only hold letters, digits, '_', '.', '-'" >&2; exit 2; }
[ -d "$run" ] || { echo "publish_run.sh: no run directory $run" >&2; exit 2; }
[ -f "$run/command.txt" ] || { echo "publish_run.sh: $run has no command.txt: not a run directory" >&2; exit 2; }
if [ ! -f "$run/summary.yaml" ]; then
  name=${name}_partial
fi
dest=${CODER_PUBLISHED:-$root/docs/results/runs}/$name
mkdir -p "$dest"
for f in command.txt machine.txt episodes.csv evals.csv pretrain.csv train.csv summary.yaml warnings.log \
  best_policy.txt best_episodes.csv; do
  if [ -f "$run/$f" ]; then
    cp "$run/$f" "$dest/"
  fi
done
echo "copied to ${dest#"$root"/}"
exec /usr/bin/python3 "$root/scripts/run_figures.py" "$dest"
