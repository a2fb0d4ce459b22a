#include <gtest/gtest.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

#include "coder/core/atomic_file.h"
#include "coder/core/error.h"
#include "coder/learning/policy.h"
#include "coder/learning/sac_agent.h"
#include "coder/learning/torch_runtime.h"
#include "tiny_task.h"

namespace coder {
namespace learning {
namespace {

using testing::DotBandit;
using testing::dotFrame;
using testing::tinyConfig;

class SacAgentTest : public ::testing::Test {
 protected:
  // One thread: ctest runs two test binaries at once on two cores.
  void SetUp() override { TorchRuntime::configure(1); }
  std::string tempPath(const std::string& name) { return ::testing::TempDir() + "/coder_" + name; }
};

// The farthest any coordinate of the deterministic action lands from
// `taught`, over 10 frames of the task (dot to the right and left in turn).
float farthestFrom(const SacAgent::ActionArray& taught, SacAgent& agent, DotBandit& task) {
  float worst = 0.0F;
  for (int i = 0; i < 10; ++i) {
    const auto a = agent.act(task.frame(i % 2 == 0), true);
    for (int d = 0; d < 4; ++d) {
      worst = std::max(worst, std::abs(a[d] - taught[d]));
    }
  }
  return worst;
}

// Which half of each batch of halfPaidRun is flagged as demonstrations.
enum class DemoHalf { kNone, kPaid, kUnpaid };

// 300 updates of an agent of config `c` on batches whose even half takes
// `taught` and is paid 1 and whose odd half takes the opposite action and
// is paid 0, `demos` flagging one half as demonstrations (kNone leaves
// batch.is_demo empty). Returns how far the deterministic action lands
// from `taught` (farthestFrom); *share is the cloning term's share at the
// last actor step.
float halfPaidRun(const core::CoderConfig& c, const SacAgent::ActionArray& taught, DemoHalf demos,
                  double* share) {
  SacAgent agent(c);
  DotBandit task(32, 9);
  for (int i = 0; i < 300; ++i) {
    Batch b = task.batch(32);
    if (demos != DemoHalf::kNone) {
      b.is_demo.assign(static_cast<std::size_t>(b.size), 0);
    }
    for (int k = 0; k < b.size; ++k) {
      const bool paid = k % 2 == 0;
      const float sign = paid ? 1.0F : -1.0F;
      for (int d = 0; d < 4; ++d) {
        b.actions[4 * k + d] = sign * taught[d];
      }
      b.rewards[k] = paid ? 1.0F : 0.0F;
      if (demos != DemoHalf::kNone) {
        b.is_demo[static_cast<std::size_t>(k)] = paid == (demos == DemoHalf::kPaid) ? 1 : 0;
      }
    }
    const core::Metrics m = agent.update(b);
    if (i % 2 == 0) {  // actor steps
      *share = core::metric(m, "actor_bc_share");
    }
  }
  return farthestFrom(taught, agent, task);
}

// The learning tests run in both precisions: bf16 convolutions must learn too.
class SacAgentPrecisionTest : public SacAgentTest,
                              public ::testing::WithParamInterface<std::string> {
 protected:
  core::CoderConfig config(int seed) const {
    core::CoderConfig c = tinyConfig(seed);
    c.precision = GetParam();
    return c;
  }
};

INSTANTIATE_TEST_SUITE_P(Precisions, SacAgentPrecisionTest, ::testing::Values("fp32", "bf16"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

TEST_F(SacAgentTest, RefusesAConfigWithAnUnknownPrecisionOrDevice) {
  core::CoderConfig c = tinyConfig(1);
  c.precision = "fp16";
  try {
    SacAgent agent(c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'fp16' is not one of fp32, bf16"), std::string::npos)
        << e.what();
  }
  c = tinyConfig(1);
  c.device = "tpu";
  EXPECT_THROW(SacAgent{c}, ConfigError);
  c.device = "cuda";
  c.precision = "bf16";
  try {
    SacAgent agent(c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bf16 is implemented for device cpu only"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(SacAgentTest, AutoPrecisionIsBf16OnlyOnACpuWithNativeBf16) {
  core::CoderConfig c = tinyConfig(3);
  c.precision = "auto";
  SacAgent agent(c);
  EXPECT_EQ(agent.config().precision, TorchRuntime::nativeBf16() ? "bf16" : "fp32");
  Policy policy = Policy::fromBytes(agent.exportPolicy(1), "the auto agent's policy");
  EXPECT_EQ(policy.precision(), agent.config().precision);
  EXPECT_EQ(TorchRuntime::resolvePrecision("auto", "cuda"), "fp32");
  EXPECT_EQ(TorchRuntime::resolvePrecision("fp32", "cpu"), "fp32");
  EXPECT_EQ(TorchRuntime::resolvePrecision("bf16", "cpu"), "bf16");
}

TEST_F(SacAgentTest, Bf16ChangesTheArithmeticButNotTheLoss) {
  core::CoderConfig c = tinyConfig(6);
  SacAgent fp32(c);
  c.precision = "bf16";
  SacAgent bf16(c);
  DotBandit task(32, 6);
  const Batch batch = task.batch(32);
  // Same seed, same weights, same batch: the first losses differ only by rounding.
  const double a = fp32.update(batch).at("critic_loss");
  const double b = bf16.update(batch).at("critic_loss");
  EXPECT_NE(a, b) << "bf16 made no difference: is autocast engaged?";
  EXPECT_NEAR(a, b, 0.05 * std::abs(a) + 1e-3);
}

TEST_P(SacAgentPrecisionTest, LearnsTheRewardedActionOnAPixelBandit) {
  SacAgent agent(config(1));
  DotBandit task(32, 5);
  const auto left = task.frame(false);
  const auto right = task.frame(true);
  const SacAgent::ActionArray go_left{-0.8F, 0, 0, 0};
  const SacAgent::ActionArray go_right{0.8F, 0, 0, 0};
  for (int i = 0; i < 400; ++i) {
    agent.update(task.batch(32));
  }
  // The critic ranks the rewarded action above the other in both states...
  EXPECT_GT(agent.criticValue(right, go_right), agent.criticValue(right, go_left) + 0.3);
  EXPECT_GT(agent.criticValue(left, go_left), agent.criticValue(left, go_right) + 0.3);
  // ...and the deterministic policy points at the dot.
  int correct = 0;
  for (int i = 0; i < 20; ++i) {
    const bool r = i % 2 == 0;
    correct += (agent.act(task.frame(r), true)[0] > 0.0F) == r ? 1 : 0;
  }
  EXPECT_GE(correct, 19);

  // The exported policy acts in the learner's precision (bf16 only where it
  // is native): exactly like the agent in fp32, within bf16 rounding of it in
  // bf16, pointing the same way.
  Policy policy = Policy::fromBytes(agent.exportPolicy(1), "the bandit's policy");
  EXPECT_EQ(policy.precision(), TorchRuntime::nativeBf16() ? GetParam() : "fp32");
  for (int i = 0; i < 20; ++i) {
    const auto obs = task.frame(i % 2 == 0);
    const auto expected = agent.act(obs, true);
    const auto got = policy.act(obs);
    if (policy.precision() == "fp32") {
      EXPECT_EQ(got, expected);
    }
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(got[k], expected[k], 0.02) << "action " << k << ", frame " << i;
    }
    EXPECT_EQ(got[0] > 0.0F, expected[0] > 0.0F);
  }
}

TEST_P(SacAgentPrecisionTest, ContrastivePretrainingLearnsToMatchCropsOfTheSameFrame) {
  SacAgent agent(config(2));
  // 64 distinct frames: dot position and colour vary.
  std::vector<std::vector<std::uint8_t>> frames;
  for (int i = 0; i < 64; ++i) {
    frames.push_back(dotFrame(32, 2 + (i * 5) % 22, 2 + (i * 11) % 22, i % 3));
  }
  std::mt19937 rng(4);
  auto batch = [&] {
    Batch b;
    b.size = 32;
    b.channels = 6;
    b.height = b.width = 32;
    std::vector<int> idx(frames.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::shuffle(idx.begin(), idx.end(), rng);
    for (int i = 0; i < b.size; ++i) {
      b.obs.insert(b.obs.end(), frames[idx[i]].begin(), frames[idx[i]].end());
    }
    return b;
  };
  double first_loss = 0;
  double last_loss = 0;
  double last_accuracy = 0;
  const int iterations = 250;
  for (int i = 0; i < iterations; ++i) {
    const Metrics m = agent.pretrainStep(batch());
    if (i == 0) {
      first_loss = m.at("contrastive_loss");
    }
    if (i >= iterations - 20) {  // average of the last 20
      last_loss += m.at("contrastive_loss") / 20.0;
      last_accuracy += m.at("contrastive_accuracy") / 20.0;
    }
  }
  EXPECT_LT(last_loss, 0.5 * first_loss) << "first " << first_loss << ", last " << last_loss;
  EXPECT_GT(last_accuracy, 0.5) << "chance is 1/32";
  EXPECT_EQ(agent.pretrainIterations(), iterations);
  agent.finishPretraining();
  EXPECT_TRUE(agent.pretrained());
  EXPECT_THROW(agent.pretrainStep(batch()), Error);
}

// Every tensor of module `name` in a checkpoint, by dotted parameter name.
std::map<std::string, torch::Tensor> moduleTensors(const std::string& path,
                                                   const std::string& name) {
  torch::serialize::InputArchive checkpoint;
  checkpoint.load_from(path);
  torch::serialize::InputArchive module;
  checkpoint.read(name, module);
  std::map<std::string, torch::Tensor> out;
  std::function<void(torch::serialize::InputArchive&, const std::string&)> walk =
      [&](torch::serialize::InputArchive& a, const std::string& prefix) {
        for (const std::string& key : a.keys()) {
          torch::Tensor t;
          torch::serialize::InputArchive child;
          if (a.try_read(key, t)) {
            out[prefix + key] = t;
          } else if (a.try_read(key, child)) {
            walk(child, prefix + key + ".");
          }
        }
      };
  walk(module, "");
  return out;
}

TEST_F(SacAgentTest, KeyEncoderMovesOnlyByItsMovingAverage) {
  const core::CoderConfig c = tinyConfig(7);
  SacAgent agent(c);
  Batch frames;
  frames.size = 16;
  frames.channels = 6;
  frames.height = frames.width = 32;
  for (int i = 0; i < frames.size; ++i) {
    const auto f = dotFrame(32, 2 + i, 20 - i, i % 3);
    frames.obs.insert(frames.obs.end(), f.begin(), f.end());
  }
  const std::string before = tempPath("ema_before.pt");
  const std::string after = tempPath("ema_after.pt");
  agent.save(before);
  agent.pretrainStep(frames);
  agent.save(after);
  const double tau = c.pretrain.key_tau;
  for (const auto& pair :
       {std::make_pair("trunk", "target_trunk"), std::make_pair("critic_proj", "target_proj")}) {
    const auto online0 = moduleTensors(before, pair.first);
    const auto online1 = moduleTensors(after, pair.first);
    const auto key0 = moduleTensors(before, pair.second);
    const auto key1 = moduleTensors(after, pair.second);
    ASSERT_FALSE(online1.empty());
    ASSERT_EQ(key1.size(), online1.size());
    bool online_moved = false;
    for (const auto& entry : online1) {
      const std::string& n = entry.first;
      online_moved = online_moved || !torch::equal(entry.second, online0.at(n));
      // No gradient step: exactly (1 - tau) key + tau online, nothing else.
      const torch::Tensor expected = (1.0 - tau) * key0.at(n) + tau * entry.second;
      EXPECT_TRUE(torch::allclose(key1.at(n), expected, 1e-5, 1e-6)) << pair.second << "." << n;
    }
    EXPECT_TRUE(online_moved) << pair.first << " did not learn";
  }
  std::remove(before.c_str());
  std::remove(after.c_str());
}

TEST_P(SacAgentPrecisionTest, BehaviourCloningFitsTheDemoActions) {
  SacAgent agent(config(3));
  DotBandit task(32, 9);
  Batch demos;
  demos.size = 32;
  demos.channels = 6;
  demos.height = demos.width = 32;
  for (int i = 0; i < demos.size; ++i) {
    const bool right = i % 2 == 0;
    const auto f = task.frame(right);
    demos.obs.insert(demos.obs.end(), f.begin(), f.end());
    demos.actions.insert(demos.actions.end(),
                         {right ? 0.7F : -0.7F, 0.2F, right ? -0.5F : 0.5F, right ? 1.0F : -1.0F});
  }
  double loss = 0;
  for (int i = 0; i < 300; ++i) {
    loss = agent.behaviourCloningStep(demos).at("bc_loss");
  }
  EXPECT_LT(loss, 0.01);
  const auto a = agent.act(task.frame(true), true);
  EXPECT_NEAR(a[0], 0.7F, 0.15F);
  EXPECT_NEAR(a[2], -0.5F, 0.15F);
}

TEST_F(SacAgentTest, CheckpointRoundTripReproducesOutputsBitForBit) {
  DotBandit task(32, 11);
  SacAgent a(tinyConfig(4));
  for (int i = 0; i < 5; ++i) {
    a.update(task.batch(16));
  }
  const std::string path = tempPath("checkpoint.pt");
  a.save(path);
  SacAgent b(tinyConfig(5));  // different initial weights
  const auto obs = task.frame(true);
  ASSERT_NE(a.act(obs, true), b.act(obs, true));
  b.load(path);
  EXPECT_EQ(a.act(obs, true), b.act(obs, true));
  EXPECT_EQ(a.criticValue(obs, {0.1F, 0.2F, 0.3F, 0.4F}),
            b.criticValue(obs, {0.1F, 0.2F, 0.3F, 0.4F}));
  EXPECT_EQ(b.updates(), 5);
  EXPECT_EQ(a.alpha(), b.alpha());
  // Training goes on from the restored optimiser state.
  EXPECT_NO_THROW(b.update(task.batch(16)));
  EXPECT_EQ(b.updates(), 6);
}

// A resumed run goes on as the uninterrupted one does: the checkpoint holds
// the crops' random stream and the policy noise's, so the next update after
// a load is the one the saved agent makes.
TEST_F(SacAgentTest, AnUpdateAfterALoadIsTheOneTheSavedAgentMakes) {
  DotBandit task(32, 11);
  SacAgent a(tinyConfig(4));
  for (int i = 0; i < 5; ++i) {
    a.update(task.batch(16));
  }
  const std::string path = tempPath("resume.pt");
  a.save(path);
  const core::Batch next = task.batch(16);
  const core::Metrics expected = a.update(next);
  SacAgent b(tinyConfig(5));
  b.load(path);
  EXPECT_EQ(b.update(next), expected);
}

TEST_F(SacAgentTest, CheckpointErrorsNameTheFileAndTheMismatch) {
  SacAgent a(tinyConfig(4));
  const std::string path = tempPath("mismatch.pt");
  a.save(path);
  core::CoderConfig other = tinyConfig(4);
  other.encoder.filters = 16;
  SacAgent b(other);
  try {
    b.load(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("encoder.filters is 8 in the file but 16"),
              std::string::npos)
        << e.what();
  }
  const std::string corrupt = tempPath("corrupt.pt");
  core::AtomicFile::write(corrupt, "definitely not a checkpoint");
  try {
    a.load(corrupt);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(corrupt + ": corrupt"), std::string::npos) << e.what();
  }
  EXPECT_THROW(a.load(tempPath("does_not_exist.pt")), Error);
  // A policy is not a checkpoint.
  const auto policy = a.exportPolicy(1);
  const std::string policy_path = tempPath("policy_as_ckpt.pt");
  core::AtomicFile::write(policy_path, std::string(policy.begin(), policy.end()));
  try {
    a.load(policy_path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("format 'coder-policy-1', expected 'coder-checkpoint-1'"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(SacAgentTest, PolicyExportActsIdenticallyInAFreshProcess) {
  DotBandit task(32, 13);
  SacAgent agent(tinyConfig(6));
  for (int i = 0; i < 3; ++i) {
    agent.update(task.batch(16));
  }
  const auto bytes = agent.exportPolicy(42);
  const std::string policy_path = tempPath("policy.pt");
  core::AtomicFile::write(policy_path, std::string(bytes.begin(), bytes.end()));
  const auto obs = task.frame(false);
  const std::string obs_path = tempPath("obs.raw");
  core::AtomicFile::write(obs_path, std::string(obs.begin(), obs.end()));

  Policy policy = Policy::fromFile(policy_path);
  EXPECT_EQ(policy.version(), 42U);
  const auto expected = agent.act(obs, true);
  EXPECT_EQ(policy.act(obs), expected);

  const std::string command = std::string(CODER_POLICY_TOOL) + " " + policy_path + " " + obs_path;
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::array<float, 4> fresh{};
  unsigned long long version = 0;
  const int read = std::fscanf(pipe, "version %llu action %a %a %a %a", &version, &fresh[0],
                               &fresh[1], &fresh[2], &fresh[3]);
  EXPECT_EQ(pclose(pipe), 0);
  ASSERT_EQ(read, 5) << command;
  EXPECT_EQ(version, 42U);
  EXPECT_EQ(fresh, expected);
}

TEST_F(SacAgentTest, APolicyWithAnUnknownPrecisionIsRefusedNamingTheEntry) {
  torch::serialize::OutputArchive archive;
  archive.write("format", c10::IValue(std::string("coder-policy-1")));
  archive.write("act_precision", c10::IValue(std::string("fp16")));
  std::ostringstream out;
  archive.save_to(out);
  const std::string path = tempPath("fp16_policy.pt");
  core::AtomicFile::write(path, out.str());
  try {
    Policy::fromFile(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": entry 'act_precision' is 'fp16', expected fp32 "
                                                "or bf16"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(SacAgentTest, NanInABatchIsRefusedAndWeightsStayUntouched) {
  DotBandit task(32, 17);
  SacAgent agent(tinyConfig(7));
  const auto obs = task.frame(true);
  const auto before = agent.act(obs, true);
  Batch bad = task.batch(8);
  bad.rewards[3] = std::numeric_limits<float>::quiet_NaN();
  try {
    agent.update(bad);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("batch.rewards[3] is not finite"), std::string::npos);
  }
  bad = task.batch(8);
  bad.actions[5] = std::numeric_limits<float>::infinity();
  EXPECT_THROW(agent.update(bad), InvalidInput);
  // Finite inputs whose loss overflows: refused before any optimiser step.
  bad = task.batch(8);
  bad.rewards.assign(8, 3e38F);
  try {
    agent.update(bad);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("critic loss is not finite"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(agent.act(obs, true), before);
  EXPECT_EQ(agent.updates(), 0);
}

// The critic's mean value of 10 actions along x after 300 updates on
// batches that all pay 1 and end their episodes, so that every TD target
// is 1. *smallest and *largest: the range of the largest TD target each
// update logged (before any cap).
double learnedValueOfAPaidEnd(const core::CoderConfig& c, double* smallest, double* largest) {
  SacAgent agent(c);
  DotBandit task(32, 8);
  *smallest = std::numeric_limits<double>::infinity();
  *largest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 300; ++i) {
    Batch b = task.batch(32);
    b.rewards.assign(b.rewards.size(), 1.0F);
    const double target = agent.update(b).at("max_target");
    *smallest = std::min(*smallest, target);
    *largest = std::max(*largest, target);
  }
  double mean = 0.0;
  for (int i = 0; i < 10; ++i) {
    const float dx = -0.9F + 0.2F * static_cast<float>(i);
    mean += agent.criticValue(task.frame(i % 2 == 0), {dx, 0.0F, 0.0F, 0.0F}) / 10.0;
  }
  return mean;
}

TEST_F(SacAgentTest, CriticTargetMaxBoundsWhatTheCriticLearns) {
  // The critic learns the target of 1 without a bound and the bound where it
  // is lower; the logged target is the one before the cap.
  auto learned = [](double bound) {
    core::CoderConfig c = tinyConfig(8);
    c.sac.critic_target_max = bound;
    double smallest = 0.0;
    double largest = 0.0;
    const double value = learnedValueOfAPaidEnd(c, &smallest, &largest);
    // Every update's logged target is 1.
    EXPECT_DOUBLE_EQ(smallest, 1.0) << "bound " << bound;
    EXPECT_DOUBLE_EQ(largest, 1.0) << "bound " << bound;
    return value;
  };
  EXPECT_NEAR(learned(0.0), 1.0, 0.15);
  EXPECT_NEAR(learned(0.4), 0.4, 0.1);
  EXPECT_NEAR(learned(5.0), 1.0, 0.15);  // a bound above every target changes nothing
}

TEST_F(SacAgentTest, ACriticWithLayerNormLearnsItsTargetAndIsAnotherNetwork) {
  core::CoderConfig plain = tinyConfig(8);
  core::CoderConfig normed = plain;
  normed.critic.layer_norm = true;
  double smallest = 0.0;
  double largest = 0.0;
  EXPECT_NEAR(learnedValueOfAPaidEnd(normed, &smallest, &largest), 1.0, 0.15);
  // Same seed, same weights of l1-l3: only the normalisation tells them apart.
  DotBandit task(32, 8);
  const auto obs = task.frame(true);
  SacAgent a(plain);
  SacAgent b(normed);
  EXPECT_NE(a.criticValue(obs, {0.1F, 0.2F, 0.3F, 0.4F}),
            b.criticValue(obs, {0.1F, 0.2F, 0.3F, 0.4F}));
  EXPECT_EQ(a.act(obs, true), b.act(obs, true));  // the actor is untouched
}

TEST_F(SacAgentTest, ACheckpointKeepsTheCriticLayerNormAndRefusesTheOtherCritic) {
  DotBandit task(32, 11);
  core::CoderConfig normed = tinyConfig(4);
  normed.critic.layer_norm = true;
  SacAgent a(normed);
  for (int i = 0; i < 5; ++i) {
    a.update(task.batch(16));
  }
  const std::string with = tempPath("critic_ln.pt");
  a.save(with);
  core::CoderConfig other = normed;
  other.seed = 5;
  SacAgent b(other);
  b.load(with);
  const auto obs = task.frame(true);
  EXPECT_EQ(a.criticValue(obs, {0.1F, 0.2F, 0.3F, 0.4F}),
            b.criticValue(obs, {0.1F, 0.2F, 0.3F, 0.4F}));
  SacAgent plain(tinyConfig(4));
  const std::string without = tempPath("critic_plain.pt");
  plain.save(without);
  const auto refusal = [](SacAgent& agent, const std::string& path) {
    try {
      agent.load(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  SacAgent plain_loader(tinyConfig(6));
  EXPECT_EQ(refusal(plain_loader, with),
            with + ": critic.layer_norm is true in the file but false in the configuration");
  EXPECT_EQ(refusal(b, without),
            without + ": critic.layer_norm is false in the file but true in the configuration");
  // A file written without the LayerNorm (as every one before the option)
  // loads into an agent without it.
  EXPECT_EQ(refusal(plain_loader, without), "loaded");
  // An agent built with a checkpoint's own shape loads it, whichever config
  // it started from.
  EXPECT_TRUE(SacAgent::withShapeOf(with, tinyConfig(6)).critic.layer_norm);
  EXPECT_FALSE(SacAgent::withShapeOf(without, normed).critic.layer_norm);
  SacAgent shaped(SacAgent::withShapeOf(with, tinyConfig(6)));
  EXPECT_EQ(refusal(shaped, with), "loaded");
  EXPECT_THROW(SacAgent::withShapeOf(tempPath("no_such_checkpoint.pt"), normed), Error);
}

TEST_F(SacAgentTest, TheCloningTermCopiesTheActionsTheCriticPrefersAndNoOthers) {
  // Every transition of the batch takes one action and is paid 1: the critic
  // values it, so the cloning term pulls the actor's mean onto it; without the
  // term the actor climbs the critic elsewhere.
  const SacAgent::ActionArray taught{0.6F, -0.5F, 0.4F, -0.7F};
  // demos: -1 leaves batch.is_demo empty, 0 / 1 flags every transition so,
  // and the term then clones demonstrations only; rewarded likewise with
  // batch.rewarded, the term then cloning rewarded episodes only.
  auto farthest = [&](double weight, double decay_updates, int demos = -1, int rewarded = -1) {
    core::CoderConfig c = tinyConfig(9);
    c.sac.actor_bc_weight = weight;
    c.sac.actor_bc_decay_updates = decay_updates;
    c.sac.actor_bc_demos_only = demos >= 0;
    c.sac.actor_bc_rewarded_only = rewarded >= 0;
    SacAgent agent(c);
    DotBandit task(32, 9);
    double share = 0.0;
    for (int i = 0; i < 300; ++i) {
      Batch b = task.batch(32);
      for (int k = 0; k < b.size; ++k) {
        std::copy(taught.begin(), taught.end(), b.actions.begin() + 4 * k);
      }
      if (demos >= 0) {
        b.is_demo.assign(static_cast<std::size_t>(b.size), static_cast<std::uint8_t>(demos));
      }
      if (rewarded >= 0) {
        b.rewarded.assign(static_cast<std::size_t>(b.size), static_cast<std::uint8_t>(rewarded));
      }
      b.rewards.assign(b.rewards.size(), 1.0F);
      const core::Metrics m = agent.update(b);
      if (i % 2 == 0) {  // actor steps
        share = core::metric(m, "actor_bc_share");
      }
    }
    if (weight == 0.0 || decay_updates > 0.0) {
      EXPECT_TRUE(std::isnan(share)) << "no cloning (or none left), no share";
    }
    return farthestFrom(taught, agent, task);
  };
  const float cloned = farthest(0.4, 0.0);
  const float own = farthest(0.0, 0.0);
  EXPECT_LT(cloned, 0.25F);  // 0.14 measured; 0.65 without the term
  EXPECT_GT(own, 0.3F);
  // A term that decays over the first 20 of the 300 updates leaves the actor
  // to SAC for the rest: it ends where the actor without the term does.
  const float let_go = farthest(0.4, 20.0);
  EXPECT_GT(let_go, 0.3F) << "cloned " << cloned << ", own " << own;
  // Cloning demonstrations only: the same batch copied when it is demos,
  // not when it is the agent's own.
  EXPECT_LT(farthest(0.4, 0.0, 1), 0.25F);
  EXPECT_GT(farthest(0.4, 0.0, 0), 0.3F);
  // Cloning rewarded episodes only: copied when they earned a reward, not
  // when they did not.
  EXPECT_LT(farthest(0.4, 0.0, -1, 1), 0.25F);
  EXPECT_GT(farthest(0.4, 0.0, -1, 0), 0.3F);

  // On the bandit (random actions, paid where they point at the dot) the term
  // leaves the learning to SAC, and a batch of actions that point away from
  // the dot, which the trained critic rates below the policy's, is not cloned.
  core::CoderConfig c = tinyConfig(1);
  c.sac.actor_bc_weight = 0.4;
  SacAgent agent(c);
  DotBandit task(32, 5);
  for (int i = 0; i < 400; ++i) {
    agent.update(task.batch(32));
  }
  int correct = 0;
  for (int i = 0; i < 20; ++i) {
    const bool r = i % 2 == 0;
    correct += (agent.act(task.frame(r), true)[0] > 0.0F) == r ? 1 : 0;
  }
  EXPECT_GE(correct, 19);
  Batch away = task.batch(32);
  for (int k = 0; k < away.size; ++k) {
    float& dx = away.actions[4 * k];
    if ((dx > 0.0F) == (away.rewards[k] > 0.5F)) {  // the dot is to the right
      dx = -std::abs(dx);
    } else {
      dx = std::abs(dx);
    }
    away.rewards[k] = 0.0F;
  }
  if (agent.updates() % 2 != 0) {
    agent.update(task.batch(32));
  }
  EXPECT_LT(core::metric(agent.update(away), "actor_bc_share"), 0.1);
}

TEST_F(SacAgentTest, WithoutItsFilterTheCloningTermCopiesActionsTheCriticRatesLower) {
  // Half of each batch takes the taught action and is paid 1, the other half
  // the opposite action and is paid 0. The filtered term copies at most the
  // paid half (by the end none: its critic rates the policy's own action
  // higher) and the actor ends near the taught action; without the filter
  // the term copies both halves, whose mean is the zero action, and pulls
  // the actor away from the taught one.
  const SacAgent::ActionArray taught{0.6F, -0.5F, 0.4F, -0.7F};
  auto run = [&](bool unfiltered, double* share) {
    core::CoderConfig c = tinyConfig(9);
    c.sac.actor_bc_weight = 0.4;
    c.sac.actor_bc_unfiltered = unfiltered;
    return halfPaidRun(c, taught, DemoHalf::kNone, share);
  };
  double filtered_share = 0.0;
  double unfiltered_share = 0.0;
  const float filtered = run(false, &filtered_share);
  const float unfiltered = run(true, &unfiltered_share);
  EXPECT_LT(filtered, 0.35F);  // 0.30 measured
  EXPECT_LE(filtered_share, 0.5) << "the unpaid half is never cloned";
  EXPECT_DOUBLE_EQ(unfiltered_share, 1.0);
  EXPECT_GT(unfiltered, filtered + 0.1F);  // 0.50 measured
}

TEST_F(SacAgentTest, KeepingTheDemosClonesThemEvenWhereTheCriticRatesThemLower) {
  // The batch of the test above, with one half flagged as demos. The unpaid
  // half, the opposite action, is what the critic comes to rate below the
  // policy's own: flagged as demos, the filter passes it under
  // sac.actor_bc_keep_demos and the term pulls the actor away from the
  // taught action; without that setting the filter drops it as before.
  const SacAgent::ActionArray taught{0.6F, -0.5F, 0.4F, -0.7F};
  auto run = [&](bool keep, DemoHalf demos, double* share) {
    core::CoderConfig c = tinyConfig(9);
    c.sac.actor_bc_weight = 0.4;
    c.sac.actor_bc_keep_demos = keep;
    return halfPaidRun(c, taught, demos, share);
  };
  double filtered_share = 0.0;
  double kept_share = 0.0;
  double paid_kept_share = 0.0;
  const float filtered = run(false, DemoHalf::kUnpaid, &filtered_share);
  const float kept = run(true, DemoHalf::kUnpaid, &kept_share);
  const float paid_kept = run(true, DemoHalf::kPaid, &paid_kept_share);
  EXPECT_LE(filtered_share, 0.5);
  EXPECT_GE(kept_share, 0.5) << "every demo transition is cloned";
  // 0.30 and 0.50 measured (shares 0 and 1 at the last actor step).
  EXPECT_GT(kept, filtered + 0.1F) << "filtered " << filtered << ", kept " << kept;
  // Kept demos that are the paid half hold the actor on the taught action.
  EXPECT_GE(paid_kept_share, 0.5);
  EXPECT_LT(paid_kept, 0.35F) << "filtered " << filtered;  // 0.18 measured
}

TEST_F(SacAgentTest, TheCloningWeightFallsLinearlyOverItsDecayAndResumesWithTheAgent) {
  core::CoderConfig c = tinyConfig(3);
  c.sac.actor_bc_weight = 0.4;
  c.sac.actor_bc_decay_updates = 10.0;
  SacAgent agent(c);
  DotBandit task(32, 3);
  EXPECT_DOUBLE_EQ(agent.cloningWeight(), 0.4);
  for (int i = 0; i < 4; ++i) {
    agent.update(task.batch(8));
  }
  EXPECT_NEAR(agent.cloningWeight(), 0.24, 1e-12);  // 0.4 * (1 - 4 / 10)
  const std::string path = tempPath("decaying_cloning.pt");
  agent.save(path);
  SacAgent resumed(c);
  resumed.load(path);
  EXPECT_NEAR(resumed.cloningWeight(), 0.24, 1e-12) << "the schedule follows the saved updates";
  std::remove(path.c_str());
  bool cloned_on_an_actor_step = false;
  for (int i = 4; i < 14; ++i) {
    const core::Metrics m = agent.update(task.batch(8));
    if (i % 2 == 0 && i < 10) {
      cloned_on_an_actor_step =
          cloned_on_an_actor_step || !std::isnan(core::metric(m, "actor_bc_share"));
    }
    if (i % 2 == 0 && i >= 10) {
      // Reported as NaN, not left out: logs keep a left-out metric's last value.
      ASSERT_EQ(m.count("actor_bc_share"), 1U) << "update " << i;
      EXPECT_TRUE(std::isnan(m.at("actor_bc_share"))) << "update " << i;
    }
  }
  EXPECT_TRUE(cloned_on_an_actor_step);
  EXPECT_DOUBLE_EQ(agent.cloningWeight(), 0.0);
  c.sac.actor_bc_decay_updates = 0.0;
  EXPECT_DOUBLE_EQ(SacAgent(c).cloningWeight(), 0.4) << "no decay: the weight stays";
}

TEST_F(SacAgentTest, WrongShapesStateExpectedAndGot) {
  SacAgent agent(tinyConfig(8));
  DotBandit task(32, 19);
  // The InvalidInput message of an update of `b`, or a note that there was
  // none (which no expected message contains).
  auto updateError = [&agent](const Batch& b) -> std::string {
    try {
      agent.update(b);
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "(the update was accepted)";
  };
  Batch b = task.batch(4);
  b.channels = 3;
  std::string error = updateError(b);
  EXPECT_NE(error.find("expected 6 x 32 x 32 (channels x height x width), got 3 x 32 x 32"),
            std::string::npos)
      << error;
  b = task.batch(4);
  b.next_obs.resize(10);
  EXPECT_THROW(agent.update(b), InvalidInput);
  b = task.batch(4);
  b.is_demo.assign(3, 1);
  error = updateError(b);
  EXPECT_NE(error.find("batch.is_demo: expected 4 flags or none, got 3"), std::string::npos)
      << error;
  b = task.batch(4);
  b.rewarded.assign(5, 0);
  error = updateError(b);
  EXPECT_NE(error.find("batch.rewarded: expected 4 flags or none, got 5"), std::string::npos)
      << error;
  try {
    agent.act(std::vector<std::uint8_t>(100), true);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("got 100"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace learning
}  // namespace coder
