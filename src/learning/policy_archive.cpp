#include "policy_archive.h"

#include <sstream>

#include "coder/core/atomic_file.h"
#include "coder/core/error.h"

namespace coder {
namespace learning {

namespace {

std::vector<std::pair<std::string, int*>> intFields(core::CoderConfig* c) {
  return {{"observation.cameras", &c->observation.cameras},
          {"observation.image_size", &c->observation.image_size},
          {"observation.crop_size", &c->observation.crop_size},
          {"encoder.conv_layers", &c->encoder.conv_layers},
          {"encoder.filters", &c->encoder.filters},
          {"encoder.feature_dim", &c->encoder.feature_dim},
          {"actor.hidden_dim", &c->actor.hidden_dim},
          {"critic.hidden_dim", &c->critic.hidden_dim}};
}

std::vector<std::pair<std::string, double*>> doubleFields(core::CoderConfig* c) {
  return {{"actor.log_std_min", &c->actor.log_std_min},
          {"actor.log_std_max", &c->actor.log_std_max}};
}

// Yes/no shape fields added after the first files were written. One is
// written only when on, so a file without it is one written with it off,
// or before it existed (when it was always off): both read as off.
std::vector<std::pair<std::string, bool*>> optionalFlags(core::CoderConfig* c) {
  return {{"critic.layer_norm", &c->critic.layer_norm}};
}

bool readFlag(torch::serialize::InputArchive* archive, const std::string& key) {
  c10::IValue value;
  return archive->try_read(key, value) && value.toInt() != 0;
}

c10::IValue readValue(torch::serialize::InputArchive* archive, const std::string& key,
                      const std::string& source) {
  c10::IValue value;
  if (!archive->try_read(key, value)) {
    throw Error(source + ": entry '" + key + "' is missing");
  }
  return value;
}

torch::serialize::InputArchive checkFormat(torch::serialize::InputArchive archive,
                                           const std::string& source, const char* format) {
  c10::IValue tag;
  if (!archive.try_read("format", tag) || !tag.isString()) {
    throw Error(source + ": not a coder file (no format tag); expected " + format);
  }
  if (tag.toStringRef() != format) {
    throw Error(source + ": format '" + tag.toStringRef() + "', expected '" + format + "'");
  }
  return archive;
}

}  // namespace

void writeShape(torch::serialize::OutputArchive* archive, const core::CoderConfig& config) {
  core::CoderConfig c = config;
  for (const auto& f : intFields(&c)) {
    archive->write("shape." + f.first, c10::IValue(static_cast<std::int64_t>(*f.second)));
  }
  for (const auto& f : doubleFields(&c)) {
    archive->write("shape." + f.first, c10::IValue(*f.second));
  }
  for (const auto& f : optionalFlags(&c)) {
    if (*f.second) {
      archive->write("shape." + f.first, c10::IValue(static_cast<std::int64_t>(1)));
    }
  }
}

void checkShape(torch::serialize::InputArchive* archive, const core::CoderConfig& config,
                const std::string& source) {
  core::CoderConfig c = config;
  for (const auto& f : intFields(&c)) {
    const std::int64_t stored = readValue(archive, "shape." + f.first, source).toInt();
    if (stored != *f.second) {
      throw Error(source + ": " + f.first + " is " + std::to_string(stored) + " in the file but " +
                  std::to_string(*f.second) + " in the configuration");
    }
  }
  for (const auto& f : doubleFields(&c)) {
    const double stored = readValue(archive, "shape." + f.first, source).toDouble();
    if (stored != *f.second) {
      throw Error(source + ": " + f.first + " is " + std::to_string(stored) + " in the file but " +
                  std::to_string(*f.second) + " in the configuration");
    }
  }
  for (const auto& f : optionalFlags(&c)) {
    const bool stored = readFlag(archive, "shape." + f.first);
    if (stored != *f.second) {
      const auto word = [](bool on) { return on ? std::string("true") : std::string("false"); };
      throw Error(source + ": " + f.first + " is " + word(stored) + " in the file but " +
                  word(*f.second) + " in the configuration");
    }
  }
}

void readShape(torch::serialize::InputArchive* archive, core::CoderConfig* config,
               const std::string& source) {
  for (const auto& f : intFields(config)) {
    *f.second = static_cast<int>(readValue(archive, "shape." + f.first, source).toInt());
  }
  for (const auto& f : doubleFields(config)) {
    *f.second = readValue(archive, "shape." + f.first, source).toDouble();
  }
  for (const auto& f : optionalFlags(config)) {
    *f.second = readFlag(archive, "shape." + f.first);
  }
}

torch::serialize::InputArchive openArchive(const std::string& path, const char* format,
                                           const torch::Device& device) {
  const std::string data = core::AtomicFile::read(path);
  return openArchive(std::vector<std::uint8_t>(data.begin(), data.end()), path, format, device);
}

torch::serialize::InputArchive openArchive(const std::vector<std::uint8_t>& bytes,
                                           const std::string& source, const char* format,
                                           const torch::Device& device) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(reinterpret_cast<const char*>(bytes.data()), bytes.size(), device);
  } catch (const c10::Error& e) {
    throw Error(source + ": corrupt or not a coder file (" + std::to_string(bytes.size()) +
                " bytes): " + e.what_without_backtrace());
  }
  return checkFormat(std::move(archive), source, format);
}

std::vector<std::uint8_t> writePolicyArchive(const core::CoderConfig& config, ConvTrunkImpl& trunk,
                                             ActorImpl& actor, std::uint64_t version) {
  torch::serialize::OutputArchive archive;
  archive.write("format", c10::IValue(std::string(kPolicyFormat)));
  archive.write("version", c10::IValue(static_cast<std::int64_t>(version)));
  writeShape(&archive, config);
  archive.write(kPolicyPrecisionKey, c10::IValue(config.precision));
  torch::serialize::OutputArchive trunk_archive;
  trunk.save(trunk_archive);
  archive.write("trunk", trunk_archive);
  torch::serialize::OutputArchive actor_archive;
  actor.save(actor_archive);
  archive.write("actor", actor_archive);
  std::ostringstream out;
  archive.save_to(out);
  const std::string s = out.str();
  return {s.begin(), s.end()};
}

}  // namespace learning
}  // namespace coder
