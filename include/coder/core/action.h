#pragma once

#include <array>
#include <string>
#include <vector>

namespace coder {
namespace core {

/// One agent action: an end-effector displacement and a gripper command, each
/// normalised to [-1, 1]. The arm scales dx, dy, dz by its step size [m] and
/// clamps the target to the workspace box; gripper -1 closes fully, +1 opens.
struct Action {
  static constexpr std::size_t kSize = 4;

  float dx = 0.0F;       ///< displacement along base x, in steps [-1, 1]
  float dy = 0.0F;       ///< displacement along base y, in steps [-1, 1]
  float dz = 0.0F;       ///< displacement along base z (up), in steps [-1, 1]
  float gripper = 0.0F;  ///< -1 close .. +1 open

  /// Builds an action from 4 numbers.
  /// @throws InvalidInput naming the field when the length is not 4, a value
  ///         is NaN/inf, or a value lies outside [-1, 1].
  static Action fromVector(const std::vector<float>& values);

  /// Checks this action; throws InvalidInput naming the offending field.
  void validate() const;

  std::array<float, kSize> toArray() const { return {dx, dy, dz, gripper}; }

  /// Field names in order, for messages and CSV headers.
  static const std::array<std::string, kSize>& fieldNames();
};

}  // namespace core
}  // namespace coder
