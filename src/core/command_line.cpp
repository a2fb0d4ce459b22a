#include "coder/core/command_line.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "coder/core/training_loop.h"

namespace coder {
namespace core {

CommandLine::CommandLine(int argc, const char* const* argv) : argc_(argc), argv_(argv) {}

bool CommandLine::next() {
  if (index_ + 1 >= argc_) {
    return false;
  }
  option_ = argv_[++index_];
  return true;
}

std::string CommandLine::value() {
  if (index_ + 1 >= argc_) {
    throw UsageError("option " + option_ + " needs a value");
  }
  return argv_[++index_];
}

std::string CommandLine::checkedValue(
    const std::function<std::string(const std::string&)>& problem) {
  std::string v = value();
  const std::string error = problem(v);
  if (!error.empty()) {
    throw UsageError("option " + option_ + ": " + error);
  }
  return v;
}

long long CommandLine::integerIn(long long lo, long long hi) {
  const std::string v = value();
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno == ERANGE) {
    throw UsageError("option " + option_ + ": '" + v + "' is not a whole number");
  }
  if (x < lo || x > hi) {
    throw UsageError("option " + option_ + ": " + v + " is outside [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  }
  return x;
}

double CommandLine::realIn(double lo, double hi) {
  const std::string v = value();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || errno == ERANGE) {
    throw UsageError("option " + option_ + ": '" + v + "' is not a number");
  }
  if (!(x >= lo && x <= hi)) {
    char range[64];
    std::snprintf(range, sizeof(range), "[%g, %g]", lo, hi);
    throw UsageError("option " + option_ + ": " + v + " is outside " + range);
  }
  return x;
}

void CommandLine::unknown() const { throw UsageError("unknown option " + option_); }

bool SceneChoice::read(CommandLine& cl) {
  const std::string& key = cl.option();
  if (key == "--seed") {
    seed_ = cl.integerIn(0, 4294967295LL);
  } else if (key == "--run-seed") {
    run_seed_ = cl.integerIn(0, 4294967295LL);
  } else if (key == "--final-scene") {
    final_scene_ = cl.integerIn(0, 100000);
  } else {
    return false;
  }
  return true;
}

std::uint64_t SceneChoice::resetSeed(std::uint64_t fallback) const {
  if ((run_seed_ >= 0) != (final_scene_ >= 0) || (final_scene_ >= 0 && seed_ >= 0)) {
    throw UsageError("--run-seed and --final-scene go together and replace --seed");
  }
  if (final_scene_ >= 0) {
    return finalEvaluationSeed(static_cast<std::uint64_t>(run_seed_),
                               static_cast<int>(final_scene_));
  }
  return seed_ >= 0 ? static_cast<std::uint64_t>(seed_) : fallback;
}

std::optional<int> readCommandLine(int argc, const char* const* argv, const std::string& tool,
                                   const std::string& usage,
                                   const std::function<void(CommandLine&)>& read,
                                   const std::function<void()>& check) {
  CommandLine cl(argc, argv);
  try {
    while (cl.next()) {
      if (cl.isHelp()) {
        std::printf("%s", usage.c_str());
        return 0;
      }
      read(cl);
    }
    if (check) {
      check();
    }
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\n%s", tool.c_str(), e.what(), usage.c_str());
    return 2;
  }
  return std::nullopt;
}

}  // namespace core
}  // namespace coder
