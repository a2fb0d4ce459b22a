# coder: one command each to install, build, test and train.
#   make test    install dependencies if needed, build, run every test
#   make train   install if needed, build, train in the simulator (TASK=pickup)
#   make build   install dependencies if needed, build the package
#   make lint    clang-format check + clang-tidy naming checks
#   make format  reformat the sources in place
# Every target is idempotent; with nothing changed each returns in seconds.

SHELL := /bin/bash
# catkin and ROS tools need Debian's python3, not a pyenv shim earlier on PATH.
export PATH := /usr/bin:/bin:$(PATH)
export ROS_HOSTNAME ?= 127.0.0.1
export ROS_MASTER_URI ?= http://127.0.0.1:11311
export CCACHE_DIR ?= $(CURDIR)/.cache/ccache

WS := $(CURDIR)/catkin_ws
JOBS ?= 2
BUILD_TYPE ?= RelWithDebInfo
# Extra CMake arguments, e.g. CATKIN_ARGS=-DTorch_DIR=/opt/libtorch/share/cmake/Torch
CATKIN_ARGS ?=
CATKIN_MAKE := cd $(WS) && catkin_make -j$(JOBS) \
	-DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DPYTHON_EXECUTABLE=/usr/bin/python3 \
	-DCATKIN_ENABLE_TESTING=ON $(CATKIN_ARGS)

.PHONY: deps build test lint format clean train

TASK ?= pickup
TRAIN_ARGS ?=

deps:
	@scripts/install_deps.sh

build: deps
	+$(CATKIN_MAKE)

test: build
	+$(CATKIN_MAKE) tests
	@scripts/run_tests.sh $(WS)/build

# Training in the simulator: the whole ROS graph (xarm_sim, replay_buffer,
# learner, actor). Extra roslaunch arguments: TRAIN_ARGS="rviz:=true demos:=5".
train: build
	+$(CATKIN_MAKE) install >/dev/null
	@set +u; source $(WS)/install/setup.bash; set -u; \
	  roslaunch coder train.launch task:=$(TASK) $(TRAIN_ARGS)

lint: build
	@scripts/lint.sh

format:
	@scripts/lint.sh --fix

clean:
	rm -rf $(WS)/build $(WS)/devel $(WS)/logs $(WS)/install

# Learner throughput: coder's LibTorch agent and the plain PyTorch version of
# the same architecture, side by side; ends with `ratio: X` (SAC updates/s).
.PHONY: bench-learner
bench-learner: build
	@scripts/bench_learner.sh $(WS)

# Simulator throughput, single thread: physics only and with both renders.
.PHONY: bench-sim
bench-sim: build
	@for task in pickup pull; do $(WS)/devel/lib/coder/coder_bench_sim --task $$task; done

# Replay buffer: durable inserts/s, sample latency from a full 100,000 buffer,
# memory per transition (needs about 6 GB of memory and 12 GB of disk).
.PHONY: bench-replay
bench-replay: build
	@$(WS)/devel/lib/coder/coder_bench_replay

# Fuzzes the xArm decoders (command frames, real-time reports, gripper
# Modbus) with libFuzzer + AddressSanitizer for FUZZ_SECONDS (needs clang);
# the corpus grows in .cache/fuzz_corpus, crashes land in .cache/fuzz_crashes.
FUZZ_SECONDS ?= 60
XARM_DECODERS := src/xarm/frame_codec.cpp src/xarm/commands.cpp src/xarm/realtime_report.cpp \
	src/xarm/gripper_modbus.cpp
.PHONY: fuzz
fuzz:
	@mkdir -p .cache/fuzz_corpus .cache/fuzz_crashes
	clang++ -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
		-Iinclude test/fuzz/fuzz_xarm_decoders.cpp $(XARM_DECODERS) -o .cache/fuzz_xarm_decoders
	.cache/fuzz_xarm_decoders -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
		-artifact_prefix=.cache/fuzz_crashes/ .cache/fuzz_corpus
