#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace YAML {  // NOLINT(readability-identifier-naming): yaml-cpp's namespace
class Node;
}

namespace coder {
namespace core {

/// Strict, typed access to one YAML configuration document.
///
/// Every read names its key; a value of the wrong type or out of range throws
/// ConfigError with the source (file name) and the full dotted key. Keys that
/// no read asked for are rejected by finish(), so a misspelt key never passes
/// silently. Absent keys keep the caller's default.
class YamlReader {
 public:
  /// Parses a file. @throws ConfigError naming the file when it cannot be
  /// opened or is not valid YAML (with line and column).
  static YamlReader fromFile(const std::string& path);

  /// Parses text; `source` names it in error messages.
  static YamlReader fromString(const std::string& text, const std::string& source);

  /// The mapping under `key` (an empty reader when absent).
  /// @throws ConfigError when the key exists but is not a mapping.
  YamlReader section(const std::string& key) const;

  bool has(const std::string& key) const;

  /// Keys of this mapping in file order (empty when absent or not a mapping).
  std::vector<std::string> keys() const;

  void read(const std::string& key, bool* value) const;
  void read(const std::string& key, std::string* value) const;
  void read(const std::string& key, int* value, int min, int max) const;
  void read(const std::string& key, double* value, double min, double max) const;
  void read(const std::string& key, float* value, float min, float max) const;
  void read(const std::string& key, std::vector<double>* value, std::size_t size, double min,
            double max) const;

  /// Reads a string that must be one of `allowed`; the error lists them.
  void readEnum(const std::string& key, std::string* value,
                const std::vector<std::string>& allowed) const;

  /// Throws ConfigError for the first key in the document that no read
  /// covered, naming it and listing the keys valid at that level.
  void finish() const;

  /// "file: key 'a.b'" — for callers that validate relations between keys.
  std::string describe(const std::string& key) const;

  const std::string& source() const { return state_->source; }

  ~YamlReader();
  YamlReader(const YamlReader& other);
  YamlReader& operator=(const YamlReader& other);

 private:
  struct State {
    std::string source;
    std::set<std::string> consumed;  // full dotted keys that a read asked for
  };

  YamlReader(std::shared_ptr<State> state, std::unique_ptr<YAML::Node> node, std::string prefix);

  std::string fullKey(const std::string& key) const;
  bool lookup(const std::string& key, YAML::Node* out) const;
  template <typename T>
  T convert(const std::string& key, const YAML::Node& node, const char* expected) const;

  std::shared_ptr<State> state_;
  std::unique_ptr<YAML::Node> node_;
  std::string prefix_;
};

}  // namespace core
}  // namespace coder
