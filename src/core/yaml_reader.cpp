#include "coder/core/yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "coder/core/error.h"

namespace coder {
namespace core {

namespace {

std::string joinKeys(const std::vector<std::string>& keys) {
  std::string out;
  for (const auto& k : keys) {
    out += (out.empty() ? "" : ", ") + k;
  }
  return out;
}

template <typename T>
std::string rangeText(T min, T max) {
  std::ostringstream out;
  out << "[" << min << ", " << max << "]";
  return out.str();
}

}  // namespace

YamlReader::YamlReader(std::shared_ptr<State> state, std::unique_ptr<YAML::Node> node,
                       std::string prefix)
    : state_(std::move(state)), node_(std::move(node)), prefix_(std::move(prefix)) {}

YamlReader::~YamlReader() = default;

YamlReader::YamlReader(const YamlReader& other)
    : state_(other.state_),
      node_(std::make_unique<YAML::Node>(*other.node_)),
      prefix_(other.prefix_) {}

YamlReader& YamlReader::operator=(const YamlReader& other) {
  if (this != &other) {
    state_ = other.state_;
    node_ = std::make_unique<YAML::Node>(*other.node_);
    prefix_ = other.prefix_;
  }
  return *this;
}

YamlReader YamlReader::fromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw ConfigError(path + ": cannot open config file");
  }
  std::stringstream text;
  text << in.rdbuf();
  return fromString(text.str(), path);
}

YamlReader YamlReader::fromString(const std::string& text, const std::string& source) {
  auto node = std::make_unique<YAML::Node>();
  try {
    *node = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    std::ostringstream msg;
    msg << source << ": invalid YAML at line " << e.mark.line + 1 << ", column "
        << e.mark.column + 1 << ": " << e.msg;
    throw ConfigError(msg.str());
  }
  if (!node->IsNull() && !node->IsMap()) {
    throw ConfigError(source + ": expected a mapping of keys at the top level");
  }
  auto state = std::make_shared<State>();
  state->source = source;
  return YamlReader(std::move(state), std::move(node), "");
}

std::string YamlReader::fullKey(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

std::string YamlReader::describe(const std::string& key) const {
  return state_->source + ": key '" + fullKey(key) + "'";
}

bool YamlReader::has(const std::string& key) const {
  return node_->IsMap() && (*node_)[key].IsDefined() && !(*node_)[key].IsNull();
}

std::vector<std::string> YamlReader::keys() const {
  std::vector<std::string> out;
  if (node_->IsMap()) {
    for (const auto& kv : *node_) {
      out.push_back(kv.first.as<std::string>());
    }
  }
  return out;
}

bool YamlReader::lookup(const std::string& key, YAML::Node* out) const {
  state_->consumed.insert(fullKey(key));
  if (!has(key)) {
    return false;
  }
  *out = (*node_)[key];
  if (!out->IsScalar() && !out->IsSequence()) {
    throw ConfigError(describe(key) + ": expected a value, got a mapping");
  }
  return true;
}

template <typename T>
T YamlReader::convert(const std::string& key, const YAML::Node& node, const char* expected) const {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(describe(key) + ": expected " + expected + ", got '" +
                      (node.IsScalar() ? node.Scalar() : std::string("a sequence")) + "'");
  }
}

YamlReader YamlReader::section(const std::string& key) const {
  state_->consumed.insert(fullKey(key));
  auto child = std::make_unique<YAML::Node>();
  if (has(key)) {
    *child = (*node_)[key];
    if (!child->IsMap()) {
      throw ConfigError(describe(key) + ": expected a mapping of keys");
    }
  }
  return YamlReader(state_, std::move(child), fullKey(key));
}

void YamlReader::read(const std::string& key, bool* value) const {
  YAML::Node node;
  if (lookup(key, &node)) {
    *value = convert<bool>(key, node, "true or false");
  }
}

void YamlReader::read(const std::string& key, std::string* value) const {
  YAML::Node node;
  if (lookup(key, &node)) {
    if (!node.IsScalar()) {
      throw ConfigError(describe(key) + ": expected a string, got a sequence");
    }
    *value = node.Scalar();
  }
}

void YamlReader::read(const std::string& key, int* value, int min, int max) const {
  YAML::Node node;
  if (!lookup(key, &node)) {
    return;
  }
  const int v = convert<int>(key, node, "an integer");
  if (v < min || v > max) {
    throw ConfigError(describe(key) + ": value " + std::to_string(v) + " is outside " +
                      rangeText(min, max));
  }
  *value = v;
}

void YamlReader::read(const std::string& key, double* value, double min, double max) const {
  YAML::Node node;
  if (!lookup(key, &node)) {
    return;
  }
  const double v = convert<double>(key, node, "a number");
  if (!std::isfinite(v) || v < min || v > max) {
    std::ostringstream msg;
    msg << describe(key) << ": value " << node.Scalar() << " is outside " << rangeText(min, max);
    throw ConfigError(msg.str());
  }
  *value = v;
}

void YamlReader::read(const std::string& key, float* value, float min, float max) const {
  double v = *value;
  read(key, &v, static_cast<double>(min), static_cast<double>(max));
  *value = static_cast<float>(v);
}

void YamlReader::read(const std::string& key, std::vector<double>* value, std::size_t size,
                      double min, double max) const {
  YAML::Node node;
  if (!lookup(key, &node)) {
    return;
  }
  if (!node.IsSequence() || node.size() != size) {
    throw ConfigError(describe(key) + ": expected a list of " + std::to_string(size) + " numbers");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < size; ++i) {
    const std::string element_key = key + "[" + std::to_string(i) + "]";
    const double v = convert<double>(element_key, node[i], "a number");
    if (!std::isfinite(v) || v < min || v > max) {
      std::ostringstream msg;
      msg << describe(element_key) << ": value " << node[i].Scalar() << " is outside "
          << rangeText(min, max);
      throw ConfigError(msg.str());
    }
    out.push_back(v);
  }
  *value = out;
}

void YamlReader::readEnum(const std::string& key, std::string* value,
                          const std::vector<std::string>& allowed) const {
  std::string v = *value;
  read(key, &v);
  for (const auto& a : allowed) {
    if (a == v) {
      *value = v;
      return;
    }
  }
  throw ConfigError(describe(key) + ": value '" + v + "' is not one of: " + joinKeys(allowed));
}

void YamlReader::finish() const {
  if (!node_->IsMap()) {
    return;
  }
  std::vector<std::string> keys;
  for (const auto& entry : *node_) {
    keys.push_back(entry.first.as<std::string>());
  }
  for (const auto& k : keys) {
    const std::string full = fullKey(k);
    if (state_->consumed.count(full) == 0) {
      std::vector<std::string> known;
      const std::string level = prefix_.empty() ? "" : prefix_ + ".";
      for (const auto& c : state_->consumed) {
        if (c.compare(0, level.size(), level) == 0 &&
            c.find('.', level.size()) == std::string::npos) {
          known.push_back(c.substr(level.size()));
        }
      }
      throw ConfigError(state_->source + ": unknown key '" + full +
                        "' (valid keys here: " + joinKeys(known) + ")");
    }
    const YAML::Node child = (*node_)[k];
    if (child.IsMap()) {
      YamlReader(state_, std::make_unique<YAML::Node>(child), full).finish();
    }
  }
}

}  // namespace core
}  // namespace coder
