#!/usr/bin/env bash
# Smoke and resume test of coder_experiment on the simulator with a small
# network: every method completes and writes its logs and summary; a run
# killed with SIGKILL after a checkpoint resumes without repeating its
# demonstrations or pre-training, or logging an episode twice, and, its
# replay cut back to the checkpoint, exactly as if it had not stopped, as
# does one stopped by SIGTERM; a finished run
# extends to more episodes, and one started on another simulator revision is
# not trained on, nor one given other settings than it started with; one
# killed before its first checkpoint starts over, its
# replay cut, and replay files no run left are refused, not cut; the
# periodic evaluations choose a best policy that the final scenes then
# test; bad --precision / --updates-per-step values and
# malformed options are refused (both tools); coder_sim_view replays a run's
# checkpoint and traces it step by step, and coder_trace_contacts replays a
# trace with the block's contacts; scripts/critic_check.py sets the
# critic's values in a trace against the returns; scripts/move_traces.py sums
# up and plots move traces; scripts/run_figures.py prints a run's figures
# and scripts/publish_run.sh copies a run's logs and prints them;
# scripts/trace_final_eval.sh replays a run's final
# evaluation and checks it against the run's log; coder_bench_replay leaves a
# directory that is not its own alone; the benchmarks name bad input instead
# of aborting;
# scripts/run_experiments.sh runs a queue --jobs at a time, SIGTERM stops it
# at its runs' checkpoints (a run gets it once, however often the runner is
# told), and --status says where its runs stand.
# Usage: test_experiment.sh <coder_experiment binary> <source dir> <scratch dir>
set -euo pipefail
exe=$1
src=$2
scratch=$3
rm -rf "$scratch"
mkdir -p "$scratch"
common=(--task reach --demos 2 --episodes 2 --eval-every 1 --eval-episodes 1 --final-eval 2
        --config "$src/test/data/smoke_coder.yaml")

fail() { echo "FAIL: $*"; exit 1; }

# Waits (up to 60 s) until the run in $1 has logged training episode $2.
wait_for_episode() {
  for _ in $(seq 1 1200); do
    if [ -f "$1/episodes.csv" ] && grep -q "^train,$2," "$1/episodes.csv"; then
      return 0
    fi
    sleep 0.05
  done
}

# Bad overrides are refused at once (status 2), naming the option and the value.
refused() {
  local expected=$1
  shift
  local out status=0
  out=$("$exe" "$@" 2>&1) || status=$?
  [ "$status" -eq 2 ] || fail "$* exited with $status, expected 2"
  grep -qF -- "$expected" <<<"$out" || fail "$*: no '$expected' in: $out"
}
refused "option --precision: 'fp16' is not one of fp32, bf16, auto" --precision fp16
refused "option --updates-per-step: 'many' is not a number" --updates-per-step many
refused "option --updates-per-step: 5000 is outside [0, 1000]" --updates-per-step 5000
refused "option --demo-fraction: 1.5 is outside [0, 1]" --demo-fraction 1.5
refused "option --critic-lr: 'fast' is not a number" --critic-lr fast
refused "option --critic-tau: 2 is outside" --critic-tau 2
refused "option --actor-lr: 0 is outside" --actor-lr 0
refused "option --critic-target-max: -1 is outside [0, 1e+12]" --critic-target-max -1
refused "option --demos: '2x' is not a whole number" --demos 2x
refused "option --episodes: -5 is outside [0, 1000000]" --episodes -5
refused "option --seed needs a value" --task reach --seed
refused "option --threads: 0 is outside [1, 256]" --threads 0
refused "option --grasp-hold-steps: 30 is outside [0, 20]" --grasp-hold-steps 30
refused "unknown option --bogus" --bogus
"$exe" --help | grep -q "^usage: coder_experiment --task T" || fail "--help: no usage"
# A bad task or method is named, and leaves no run directory behind.
for bad in "--task stack:unknown task 'stack'" "--method dqn:method 'dqn' is not one of" \
  "--task reach --grasp-hold-steps 0:the reach task has no scripted grasp (pickup and move have one)"; do
  status=0
  # shellcheck disable=SC2086  # the options are split on purpose
  out=$("$exe" ${bad%%:*} --run-dir "$scratch/bad_run" 2>&1) || status=$?
  [ "$status" -ne 0 ] && grep -qF -- "${bad#*:}" <<<"$out" ||
    fail "${bad%%:*}: status $status, output: $out"
  [ ! -e "$scratch/bad_run" ] || fail "${bad%%:*} left a run directory behind"
done

# The CoDER run also overrides the critic's learning rate, target rate and
# target bound, the actor's learning rate and its cloning term (with a decay
# far longer than the run, so every row clones, demos of rewarded episodes
# only, without the Q filter, the demos kept past it) and puts LayerNorm in
# the critic; the runs that resume copies of it give the same options
# (coder_run).
coder_overrides=(--critic-lr 0.0005 --critic-tau 0.02 --actor-lr 0.0002 --critic-target-max 50
  --actor-bc-weight 0.4 --actor-bc-decay-updates 100000 --actor-bc-demos-only
  --actor-bc-rewarded-only --actor-bc-unfiltered --actor-bc-keep-demos --critic-layer-norm)
coder_run=(--method coder --demo-fraction 0.5 "${coder_overrides[@]}")
for method in coder rad bc; do
  dir=$scratch/$method
  # RAD and BC are given the cloning term too, and BC the critic's
  # LayerNorm: they run without them and say so.
  overrides=(--actor-bc-weight 0.3)
  [ "$method" != bc ] || overrides+=(--critic-layer-norm)
  [ "$method" != coder ] || overrides=("${coder_overrides[@]}")
  "$exe" "${common[@]}" --method "$method" --demo-fraction 0.5 "${overrides[@]}" --run-dir "$dir" \
    > "$dir.log" 2>&1 ||
    { cat "$dir.log"; fail "$method run exited non-zero"; }
  for f in episodes.csv evals.csv summary.yaml checkpoint.pt loop_state.txt; do
    [ -s "$dir/$f" ] || fail "$method: $f missing"
  done
  grep -q "^final_episodes: 2$" "$dir/summary.yaml" || fail "$method: no final evaluation of 2"
  grep -q "^threads: [0-9]" "$dir/summary.yaml" || fail "$method: no thread count in summary.yaml"
  grep -q "^sim_revision: [1-9]" "$dir/summary.yaml" || fail "$method: no sim_revision in summary.yaml"
  grep -q '^cpu: ".\+"$' "$dir/summary.yaml" || fail "$method: no cpu model in summary.yaml"
  grep -qE '^bf16_native: (true|false)$' "$dir/summary.yaml" || fail "$method: no bf16_native"
  grep -qE '^libtorch: "[0-9]+\.[0-9]+\.[0-9]+"$' "$dir/summary.yaml" ||
    fail "$method: no LibTorch version in summary.yaml"
  grep -qE '^cpu: .+; bf16: (native|emulated); LibTorch [0-9.]+$' "$dir/machine.txt" ||
    fail "$method: machine.txt does not name the machine"
  grep -q "final evaluation" "$dir.log" || fail "$method: no final evaluation line"
  echo "ok: $method run"
done
# The demo share and the cloning term, given to all three, apply to CoDER
# only; the others warn that they run with 0.
! grep -q "warning: --" "$scratch/coder.log" || fail "coder: warned of an option: $(grep warning "$scratch/coder.log")"
for m in rad bc; do
  grep -q "^coder_experiment: warning: --demo-fraction 0.5 does not apply to this run (.*); it uses 0$" \
    "$scratch/$m.log" || fail "$m: no warning that --demo-fraction does not apply"
  grep -q "^coder_experiment: warning: --actor-bc-weight 0.3 does not apply to this run (.*--method $m runs without it); it uses 0$" \
    "$scratch/$m.log" || fail "$m: no warning that --actor-bc-weight does not apply"
done
grep -q "^coder_experiment: warning: the critic's LayerNorm .* does not apply to BC, which trains no critic$" \
  "$scratch/bc.log" || fail "bc: no warning that --critic-layer-norm does not apply"
! grep -q "LayerNorm" "$scratch/rad.log" "$scratch/coder.log" || fail "coder or rad warned of the LayerNorm"
[ "$(grep -c '^demo,' "$scratch/coder/episodes.csv")" = 2 ] || fail "coder: expected 2 demo episodes"
[ "$(grep -c '^demo,' "$scratch/rad/episodes.csv" || true)" = 0 ] || fail "rad: has demos"
[ -s "$scratch/coder/pretrain.csv" ] || fail "coder: no pre-training log"
# train.csv gives both entropies; the squashed policy's is the lower.
head -1 "$scratch/coder/train.csv" | grep -q ",entropy,.*,policy_entropy,max_target,actor_bc_share$" ||
  fail "coder: train.csv lacks policy_entropy, max_target or actor_bc_share: $(head -1 "$scratch/coder/train.csv")"
awk -F, 'NR > 1 && !($9 + 0 == $9 && $9 < $5) { bad = 1 } END { exit bad || NR < 2 }' \
  "$scratch/coder/train.csv" || fail "coder: policy_entropy not a number below entropy in train.csv"
awk -F, 'NR > 1 && !($10 + 0 == $10) { bad = 1 } END { exit bad || NR < 2 }' \
  "$scratch/coder/train.csv" || fail "coder: max_target not a number in train.csv"
# With the cloning term each row gives the share of the batch it cloned; RAD
# runs without it, though the smoke config (as config/coder.yaml) turns it on.
awk -F, 'NR > 1 && !($11 + 0 == $11 && $11 >= 0 && $11 <= 1) { bad = 1 } END { exit bad || NR < 2 }' \
  "$scratch/coder/train.csv" || fail "coder: actor_bc_share not a share in train.csv"
awk -F, 'NR > 1 && $11 != "nan" { bad = 1 } END { exit bad || NR < 2 }' "$scratch/rad/train.csv" ||
  fail "rad: train.csv gives an actor_bc_share without the cloning term"
