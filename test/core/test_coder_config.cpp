#include <gtest/gtest.h>

#include "coder/core/coder_config.h"
#include "coder/core/error.h"
#include "coder/core/yaml_reader.h"

namespace coder {
namespace core {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    CoderConfig::parse(YamlReader::fromString(yaml, "coder.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CoderConfig, ShippedFileMatchesTheMethodDefaults) {
  const CoderConfig c = CoderConfig::load(std::string(CODER_SOURCE_DIR) + "/config/coder.yaml");
  const CoderConfig d;
  EXPECT_EQ(c.observation.image_size, 100);
  EXPECT_EQ(c.observation.crop_size, 84);
  EXPECT_EQ(c.encoder.filters, 32);
  EXPECT_EQ(c.encoder.feature_dim, 50);
  EXPECT_EQ(c.sac.batch_size, 128);
  EXPECT_DOUBLE_EQ(c.sac.critic_tau, 0.01);
  EXPECT_DOUBLE_EQ(c.sac.encoder_tau, 0.05);
  EXPECT_DOUBLE_EQ(c.sac.alpha_beta1, 0.5);
  EXPECT_EQ(c.pretrain.iterations, 1600);
  EXPECT_EQ(c.replay.capacity, 100000);
  // The protocol the results were measured with; the struct is plain fp32, 1.
  EXPECT_EQ(c.precision, "auto");
  EXPECT_DOUBLE_EQ(c.sac.updates_per_step, 4.0);
  EXPECT_EQ(d.precision, "fp32");
  EXPECT_DOUBLE_EQ(d.sac.updates_per_step, 1.0);
  EXPECT_DOUBLE_EQ(c.replay.demo_fraction, 0.5);
  EXPECT_DOUBLE_EQ(d.replay.demo_fraction, 0.0);
  // The cloning term is on in the file (its results, docs/RESULTS.md), off in
  // the struct: SAC's own actor loss, as the paper.
  EXPECT_DOUBLE_EQ(c.sac.actor_bc_weight, 0.2);
  EXPECT_DOUBLE_EQ(d.sac.actor_bc_weight, 0.0);
  // The file and the struct defaults must not drift apart.
  EXPECT_EQ(c.actor.hidden_dim, d.actor.hidden_dim);
  EXPECT_DOUBLE_EQ(c.sac.init_temperature, d.sac.init_temperature);
  EXPECT_EQ(c.bc.epochs, d.bc.epochs);
  EXPECT_DOUBLE_EQ(c.sac.critic_loss_alarm, d.sac.critic_loss_alarm);
  EXPECT_EQ(c.sac.critic_loss_window, d.sac.critic_loss_window);
  EXPECT_DOUBLE_EQ(c.sac.critic_target_max, d.sac.critic_target_max);
  EXPECT_DOUBLE_EQ(c.sac.actor_bc_decay_updates, d.sac.actor_bc_decay_updates);
  EXPECT_EQ(c.sac.actor_bc_demos_only, d.sac.actor_bc_demos_only);
  EXPECT_EQ(c.sac.actor_bc_rewarded_only, d.sac.actor_bc_rewarded_only);
  EXPECT_EQ(c.sac.actor_bc_unfiltered, d.sac.actor_bc_unfiltered);
  EXPECT_EQ(c.sac.actor_bc_keep_demos, d.sac.actor_bc_keep_demos);
  EXPECT_FALSE(c.critic.layer_norm);
  EXPECT_EQ(c.critic.layer_norm, d.critic.layer_norm);
}

TEST(CoderConfig, ReadsTheCriticLayerNormAndRefusesANonBoolean) {
  EXPECT_TRUE(CoderConfig::parse(YamlReader::fromString("critic:\n  layer_norm: true\n", "c.yaml"))
                  .critic.layer_norm);
  const std::string e = errorOf("critic:\n  layer_norm: 2\n");
  EXPECT_NE(e.find("critic.layer_norm"), std::string::npos) << e;
}

TEST(CoderConfig, RejectsUnknownKeyNamingFileAndKey) {
  const std::string e = errorOf("sac:\n  critic_taux: 0.1\n");
  EXPECT_NE(e.find("coder.yaml: unknown key 'sac.critic_taux'"), std::string::npos) << e;
}

TEST(CoderConfig, RejectsOutOfRangeValues) {
  EXPECT_NE(errorOf("sac:\n  discount: 1.5\n").find("key 'sac.discount'"), std::string::npos);
  EXPECT_NE(errorOf("replay:\n  capacity: 0\n").find("key 'replay.capacity'"), std::string::npos);
  EXPECT_NE(errorOf("sac:\n  critic_loss_alarm: -1\n").find("key 'sac.critic_loss_alarm'"),
            std::string::npos);
  EXPECT_NE(errorOf("sac:\n  critic_loss_window: 0\n").find("key 'sac.critic_loss_window'"),
            std::string::npos);
  EXPECT_NE(errorOf("sac:\n  critic_target_max: -100\n").find("key 'sac.critic_target_max'"),
            std::string::npos);
  EXPECT_NE(errorOf("sac:\n  actor_bc_weight: -0.4\n").find("key 'sac.actor_bc_weight'"),
            std::string::npos);
  EXPECT_NE(
      errorOf("sac:\n  actor_bc_decay_updates: -1\n").find("key 'sac.actor_bc_decay_updates'"),
      std::string::npos);
  EXPECT_NE(errorOf("device: gpu\n").find("not one of: cpu, cuda"), std::string::npos);
  EXPECT_NE(errorOf("precision: fp16\n").find("not one of: fp32, bf16, auto"), std::string::npos);
}

TEST(CoderConfig, ChecksPrecisionValuesInOnePlace) {
  for (const char* ok : {"fp32", "bf16", "auto"}) {
    EXPECT_EQ(CoderConfig::precisionError(ok), "") << ok;
  }
  EXPECT_EQ(CoderConfig::precisionError("fp16"), "'fp16' is not one of fp32, bf16, auto");
  EXPECT_EQ(CoderConfig::precisionError(""), "'' is not one of fp32, bf16, auto");
  CoderConfig c;
  c.precision = "BF16";  // case matters, as in the config file
  try {
    c.validateDevice();
    ADD_FAILURE() << "validateDevice accepted precision BF16";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "precision: 'BF16' is not one of fp32, bf16, auto");
  }
}

TEST(CoderConfig, RejectsInconsistentCombinations) {
  EXPECT_NE(errorOf("observation:\n  image_size: 64\n  crop_size: 84\n")
                .find("'observation.crop_size': 84 is larger than image_size 64"),
            std::string::npos);
  EXPECT_NE(errorOf("actor:\n  log_std_min: 2\n  log_std_max: 0\n").find("must be below"),
            std::string::npos);
  EXPECT_NE(errorOf("observation:\n  crop_size: 16\n  image_size: 16\nencoder:\n  conv_layers: 8\n")
                .find("leave no pixels"),
            std::string::npos);
  EXPECT_NE(
      errorOf("device: cuda\nprecision: bf16\n").find("bf16 is implemented for device cpu only"),
      std::string::npos);
}

}  // namespace
}  // namespace core
}  // namespace coder
