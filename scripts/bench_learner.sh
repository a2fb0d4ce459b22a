#!/usr/bin/env bash
# Runs coder_bench_learner in fp32 and in bf16 and the PyTorch baseline one
# after the other on the same machine, and prints `ratio: X` (coder's SAC
# updates/s with config/coder.yaml over PyTorch's) and `ratio bf16: X`.
set -euo pipefail
ws=${1:?usage: bench_learner.sh <catkin workspace>}
export PATH=/usr/bin:/bin:$PATH
root=$(cd "$(dirname "$0")/.." && pwd)
echo "== coder (LibTorch, C++), config/coder.yaml"
coder_out=$("$ws/devel/lib/coder/coder_bench_learner" "$root/config/coder.yaml")
echo "$coder_out"
echo "== coder, bf16 convolutions"
bf16_out=$("$ws/devel/lib/coder/coder_bench_learner" "$root/config/coder.yaml" --precision bf16)
echo "$bf16_out"
echo "== plain PyTorch (Debian python3-torch)"
# The same glibc malloc tuning that coder applies in-process (TorchRuntime);
# without it PyTorch's step times are several times slower here, which would
# flatter the ratio.
py_out=$(MALLOC_MMAP_THRESHOLD_=33554432 MALLOC_TRIM_THRESHOLD_=1073741824 \
  MALLOC_TOP_PAD_=268435456 /usr/bin/python3 "$root/scripts/bench_learner_python.py")
echo "$py_out"
rate() { awk -F': ' '/^sac updates\/s/ {print $2}' <<<"$1"; }
c=$(rate "$coder_out")
b=$(rate "$bf16_out")
p=$(rate "$py_out")
awk -v c="$c" -v b="$b" -v p="$p" 'BEGIN { printf "ratio: %.2f\nratio bf16: %.2f\n", c / p, b / p }'
