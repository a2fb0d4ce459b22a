// coder_bench_sim: simulated steps per second on one thread, physics only and
// with both 100x100 camera renders, under the scripted expert (so contacts
// happen as in real episodes). Prints `physics only: N steps/s` and
// `with 2 renders: N steps/s`, and where the time of a rendered step goes.
// Usage: coder_bench_sim [--task pickup] [--steps 2000] [--repeat 3] [--shadows]
// (--shadows: shadow maps on, as `shadows: true` in config/sim.yaml). Each
// figure is the best of --repeat passes, every pass is listed: on a shared
// machine other tenants only ever add time, so the best pass is the closest
// to what the code costs.
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "coder/core/command_line.h"
#include "coder/sim/xarm_sim.h"

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Pass {
  double total = 0.0;  // [s] wall time of the pass
  double physics = 0.0;
  double render = 0.0;
  double expert = 0.0;
  double resets = 0.0;
};

// `steps` expert-driven steps from seed `*seed` on, rendering after each one
// when `render` is set.
Pass runPass(coder::sim::XarmSim* sim, int steps, bool render, std::uint64_t* seed) {
  Pass p;
  sim->reset((*seed)++);
  const auto start = Clock::now();
  for (int i = 0; i < steps; ++i) {
    auto t = Clock::now();
    const coder::core::Action a = sim->expertAction();
    p.expert += since(t);
    t = Clock::now();
    const coder::sim::SimStep s = sim->step(a);
    p.physics += since(t);
    if (render) {
      t = Clock::now();
      sim->observation();
      p.render += since(t);
    }
    if (s.done) {
      t = Clock::now();
      sim->reset((*seed)++);
      p.resets += since(t);
    }
  }
  p.total = since(start);
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  std::string task = "pickup";
  int steps = 2000;
  int repeat = 3;
  bool shadows = false;
  const auto status = coder::core::readCommandLine(
      argc, argv, "coder_bench_sim",
      "usage: coder_bench_sim [--task T] [--steps N] [--repeat R] [--shadows]\n",
      [&](coder::core::CommandLine& cl) {
        if (cl.option() == "--shadows") {
          shadows = true;
        } else if (cl.option() == "--task") {
          task = cl.value();
        } else if (cl.option() == "--steps") {
          steps = static_cast<int>(cl.integerIn(1, 10000000));
        } else if (cl.option() == "--repeat") {
          repeat = static_cast<int>(cl.integerIn(1, 1000));
        } else {
          cl.unknown();
        }
      });
  if (status) {
    return *status;
  }
  try {
    const std::string root = CODER_SOURCE_DIR;
    coder::sim::SimConfig config = coder::sim::SimConfig::load(root + "/config/sim.yaml");
    config.shadows = shadows;
    auto sim = std::make_unique<coder::sim::XarmSim>(
        config, task, coder::sim::TaskConfig::load(root + "/config/tasks/" + task + ".yaml"), root,
        true);
    std::printf("shadows %s, %s, %d steps a pass, best of %d passes\n", shadows ? "on" : "off",
                task.c_str(), steps, repeat);
    std::uint64_t seed = 0;
    Pass best[2];
    for (int r = 0; r < repeat; ++r) {
      for (int rendered = 0; rendered < 2; ++rendered) {
        const Pass p = runPass(sim.get(), steps, rendered == 1, &seed);
        std::printf("  pass %d %s: %.0f steps/s\n", r + 1,
                    rendered ? "with 2 renders" : "physics only", steps / p.total);
        if (r == 0 || p.total < best[rendered].total) {
          best[rendered] = p;
        }
      }
    }
    std::printf("physics only: %.0f steps/s\n", steps / best[0].total);
    std::printf("with 2 renders: %.0f steps/s\n", steps / best[1].total);
    const Pass& b = best[1];
    std::printf(
        "rendered step: physics %.3f ms (%d substeps), 2 renders + readback %.3f ms, "
        "expert %.3f ms, resets %.3f ms per step\n",
        1e3 * b.physics / steps, sim->config().substeps, 1e3 * b.render / steps,
        1e3 * b.expert / steps, 1e3 * b.resets / steps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coder_bench_sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