grep -q "^critic_lr: 0.0005$" "$scratch/coder/summary.yaml" &&
  grep -q "^critic_tau: 0.02$" "$scratch/coder/summary.yaml" &&
  grep -q "^critic_lr: 0.001$" "$scratch/rad/summary.yaml" &&
  grep -q "^critic_tau: 0.01$" "$scratch/rad/summary.yaml" &&
  grep -q "^actor_lr: 0.0002$" "$scratch/coder/summary.yaml" &&
  grep -q "^actor_lr: 0.001$" "$scratch/rad/summary.yaml" &&
  grep -q "^critic_target_max: 50$" "$scratch/coder/summary.yaml" &&
  grep -q "^critic_target_max: 0$" "$scratch/rad/summary.yaml" &&
  grep -q "^actor_bc_weight: 0.4$" "$scratch/coder/summary.yaml" &&
  grep -q "^actor_bc_weight: 0$" "$scratch/rad/summary.yaml" &&
  grep -q "^actor_bc_weight: 0$" "$scratch/bc/summary.yaml" &&
  grep -q "^actor_bc_decay_updates: 100000$" "$scratch/coder/summary.yaml" &&
  grep -q "^actor_bc_decay_updates: 0$" "$scratch/rad/summary.yaml" &&
  grep -q "^actor_bc_demos_only: true$" "$scratch/coder/summary.yaml" &&
  grep -q "^actor_bc_demos_only: false$" "$scratch/rad/summary.yaml" &&
  grep -q "^actor_bc_rewarded_only: true$" "$scratch/coder/summary.yaml" &&
  grep -q "^actor_bc_rewarded_only: false$" "$scratch/rad/summary.yaml" &&
  grep -q "^actor_bc_unfiltered: true$" "$scratch/coder/summary.yaml" &&
  grep -q "^actor_bc_unfiltered: false$" "$scratch/rad/summary.yaml" &&
  grep -q "^actor_bc_keep_demos: true$" "$scratch/coder/summary.yaml" &&
  grep -q "^actor_bc_keep_demos: false$" "$scratch/rad/summary.yaml" &&
  grep -q "^critic_layer_norm: true$" "$scratch/coder/summary.yaml" &&
  grep -q "^critic_layer_norm: false$" "$scratch/rad/summary.yaml" &&
  grep -q "^critic_layer_norm: false$" "$scratch/bc/summary.yaml" ||
  fail "summary.yaml does not give the critic and actor settings in effect"
# Without --run-dir a run is named after its task, method, demos, precision
# and overrides, the overrides in a fixed order whatever the command line's
# (published run directories carry these names).
mkdir -p "$scratch/named"
(cd "$scratch/named" &&
  "$exe" --task reach --method rad --episodes 0 --final-eval 0 --config "$src/test/data/smoke_coder.yaml" \
    --critic-layer-norm --actor-bc-keep-demos --actor-bc-unfiltered --actor-bc-rewarded-only \
    --actor-bc-demos-only --actor-bc-decay-updates 500 \
    --actor-lr 0.0002 --precision fp32 --critic-tau 0.02 --updates-per-step 2 > log 2>&1) ||
  { cat "$scratch/named/log"; fail "run without --run-dir exited non-zero"; }
[ -s "$scratch/named/runs/reach_rad_d0_nopre_fp32_ups2_ctau0.02_alr0.0002_abcd500_abcdemos_abcrew_abcunf_abckeep_cln_s0/summary.yaml" ] ||
  fail "default run directory not named as before: $(ls "$scratch/named/runs")"
grep -q "^actor_lr: 0.0002$" "$scratch/named/runs/reach_rad_d0_nopre_fp32_ups2_ctau0.02_alr0.0002_abcd500_abcdemos_abcrew_abcunf_abckeep_cln_s0/summary.yaml" ||
  fail "default-named run: summary.yaml does not give actor_lr 0.0002"
grep -q "^done: no final evaluation (--final-eval 0)" "$scratch/named/log" ||
  fail "run with --final-eval 0: no 'no final evaluation' line in $(cat "$scratch/named/log")"
# The demos' grasp hold names the run too, and summary.yaml gives it for the
# tasks with a scripted grasp only.
(cd "$scratch/named" &&
  "$exe" --task pickup --method rad --episodes 0 --final-eval 0 --config "$src/test/data/smoke_coder.yaml" \
    --grasp-hold-steps 0 > log.pickup 2>&1) ||
  { cat "$scratch/named/log.pickup"; fail "pickup run with --grasp-hold-steps exited non-zero"; }
grep -q "^grasp_hold_steps: 0$" "$scratch/named/runs/pickup_rad_d0_nopre_ghs0_s0/summary.yaml" ||
  fail "--grasp-hold-steps 0: no run pickup_rad_d0_nopre_ghs0_s0 saying so: $(ls "$scratch/named/runs")"
! grep -q "^grasp_hold_steps:" "$scratch/named/runs/reach_rad_d0_nopre_fp32_ups2_ctau0.02_alr0.0002_abcd500_abcdemos_abcrew_abcunf_abckeep_cln_s0/summary.yaml" ||
  fail "reach: summary.yaml gives a grasp hold"
# CoDER with no demos and pre-training on has nothing to pre-train on: it is
# refused before a run directory is made.
(cd "$scratch/named" &&
  ! "$exe" --task reach --method coder --demos 0 --episodes 0 --final-eval 0 \
    --config "$src/test/data/smoke_coder.yaml" > log.nodemos 2>&1) ||
  fail "coder --demos 0 with pre-training ran"
grep -q "needs demo_episodes >= 1, or pre-training off" "$scratch/named/log.nodemos" ||
  fail "coder --demos 0: no clear error: $(cat "$scratch/named/log.nodemos")"
[ ! -e "$scratch/named/runs/reach_coder_d0_s0" ] || fail "coder --demos 0: left a run directory"
echo "ok: default run directory name"
# The summary gives the demo share only where SAC samples demos.
for m in coder:0.5 rad:0 bc:0; do
  grep -q "^demo_fraction: ${m#*:}$" "$scratch/${m%%:*}/summary.yaml" ||
    fail "${m%%:*}: summary.yaml does not say demo_fraction: ${m#*:}"
done

# The critic watch: the smoke runs never fill the shipped 1,000-update window,
# so none warned; with a 10-update window and a limit no loss stays under, the
# run warns once, on stdout and in warnings.log, and still finishes.
for m in coder rad bc; do
  [ ! -e "$scratch/$m/warnings.log" ] || fail "$m: warned: $(cat "$scratch/$m/warnings.log")"
done
dir=$scratch/watch
sed 's/^sac:$/sac:\n  critic_loss_alarm: 1.0e-9\n  critic_loss_window: 10/' \
  "$src/test/data/smoke_coder.yaml" > "$scratch/watch.yaml"
grep -q "critic_loss_window: 10" "$scratch/watch.yaml" || fail "watch: config not rewritten"
"$exe" "${common[@]}" --config "$scratch/watch.yaml" --method coder --episodes 1 --run-dir "$dir" \
  > "$dir.log" 2>&1 || { cat "$dir.log"; fail "watched run exited non-zero"; }
[ "$(grep -c "warning: critic loss has averaged .* over the last 10 updates" "$dir.log")" = 1 ] ||
  fail "watch: expected one warning on stdout: $(cat "$dir.log")"
[ "$(grep -c "above sac.critic_loss_alarm 1e-09" "$dir/warnings.log")" = 1 ] ||
  fail "watch: expected one warning in warnings.log"
grep -q "^training_episodes: 1$" "$dir/summary.yaml" || fail "watch: run did not finish"
# A CoDER run without --actor-bc-weight clones at the config's weight.
grep -q "^actor_bc_weight: 0.2$" "$dir/summary.yaml" ||
  fail "watch: summary.yaml does not give the config's actor_bc_weight 0.2"
echo "ok: critic watch"

# Resume: kill after an online episode the last checkpoint does not cover
# (checkpoints after episodes 2, 4, 6), then run again: the run goes on from
# the checkpoint and its logs lose the rows written after it, so no episode is
# logged twice.
dir=$scratch/resume
"$exe" "${common[@]}" --method coder --episodes 6 --checkpoint-every 2 --run-dir "$dir" \
  > "$dir.log" 2>&1 &
pid=$!
wait_for_episode "$dir" 3
kill -KILL "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
grep -q '^episode [1-9]' "$dir/loop_state.txt" || fail "resume: no checkpoint before the kill"
[ -s "$dir/log_rows.txt" ] || fail "resume: no log_rows.txt with the checkpoint"
at_kill=$(sed -n 's/^episode //p' "$dir/loop_state.txt")
"$exe" "${common[@]}" --method coder --episodes 6 --checkpoint-every 2 --run-dir "$dir" \
  > "$dir.resumed.log" 2>&1 || { cat "$dir.resumed.log"; fail "resumed run exited non-zero"; }
grep -q "^resuming" "$dir.resumed.log" || fail "resume: did not resume"
if grep -qE '^\[ *[0-9]+ s\] (pretrain|demo) ' "$dir.resumed.log"; then
  fail "resume: repeated demonstrations or pre-training"
fi
grep -q "^training_episodes: 6$" "$dir/summary.yaml" || fail "resume: did not reach 6 episodes"
[ "$(wc -l < "$dir/machine.txt")" -eq "$(wc -l < "$dir/command.txt")" ] ||
  fail "resume: machine.txt does not hold one line per start, as command.txt does"
[ "$(wc -l < "$dir/machine.txt")" -ge 2 ] || fail "resume: machine.txt lost the first start"
if [ "$at_kill" -lt 3 ]; then
  grep -q "^resuming: dropped the log rows written after the checkpoint (episodes.csv [1-9]" \
    "$dir.resumed.log" || fail "resume from episode $at_kill: no rows dropped: $(cat "$dir.resumed.log")"
else
  echo "note: the kill came after the checkpoint of episode $at_kill; no rows to drop"
