#!/usr/bin/env bash
# Runs coder_bench_learner and the PyTorch baseline one after the other on the
# same machine and prints `ratio: X` (coder's SAC updates/s over PyTorch's).
set -euo pipefail
ws=${1:?usage: bench_learner.sh <catkin workspace>}
export PATH=/usr/bin:/bin:$PATH
root=$(cd "$(dirname "$0")/.." && pwd)
echo "== coder (LibTorch, C++)"
coder_out=$("$ws/devel/lib/coder/coder_bench_learner" "$root/config/coder.yaml")
echo "$coder_out"
echo "== plain PyTorch (Debian python3-torch)"
# The same glibc malloc tuning that coder applies in-process (TorchRuntime);
# without it PyTorch's step times are several times slower here, which would
# flatter the ratio.
py_out=$(MALLOC_MMAP_THRESHOLD_=33554432 MALLOC_TRIM_THRESHOLD_=1073741824 \
  MALLOC_TOP_PAD_=268435456 /usr/bin/python3 "$root/scripts/bench_learner_python.py")
echo "$py_out"
c=$(awk -F': ' '/^sac updates\/s/ {print $2}' <<<"$coder_out")
p=$(awk -F': ' '/^sac updates\/s/ {print $2}' <<<"$py_out")
awk -v c="$c" -v p="$p" 'BEGIN { printf "ratio: %.2f\n", c / p }'
