#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "coder/core/error.h"

namespace coder {
namespace core {

/// A command line that cannot be run as given; the message names the option
/// and what was wrong with it (the tool prints it with its usage and exits 2).
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(message) {}
};

/// Reads the `--option [value]` arguments of coder's command-line tools, one
/// at a time, with strict values: a number is the whole argument ("2x" and
/// "1e9" are not whole numbers), and every error names the option.
///
///   CommandLine cl(argc, argv);
///   while (cl.next()) {
///     if (cl.option() == "--seed") seed = cl.integerIn(0, 1 << 30);
///     else if (cl.option() == "--no-aug") augment = false;
///     else cl.unknown();
///   }
class CommandLine {
 public:
  CommandLine(int argc, const char* const* argv);

  /// Moves to the next argument; false when none is left.
  bool next();

  /// The argument next() moved to, e.g. "--seed".
  const std::string& option() const { return option_; }

  /// Whether the argument asks for the usage text (--help or -h).
  bool isHelp() const { return option_ == "--help" || option_ == "-h"; }

  /// The option's value: the argument after it.
  /// @throws UsageError "option --seed needs a value" when none follows.
  std::string value();

  /// The option's value, checked by `problem`, which returns what is wrong
  /// with a value ("" when nothing is), e.g. CoderConfig::precisionError.
  /// @throws UsageError "option --precision: <problem>" when it is not "".
  std::string checkedValue(const std::function<std::string(const std::string&)>& problem);

  /// The value as an integer in [lo, hi].
  /// @throws UsageError "option --demos: '2x' is not a whole number" or
  ///         "option --demos: -3 is outside [0, 1000]".
  long long integerIn(long long lo, long long hi);

  /// The value as a real number in [lo, hi] (NaN is outside every range).
  /// @throws UsageError "option --demo-fraction: 'x' is not a number" or
  ///         "option --demo-fraction: 1.5 is outside [0, 1]".
  double realIn(double lo, double hi);

  /// @throws UsageError "unknown option --x", for the option no branch took.
  [[noreturn]] void unknown() const;

 private:
  int argc_;
  const char* const* argv_;
  int index_ = 0;
  std::string option_;
};

/// The scene a simulator tool starts from, named by --seed S (the reset seed
/// itself) or by --run-seed S --final-scene E (scene E, from 0, of the final
/// evaluation of a run trained with seed S: finalEvaluationSeed(S, E)).
///
///   SceneChoice scene;
///   ... in the read callback: if (!scene.read(cl)) { other options }
///   const std::uint64_t seed = scene.resetSeed(0);  // 0 when none was named
class SceneChoice {
 public:
  /// Takes the option `cl` is on when it is --seed, --run-seed or
  /// --final-scene (with its value); false for any other option.
  /// @throws UsageError for a value that is not a whole number in range.
  bool read(CommandLine& cl);

  /// Whether the command line named a scene either way.
  bool given() const { return seed_ >= 0 || run_seed_ >= 0 || final_scene_ >= 0; }

  /// The reset seed of the scene named, or `fallback` when none was.
  /// @throws UsageError "--run-seed and --final-scene go together and replace
  ///         --seed" when one comes without the other or with --seed.
  std::uint64_t resetSeed(std::uint64_t fallback) const;

 private:
  long long seed_ = -1;
  long long run_seed_ = -1;
  long long final_scene_ = -1;
};

/// A tool's whole command line: calls `read` once per argument (option()
/// set; it takes values and calls unknown() for what it does not know), then
/// `check` (if given) once, which throws UsageError for options that do not
/// go together. --help or -h prints `usage` on stdout; a UsageError prints
/// "<tool>: <message>" and `usage` on stderr.
/// @return the status the tool exits with, 0 after --help and 2 after an
///         error, or nothing when the command line was read and the tool goes on.
std::optional<int> readCommandLine(int argc, const char* const* argv, const std::string& tool,
                                   const std::string& usage,
                                   const std::function<void(CommandLine&)>& read,
                                   const std::function<void()>& check = nullptr);

}  // namespace core
}  // namespace coder