fi
[ "$(awk -F, '$1 == "train" { print $2 }' "$dir/episodes.csv" | tr '\n' ' ')" = "1 2 3 4 5 6 " ] ||
  fail "resume: training episodes logged $(awk -F, '$1 == "train" { printf "%s ", $2 }' "$dir/episodes.csv")"
[ "$(awk -F, '$5 == 1' "$dir/evals.csv" | wc -l)" = 1 ] || fail "resume: not one final evaluation"
awk -F, 'NR > 2 && $1 <= last { exit 1 } { last = $1 }' "$dir/train.csv" ||
  fail "resume: train.csv updates not increasing"
echo "ok: resumed after SIGKILL"

# Fails unless the run in $1 logged what $scratch/straight did: the same
# episodes, returns, evaluations and losses (wall times aside). $2 says how
# the run in $1 was interrupted.
same_rows_as_straight() {
  local cols log fields
  for cols in "episodes.csv 1-5,7,8" "evals.csv 1-6" "train.csv 1-7,9,10"; do
    read -r log fields <<<"$cols"
    cmp -s <(cut -d, -f"$fields" "$scratch/straight/$log") <(cut -d, -f"$fields" "$1/$log") ||
      fail "$2: $log differs from the uninterrupted run's: $(diff <(cut -d, -f"$fields" "$scratch/straight/$log") <(cut -d, -f"$fields" "$1/$log") | head -4)"
  done
}

# SIGTERM stops a run at the end of its training episode, at a checkpoint;
# resumed, it goes on exactly as the same run without a stop: the same
# episodes, returns, evaluations and losses (wall times aside).
exact=(--task reach --demos 2 --episodes 4 --eval-every 2 --eval-episodes 1 --final-eval 2
       --threads 1 --checkpoint-every 100 --config "$src/test/data/smoke_coder.yaml" --method coder)
"$exe" "${exact[@]}" --run-dir "$scratch/straight" > "$scratch/straight.log" 2>&1 ||
  { cat "$scratch/straight.log"; fail "uninterrupted run exited non-zero"; }
dir=$scratch/stopped
"$exe" "${exact[@]}" --run-dir "$dir" > "$dir.log" 2>&1 &
pid=$!
wait_for_episode "$dir" 1
kill -TERM "$pid"
status=0
wait "$pid" || status=$?
[ "$status" -eq 143 ] &&
  grep -q "^stopped by signal 15 after training episode [1-4], at a checkpoint; the same command resumes the run$" "$dir.log" ||
  fail "SIGTERM: status $status: $(tail -3 "$dir.log")"
[ ! -e "$dir/summary.yaml" ] || fail "SIGTERM: the stopped run wrote summary.yaml"
"$exe" "${exact[@]}" --run-dir "$dir" > "$dir.resumed.log" 2>&1 ||
  { cat "$dir.resumed.log"; fail "run stopped by SIGTERM did not resume"; }
same_rows_as_straight "$dir" "stopped and resumed"
echo "ok: a run stopped by SIGTERM resumes exactly as if it had not stopped"

# SIGKILL after a checkpoint, with the transitions of the next episode
# stored: resumed, the run cuts them from its replay (the resumed run plays
# that episode again) and goes on exactly as the uninterrupted one.
dir=$scratch/killed
"$exe" "${exact[@]}" --checkpoint-every 2 --run-dir "$dir" > "$dir.log" 2>&1 &
pid=$!
wait_for_episode "$dir" 3
kill -KILL "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
grep -q '^episode 2$' "$dir/loop_state.txt" ||
  fail "SIGKILL: the last checkpoint is not episode 2's: $(grep '^episode' "$dir/loop_state.txt")"
"$exe" "${exact[@]}" --checkpoint-every 2 --run-dir "$dir" > "$dir.resumed.log" 2>&1 ||
  { cat "$dir.resumed.log"; fail "run killed by SIGKILL did not resume"; }
grep -qE "^replay recovery: removed 0 demo and [1-9][0-9]* online transition\(s\) of the episodes from [0-9]+ on$" \
  "$dir.resumed.log" || fail "SIGKILL: no transitions cut from the replay: $(head -5 "$dir.resumed.log")"
same_rows_as_straight "$dir" "killed and resumed"
echo "ok: a run killed after a checkpoint resumes exactly as if it had not stopped"

# A finished run given more episodes trains on from its checkpoint (no demos
# or pre-training again) and evaluates its final policy a second time; one
# given no more, or a BC run, stays as it is.
dir=$scratch/extend
cp -r "$scratch/coder" "$dir"
"$exe" "${common[@]}" "${coder_run[@]}" --episodes 3 --run-dir "$dir" > "$dir.log" 2>&1 ||
  { cat "$dir.log"; fail "extended run exited non-zero"; }
grep -qF "extending $dir: it finished after 2 training episodes; training on to 3" "$dir.log" ||
  fail "extend: no 'extending' line: $(cat "$dir.log")"
if grep -qE '^\[ *[0-9]+ s\] (pretrain|demo) ' "$dir.log"; then
  fail "extend: repeated demonstrations or pre-training"
fi
grep -q "^training_episodes: 3$" "$dir/summary.yaml" || fail "extend: summary.yaml not of 3 episodes"
[ "$(awk -F, '$1 == "train" { print $2 }' "$dir/episodes.csv" | tr '\n' ' ')" = "1 2 3 " ] ||
  fail "extend: training episodes logged $(awk -F, '$1 == "train" { printf "%s ", $2 }' "$dir/episodes.csv")"
[ "$(awk -F, '$5 == 1 { printf "%s ", $1 }' "$dir/evals.csv")" = "2 3 " ] ||
  fail "extend: final evaluations after $(awk -F, '$5 == 1 { printf "%s ", $1 }' "$dir/evals.csv")"
for again in "coder --episodes 3:$dir" "coder --episodes 2:$dir" "bc --episodes 5:$scratch/bc"; do
  # shellcheck disable=SC2086  # the options are split on purpose
  out=$("$exe" "${common[@]}" --method ${again%%:*} --run-dir "${again#*:}" 2>&1) ||
    fail "--method ${again%%:*} on a finished run: $out"
  grep -qF "${again#*:} already finished; see summary.yaml" <<<"$out" ||
    fail "--method ${again%%:*} on a finished run did not leave it: $out"
done
echo "ok: a finished run extends to more episodes"

# The best policy: the periodic evaluations after episodes 1 and 2 (the last
# included) choose it, the later on a tie; it plays the final evaluation's
# scenes too, its own unless it is the final policy.
for m in coder rad; do
  dir=$scratch/$m
  [ "$(awk -F, '$5 == 0 { printf "%s ", $1 }' "$dir/evals.csv")" = "1 2 " ] ||
    fail "$m: periodic evaluations after $(awk -F, '$5 == 0 { printf "%s ", $1 }' "$dir/evals.csv")"
  best=$(sed -n 's/^best_policy_episode: //p' "$dir/summary.yaml")
  best_final=$(sed -n 's/^best_policy_final_successes: //p' "$dir/summary.yaml")
  final=$(sed -n 's/^final_successes: //p' "$dir/summary.yaml")
  s1=$(awk -F, '$1 == 1 && $5 == 0 { print $2 }' "$dir/evals.csv")
  s2=$(awk -F, '$1 == 2 && $5 == 0 { print $2 }' "$dir/evals.csv")
  expected=2; [ "$s1" -le "$s2" ] || expected=1
  [ "$best" = "$expected" ] || fail "$m: best policy after episode $best; evaluations $s1, $s2"
  grep -qx "episode $best" "$dir/best_policy.txt" && [ -s "$dir/best_checkpoint.pt" ] ||
    fail "$m: best_policy.txt or best_checkpoint.pt missing or wrong"
  rows=$(grep -c '^eval,' "$dir/best_episodes.csv" || true)
  if [ "$best" = 2 ]; then
    [ "$best_final" = "$final" ] && [ "$rows" = 0 ] ||
      fail "$m: the final policy is the best, yet best_policy_final_successes $best_final, $rows rows"
    grep -q "^best policy: after 2 episodes ($s2/1 in the periodic evaluations), $final/2 final" \
      "$dir.log" || fail "$m: no best-policy line: $(tail -3 "$dir.log")"
  else
    [ "$rows" = 2 ] && [ "$best_final" = "$(grep -c '^eval,[01],1,' "$dir/best_episodes.csv")" ] ||
      fail "$m: best policy's evaluation: $best_final successes, $rows rows"
  fi
done
grep -q "^best_policy_episode: -1$" "$scratch/bc/summary.yaml" &&
  grep -q "^best_policy_final_successes: -1$" "$scratch/bc/summary.yaml" ||
  fail "bc: summary.yaml gives a best policy"
# A record that names another update than best_checkpoint.pt holds is not
# evaluated (no periodic evaluations on the way to 3 replace it), and a
# malformed record is refused, naming the file and line.
dir=$scratch/best_mismatch
cp -r "$scratch/coder" "$dir"
printf 'episode 1\nupdates 999999\nsuccesses 1\nepisodes 1\n' > "$dir/best_policy.txt"
"$exe" "${common[@]}" "${coder_run[@]}" --episodes 3 --eval-every 0 --run-dir "$dir" > "$dir.log" 2>&1 ||
  { cat "$dir.log"; fail "best mismatch: run exited non-zero"; }
grep -qF "best_checkpoint.pt holds the policy of update" "$dir.log" &&
  grep -qF "but best_policy.txt names update 999999" "$dir.log" &&
  grep -q "^best_policy_final_successes: -1$" "$dir/summary.yaml" ||
  fail "best mismatch: $(cat "$dir.log")"
# An earlier best (a record set to outrank every later evaluation, naming the
# update its checkpoint holds) plays the final scenes itself.
dir=$scratch/best_earlier
cp -r "$scratch/coder" "$dir"
updates=$(sed -n 's/^updates //p' "$scratch/coder/best_policy.txt")
printf 'episode 1\nupdates %s\nsuccesses 1\nepisodes 1\n' "$updates" > "$dir/best_policy.txt"
"$exe" "${common[@]}" "${coder_run[@]}" --episodes 3 --eval-every 0 --run-dir "$dir" > "$dir.log" 2>&1 ||
  { cat "$dir.log"; fail "earlier best: run exited non-zero"; }
