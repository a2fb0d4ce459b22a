#include "coder/core/best_policy.h"

#include <map>
#include <sstream>

#include "coder/core/error.h"

namespace coder {
namespace core {

bool BestPolicy::offer(int episode, std::int64_t updates, int successes, int episodes) {
  if (episodes < 1 || successes < 0 || successes > episodes || episode < 0 || updates < 0) {
    throw InvalidInput("best policy: an evaluation after episode " + std::to_string(episode) +
                       " (update " + std::to_string(updates) + ") with " +
                       std::to_string(successes) + " of " + std::to_string(episodes) +
                       " successes; expected episodes >= 1, successes in [0, episodes], and "
                       "episode and update >= 0");
  }
  // Rates compared as cross products: exact, whatever the episode counts.
  const bool better = empty() || static_cast<std::int64_t>(successes) * episodes_ >=
                                     static_cast<std::int64_t>(successes_) * episodes;
  if (better) {
    episode_ = episode;
    updates_ = updates;
    successes_ = successes;
    episodes_ = episodes;
  }
  return better;
}

std::string BestPolicy::toText() const {
  if (empty()) {
    return "";
  }
  std::ostringstream out;
  out << "episode " << episode_ << "\nupdates " << updates_ << "\nsuccesses " << successes_
      << "\nepisodes " << episodes_ << "\n";
  return out.str();
}

BestPolicy BestPolicy::fromText(const std::string& text, const std::string& source) {
  BestPolicy best;
  if (text.empty()) {
    return best;
  }
  std::map<std::string, std::int64_t> values;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    std::string key;
    std::int64_t value = 0;
    std::string rest;
    if (!(fields >> key >> value) || (fields >> rest)) {
      throw Error(source + ": line " + std::to_string(number) + " is not '<key> <whole number>'");
    }
    if (key != "episode" && key != "updates" && key != "successes" && key != "episodes") {
      throw Error(source + ": line " + std::to_string(number) + ": unknown key '" + key + "'");
    }
    values[key] = value;
  }
  for (const char* key : {"episode", "updates", "successes", "episodes"}) {
    if (values.count(key) == 0) {
      throw Error(source + ": no '" + key + "' line");
    }
  }
  try {
    best.offer(static_cast<int>(values["episode"]), values["updates"],
               static_cast<int>(values["successes"]), static_cast<int>(values["episodes"]));
  } catch (const InvalidInput& e) {
    throw Error(source + ": " + e.what());
  }
  return best;
}

}  // namespace core
}  // namespace coder
