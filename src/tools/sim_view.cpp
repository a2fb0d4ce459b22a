// coder_sim_view: runs one simulated episode and saves what the agent sees.
// Usage: coder_sim_view --task pickup [--seed 0 | --run-seed S --final-scene E]
//                       [--policy expert|random|<policy.pt>]
//                       [--checkpoint <run>/checkpoint.pt [--config config/coder.yaml]]
//                       [--out docs/sim_pickup] [--every 5] [--scale 3] [--trace F.csv]
// Writes <out>.png (a contact sheet: both cameras side by side, every Nth
// step) and <out>.avi (every step), and prints the episode's outcome. A
// policy file (as the learner publishes it) or a training checkpoint acts
// deterministically, as in evaluation episodes (a checkpoint's networks are
// built with the sizes it records, whatever --config says). --trace also writes a CSV
// with a row per step: the action, the TCP and finger aperture, the task's
// goal, every free object's position, the success detector, the reward, and
// (with --checkpoint) q: the critic's min(Q1, Q2) of the step's observation
// and action, to set against the discounted return that followed
// (scripts/critic_check.py). With --checkpoint and --policy expert (or
// random) that policy acts and the checkpoint's critic scores its actions:
// what the critic thinks of the scripted expert's episode in a scene its own
// actor fails. --run-seed S --final-scene E starts from scene E
// (0-based) of the final evaluation of a run trained with --seed S, the
// episode that run's final success rate counted (scripts/trace_final_eval.sh).
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <array>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "coder/core/action.h"
#include "coder/core/coder_config.h"
#include "coder/core/command_line.h"
#include "coder/core/error.h"
#include "coder/learning/policy.h"
#include "coder/learning/sac_agent.h"
#include "coder/learning/torch_runtime.h"
#include "coder/sim/xarm_sim.h"

namespace {

const char* const kUsage =
    "usage: coder_sim_view --task T [--seed S | --run-seed S --final-scene E]\n"
    "                      [--policy expert|random|<policy.pt>]\n"
    "                      [--checkpoint <run>/checkpoint.pt [--config config/coder.yaml]]\n"
    "                      [--out sim_view] [--every 5] [--scale 3] [--root <package dir>]\n"
    "                      [--trace <file.csv>]\n"
    "       coder_sim_view --sim-revision [--task T] [--root <package dir>]\n";

// Per-step state of an episode, for looking at what a policy did in numbers.
class Trace {
 public:
  Trace(const std::string& path, const coder::sim::XarmSim& sim) : out_(path) {
    if (!out_) {
      throw coder::Error("cannot write the trace file '" + path + "'");
    }
    const mjModel* m = sim.mujoco().model();
    for (int b = 1; b < m->nbody; ++b) {
      const int j = m->body_jntadr[b];
      if (j >= 0 && m->jnt_type[j] == mjJNT_FREE) {
        bodies_.push_back(b);
      }
    }
    out_ << "step,action_x,action_y,action_z,action_gripper,tcp_x,tcp_y,tcp_z,aperture,goal_x,"
            "goal_y,goal_z";
    for (int b : bodies_) {
      const char* name = mj_id2name(m, mjOBJ_BODY, b);
      const std::string n = name != nullptr ? name : "body" + std::to_string(b);
      out_ << "," << n << "_x," << n << "_y," << n << "_z";
    }
    out_ << ",success,reward,q\n";
  }

  // The state after `action` (none for the state after reset) and the step's
  // reward; q is left empty where there is no critic (a null `q`).
  void row(const coder::sim::XarmSim& sim, const coder::core::Action* action, bool success,
           float reward = 0.0F, const double* q = nullptr) {
    out_ << sim.stepsTaken();
    if (action != nullptr) {
      for (float value : action->toArray()) {
        out_ << "," << value;
      }
    } else {
      out_ << std::string(coder::core::Action::kSize, ',');
    }
    const coder::sim::ArmReadout arm = sim.arm();
    const std::array<double, 3> goal = sim.goal();
    out_ << "," << arm.tcp[0] << "," << arm.tcp[1] << "," << arm.tcp[2] << "," << arm.aperture
         << "," << goal[0] << "," << goal[1] << "," << goal[2];
    const mjData* d = sim.mujoco().data();
    for (int b : bodies_) {
      const mjtNum* p = d->xpos + coder::sim::xyzOffset(b);
      out_ << "," << p[0] << "," << p[1] << "," << p[2];
    }
    out_ << "," << (success ? 1 : 0) << ",";
    if (action != nullptr) {
      out_ << reward;
    }
    out_ << ",";
    if (q != nullptr) {
      out_ << *q;
    }
    out_ << "\n";
    if (!out_) {
      throw coder::Error("writing the trace file failed");
    }
  }

