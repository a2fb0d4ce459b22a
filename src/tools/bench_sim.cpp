// coder_bench_sim: simulated steps per second on one thread, physics only and
// with both 100x100 camera renders, under the scripted expert (so contacts
// happen as in real episodes). Prints `physics only: N steps/s` and
// `with 2 renders: N steps/s`, and where the time of a rendered step goes.
// Usage: coder_bench_sim [--task pickup] [--steps 2000] [--shadows]
// (--shadows: shadow maps on, as `shadows: true` in config/sim.yaml)
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "coder/sim/xarm_sim.h"

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string task = "pickup";
  int steps = 2000;
  bool shadows = false;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "--shadows") {
      shadows = true;
    } else if (key == "--task" && i + 1 < argc) {
      task = argv[++i];
    } else if (key == "--steps" && i + 1 < argc) {
      steps = std::stoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: coder_bench_sim [--task T] [--steps N] [--shadows]\n");
      return 2;
    }
  }
  const std::string root = CODER_SOURCE_DIR;
  coder::sim::SimConfig config = coder::sim::SimConfig::load(root + "/config/sim.yaml");
  config.shadows = shadows;
  auto sim = std::make_unique<coder::sim::XarmSim>(
      config, task, coder::sim::TaskConfig::load(root + "/config/tasks/" + task + ".yaml"), root,
      true);
  std::printf("shadows %s\n", shadows ? "on" : "off");
  double physics = 0.0;
  double render = 0.0;
  double expert = 0.0;
  double resets = 0.0;
  std::uint64_t seed = 0;
  for (int pass = 0; pass < 2; ++pass) {
    sim->reset(seed++);
    const auto start = Clock::now();
    for (int i = 0; i < steps; ++i) {
      auto t = Clock::now();
      const coder::core::Action a = sim->expertAction();
      expert += pass == 1 ? since(t) : 0.0;
      t = Clock::now();
      const coder::sim::SimStep s = sim->step(a);
      physics += pass == 1 ? since(t) : 0.0;
      if (pass == 1) {
        t = Clock::now();
        sim->observation();
        render += since(t);
      }
      if (s.done) {
        t = Clock::now();
        sim->reset(seed++);
        resets += pass == 1 ? since(t) : 0.0;
      }
    }
    const double total = since(start);
    std::printf("%s: %.0f steps/s (%s, %d steps)\n", pass == 0 ? "physics only" : "with 2 renders",
                steps / total, task.c_str(), steps);
  }
  std::printf(
      "rendered step: physics %.3f ms (%d substeps), 2 renders + readback %.3f ms, "
      "expert %.3f ms, resets %.3f ms per step\n",
      1e3 * physics / steps, sim->config().substeps, 1e3 * render / steps, 1e3 * expert / steps,
      1e3 * resets / steps);
  return 0;
}