best_final=$(sed -n 's/^best_policy_final_successes: //p' "$dir/summary.yaml")
[ "$(grep -c '^eval,' "$dir/best_episodes.csv")" = 2 ] &&
  [ "$best_final" = "$(grep -c '^eval,[01],1,' "$dir/best_episodes.csv")" ] &&
  grep -q "^best_policy_episode: 1$" "$dir/summary.yaml" &&
  grep -q "best policy (after 1 episodes, 1/1 in the periodic evaluations): $best_final/2 final" \
    "$dir.log" || fail "earlier best: $(cat "$dir.log")"
dir=$scratch/best_bad
cp -r "$scratch/coder" "$dir"
echo "episode one" > "$dir/best_policy.txt"
status=0
out=$("$exe" "${common[@]}" "${coder_run[@]}" --episodes 3 --run-dir "$dir" 2>&1) || status=$?
[ "$status" -eq 1 ] && grep -qF "$dir/best_policy.txt: line 1 is not '<key> <whole number>'" <<<"$out" ||
  fail "malformed best_policy.txt: status $status: $out"
echo "ok: the best policy is chosen by the periodic evaluations and tested on the final scenes"

# A run trains on one simulator revision: it records its own when it starts,
# and a run started on another (or before revisions were recorded, or whose
# record is not a revision) is not trained on, its logs untouched; finished,
# it can still be asked about.
revision=$(sed -n 's/^sim_revision: //p' "$scratch/coder/summary.yaml")
[ "$(cat "$scratch/coder/sim_revision.txt")" = "$revision" ] ||
  fail "revision: sim_revision.txt '$(cat "$scratch/coder/sim_revision.txt")', summary.yaml '$revision'"
for case in missing:"started before simulator revisions were recorded" \
  older:"it was started on simulator revision $((revision - 1)), this coder_experiment simulates revision $revision" \
  malformed:"revision_malformed/sim_revision.txt: not a simulator revision (a whole number >= 1)"; do
  dir=$scratch/revision_${case%%:*}
  cp -r "$scratch/coder" "$dir"
  case ${case%%:*} in
    missing) rm "$dir/sim_revision.txt" ;;
    older) echo $((revision - 1)) > "$dir/sim_revision.txt" ;;
    malformed) echo three > "$dir/sim_revision.txt" ;;
  esac
  cp "$dir/episodes.csv" "$dir.episodes.before"
  if out=$("$exe" "${common[@]}" "${coder_run[@]}" --episodes 3 --run-dir "$dir" 2>&1); then
    fail "revision ${case%%:*}: trained on: $out"
  fi
  grep -qF "${case#*:}" <<<"$out" || fail "revision ${case%%:*}: no clear error: $out"
  cmp -s "$dir/episodes.csv" "$dir.episodes.before" || fail "revision ${case%%:*}: episodes.csv changed"
  out=$("$exe" "${common[@]}" --method coder --episodes 2 --run-dir "$dir" 2>&1) ||
    fail "revision ${case%%:*}: a finished run's look-up failed: $out"
done
# A run records what it learns with (run_settings.yaml, the same lines as
# summary.yaml's); a resume that would train on with other settings, or
# against a record holding a key this build does not set, is refused,
# naming each difference, its logs untouched; a run without the record
# resumes with a note.
settings=$scratch/coder/run_settings.yaml
grep -q "^seed: 0$" "$settings" && grep -q "^method: coder$" "$settings" ||
  fail "settings: run_settings.yaml: $(cat "$settings")"
while IFS= read -r line; do
  grep -qxF "$line" "$scratch/coder/summary.yaml" || fail "settings: summary.yaml lacks '$line'"
done < "$settings"
for case in seed:"--seed 5":"seed 0 at its start, 5 now" \
  demos:"--demos 3":"demos 2 at its start, 3 now" \
  extra::"bogus 1 at its start, not set now"; do
  IFS=: read -r name options expected <<<"$case"
  dir=$scratch/settings_$name
  cp -r "$scratch/coder" "$dir"
  [ "$name" = extra ] && echo "bogus: 1" >> "$dir/run_settings.yaml"
  cp "$dir/episodes.csv" "$dir.episodes.before"
  status=0
  # shellcheck disable=SC2086  # the options are split on purpose
  out=$("$exe" "${common[@]}" "${coder_run[@]}" --episodes 3 $options --run-dir "$dir" 2>&1) ||
    status=$?
  [ "$status" -eq 1 ] && grep -qF "resuming $dir: this command learns with other settings" <<<"$out" &&
    grep -qF "$expected" <<<"$out" || fail "settings $name: status $status: $out"
  cmp -s "$dir/episodes.csv" "$dir.episodes.before" || fail "settings $name: episodes.csv changed"
  [ "$(wc -l < "$dir/command.txt")" = "$(wc -l < "$scratch/coder/command.txt")" ] ||
    fail "settings $name: command.txt gained a line"
done
dir=$scratch/settings_unrecorded
cp -r "$scratch/coder" "$dir"
rm "$dir/run_settings.yaml"
out=$("$exe" "${common[@]}" "${coder_run[@]}" --episodes 3 --run-dir "$dir" 2>&1) ||
  fail "settings: a run without run_settings.yaml did not resume: $out"
grep -qF "resuming $dir: it has no run_settings.yaml" <<<"$out" &&
  grep -q "^training_episodes: 3$" "$dir/summary.yaml" || fail "settings unrecorded: $out"
# A run recorded before run_settings.yaml gained actor_bc_keep_demos and
# critic_layer_norm learned without them: it resumes with them off, not on.
dir=$scratch/settings_older
cp -r "$scratch/rad" "$dir"
sed -i '/^actor_bc_keep_demos:/d; /^critic_layer_norm:/d' "$dir/run_settings.yaml"
out=$("$exe" "${common[@]}" --method rad --demo-fraction 0.5 --actor-bc-weight 0.3 --episodes 3 \
  --run-dir "$dir" 2>&1) || fail "settings older: a record without actor_bc_keep_demos: $out"
grep -q "^training_episodes: 3$" "$dir/summary.yaml" || fail "settings older: $out"
dir=$scratch/settings_older_on
cp -r "$scratch/coder" "$dir"
sed -i '/^actor_bc_keep_demos:/d; /^critic_layer_norm:/d' "$dir/run_settings.yaml"
status=0
out=$("$exe" "${common[@]}" "${coder_run[@]}" --episodes 3 --run-dir "$dir" 2>&1) || status=$?
[ "$status" -eq 1 ] && grep -qF "actor_bc_keep_demos (not recorded) at its start, true now" <<<"$out" &&
  grep -qF "critic_layer_norm (not recorded) at its start, true now" <<<"$out" ||
  fail "settings older, kept demos and the critic's LayerNorm: status $status: $out"
echo "ok: a resume that would learn with other settings than the run's start is refused"
# A new run in a directory whose replay a run killed before its first
# checkpoint left (sim_revision.txt, no loop_state.txt) starts over, the
# replay cut; replay files there without the record are someone else's and
# refused, untouched.
dir=$scratch/killed_early
mkdir -p "$dir"
cp -r "$scratch/coder/replay" "$scratch/coder/sim_revision.txt" "$dir/"
out=$("$exe" "${common[@]}" --method coder --run-dir "$dir" 2>&1) ||
  fail "killed before its first checkpoint: did not start over: $out"
grep -qE "replay recovery: removed [1-9][0-9]* demo and [1-9][0-9]* online transition\(s\) of the episodes from 1 on" \
  <<<"$out" || fail "killed before its first checkpoint: the replay was not cut: $(head -5 <<<"$out")"
dir=$scratch/foreign
mkdir -p "$dir"
cp -r "$scratch/coder/replay" "$dir/"
(cd "$dir/replay" && find . -type f -exec md5sum {} + | sort) > "$dir.sums"
if out=$("$exe" "${common[@]}" --method coder --run-dir "$dir" 2>&1); then
  fail "foreign replay: a run started on it: $out"
fi
grep -qF "$dir/replay holds" <<<"$out" && grep -qF "(nothing was removed)" <<<"$out" ||
  fail "foreign replay: no clear error: $out"
cmp -s "$dir.sums" <(cd "$dir/replay" && find . -type f -exec md5sum {} + | sort) ||
  fail "foreign replay: its files changed"
[ ! -e "$dir/loop_state.txt" ] && [ ! -e "$dir/sim_revision.txt" ] ||
  fail "foreign replay: the refused run left a run behind"
# coder_sim_view tells the revision of the scene it simulates: the one the
# runs record.
out=$("$(dirname "$exe")/coder_sim_view" --sim-revision --task move 2>&1) ||
  fail "sim_view --sim-revision: $out"
[ "$out" = "simulator revision $revision" ] ||
  fail "sim_view --sim-revision: '$out', the runs record revision $revision"
echo "ok: runs stay on the simulator revision they started on"

# coder_sim_view acts with a run's checkpoint and draws what the cameras saw.
view=$(dirname "$exe")/coder_sim_view
out=$("$view" --task reach --seed 3 --checkpoint "$scratch/coder/checkpoint.pt" \
  --config "$src/test/data/smoke_coder.yaml" --out "$scratch/view" --trace "$scratch/trace.csv" 2>&1) ||
  fail "sim_view with a checkpoint: $out"
grep -q "^task reach seed 3 policy $scratch/coder/checkpoint.pt: .* after 50 steps" <<<"$out" ||
  fail "sim_view: unexpected output: $out"
[ -s "$scratch/view.png" ] || fail "sim_view: no contact sheet"
# The trace: a header naming the block's position, the state after reset and
# one row per step, each with as many fields as the header.
head -n 1 "$scratch/trace.csv" | grep -q "^step,action_x,.*,tcp_z,aperture,goal_x,goal_y,goal_z,block_x,block_y,block_z,success,reward,q$" ||
  fail "sim_view trace header: $(head -n 1 "$scratch/trace.csv")"
