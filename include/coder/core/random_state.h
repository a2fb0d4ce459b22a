#pragma once

#include <random>
#include <string>

namespace coder {
namespace core {

/// The state of a random number generator as one line of text, for a
/// checkpoint: randomStateFromText() of it goes on with the same numbers.
std::string randomStateToText(const std::mt19937_64& rng);

/// Reads randomStateToText(). @throws Error "<what> is not the state of a
/// random number generator" for any other text.
std::mt19937_64 randomStateFromText(const std::string& text, const std::string& what);

}  // namespace core
}  // namespace coder