 private:
  std::ofstream out_;
  std::vector<int> bodies_;
};

// Both cameras of a 6 x S x S observation side by side, BGR, upscaled.
cv::Mat sideBySide(const std::vector<std::uint8_t>& obs, int side, int scale) {
  cv::Mat out(side, 2 * side, CV_8UC3);
  const std::size_t plane = static_cast<std::size_t>(side) * side;
  for (int cam = 0; cam < 2; ++cam) {
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * side + x;
        const std::size_t red = 3 * static_cast<std::size_t>(cam) * plane + i;
        out.at<cv::Vec3b>(y, cam * side + x) =
            cv::Vec3b(obs[red + 2 * plane], obs[red + plane], obs[red]);
      }
    }
  }
  cv::Mat big;
  cv::resize(out, big, cv::Size(), scale, scale, cv::INTER_NEAREST);
  return big;
}

}  // namespace

int main(int argc, char** argv) {
  std::string task = "pickup";
  std::string policy = "expert";
  bool policy_given = false;
  std::string out = "sim_view";
  std::string root = CODER_SOURCE_DIR;
  std::string checkpoint;
  std::string trace_path;
  std::string config_path = std::string(CODER_SOURCE_DIR) + "/config/coder.yaml";
  coder::core::SceneChoice scene;
  std::uint64_t seed = 0;
  int every = 5;
  int scale = 3;
  bool revision_only = false;
  const auto status = coder::core::readCommandLine(
      argc, argv, "coder_sim_view", kUsage,
      [&](coder::core::CommandLine& cl) {
        if (scene.read(cl)) {
          return;  // --seed, --run-seed or --final-scene
        }
        const std::string& key = cl.option();
        if (key == "--task") {
          task = cl.value();
        } else if (key == "--policy") {
          policy = cl.value();
          policy_given = true;
        } else if (key == "--out") {
          out = cl.value();
        } else if (key == "--every") {
          every = static_cast<int>(cl.integerIn(1, 1000));
        } else if (key == "--scale") {
          scale = static_cast<int>(cl.integerIn(1, 16));
        } else if (key == "--root") {
          root = cl.value();
        } else if (key == "--checkpoint") {
          checkpoint = cl.value();
        } else if (key == "--config") {
          config_path = cl.value();
        } else if (key == "--trace") {
          trace_path = cl.value();
        } else if (key == "--sim-revision") {
          revision_only = true;
        } else {
          cl.unknown();
        }
      },
      [&] { seed = scene.resetSeed(0); });
  if (status) {
    return *status;
  }
  if (revision_only) {
    // The revision of the scene this program simulates, as the scene built
    // by the libcoder_sim it runs with records it.
    try {
      const auto sim = coder::sim::XarmSim::fromPackage(root, task, false);
      const int revision = coder::sim::sceneRevisionOf(sim->mujoco().model());
      if (revision > 0) {
        std::printf("simulator revision %d\n", revision);
      } else {
        std::printf("simulator revision 2 or earlier (the scene records none)\n");
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "coder_sim_view: %s\n", e.what());
      return 1;
    }
    return 0;
  }
  const bool scripted = policy == "expert" || policy == "random";
  if (!checkpoint.empty() && policy_given && !scripted) {
    std::fprintf(stderr,
                 "coder_sim_view: --policy '%s' and --checkpoint both name an actor; with "
                 "--checkpoint, --policy may only be expert or random (the checkpoint's critic "
                 "then scores their actions)\n%s",
                 policy.c_str(), kUsage);
    return 2;
  }
  // The checkpoint acts unless a scripted policy was asked for.
  const bool checkpoint_acts = !checkpoint.empty() && !policy_given;
  std::string shown = policy;  // what acts, as the outcome line names it
  try {
    // A trained actor: an exported policy file or a checkpoint's agent.
    std::unique_ptr<coder::learning::Policy> trained_policy;
    std::unique_ptr<coder::learning::SacAgent> agent;
    if (!checkpoint.empty()) {
      // The networks as the checkpoint has them, whatever the config file says.
      coder::core::CoderConfig config = coder::learning::SacAgent::withShapeOf(
          checkpoint, coder::core::CoderConfig::load(config_path));
      config.precision = "fp32";  // acting is fp32 in the learner either way
      coder::learning::TorchRuntime::configure(1);
      agent = std::make_unique<coder::learning::SacAgent>(config);
      agent->load(checkpoint);
      shown = checkpoint_acts ? checkpoint : policy + " (critic " + checkpoint + ")";
    } else if (!scripted) {
      coder::learning::TorchRuntime::configure(1);
      trained_policy =
          std::make_unique<coder::learning::Policy>(coder::learning::Policy::fromFile(policy));
    }
    auto sim = coder::sim::XarmSim::fromPackage(root, task);
    sim->reset(seed);
    const int side = sim->config().image_size;
    std::vector<cv::Mat> frames{sideBySide(sim->observation(), side, scale)};
    std::unique_ptr<Trace> trace;
    if (!trace_path.empty()) {
      trace = std::make_unique<Trace>(trace_path, *sim);
      trace->row(*sim, nullptr, false);
    }
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::uniform_real_distribution<float> u(-1.0F, 1.0F);
    coder::sim::SimStep result;
    bool success = false;
    while (!result.done) {
      coder::core::Action a;
      double q = 0.0;
      if (checkpoint_acts || trained_policy) {
        const std::array<float, 4> act =
            agent ? agent->act(sim->observation(), true) : trained_policy->act(sim->observation());
        a = coder::core::Action{act[0], act[1], act[2], act[3]};
      } else if (policy == "expert") {
        a = sim->expertAction();
      } else {
        a = coder::core::Action{u(rng), u(rng), u(rng), u(rng)};
      }
      if (agent && trace) {
        q = agent->criticValue(sim->observation(), a.toArray());
      }
      result = sim->step(a);
      success = success || result.success;
      if (trace) {
        trace->row(*sim, &a, result.success, result.reward, agent ? &q : nullptr);
      }
      frames.push_back(sideBySide(sim->observation(), side, scale));
    }
    cv::VideoWriter video(out + ".avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                          frames[0].size());
    for (const auto& f : frames) {
      video.write(f);
    }
    std::vector<cv::Mat> picked;
    for (std::size_t i = 0; i < frames.size(); i += static_cast<std::size_t>(every)) {
      picked.push_back(frames[i]);
    }
    if ((frames.size() - 1) % static_cast<std::size_t>(every) != 0) {
      picked.push_back(frames.back());
    }
    const int columns = 4;
    while (picked.size() % columns != 0) {
      picked.push_back(cv::Mat::zeros(frames[0].size(), frames[0].type()));
    }
    std::vector<cv::Mat> rows;
    for (std::size_t r = 0; r < picked.size(); r += columns) {
      cv::Mat row;
      cv::hconcat(std::vector<cv::Mat>(picked.begin() + static_cast<long>(r),
                                       picked.begin() + static_cast<long>(r + columns)),
                  row);
      rows.push_back(row);
    }
    cv::Mat sheet;
    cv::vconcat(rows, sheet);
    cv::imwrite(out + ".png", sheet);
    std::printf("task %s seed %llu policy %s: %s after %d steps (%s.png, %s.avi)\n", task.c_str(),
                static_cast<unsigned long long>(seed), shown.c_str(),
                success ? "success" : "no success", sim->stepsTaken(), out.c_str(), out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coder_sim_view: %s\n", e.what());
    return 1;
  }
  return 0;
}
