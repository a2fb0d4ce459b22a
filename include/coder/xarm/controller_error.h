#pragma once

#include <string>

#include "coder/core/error.h"

namespace coder {
namespace xarm {

/// The controller reports an error code (register 15 or the status byte).
/// code() is the controller's number; the message names it.
class ControllerError : public Error {
 public:
  explicit ControllerError(int code, const std::string& context = "");
  int code() const { return code_; }

  /// Name of a controller error code, e.g. 31 -> "collision"; unknown codes
  /// read "controller error <n>".
  static std::string name(int code);

 private:
  int code_;
};

}  // namespace xarm
}  // namespace coder