[ "$(wc -l < "$scratch/trace.csv")" = 52 ] || fail "sim_view trace: $(wc -l < "$scratch/trace.csv") lines, not a header and 51 rows"
awk -F, 'NR == 1 { n = NF } NF != n || (NR > 1 && $1 != NR - 2) { exit 1 }' "$scratch/trace.csv" ||
  fail "sim_view trace: rows out of step or of the wrong width"
# A checkpoint's trace gives every step a reward and a finite critic value;
# the state after reset has neither.
awk -F, 'NR == 2 && ($(NF-1) != "" || $NF != "") { exit 1 }
         NR > 2 && ($(NF-1) !~ /^[01]$/ || $NF !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) { exit 1 }' \
  "$scratch/trace.csv" || fail "sim_view trace: reward or q missing or malformed"
out=$(/usr/bin/python3 "$src/scripts/critic_check.py" "$scratch/trace.csv" 2>&1) &&
  grep -q "^all: 1 episodes, mean q0 " <<<"$out" || fail "critic_check.py on a checkpoint's trace: $out"
# With --policy expert the scripted expert acts (and succeeds) while the
# checkpoint's critic scores its actions; a policy file beside a checkpoint
# names two actors and is refused.
out=$("$view" --task reach --seed 3 --policy expert --checkpoint "$scratch/coder/checkpoint.pt" \
  --config "$src/test/data/smoke_coder.yaml" --out "$scratch/view_x" --trace "$scratch/trace_x.csv" 2>&1) ||
  fail "sim_view, expert scored by a checkpoint: $out"
grep -q "^task reach seed 3 policy expert (critic $scratch/coder/checkpoint.pt): success after" <<<"$out" ||
  fail "sim_view, expert scored by a checkpoint: unexpected output: $out"
awk -F, 'NR > 2 && $NF !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ { exit 1 }' "$scratch/trace_x.csv" ||
  fail "sim_view, expert scored by a checkpoint: q missing"
"$view" --task reach --seed 3 --out "$scratch/view_e" --trace "$scratch/trace_e.csv" > /dev/null 2>&1 ||
  fail "sim_view with the expert alone"
cmp -s <(cut -d, -f1-9 "$scratch/trace_e.csv") <(cut -d, -f1-9 "$scratch/trace_x.csv") ||
  fail "sim_view, expert scored by a checkpoint: not the expert's episode"
status=0
out=$("$view" --task reach --policy "$scratch/policy.pt" --checkpoint "$scratch/coder/checkpoint.pt" \
  --out "$scratch/v5" 2>&1) || status=$?
[ "$status" -eq 2 ] && grep -qF -- "--policy '$scratch/policy.pt' and --checkpoint both name an actor" <<<"$out" ||
  fail "sim_view with a policy file and a checkpoint: status $status, output: $out"
[ ! -e "$scratch/v5.png" ] || fail "sim_view ran an episode with two actors"
# coder_trace_contacts replays a traced pickup episode's actions, the same
# episode step for step, and names the block's contacts; a trace the seed
# does not reproduce fails it at the first step off, and a trace without the
# block's columns or another task is refused.
contacts=$(dirname "$exe")/coder_trace_contacts
"$view" --task pickup --seed 5 --out "$scratch/view_p" --trace "$scratch/trace_p.csv" > /dev/null 2>&1 ||
  fail "sim_view, the expert on pickup"
out=$("$contacts" --task pickup --seed 5 --trace "$scratch/trace_p.csv" 2>&1) ||
  fail "trace_contacts: $out"
grep -q "^every step matched the trace$" <<<"$out" && grep -q "^  contact: left_finger (geom " <<<"$out" &&
  grep -q "^  contact: world (geom table), depth " <<<"$out" ||
  fail "trace_contacts: no matched replay with the fingers' and table's contacts: $out"
status=0
out=$("$contacts" --task pickup --seed 6 --trace "$scratch/trace_p.csv" 2>&1) || status=$?
[ "$status" -eq 1 ] && grep -q "^step 1: the block is .* mm from the trace's .*: not the traced episode" <<<"$out" ||
  fail "trace_contacts with another seed: status $status, output: $out"
cut -d, -f1-12 "$scratch/trace_p.csv" > "$scratch/trace_noblock.csv"
for bad in "--task pickup --seed 5 --trace $scratch/trace_noblock.csv:no 'block_x' column" \
  "--task reach --seed 5 --trace $scratch/trace_p.csv:only pickup and move have a block" \
  "--task pickup --trace $scratch/trace_p.csv:either --seed or --run-seed with --final-scene" \
  "--task pickup --trace $scratch/trace_p.csv --run-seed 2:--run-seed and --final-scene go together"; do
  status=0
  out=$("$contacts" ${bad%%:*} 2>&1) || status=$?
  [ "$status" -eq 2 ] && grep -qF -- "${bad#*:}" <<<"$out" ||
    fail "trace_contacts ${bad%%:*}: status $status, output: $out"
done
# scripts/trace_final_eval.sh replays a run's final evaluation scene by scene
# and checks every return against the run's episodes.csv; a log that
# disagrees (here a return no 50-step episode can have) fails it, and a run
# directory without a checkpoint or a scene count beyond the run's is refused.
tracer=$src/scripts/trace_final_eval.sh
smoke=(--config "$src/test/data/smoke_coder.yaml")
out=$(CODER_SIM_VIEW=$view "$tracer" "$scratch/coder" "$scratch/final" "${smoke[@]}" 2>&1) ||
  fail "trace_final_eval.sh: $out"
seed=$(sed -n 's/^seed: //p' "$scratch/coder/summary.yaml")
wins=$(sed -n 's/^final_successes: //p' "$scratch/coder/summary.yaml")
grep -qx "reach seed $seed: $wins of 2 scenes succeeded; traces in $scratch/final" <<<"$out" &&
  [ "$(grep -c '^scene [01]: success [01], return [0-9]*$' <<<"$out")" = 2 ] &&
  [ -s "$scratch/final/t00.csv" ] && [ -s "$scratch/final/t01.csv" ] || fail "trace_final_eval.sh: $out"
cp -r "$scratch/coder" "$scratch/tampered"
# Two passes: the first finds the last eval row (the final evaluation's last
# scene), the second rewrites its return.
awk -F, -v OFS=, 'NR == FNR { if ($1 == "eval") last = FNR; next } FNR == last { $4 = 51 } 1' \
  "$scratch/coder/episodes.csv" "$scratch/coder/episodes.csv" > "$scratch/tampered/episodes.csv"
status=0
out=$(CODER_SIM_VIEW=$view "$tracer" "$scratch/tampered" "$scratch/final_t" "${smoke[@]}" 2>&1) || status=$?
[ "$status" -eq 1 ] && grep -q "^scene 1: .*, but the run logged 51$" <<<"$out" &&
  grep -qF "1 of 2 returns differ from the run's" <<<"$out" ||
  fail "trace_final_eval.sh on a log that disagrees: status $status: $out"
# With --expert the expert acts in the same scenes (and succeeds in both), the
# critic scores it, and the log is not held against its returns.
out=$(CODER_SIM_VIEW=$view "$tracer" "$scratch/tampered" "$scratch/final_x" --expert "${smoke[@]}" 2>&1) ||
  fail "trace_final_eval.sh --expert: $out"
grep -qx "reach seed $seed: 2 of 2 scenes succeeded; traces in $scratch/final_x" <<<"$out" &&
  grep -q "^scene 1: success 1, return [0-9]* (expert; the run logged 51)$" <<<"$out" &&
  awk -F, 'NR > 2 && $NF !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ { exit 1 }' "$scratch/final_x/t01.csv" ||
  fail "trace_final_eval.sh --expert: $out"
mkdir -p "$scratch/published" && cp "$scratch/coder/summary.yaml" "$scratch/coder/episodes.csv" "$scratch/published"
for bad in "$scratch/published $scratch/x:no $scratch/published/checkpoint.pt" \
           "$scratch/coder $scratch/x --episodes 3:--episodes 3: the run's final evaluation has only 2 scenes" \
           "$scratch/coder $scratch/x --episodes two:--episodes 'two' is not a whole number" \
           "$scratch/coder $scratch/x --bogus 1:unknown option '--bogus'" \
           "$scratch/coder:expected a run directory and an output directory"; do
  status=0
  # shellcheck disable=SC2086  # the options are split on purpose
  out=$(CODER_SIM_VIEW=$view "$tracer" ${bad%%:*} 2>&1) || status=$?
  [ "$status" -eq 2 ] && grep -qF -- "${bad#*:}" <<<"$out" || fail "trace_final_eval.sh ${bad%%:*}: status $status: $out"
done
echo "ok: trace_final_eval.sh replays a run's final evaluation and checks it against the log"
# critic_check.py's returns, on a hand-made 3-step episode with discount 0.5:
# rewards 0, 1, 1 hold to the end, so G = 2 at the last step (1 + 0.5 * 1 /
# 0.5), 2 before it (1 + 0.5 * 2) and 1 at the first (0 + 0.5 * 2); q is 3, 2, 2.
{
  echo "step,success,reward,q"
  echo "0,0,,"
  echo "1,0,0,3"
  echo "2,1,1,2"
  echo "3,1,1,2"
} > "$scratch/hand.csv"
out=$(/usr/bin/python3 "$src/scripts/critic_check.py" --discount 0.5 "$scratch/hand.csv" 2>&1) &&
  grep -qx "successful: 1 episodes, mean q0 3.00, mean G0 1.00, mean q-G 0.67" <<<"$out" &&
  grep -qx "q above the largest return 1/(1-discount) = 2.00: 1 of 3 steps, max q 3.00" <<<"$out" ||
  fail "critic_check.py on the hand-made episode: $out"
# scripts/move_traces.py sums up move traces: the scripted expert succeeds,
# lifting the block, and the summary places it in one band of each kind.
"$view" --task move --seed 5 --policy expert --out "$scratch/move5" --every 50 \
  --trace "$scratch/move5.csv" > /dev/null 2>&1 || fail "sim_view: no move trace"
