// coder_bench_learner: throughput of the learning core at the method's sizes
// (2 cameras, 100 px images cropped to 84, batch 128). Prints one figure per
// line; no assertion on time. Act latency is measured twice: the agent's
// act() on the learner's threads, and an exported Policy on one thread, as
// the actor node runs it.
// Usage: coder_bench_learner [config.yaml] [--precision fp32|bf16]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include "coder/core/coder_config.h"
#include "coder/core/command_line.h"
#include "coder/learning/policy.h"
#include "coder/learning/sac_agent.h"
#include "coder/learning/torch_runtime.h"

namespace {

using coder::core::Batch;

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

Batch randomBatch(const coder::core::CoderConfig& c, int n, std::mt19937* rng) {
  Batch b;
  b.size = n;
  b.channels = 3 * c.observation.cameras;
  b.height = b.width = c.observation.image_size;
  std::uniform_int_distribution<int> pixel(0, 255);
  std::uniform_real_distribution<float> u(-1.0F, 1.0F);
  b.obs.resize(static_cast<std::size_t>(n) * b.imageBytes());
  b.next_obs.resize(b.obs.size());
  for (auto& p : b.obs) {
    p = static_cast<std::uint8_t>(pixel(*rng));
  }
  for (auto& p : b.next_obs) {
    p = static_cast<std::uint8_t>(pixel(*rng));
  }
  for (int i = 0; i < n; ++i) {
    b.actions.insert(b.actions.end(), {u(*rng), u(*rng), u(*rng), u(*rng)});
    b.rewards.push_back(i % 7 == 0 ? 1.0F : 0.0F);
    b.terminals.push_back(0);
  }
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  std::string precision;
  const auto status = coder::core::readCommandLine(
      argc, argv, "coder_bench_learner",
      "usage: coder_bench_learner [config.yaml] [--precision fp32|bf16|auto]\n",
      [&](coder::core::CommandLine& cl) {
        if (cl.option() == "--precision") {
          precision = cl.checkedValue(coder::core::CoderConfig::precisionError);
        } else if (!cl.option().empty() && cl.option()[0] != '-') {
          if (!path.empty()) {
            throw coder::core::UsageError("a second config file " + cl.option() + " (after " +
                                          path + ")");
          }
          path = cl.option();
        } else {
          cl.unknown();
        }
      });
  if (status) {
    return *status;
  }
  try {
    coder::core::CoderConfig config =
        path.empty() ? coder::core::CoderConfig() : coder::core::CoderConfig::load(path);
    if (!precision.empty()) {
      config.precision = precision;
    }
    config.precision =
        coder::learning::TorchRuntime::resolvePrecision(config.precision, config.device);
    std::printf("precision %s\n", config.precision.c_str());
    coder::learning::TorchRuntime::configure(config.threads);
    std::printf("%s, %d threads\n", coder::learning::TorchRuntime::describe().c_str(),
                coder::learning::TorchRuntime::threads());
    coder::learning::SacAgent agent(config);
    std::mt19937 rng(1);
    const auto batch = randomBatch(config, config.sac.batch_size, &rng);

    // Contrastive iterations first: the method runs them before any SAC update.
    const int warmup = 2;
    const int pretrain_iters = 10;
    for (int i = 0; i < warmup; ++i) {
      agent.pretrainStep(batch);
    }
    auto t0 = Clock::now();
    for (int i = 0; i < pretrain_iters; ++i) {
      agent.pretrainStep(batch);
    }
    const double pretrain_rate = pretrain_iters / seconds(t0, Clock::now());
    agent.finishPretraining();

    // An even count so actor and target steps weigh as in training.
    const int updates = 20;
    for (int i = 0; i < warmup; ++i) {
      agent.update(batch);
    }
    std::vector<double> update_times;
    for (int i = 0; i < updates; ++i) {
      const auto s = Clock::now();
      agent.update(batch);
      update_times.push_back(seconds(s, Clock::now()));
    }
    double total = 0;
    for (double t : update_times) {
      total += t;
    }
    std::sort(update_times.begin(), update_times.end());

    std::vector<std::uint8_t> obs(batch.obs.begin(),
                                  batch.obs.begin() + static_cast<long>(batch.imageBytes()));
    std::vector<double> act_times;
    for (int i = 0; i < 20; ++i) {
      agent.act(obs, true);
    }
    for (int i = 0; i < 500; ++i) {
      const auto s = Clock::now();
      agent.act(obs, i % 2 == 0);
      act_times.push_back(seconds(s, Clock::now()) * 1e3);
    }
    std::sort(act_times.begin(), act_times.end());

    // The actor node acts through an exported Policy on one thread.
    coder::learning::Policy policy =
        coder::learning::Policy::fromBytes(agent.exportPolicy(1), "the benchmark's agent");
    coder::learning::TorchRuntime::configure(1);
    std::vector<double> policy_times;
    for (int i = 0; i < 20; ++i) {
      policy.act(obs);
    }
    for (int i = 0; i < 500; ++i) {
      const auto s = Clock::now();
      policy.act(obs, i % 2 == 0);
      policy_times.push_back(seconds(s, Clock::now()) * 1e3);
    }
    std::sort(policy_times.begin(), policy_times.end());

    std::printf("sac update (batch %d, %dx%dx%d): median %.1f ms, best %.1f ms\n",
                config.sac.batch_size, 3 * config.observation.cameras, config.observation.crop_size,
                config.observation.crop_size, 1e3 * update_times[update_times.size() / 2],
                1e3 * update_times.front());
    std::printf("sac updates/s: %.2f\n", updates / total);
    std::printf("contrastive iterations/s: %.2f (%d iterations: %.0f s)\n", pretrain_rate,
                config.pretrain.iterations, config.pretrain.iterations / pretrain_rate);
    std::printf("act latency: p50 %.2f ms, p99 %.2f ms\n", act_times[act_times.size() / 2],
                act_times[act_times.size() * 99 / 100]);
    std::printf("policy act latency, 1 thread (the actor node, %s): p50 %.2f ms, p99 %.2f ms\n",
                policy.precision().c_str(), policy_times[policy_times.size() / 2],
                policy_times[policy_times.size() * 99 / 100]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coder_bench_learner: %s\n", e.what());
    return 1;
  }
  return 0;
}
