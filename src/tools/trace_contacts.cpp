// Replays a traced pickup or move episode's actions open loop in the
// simulator and prints, after every step, where the block is, how fast it
// moves and every contact it has (the other body and the depth): what the
// trace cannot show when a block is struck, squeezed or flies off.
//
// Usage: coder_trace_contacts --task pickup|move --trace F.csv
//                             (--seed S | --run-seed S --final-scene E) [--root <package dir>]
//   --trace F.csv   written by coder_sim_view --trace (scripts/trace_final_eval.sh)
//   --seed S        the episode's reset seed (coder_sim_view's log line says it), or
//   --run-seed S --final-scene E   scene E of run seed S's final evaluation
// The physics is deterministic, so the replay retraces the episode; each step's
// block position is checked against the trace's (to 1 mm: the trace prints 6
// significant digits), and the first step off it ends the replay.
// Exit status: 0 when every step matched, 1 when one did not or the
// simulator refused an action, 2 on bad arguments or an unreadable trace.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "coder/core/command_line.h"
#include "coder/core/error.h"
#include "coder/sim/xarm_sim.h"

namespace {

const char* const kUsage =
    "usage: coder_trace_contacts --task pickup|move --trace F.csv\n"
    "                            (--seed S | --run-seed S --final-scene E) [--root <package "
    "dir>]\n";

struct TraceStep {
  std::string step;
  std::vector<float> action;
  double block[3] = {0, 0, 0};
};

// The trace's steps after step 0 (which has no action). Throws a message
// naming the file and line for a missing column or a field that is no number.
std::vector<TraceStep> readTrace(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw coder::Error("cannot read the trace " + path);
  }
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> column;
  {
    std::stringstream header(line);
    std::size_t i = 0;
    for (std::string name; std::getline(header, name, ',');) {
      column[name] = i++;
    }
  }
  static const char* const kNeeded[] = {"step",           "action_x", "action_y", "action_z",
                                        "action_gripper", "block_x",  "block_y",  "block_z"};
  for (const char* name : kNeeded) {
    if (column.count(name) == 0) {
      throw coder::Error(path + ": no '" + name +
                         "' column (a trace of coder_sim_view --trace; only pickup and "
                         "move traces carry the block)");
    }
  }
  std::size_t width = 0;  // fields a row needs (trailing empty ones, e.g. q, may be cut)
  for (const char* name : kNeeded) {
    width = std::max(width, column[name] + 1);
  }
  std::vector<TraceStep> steps;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) {
      f.push_back(x);
    }
    if (f.size() > column["action_x"] && f[column["action_x"]].empty()) {
      continue;  // step 0: the reset, no action
    }
    if (f.size() < width) {
      throw coder::Error(path + ": line " + std::to_string(number) + " has " +
                         std::to_string(f.size()) + " fields, fewer than the header's");
    }
    const auto number_at = [&](const char* name) {
      try {
        return std::stod(f[column[name]]);
      } catch (const std::exception&) {
        throw coder::Error(path + ": line " + std::to_string(number) + ": " + name + " '" +
                           f[column[name]] + "' is not a number");
      }
    };
    TraceStep s;
    s.step = f[column["step"]];
    for (const char* name : {"action_x", "action_y", "action_z", "action_gripper"}) {
      s.action.push_back(static_cast<float>(number_at(name)));
    }
    s.block[0] = number_at("block_x");
    s.block[1] = number_at("block_y");
    s.block[2] = number_at("block_z");
    steps.push_back(s);
  }
  if (steps.empty()) {
    throw coder::Error(path + ": no step with an action");
  }
  return steps;
}

}  // namespace

int main(int argc, char** argv) {
  std::string task;
  std::string trace_path;
  std::string root = CODER_SOURCE_DIR;
  coder::core::SceneChoice scene;
  std::uint64_t reset_seed = 0;
  const auto status = coder::core::readCommandLine(
      argc, argv, "coder_trace_contacts", kUsage,
      [&](coder::core::CommandLine& cl) {
        if (scene.read(cl)) {
          return;  // --seed, --run-seed or --final-scene
        }
        const std::string& key = cl.option();
        if (key == "--task") {
          task = cl.value();
        } else if (key == "--trace") {
          trace_path = cl.value();
        } else if (key == "--root") {
          root = cl.value();
        } else {
          cl.unknown();
        }
      },
      [&] {
        if (task != "pickup" && task != "move") {
          throw coder::core::UsageError("--task '" + task + "': only pickup and move have a block");
        }
        if (trace_path.empty() || !scene.given()) {
          throw coder::core::UsageError(
              "give --trace and either --seed or --run-seed with --final-scene");
        }
        reset_seed = scene.resetSeed(0);
      });
  if (status) {
    return *status;
  }
  std::vector<TraceStep> steps;
  try {
    steps = readTrace(trace_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coder_trace_contacts: %s\n", e.what());
    return 2;
  }
  try {
    auto sim = coder::sim::XarmSim::fromPackage(root, task, false);
    sim->reset(reset_seed);
    const mjModel* m = sim->mujoco().model();
    const int block = mj_name2id(m, mjOBJ_BODY, "block");
    std::printf("task %s, reset seed %llu, %zu steps of %s\n", task.c_str(),
                static_cast<unsigned long long>(reset_seed), steps.size(), trace_path.c_str());
    for (const TraceStep& s : steps) {
      sim->step(s.action);
      const mjData* d = sim->mujoco().data();
      const double* p = d->xpos + 3 * block;
      const double* v = d->cvel + 6 * block + 3;  // linear part, world axes
      std::printf("step %s: block %.4f %.4f %.4f, speed %.2f m/s\n", s.step.c_str(), p[0], p[1],
                  p[2], std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
      for (int c = 0; c < d->ncon; ++c) {
        const mjContact& k = d->contact[c];
        const int b1 = m->geom_bodyid[k.geom1];
        const int b2 = m->geom_bodyid[k.geom2];
        if (b1 != block && b2 != block) {
          continue;
        }
        const int other = b1 == block ? k.geom2 : k.geom1;
        const char* geom = mj_id2name(m, mjOBJ_GEOM, other);
        const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[other]);
        std::printf("  contact: %s (geom %s), depth %.1f mm\n", body ? body : "world",
                    geom ? geom : "unnamed", -1000.0 * k.dist);
      }
      const double off = std::sqrt(std::pow(p[0] - s.block[0], 2) + std::pow(p[1] - s.block[1], 2) +
                                   std::pow(p[2] - s.block[2], 2));
      if (off > 1e-3) {
        std::printf(
            "step %s: the block is %.1f mm from the trace's (%.4f %.4f %.4f): not the traced "
            "episode (another seed, simulator revision or configuration?)\n",
            s.step.c_str(), off * 1000.0, s.block[0], s.block[1], s.block[2]);
        return 1;
      }
    }
    std::printf("every step matched the trace\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coder_trace_contacts: %s\n", e.what());
    return 1;
  }
  return 0;
}
