#!/usr/bin/env bash
# Runs coder_bench_learner in fp32 and with config/coder.yaml as shipped
# (precision auto: bf16 on CPUs with native bf16, else fp32) and the PyTorch
# baseline one after the other on the same machine, ROUNDS times (default 3)
# in turn, and prints each round's ratios, then `ratio fp32: X` and, last,
# `ratio: X` (coder's SAC updates/s with the shipped config over PyTorch's) as
# the medians over the rounds: on a shared machine one round's figures move
# by 20 %.
# Usage: bench_learner.sh <catkin workspace> [rounds]
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
[[ ${1:-} != -* ]] || { echo "bench_learner.sh: unknown option '$1'" >&2; echo "usage: bench_learner.sh <catkin workspace> [rounds]" >&2; exit 2; }
ws=${1:?usage: bench_learner.sh <catkin workspace> [rounds]}
rounds=${2:-3}
export PATH=/usr/bin:/bin:$PATH
# As the learner node runs (train.launch): OpenMP threads sleep instead of
# spinning while they wait; both sides get the same policy.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
root=$(cd "$(dirname "$0")/.." && pwd)
rate() { awk -F': ' '/^sac updates\/s/ {print $2}' <<<"$1"; }
median() { sort -g | awk '{ v[NR] = $1 } END { printf "%.2f", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
ratios=""
ratios_fp32=""
for round in $(seq 1 "$rounds"); do
  echo "== round $round of $rounds: coder (LibTorch, C++), config/coder.yaml in fp32"
  fp32_out=$("$ws/devel/lib/coder/coder_bench_learner" "$root/config/coder.yaml" --precision fp32)
  echo "$fp32_out"
  echo "== coder, config/coder.yaml as shipped"
  coder_out=$("$ws/devel/lib/coder/coder_bench_learner" "$root/config/coder.yaml")
  echo "$coder_out"
  echo "== plain PyTorch (Debian python3-torch)"
  # The same glibc malloc tuning that coder applies in-process (TorchRuntime);
  # without it PyTorch's step times are several times slower here, which would
  # flatter the ratio.
  py_out=$(MALLOC_MMAP_THRESHOLD_=33554432 MALLOC_TRIM_THRESHOLD_=1073741824 \
    MALLOC_TOP_PAD_=268435456 /usr/bin/python3 "$root/scripts/bench_learner_python.py")
  echo "$py_out"
  c=$(rate "$coder_out")
  f=$(rate "$fp32_out")
  p=$(rate "$py_out")
  r=$(awk -v c="$c" -v p="$p" 'BEGIN { printf "%.2f", c / p }')
  rf=$(awk -v f="$f" -v p="$p" 'BEGIN { printf "%.2f", f / p }')
  echo "round $round: ratio $r ($(awk '/^precision/ {print $2}' <<<"$coder_out")), ratio fp32 $rf"
  ratios="$ratios$r"$'\n'
  ratios_fp32="$ratios_fp32$rf"$'\n'
done
echo "shipped config: precision $(awk '/^precision/ {print $2}' <<<"$coder_out")"
echo "ratio fp32: $(printf '%s' "$ratios_fp32" | median)"
echo "ratio: $(printf '%s' "$ratios" | median)"
