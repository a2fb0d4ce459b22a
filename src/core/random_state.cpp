#include "coder/core/random_state.h"

#include <sstream>

#include "coder/core/error.h"

namespace coder {
namespace core {

std::string randomStateToText(const std::mt19937_64& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

std::mt19937_64 randomStateFromText(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::mt19937_64 rng;
  if (!(in >> rng)) {
    throw Error(what + " is not the state of a random number generator");
  }
  return rng;
}

}  // namespace core
}  // namespace coder
