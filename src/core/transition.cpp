#include "coder/core/transition.h"

#include <cmath>
#include <string>

#include "coder/core/error.h"

namespace coder {
namespace core {

namespace {

void expectDim(const char* field, int got, int expected) {
  if (expected > 0 && got != expected) {
    throw InvalidInput(std::string("transition.") + field + ": expected " +
                       std::to_string(expected) + ", got " + std::to_string(got));
  }
  if (got < 1) {
    throw InvalidInput(std::string("transition.") + field + ": must be positive, got " +
                       std::to_string(got));
  }
}

}  // namespace

void Transition::validate(int expected_channels, int expected_height, int expected_width) const {
  expectDim("channels", channels, expected_channels);
  expectDim("height", height, expected_height);
  expectDim("width", width, expected_width);
  const std::size_t bytes = imageBytes();
  if (obs.size() != bytes) {
    throw InvalidInput("transition.obs: expected " + std::to_string(bytes) + " bytes (" +
                       std::to_string(channels) + " x " + std::to_string(height) + " x " +
                       std::to_string(width) + "), got " + std::to_string(obs.size()));
  }
  if (next_obs.size() != bytes) {
    throw InvalidInput("transition.next_obs: expected " + std::to_string(bytes) + " bytes, got " +
                       std::to_string(next_obs.size()));
  }
  action.validate();
  if (!std::isfinite(reward)) {
    throw InvalidInput("transition.reward: value is not finite");
  }
  if (terminal && !done) {
    throw InvalidInput("transition.terminal: set without done");
  }
}

}  // namespace core
}  // namespace coder