out=$(/usr/bin/python3 "$src/scripts/move_traces.py" "$scratch/move5.csv" 2>&1) ||
  fail "move_traces.py: $out"
grep -q "^episodes 1, successes 1 (0 without lifting the block)$" <<<"$out" &&
  grep -q "^failures 0: never lifted 0, lifted and lost 0, lifted and held 0$" <<<"$out" ||
  fail "move_traces.py on the expert: $out"
for key in goal_y goal_x start_dist; do
  [ "$(grep "^successes by $key: " <<<"$out" | grep -o ' 1/1' | wc -l)" = 1 ] ||
    fail "move_traces.py: the expert's episode is not in one $key band: $out"
done
# The expert closes and lifts at once: no stall. A hand-made episode that
# holds the block at the bottom for 12 steps and fails stalled, 12 steps.
grep -qx "held the block at the bottom for 10+ steps in a row: 0 failures, 0 successes" <<<"$out" &&
  grep -qx "never came down over the block: 0 of the 0 failures that never lifted it" <<<"$out" ||
  fail "move_traces.py: a stall in the expert's episode, or a failure that never came down: $out"
{
  echo "step,tcp_x,tcp_y,tcp_z,aperture,goal_x,goal_y,block_x,block_y,block_z,success"
  for i in $(seq 0 14); do
    if [ "$i" -ge 2 ] && [ "$i" -le 13 ]; then z=0.015 a=0.041; else z=0.10 a=0.08; fi
    echo "$i,0.40,0.00,$z,$a,0.40,0.20,0.40,0.00,0.02,0"
  done
} > "$scratch/stall7.csv"
out=$(/usr/bin/python3 "$src/scripts/move_traces.py" "$scratch/stall7.csv" 2>&1) &&
  grep -qx "held the block at the bottom for 10+ steps in a row: 1 failures, 0 successes" <<<"$out" &&
  grep -q "^7 0 .* 12 -$" <<<"$out" &&
  grep -qx "never came down over the block: 0 of the 1 failures that never lifted it" <<<"$out" ||
  fail "move_traces.py on a stalled episode: $out"
# The same episode with the tcp kept 10 cm up never came down over the block.
awk -F, -v OFS=, 'NR > 1 { $4 = 0.10 } 1' "$scratch/stall7.csv" > "$scratch/high8.csv"
out=$(/usr/bin/python3 "$src/scripts/move_traces.py" "$scratch/high8.csv" 2>&1) &&
  grep -qx "never came down over the block: 1 of the 1 failures that never lifted it" <<<"$out" ||
  fail "move_traces.py on an episode that never came down: $out"
# The expert's trace has no critic values, so no mean q by outcome; the same
# trace with q = the step number (1-50 after the reset row) has mean q 25.5.
! grep -q "^mean q by outcome" <<<"$out" || fail "move_traces.py: mean q without q values: $out"
awk -F, -v OFS=, 'NR > 2 { $NF = $1 } 1' "$scratch/move5.csv" > "$scratch/move5q.csv"
out=$(/usr/bin/python3 "$src/scripts/move_traces.py" "$scratch/move5q.csv" 2>&1) &&
  grep -qx "mean q by outcome: succeeded 1 episodes, 25.5; lifted and failed 0 episodes; never lifted 0 episodes" <<<"$out" ||
  fail "move_traces.py on a trace with q: $out"
out=$(/usr/bin/python3 "$src/scripts/move_traces.py" --plot "$scratch/goals.png" "$scratch/move5.csv" 2>&1) &&
  grep -qx "plot: $scratch/goals.png" <<<"$out" && [ -s "$scratch/goals.png" ] ||
  fail "move_traces.py --plot: $out"
for bad in "--plot:--plot needs a file name" ":Usage: scripts/move_traces.py [--plot goals.png]" \
           "$scratch/none.csv:$scratch/none.csv: cannot read: "; do
  # shellcheck disable=SC2086  # the options are split on purpose
  out=$(/usr/bin/python3 "$src/scripts/move_traces.py" ${bad%%:*} 2>&1) && fail "move_traces.py '${bad%%:*}' exited 0"
  grep -qF -- "${bad#*:}" <<<"$out" || fail "move_traces.py '${bad%%:*}': $out"
done
out=$(/usr/bin/python3 "$src/scripts/critic_check.py" --plot "$scratch/q.png" --title "hand-made" \
  "$scratch/hand.csv" 2>&1) &&
  grep -qx "plot: $scratch/q.png" <<<"$out" && [ -s "$scratch/q.png" ] ||
  fail "critic_check.py --plot: $out"
# A trace without critic values (no --checkpoint), a bad discount and no
# traces at all are refused, naming what is wrong.
for bad in "$scratch/move5.csv:empty or malformed q (was the trace written with --checkpoint?)" \
           "--plot:--plot needs a file name" \
           "--title x $scratch/hand.csv:--title needs --plot" \
           "$scratch/coder/episodes.csv:not a trace with rewards and critic values" \
           "--discount 1 $scratch/hand.csv:--discount: 1.0 is outside [0, 1)" \
           ":Usage: scripts/critic_check.py [--discount 0.99] [--plot q.png [--title T]]"; do
  # shellcheck disable=SC2086  # the options are split on purpose
  out=$(/usr/bin/python3 "$src/scripts/critic_check.py" ${bad%%:*} 2>&1) &&
    fail "critic_check.py '${bad%%:*}' exited 0"
  grep -qF -- "${bad#*:}" <<<"$out" || fail "critic_check.py '${bad%%:*}': $out"
done
out=$(/usr/bin/python3 "$src/scripts/move_traces.py" "$scratch/coder/episodes.csv" 2>&1) &&
  fail "move_traces.py took episodes.csv for a trace"
grep -qF "$scratch/coder/episodes.csv: not a move trace (no block_x" <<<"$out" ||
  fail "move_traces.py on episodes.csv: $out"
# scripts/switch_traces.py sums up switch traces: the scripted expert flips
# the switch, and the summary places it in one band of each kind.
"$view" --task switch --seed 5 --policy expert --out "$scratch/switch5" --every 50 \
  --trace "$scratch/switch5.csv" > /dev/null 2>&1 || fail "sim_view: no switch trace"
out=$(/usr/bin/python3 "$src/scripts/switch_traces.py" "$scratch/switch5.csv" 2>&1) &&
  grep -qx "episodes 1, successes 1" <<<"$out" &&
  grep -q "^failures 0: " <<<"$out" || fail "switch_traces.py on the expert: $out"
for key in goal_x goal_y; do
  [ "$(grep "^successes by $key: " <<<"$out" | grep -o ' 1/1' | wc -l)" = 1 ] ||
    fail "switch_traces.py: the expert's episode is not in one $key band: $out"
done
# Three hand-made failures with the switch at x 0.40: the tcp starts on it,
# goes 10 cm back and ends at the box's near edge (0.23), short of it (0.30)
# or past it (0.41). The start pose does not count as an approach.
mkdir -p "$scratch/sw"
for end in 3:0.23 7:0.30 8:0.41; do
  {
    echo "step,tcp_x,tcp_y,tcp_z,aperture,goal_x,goal_y,goal_z,success"
    echo "0,0.40,0.00,0.15,0.08,0.40,0.00,0.02,0"
    echo "1,0.30,0.00,0.10,0.08,0.40,0.00,0.02,0"
    echo "2,${end#*:},0.00,0.10,0.08,0.40,0.00,0.02,0"
  } > "$scratch/sw/t0${end%%:*}.csv"
done
out=$(/usr/bin/python3 "$src/scripts/switch_traces.py" "$scratch"/sw/t0*.csv 2>&1) &&
  grep -qx "failures 3: ended at the box's near edge (x < 0.24) 1, short of the switch elsewhere 1, at or past it 1" <<<"$out" &&
  grep -qx "03 0.400 0.000 0 - 0.100 0.230 0.000 0.100" <<<"$out" &&
  grep -qx "08 0.400 0.000 0 - 0.010 0.410 0.000 0.100" <<<"$out" ||
  fail "switch_traces.py on hand-made failures: $out"
out=$(/usr/bin/python3 "$src/scripts/switch_traces.py" "$scratch/coder/episodes.csv" 2>&1) &&
  fail "switch_traces.py took episodes.csv for a trace"
grep -qF "$scratch/coder/episodes.csv: not a switch trace (no goal_x" <<<"$out" ||
  fail "switch_traces.py on episodes.csv: $out"
out=$(/usr/bin/python3 "$src/scripts/switch_traces.py" 2>&1) && fail "switch_traces.py with no traces exited 0"
grep -qF "Usage: scripts/switch_traces.py <trace.csv>" <<<"$out" || fail "switch_traces.py with no traces: $out"
out=$(/usr/bin/python3 "$src/scripts/switch_traces.py" "$scratch/none.csv" 2>&1) &&
  fail "switch_traces.py on a missing file exited 0"
grep -qF "$scratch/none.csv: cannot read: " <<<"$out" || fail "switch_traces.py on a missing file: $out"
status=0
out=$("$view" --task reach --out "$scratch/v4" --trace "$scratch/no_such_dir/t.csv" 2>&1) || status=$?
[ "$status" -eq 1 ] && grep -qF "cannot write the trace file '$scratch/no_such_dir/t.csv'" <<<"$out" ||
  fail "sim_view with an unwritable trace: status $status, output: $out"
status=0
out=$("$view" --task reach --policy "$scratch/no_such_policy.pt" --out "$scratch/v2" 2>&1) ||
  status=$?
[ "$status" -eq 1 ] && grep -qF "$scratch/no_such_policy.pt" <<<"$out" ||
  fail "sim_view with a missing policy file: status $status, output: $out"
