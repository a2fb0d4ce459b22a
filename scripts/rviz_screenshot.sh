#!/usr/bin/env bash
# Renders rviz/coder.rviz under Xvfb while the simulated arm runs the scripted
# expert (collect_demos.launch) and saves the screen as a PNG, to check that
# the layout shows the robot, both cameras, the workspace box, the task
# target and the last episode's result.
# Usage: scripts/rviz_screenshot.sh [out.png] [task]
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
[[ ${1:-} != -* ]] || { echo "rviz_screenshot.sh: unknown option '$1'" >&2; echo "usage: rviz_screenshot.sh [out.png] [task]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/docs/rviz.png}
task=${2:-pickup}
export PATH=/usr/bin:$PATH ROS_HOSTNAME=127.0.0.1 ROS_MASTER_URI=http://127.0.0.1:11411
set +u
# shellcheck disable=SC1091
source "$root/catkin_ws/devel/setup.bash"
set -u
run_dir=$(mktemp -d /tmp/coder_rviz_XXXXXX)
display=:97
Xvfb $display -screen 0 1280x800x24 >/dev/null 2>&1 &
xvfb=$!
cleanup() {
  kill "${rviz:-}" "${launch:-}" "$xvfb" 2>/dev/null || true
  wait 2>/dev/null || true
  [ -n "${RVIZ_KEEP:-}" ] && echo "logs in $run_dir" || rm -rf "$run_dir"
}
trap cleanup EXIT
export DISPLAY=$display
roslaunch -p 11411 "$root/launch/collect_demos.launch" task:="$task" demos:=3 run_dir:="$run_dir" \
  >"$run_dir/launch.log" 2>&1 &
launch=$!
sleep 8
rviz -d "$root/rviz/coder.rviz" >"$run_dir/rviz.log" 2>&1 &
rviz=$!
# Long enough for one demonstration episode to end (its result is shown) and
# the next to be under way.
sleep "${RVIZ_WAIT:-30}"
xwd -root -display $display -silent >"$run_dir/screen.xwd"
/usr/bin/python3 "$root/scripts/xwd_to_png.py" "$run_dir/screen.xwd" "$out"
echo "wrote $out"
