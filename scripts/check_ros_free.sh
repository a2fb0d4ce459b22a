#!/usr/bin/env bash
# Fails when a ROS-free part of coder includes a ROS header. Only src/ros,
# src/nodes, include/coder/ros and test/ may include ROS.
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
[[ ${1:-} != -* ]] || { echo "check_ros_free.sh: unknown option '$1'" >&2; echo "usage: check_ros_free.sh [source root]" >&2; exit 2; }
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
pattern='^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"](ros/|rosbag/|tf2|tf2_ros/|sensor_msgs/|std_msgs/|std_srvs/|geometry_msgs/|visualization_msgs/|cv_bridge/|image_transport/|coder/[A-Z][A-Za-z]*\.h)'
status=0
for part in core learning replay sim xarm camera teleop; do
  for dir in "$root/src/$part" "$root/include/coder/$part"; do
    [ -d "$dir" ] || continue
    if hits=$(grep -rnE "$pattern" "$dir"); then
      echo "ROS header in the ROS-free part '$part' (only src/ros, src/nodes and test/ may include ROS):"
      echo "$hits"
      status=1
    fi
  done
done
[ $status -eq 0 ] && echo "ros_free_sources: core learning replay sim xarm camera teleop include no ROS headers"
exit $status