for bad in "--seed x:option --seed: 'x' is not a whole number" \
           "--scale:option --scale needs a value" \
           "--every 0:option --every: 0 is outside [1, 1000]" \
           "--help-me:unknown option --help-me" \
           "--final-scene 0:--run-seed and --final-scene go together and replace --seed" \
           "--run-seed 2:--run-seed and --final-scene go together and replace --seed" \
           "--seed 1 --run-seed 2 --final-scene 0:--run-seed and --final-scene go together" \
           "--run-seed 2 --final-scene -1:option --final-scene: -1 is outside [0, 100000]"; do
  status=0
  # shellcheck disable=SC2086  # the options are split on purpose
  out=$("$view" --out "$scratch/v3" ${bad%%:*} 2>&1) || status=$?
  [ "$status" -eq 2 ] && grep -qF -- "${bad#*:}" <<<"$out" && grep -q "^usage: coder_sim_view" <<<"$out" ||
    fail "sim_view ${bad%%:*}: status $status, output: $out"
done
[ ! -e "$scratch/v3.png" ] || fail "sim_view ran an episode despite a bad option"
"$view" --help | grep -q "^usage: coder_sim_view" || fail "sim_view --help: no usage"
echo "ok: sim_view replays a checkpoint and refuses bad options; critic_check.py checks returns"

# scripts/run_figures.py on a hand-made run: 4 training episodes, 2 and 4
# succeed; periodic evaluations 1/5 and 3/5; 16 updates whose cloned share
# is the eighth's index / 10 (0.00 for updates 1-2, ..., 0.70 for 15-16).
figs=$scratch/figs_run
mkdir -p "$figs"
{
  echo "kind,index,success,return,steps,wall_time,env_steps,updates,elapsed"
  echo "demo,0,1,3,5,0,5,0,0"
  for i in 1 2 3 4; do echo "train,$i,$(( i % 2 == 0 ? 1 : 0 )),0,5,0,0,0,0"; done
  echo "eval,0,1,3,5,0,0,0,0"
} > "$figs/episodes.csv"
printf '%s\n' "after_episode,successes,episodes,rate,final,updates,elapsed" "2,1,5,0.2,0,8,1" \
  "4,3,5,0.6,0,16,2" "4,7,10,0.7,1,16,3" > "$figs/evals.csv"
{
  echo "updates,critic_loss,actor_loss,alpha,entropy,mean_q,bc_loss,elapsed,policy_entropy,max_target,actor_bc_share"
  for u in $(seq 1 16); do echo "$u,0.25,-1,0.1,1,12.5,nan,1,0,20,0.$(( (u - 1) / 2 ))"; done
} > "$figs/train.csv"
printf '%s\n' "final_successes: 7" "final_episodes: 10" "wall_time: 41.6" "first_success_wall_time: 12.4" \
  > "$figs/summary.yaml"
