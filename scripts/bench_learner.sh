#!/usr/bin/env bash
# Runs coder_bench_learner in fp32 and in bf16 and the PyTorch baseline one
# after the other on the same machine, ROUNDS times (default 3) in turn, and
# prints each round's ratios, then `ratio: X` (coder's SAC updates/s with
# config/coder.yaml over PyTorch's) and `ratio bf16: X` as the medians over
# the rounds: on a shared machine one round's figures move by 20 %.
# Usage: bench_learner.sh <catkin workspace> [rounds]
set -euo pipefail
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
ratios_bf16=""
for round in $(seq 1 "$rounds"); do
  echo "== round $round of $rounds: coder (LibTorch, C++), config/coder.yaml"
  coder_out=$("$ws/devel/lib/coder/coder_bench_learner" "$root/config/coder.yaml")
  echo "$coder_out"
  echo "== coder, bf16"
  bf16_out=$("$ws/devel/lib/coder/coder_bench_learner" "$root/config/coder.yaml" --precision bf16)
  echo "$bf16_out"
  echo "== plain PyTorch (Debian python3-torch)"
  # The same glibc malloc tuning that coder applies in-process (TorchRuntime);
  # without it PyTorch's step times are several times slower here, which would
  # flatter the ratio.
  py_out=$(MALLOC_MMAP_THRESHOLD_=33554432 MALLOC_TRIM_THRESHOLD_=1073741824 \
    MALLOC_TOP_PAD_=268435456 /usr/bin/python3 "$root/scripts/bench_learner_python.py")
  echo "$py_out"
  c=$(rate "$coder_out")
  b=$(rate "$bf16_out")
  p=$(rate "$py_out")
  r=$(awk -v c="$c" -v p="$p" 'BEGIN { printf "%.2f", c / p }')
  rb=$(awk -v b="$b" -v p="$p" 'BEGIN { printf "%.2f", b / p }')
  echo "round $round: ratio $r, ratio bf16 $rb"
  ratios="$ratios$r"$'\n'
  ratios_bf16="$ratios_bf16$rb"$'\n'
done
echo "ratio: $(printf '%s' "$ratios" | median)"
echo "ratio bf16: $(printf '%s' "$ratios_bf16" | median)"
