#include "coder/core/coder_config.h"

#include "coder/core/error.h"
#include "coder/core/yaml_reader.h"

namespace coder {
namespace core {

CoderConfig CoderConfig::load(const std::string& path) { return parse(YamlReader::fromFile(path)); }

std::string CoderConfig::precisionError(const std::string& value) {
  if (value == "fp32" || value == "bf16" || value == "auto") {
    return "";
  }
  return "'" + value + "' is not one of fp32, bf16, auto";
}

void CoderConfig::validateDevice() const {
  const std::string error = precisionError(precision);
  if (!error.empty()) {
    throw ConfigError("precision: " + error);
  }
  if (device != "cpu" && device != "cuda") {
    throw ConfigError("device: '" + device + "' is not one of cpu, cuda");
  }
  if (precision == "bf16" && device != "cpu") {
    throw ConfigError("precision bf16 is implemented for device cpu only (device: " + device + ")");
  }
}

CoderConfig CoderConfig::parse(const YamlReader& reader) {
  CoderConfig c;
  reader.readEnum("device", &c.device, {"cpu", "cuda"});
  reader.readEnum("precision", &c.precision, {"fp32", "bf16", "auto"});
  try {
    c.validateDevice();  // the values are known by now: only the combination is left
  } catch (const ConfigError& e) {
    throw ConfigError(reader.describe("precision") + ": " + e.what());
  }
  reader.read("seed", &c.seed, 0, 1 << 30);
  reader.read("threads", &c.threads, 1, CoderConfig::kMaxThreads);

  const YamlReader obs = reader.section("observation");
  obs.read("image_size", &c.observation.image_size, 16, 1024);
  obs.read("crop_size", &c.observation.crop_size, 16, 1024);
  obs.read("cameras", &c.observation.cameras, 1, 4);
  if (c.observation.crop_size > c.observation.image_size) {
    throw ConfigError(obs.describe("crop_size") + ": " + std::to_string(c.observation.crop_size) +
                      " is larger than image_size " + std::to_string(c.observation.image_size));
  }

  const YamlReader enc = reader.section("encoder");
  enc.read("conv_layers", &c.encoder.conv_layers, 1, 8);
  enc.read("filters", &c.encoder.filters, 1, 512);
  enc.read("feature_dim", &c.encoder.feature_dim, 1, 4096);
  // Each 3x3 valid conv shrinks the map by 2 px; the first also halves it.
  const int out_side = (c.observation.crop_size - 3) / 2 + 1 - 2 * (c.encoder.conv_layers - 1);
  if (out_side < 1) {
    throw ConfigError(enc.describe("conv_layers") + ": " + std::to_string(c.encoder.conv_layers) +
                      " convolutions leave no pixels of a " +
                      std::to_string(c.observation.crop_size) + " px crop");
  }

  const YamlReader actor = reader.section("actor");
  actor.read("hidden_dim", &c.actor.hidden_dim, 1, 16384);
  actor.read("log_std_min", &c.actor.log_std_min, -20.0, 5.0);
  actor.read("log_std_max", &c.actor.log_std_max, -20.0, 5.0);
  if (c.actor.log_std_min >= c.actor.log_std_max) {
    throw ConfigError(actor.describe("log_std_min") + ": must be below log_std_max");
  }

  const YamlReader critic = reader.section("critic");
  critic.read("hidden_dim", &c.critic.hidden_dim, 1, 16384);
  critic.read("layer_norm", &c.critic.layer_norm);

  const YamlReader sac = reader.section("sac");
  sac.read("batch_size", &c.sac.batch_size, 1, 65536);
  sac.read("discount", &c.sac.discount, 0.0, 1.0);
  sac.read("init_temperature", &c.sac.init_temperature, 1e-8, 100.0);
  sac.read("actor_lr", &c.sac.actor_lr, 0.0, 1.0);
  sac.read("actor_beta1", &c.sac.actor_beta1, 0.0, 0.999999);
  sac.read("critic_lr", &c.sac.critic_lr, 0.0, 1.0);
  sac.read("critic_beta1", &c.sac.critic_beta1, 0.0, 0.999999);
  sac.read("alpha_lr", &c.sac.alpha_lr, 0.0, 1.0);
  sac.read("alpha_beta1", &c.sac.alpha_beta1, 0.0, 0.999999);
  sac.read("critic_tau", &c.sac.critic_tau, 0.0, 1.0);
  sac.read("encoder_tau", &c.sac.encoder_tau, 0.0, 1.0);
  sac.read("actor_update_every", &c.sac.actor_update_every, 1, 1000);
  sac.read("target_update_every", &c.sac.target_update_every, 1, 1000);
  sac.read("updates_per_step", &c.sac.updates_per_step, 0.0, SacConfig::kMaxUpdatesPerStep);
  sac.read("warmup_steps", &c.sac.warmup_steps, 0, 100000000);
  sac.read("critic_loss_alarm", &c.sac.critic_loss_alarm, 0.0, 1e12);
  sac.read("critic_loss_window", &c.sac.critic_loss_window, 1, 100000000);
  sac.read("critic_target_max", &c.sac.critic_target_max, 0.0, 1e12);
  sac.read("actor_bc_weight", &c.sac.actor_bc_weight, 0.0, 1e6);
  sac.read("actor_bc_decay_updates", &c.sac.actor_bc_decay_updates, 0.0, 1e12);
  sac.read("actor_bc_demos_only", &c.sac.actor_bc_demos_only);
  sac.read("actor_bc_rewarded_only", &c.sac.actor_bc_rewarded_only);
  sac.read("actor_bc_unfiltered", &c.sac.actor_bc_unfiltered);
  sac.read("actor_bc_keep_demos", &c.sac.actor_bc_keep_demos);

  const YamlReader pre = reader.section("pretrain");
  pre.read("enabled", &c.pretrain.enabled);
  pre.read("iterations", &c.pretrain.iterations, 0, 10000000);
  pre.read("batch_size", &c.pretrain.batch_size, 2, 65536);
  pre.read("lr", &c.pretrain.lr, 0.0, 1.0);
  pre.read("key_tau", &c.pretrain.key_tau, 0.0, 1.0);

  const YamlReader bc = reader.section("bc");
  bc.read("epochs", &c.bc.epochs, 1, 100000);
  bc.read("batch_size", &c.bc.batch_size, 1, 65536);
  bc.read("lr", &c.bc.lr, 0.0, 1.0);

  const YamlReader replay = reader.section("replay");
  replay.read("capacity", &c.replay.capacity, 1, 100000000);
  replay.read("demo_fraction", &c.replay.demo_fraction, 0.0, 1.0);

  reader.section("augmentation").read("random_crop", &c.augmentation.random_crop);

  reader.finish();
  return c;
}

}  // namespace core
}  // namespace coder
