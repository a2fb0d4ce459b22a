#!/usr/bin/env bash
# Runs every registered test (gtest units, rostest integration tests with their
# own master on 127.0.0.1, source checks) with ctest and exits non-zero when any
# test fails or crashes. Usage: scripts/run_tests.sh <catkin build dir>
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
[[ ${1:-} != -* ]] || { echo "run_tests.sh: unknown option '$1'" >&2; echo "usage: run_tests.sh <catkin build dir> [ctest options]" >&2; exit 2; }
build=${1:?usage: run_tests.sh <catkin build dir>}
export PATH=/usr/bin:/bin:$PATH
export ROS_HOSTNAME=127.0.0.1 ROS_IP=127.0.0.1
export ROS_MASTER_URI=${ROS_MASTER_URI:-http://127.0.0.1:11311}
export ROS_LOG_DIR=$build/ros_log
export ROS_HOME=$build/ros_home
# Stale results from a previous run must not mask this one.
rm -rf "$build/test_results"
# The rostests' run directories (replay logs, checkpoints: a few hundred MB
# a run), their devices (FIFOs, a video) and the gtest units' files
# (testing::TempDir(), which reads TEST_TMPDIR) go to a scratch directory of
# this run, removed when every test passed and kept for a look when one did
# not.
CODER_TEST_TMP=$(mktemp -d "${TMPDIR:-/tmp}/coder_tests.XXXXXX")
export CODER_TEST_TMP TEST_TMPDIR=$CODER_TEST_TMP
cd "$build"
status=0
ctest --output-on-failure --timeout 900 "$@" -j"${CTEST_JOBS:-2}" || status=$?
if [ "$status" -eq 0 ]; then
  rm -rf "$CODER_TEST_TMP"
else
  echo "run_tests.sh: the tests' run directories and scratch files are kept in $CODER_TEST_TMP" >&2
fi
exit "$status"
