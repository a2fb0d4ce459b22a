#!/usr/bin/env bash
# Installs every Debian package coder needs to build, test and run.
#
# Idempotent: packages already present are skipped, and when nothing is missing
# the script returns in well under a second without touching apt. Needs root
# (or sudo) and Debian 12's archive; nothing else is downloaded.
set -euo pipefail
case ${1:-} in -h | --help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac
[ $# -eq 0 ] || { echo "install_deps.sh: takes no arguments, got '$1'" >&2; echo "usage: install_deps.sh" >&2; exit 2; }

packages=(
  # Build tools and ROS 1 (catkin lives in /usr on Debian).
  build-essential cmake ccache pkg-config catkin python3-catkin-pkg
  ros-core-dev rosbash python3-rostest ros-std-srvs libstd-srvs-dev
  libtf2-ros-dev libcv-bridge-dev libimage-transport-dev
  ros-robot-state-publisher librobot-state-publisher-dev rviz
  # Learning: LibTorch (CPU), the OpenMP OpenBLAS that keeps 2 cores busy
  # without oversubscription, and PyTorch for the side-by-side benchmark.
  libtorch-dev libopenblas0-openmp python3-torch python3-numpy
  # Simulation and headless rendering (EGL surfaceless on Mesa, OSMesa fallback).
  libmujoco-dev libqhull-dev libegl-dev libegl-mesa0 libgl-dev libosmesa6-dev
  libgles-dev mesa-utils-bin
  # Everything else.
  libopencv-dev libeigen3-dev libyaml-cpp-dev liburdfdom-dev libgtest-dev
  libgmock-dev python3-matplotlib python3-yaml
  # Style tooling and the rviz screenshot check.
  clang-format clang-tidy xvfb x11-apps
)

installed=$(dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' "${packages[@]}" 2>/dev/null |
  awk '$2 == "ii" { print $1 }' || true)
missing=()
for p in "${packages[@]}"; do
  grep -qx "$p" <<<"$installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi

echo "install_deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"

# LibTorch must use the OpenMP OpenBLAS; the pthread variant oversubscribes.
arch_triplet=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)
openmp_blas=/usr/lib/${arch_triplet}/openblas-openmp/libblas.so.3
if [ -e "$openmp_blas" ]; then
  "${sudo_cmd[@]}" update-alternatives --set "libblas.so.3-${arch_triplet}" "$openmp_blas" || true
  "${sudo_cmd[@]}" update-alternatives --set "liblapack.so.3-${arch_triplet}" \
    "/usr/lib/${arch_triplet}/openblas-openmp/liblapack.so.3" || true
fi
echo "install_deps: done"