out=$(/usr/bin/python3 "$src/scripts/run_figures.py" "$figs" 2>&1) &&
  [ "$out" = "figs_run: final 7/10; 42 s
evaluations after 2-4 (of 5): 1, 3
training successes: 2 of 4, first at episode 2 (12 s)
share cloned by eighths of 16 updates: 0.00, 0.10, 0.20, 0.30, 0.40, 0.50, 0.60, 0.70
at update 16: mean Q 12.5, largest TD target 20.0, critic loss 0.25" ] ||
  fail "run_figures.py on the hand-made run: $out"
# Without summary.yaml the run is still running; the smoke runs print their
# final success; a directory that is no run is named, and the rest still print.
rm "$figs/summary.yaml"
out=$(/usr/bin/python3 "$src/scripts/run_figures.py" "$figs" 2>&1) &&
  [ "$(head -1 <<<"$out")" = "figs_run: running (no summary.yaml)" ] ||
  fail "run_figures.py on a run without summary.yaml: $out"
out=$(/usr/bin/python3 "$src/scripts/run_figures.py" "$scratch/coder" "$scratch/bc" 2>&1) &&
  grep -q "^coder: final [0-9]*/[0-9]*; " <<<"$out" && grep -qx "bc: final [0-9]*/[0-9]*; [0-9]* s" <<<"$out" ||
  fail "run_figures.py on the smoke runs: $out"
status=0
out=$(/usr/bin/python3 "$src/scripts/run_figures.py" "$scratch/nothing" "$scratch/coder" 2>&1) || status=$?
[ "$status" -eq 1 ] && grep -qx "run_figures.py: $scratch/nothing: no episodes.csv, not a coder_experiment run directory" <<<"$out" &&
  grep -q "^coder: final " <<<"$out" || fail "run_figures.py on a directory that is no run: status $status: $out"
out=$(/usr/bin/python3 "$src/scripts/run_figures.py" 2>&1) && fail "run_figures.py without a run exited 0"
grep -q "^Usage: scripts/run_figures.py RUN_DIR" <<<"$out" || fail "run_figures.py without a run: $out"
echo "ok: run_figures.py prints a run's figures and names a directory that is no run"

# scripts/publish_run.sh copies a run's logs, never its checkpoints or replay
# buffer, prints the copy's figures, marks a run without summary.yaml as
# partial, and refuses a bad name or a directory that is no run.
published=$scratch/published
# The script names the copy relative to the source root when it lies inside.
shown=${published#"$(cd "$src" && pwd)"/}
out=$(CODER_PUBLISHED=$published "$src/scripts/publish_run.sh" "$scratch/coder" smoke_s0 2>&1) &&
  grep -qx "copied to $shown/smoke_s0" <<<"$out" && grep -q "^smoke_s0: final [0-9]*/[0-9]*; " <<<"$out" &&
  cmp -s "$scratch/coder/summary.yaml" "$published/smoke_s0/summary.yaml" &&
  cmp -s "$scratch/coder/episodes.csv" "$published/smoke_s0/episodes.csv" &&
  [ -z "$(find "$published/smoke_s0" -name '*.pt' -o -name replay)" ] ||
  fail "publish_run.sh on the smoke run: $out; copied: $(ls "$published/smoke_s0" 2>&1)"
echo "--task pickup" > "$figs/command.txt"
out=$(CODER_PUBLISHED=$published "$src/scripts/publish_run.sh" "$figs" figs 2>&1) &&
  grep -qx "copied to $shown/figs_partial" <<<"$out" && grep -qx "figs_partial: running (no summary.yaml)" <<<"$out" ||
  fail "publish_run.sh on a run without summary.yaml: $out"
status=0
out=$(CODER_PUBLISHED=$published "$src/scripts/publish_run.sh" "$scratch/coder" "a b" 2>&1) || status=$?
[ "$status" -eq 2 ] && grep -q "name 'a b' may only hold" <<<"$out" || fail "publish_run.sh with a bad name: status $status: $out"
status=0
out=$(CODER_PUBLISHED=$published "$src/scripts/publish_run.sh" "$published" x 2>&1) || status=$?
[ "$status" -eq 2 ] && grep -q "has no command.txt: not a run directory" <<<"$out" ||
  fail "publish_run.sh on a directory that is no run: status $status: $out"
[ ! -e "$published/x" ] || fail "publish_run.sh created a copy of a directory that is no run"
echo "ok: publish_run.sh copies a run's logs and prints its figures"

# The replay benchmark empties its directory first: never one that holds
# anything but replay logs.
mkdir -p "$scratch/not_replay"
echo keep > "$scratch/not_replay/notes.txt"
status=0
out=$("$(dirname "$exe")/coder_bench_replay" --dir "$scratch/not_replay" 2>&1) || status=$?
[ "$status" -eq 2 ] && grep -qF "holds notes.txt, which is not a replay log" <<<"$out" ||
  fail "bench_replay on a foreign directory: status $status, output: $out"
[ -s "$scratch/not_replay/notes.txt" ] || fail "bench_replay deleted a file it does not own"
echo "ok: bench_replay leaves a foreign directory alone"

# The benchmarks print their usage for --help and name a bad file or task
# instead of aborting.
bin=$(dirname "$exe")
for bench in coder_bench_sim coder_bench_learner coder_bench_replay; do
  "$bin/$bench" --help | grep -q "^usage: $bench" || fail "$bench --help: no usage"
done
for bad in "coder_bench_sim --task stack:tasks/stack.yaml: cannot open config file" \
           "coder_bench_learner $scratch/no_such.yaml:no_such.yaml: cannot open config file"; do
  status=0
  # shellcheck disable=SC2086  # the options are split on purpose
  out=$("$bin"/${bad%%:*} 2>&1) || status=$?
  [ "$status" -eq 1 ] && grep -qF -- "${bad#*:}" <<<"$out" ||
    fail "${bad%%:*}: status $status, output: $out"
done
echo "ok: the benchmarks print their usage and name bad input"

act=$(dirname "$exe")/coder_policy_act
"$act" --help | grep -q "^usage: coder_policy_act <policy file>" || fail "policy_act --help: no usage"
status=0
out=$("$act" "$scratch/policy.pt" 2>&1) || status=$?
[ "$status" -eq 2 ] && grep -qF "expected 2 arguments, got 1" <<<"$out" ||
  fail "policy_act with one argument: status $status, output: $out"
echo "ok: policy_act names a wrong argument count"

# The queue runner, with a stand-in for coder_experiment that logs its
# arguments and how many runs overlap: --jobs 2 runs two at a time with
# --threads cores/2 (one at a time keeps the config's), skips finished runs
# and a line's comment, keeps a line's own --threads (and leaves it out of
# the run's name).
fake=$scratch/fake_experiment.sh
cat > "$fake" <<'FAKE'
#!/usr/bin/env bash
set -eu
all="$*"
dir=${all##*--run-dir }
echo "$*" >> "$CODER_RUNS/calls.txt"
mkdir "$CODER_RUNS/active.$$"
ls -d "$CODER_RUNS"/active.* | wc -l >> "$CODER_RUNS/overlap.txt"
sleep 0.5
rmdir "$CODER_RUNS/active.$$"
mkdir -p "$dir" && echo "final_successes: 1" > "$dir/summary.yaml"
FAKE
chmod +x "$fake"
queue=$scratch/queue.txt
printf '%s\n' "# a comment" "--task reach --seed 0" "--task reach --seed 1  # second" \
  "--task pull --seed 0 --threads 3" "" "--task drawer --seed 0" > "$queue"
qruns=$scratch/queue_runs
mkdir -p "$qruns/task_drawer_seed_0" && echo "final_successes: 1" > "$qruns/task_drawer_seed_0/summary.yaml"
runner=$src/scripts/run_experiments.sh
out=$(CODER_EXPERIMENT=$fake CODER_RUNS=$qruns "$runner" --jobs 2 "$queue" 2>&1) ||
  fail "queue runner exited non-zero: $out"
grep -qx "skip task_drawer_seed_0 (finished)" <<<"$out" || fail "queue: finished run not skipped: $out"
[ "$(wc -l < "$qruns/calls.txt")" = 3 ] || fail "queue: expected 3 runs, got $(cat "$qruns/calls.txt")"
half=$(( $(nproc) / 2 )); [ "$half" -ge 1 ] || half=1
grep -qx -- "--task reach --seed 1 --threads $half --run-dir $qruns/task_reach_seed_1" "$qruns/calls.txt" ||
  fail "queue: reach seed 1 not run with --threads $half: $(cat "$qruns/calls.txt")"
grep -qx -- "--task pull --seed 0 --threads 3 --run-dir $qruns/task_pull_seed_0" "$qruns/calls.txt" ||
  fail "queue: a line's own --threads not kept: $(cat "$qruns/calls.txt")"
[ "$(sort -n "$qruns/overlap.txt" | tail -1)" = 2 ] || fail "queue: --jobs 2 never ran two at once"
out=$(CODER_EXPERIMENT=$fake CODER_RUNS=$qruns "$runner" "$queue" 2>&1) || fail "queue rerun: $out"
[ "$(grep -c "(finished)" <<<"$out")" = 4 ] || fail "queue rerun did not skip all four: $out"
# One at a time, a run keeps the config's thread count.
rm -r "$qruns/task_reach_seed_0"
CODER_EXPERIMENT=$fake CODER_RUNS=$qruns "$runner" "$queue" > /dev/null 2>&1 || fail "queue --jobs 1 failed"
[ "$(tail -1 "$qruns/calls.txt")" = "--task reach --seed 0 --run-dir $qruns/task_reach_seed_0" ] ||
  fail "queue --jobs 1 changed the thread count: $(tail -1 "$qruns/calls.txt")"
for bad in "--jobs 0 $queue:--jobs '0' is not a whole number" "$scratch/none.txt:no queue file"; do
  status=0
  # shellcheck disable=SC2086  # the options are split on purpose
  out=$(CODER_EXPERIMENT=$fake CODER_RUNS=$qruns "$runner" ${bad%%:*} 2>&1) || status=$?
  [ "$status" -eq 2 ] && grep -qF -- "${bad#*:}" <<<"$out" || fail "runner ${bad%%:*}: status $status: $out"
done
status=0
out=$(CODER_EXPERIMENT=$scratch/no_such_experiment CODER_RUNS=$qruns "$runner" "$queue" 2>&1) || status=$?
[ "$status" -eq 2 ] && grep -qF "no coder_experiment at $scratch/no_such_experiment (build it first)" <<<"$out" ||
  fail "runner without its binary: status $status: $out"
echo "ok: the queue runner runs --jobs at a time, skips finished runs, refuses bad input"
# SIGTERM to the queue runner stops the runs going on (a stand-in that stops
# as coder_experiment does, status 143) and starts no more; a run that fails
# otherwise is reported with its status.
stopper=$scratch/stopping_experiment.sh
cat > "$stopper" <<'FAKE'
#!/usr/bin/env bash
trap 'echo "$*" >> "$CODER_RUNS/stops.txt"; exit 143' TERM
echo "$*" >> "$CODER_RUNS/calls.txt"
case "$*" in *"--seed 9"*) exit 3 ;; esac
for _ in $(seq 1 600); do sleep 0.1; done
FAKE
chmod +x "$stopper"
sruns=$scratch/stopped_queue_runs
mkdir -p "$sruns"
printf '%s\n' "--task reach --seed 0" "--task reach --seed 1" "--task reach --seed 2" > "$queue"
CODER_EXPERIMENT=$stopper CODER_RUNS=$sruns "$runner" --jobs 2 "$queue" > "$sruns/out" 2>&1 &
qpid=$!
for _ in $(seq 1 200); do
  [ "$(wc -l 2>/dev/null < "$sruns/calls.txt" || echo 0)" -lt 2 ] || break
  sleep 0.05
done
sleep 0.2
kill -TERM "$qpid"
status=0
wait "$qpid" || status=$?
out=$(cat "$sruns/out")
[ "$status" -eq 143 ] || fail "queue runner after SIGTERM: status $status: $out"
[ "$(wc -l < "$sruns/stops.txt")" = 2 ] && [ "$(wc -l < "$sruns/calls.txt")" = 2 ] ||
  fail "queue SIGTERM: runs started $(cat "$sruns/calls.txt"), stopped $(cat "$sruns/stops.txt" 2>/dev/null)"
for seed in 0 1; do
  grep -qx "stopped: task_reach_seed_$seed, at a checkpoint (the queue again resumes it)" <<<"$out" ||
    fail "queue SIGTERM: seed $seed not reported stopped: $out"
done
grep -qx "stopped by signal 15; the same command resumes the queue" <<<"$out" ||
  fail "queue SIGTERM: no closing line: $out"
printf '%s\n' "--task reach --seed 9" > "$queue"
out=$(CODER_EXPERIMENT=$stopper CODER_RUNS=$sruns "$runner" "$queue" 2>&1) || fail "queue with a failing run: $out"
grep -qx "FAILED: task_reach_seed_9 (status 3, see $sruns/task_reach_seed_9.log)" <<<"$out" ||
  fail "queue: a failed run not reported with its status: $out"
echo "ok: SIGTERM stops a queue's runs at their checkpoints and starts no more"
# A run gets SIGTERM once however often its runner is told to stop: a second
# one would end coder_experiment at once instead of at its checkpoint. The
# stand-in counts the signals that reach it and stops 1.5 s after the first;
# the runner and the run's own shell get TERM together (as from `pkill -f
# run_experiments.sh`), and the run's shell once more 0.5 s later.
counter=$scratch/counting_experiment.py
cat > "$counter" <<'FAKE'
#!/usr/bin/python3
import os, signal, sys, time
runs = os.environ["CODER_RUNS"]
first = []
def on_term(signum, frame):
    with open(os.path.join(runs, "terms.txt"), "a") as f:
        f.write("TERM\n")
    first.append(time.monotonic())
signal.signal(signal.SIGTERM, on_term)
with open(os.path.join(runs, "parent.txt"), "w") as f:
    f.write("%d\n" % os.getppid())
for _ in range(600):
    time.sleep(0.05)
    if first and time.monotonic() - first[0] > 1.5:
        sys.exit(143)
sys.exit(1)
FAKE
chmod +x "$counter"
cruns=$scratch/counted_queue_runs
mkdir -p "$cruns"
printf '%s\n' "--task reach --seed 0" > "$queue"
CODER_EXPERIMENT=$counter CODER_RUNS=$cruns "$runner" "$queue" > "$cruns/out" 2>&1 &
qpid=$!
for _ in $(seq 1 200); do
  [ -s "$cruns/parent.txt" ] && break
  sleep 0.05
done
sleep 0.2
shell=$(cat "$cruns/parent.txt")
kill -TERM "$qpid" "$shell"
sleep 0.5
kill -TERM "$shell" 2>/dev/null
status=0
wait "$qpid" || status=$?
[ "$status" -eq 143 ] && [ "$(grep -c TERM "$cruns/terms.txt")" = 1 ] ||
  fail "queue told to stop three times: status $status, the run got $(grep -c TERM "$cruns/terms.txt") SIGTERM(s): $(cat "$cruns/out")"
echo "ok: a run gets SIGTERM once however often its queue runner is told to stop"
# --status says where each run of a queue stands and starts nothing.
truns=$scratch/status_runs
mkdir -p "$truns"/task_reach_seed_{0,1,2}_episodes_80 "$truns/task_reach_seed_3"
printf '%s\n' "final_successes: 27" "final_episodes: 30" "wall_time: 5000.7" \
  "best_policy_episode: 70" "best_policy_final_successes: 28" > "$truns/task_reach_seed_0_episodes_80/summary.yaml"
for seed in 1 2; do
  printf 'episode 35\nenv_steps 2250\n' > "$truns/task_reach_seed_${seed}_episodes_80/loop_state.txt"
  printf 'kind,index,success\ntrain,35,0\ntrain,36,1\n' > "$truns/task_reach_seed_${seed}_episodes_80/episodes.csv"
  printf 'after_episode,successes,episodes,rate,final\n20,1,10,0.1,0\n30,6,10,0.6,0\n' \
    > "$truns/task_reach_seed_${seed}_episodes_80/evals.csv"
done
printf '%s\n' "--task reach --seed 0 --episodes 80" "--task reach --seed 1 --episodes 80" \
  "--task reach --seed 2 --episodes 80 --threads 1" "--task reach --seed 3" "--task reach --seed 4" > "$queue"
exec 7> "$truns/task_reach_seed_2_episodes_80.lock"
flock 7
out=$(CODER_EXPERIMENT=$fake CODER_RUNS=$truns "$runner" --status "$queue" 2>&1) || fail "queue --status: $out"
exec 7>&-
[ "$out" = "task_reach_seed_0_episodes_80: done: 27/30 final, best policy (after 70 episodes) 28/30, 5000 s
task_reach_seed_1_episodes_80: stopped, training episode 36 of 80 logged, checkpoint after 35, last evaluation after 30 episodes 6/10
task_reach_seed_2_episodes_80: running, training episode 36 of 80 logged, checkpoint after 35, last evaluation after 30 episodes 6/10
task_reach_seed_3: started, no checkpoint yet
task_reach_seed_4: not started" ] || fail "queue --status: $out"
[ ! -e "$truns/calls.txt" ] || fail "queue --status started a run"
echo "ok: the queue runner's --status says where each run stands"
echo "16 passed, 0 failed"
