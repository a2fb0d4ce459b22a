#pragma once

#include <stdexcept>
#include <string>

namespace coder {

/// Base of every exception coder throws; the message says what to fix.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A configuration file or parameter is missing, malformed or out of range.
/// The message names the file (or parameter source) and the key.
class ConfigError : public Error {
 public:
  explicit ConfigError(const std::string& message) : Error(message) {}
};

/// Data handed to coder (an action, a transition, an image) is invalid.
/// The message names the field and states what was expected.
class InvalidInput : public Error {
 public:
  explicit InvalidInput(const std::string& message) : Error(message) {}
};

}  // namespace coder
