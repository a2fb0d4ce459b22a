#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "coder/core/command_line.h"
#include "coder/core/training_loop.h"

namespace coder {
namespace core {
namespace {

// Runs `body` over a command line made of `args` (after the program name)
// and returns the UsageError's message, or "" when there was none.
template <typename Body>
std::string errorOf(const std::vector<const char*>& args, Body body) {
  std::vector<const char*> argv{"tool"};
  argv.insert(argv.end(), args.begin(), args.end());
  CommandLine cl(static_cast<int>(argv.size()), argv.data());
  try {
    while (cl.next()) {
      body(cl);
    }
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandLine, ReadsOptionsFlagsAndValuesInOrder) {
  std::vector<const char*> argv{"tool",   "--seed", "7",      "--no-aug",
                                "--rate", "0.25",   "--name", "pick up"};
  CommandLine cl(static_cast<int>(argv.size()), argv.data());
  ASSERT_TRUE(cl.next());
  EXPECT_EQ(cl.option(), "--seed");
  EXPECT_EQ(cl.integerIn(0, 10), 7);
  ASSERT_TRUE(cl.next());
  EXPECT_EQ(cl.option(), "--no-aug");
  ASSERT_TRUE(cl.next());
  EXPECT_DOUBLE_EQ(cl.realIn(0.0, 1.0), 0.25);
  ASSERT_TRUE(cl.next());
  EXPECT_EQ(cl.value(), "pick up");
  EXPECT_FALSE(cl.next());
  EXPECT_FALSE(cl.next());
}

TEST(CommandLine, AnEmptyCommandLineHasNoOptions) {
  std::vector<const char*> argv{"tool"};
  CommandLine cl(1, argv.data());
  EXPECT_FALSE(cl.next());
}

TEST(CommandLine, NamesTheOptionWhoseValueIsMissing) {
  EXPECT_EQ(errorOf({"--seed"}, [](CommandLine& cl) { cl.integerIn(0, 9); }),
            "option --seed needs a value");
  EXPECT_EQ(errorOf({"--out"}, [](CommandLine& cl) { cl.value(); }), "option --out needs a value");
}

TEST(CommandLine, AcceptsOnlyWholeNumbersInRange) {
  auto integer = [](const char* v) {
    return errorOf({"--demos", v}, [](CommandLine& cl) { cl.integerIn(0, 1000); });
  };
  EXPECT_EQ(integer("10"), "");
  EXPECT_EQ(integer("0"), "");
  EXPECT_EQ(integer("1000"), "");
  EXPECT_EQ(integer("2x"), "option --demos: '2x' is not a whole number");
  EXPECT_EQ(integer("1e3"), "option --demos: '1e3' is not a whole number");
  EXPECT_EQ(integer("2.5"), "option --demos: '2.5' is not a whole number");
  EXPECT_EQ(integer(""), "option --demos: '' is not a whole number");
  EXPECT_EQ(integer("99999999999999999999"),
            "option --demos: '99999999999999999999' is not a whole number");
  EXPECT_EQ(integer("-3"), "option --demos: -3 is outside [0, 1000]");
  EXPECT_EQ(integer("1001"), "option --demos: 1001 is outside [0, 1000]");
}

TEST(CommandLine, AcceptsOnlyRealNumbersInRange) {
  auto real = [](const char* v) {
    return errorOf({"--demo-fraction", v}, [](CommandLine& cl) { cl.realIn(0.0, 1.0); });
  };
  EXPECT_EQ(real("0.5"), "");
  EXPECT_EQ(real("1"), "");
  EXPECT_EQ(real("5e-1"), "");
  EXPECT_EQ(real("half"), "option --demo-fraction: 'half' is not a number");
  EXPECT_EQ(real("0.5x"), "option --demo-fraction: '0.5x' is not a number");
  EXPECT_EQ(real("1.5"), "option --demo-fraction: 1.5 is outside [0, 1]");
  EXPECT_EQ(real("nan"), "option --demo-fraction: nan is outside [0, 1]");
  EXPECT_EQ(real("-inf"), "option --demo-fraction: -inf is outside [0, 1]");
}

TEST(CommandLine, NamesTheProblemACheckFindsInAValue) {
  auto colour = [](const char* v) {
    std::string value;
    const std::string error = errorOf({"--colour", v}, [&value](CommandLine& cl) {
      value = cl.checkedValue([](const std::string& c) {
        return c == "red" || c == "green" ? "" : "'" + c + "' is not red or green";
      });
    });
    return error.empty() ? "value " + value : error;
  };
  EXPECT_EQ(colour("red"), "value red");
  EXPECT_EQ(colour("blue"), "option --colour: 'blue' is not red or green");
  EXPECT_EQ(
      errorOf({"--colour"},
              [](CommandLine& cl) { cl.checkedValue([](const std::string&) { return ""; }); }),
      "option --colour needs a value");
}

TEST(CommandLine, RecognisesHelpAndNamesUnknownOptions) {
  std::vector<const char*> argv{"tool", "-h", "--help", "--bogus"};
  CommandLine cl(static_cast<int>(argv.size()), argv.data());
  ASSERT_TRUE(cl.next());
  EXPECT_TRUE(cl.isHelp());
  ASSERT_TRUE(cl.next());
  EXPECT_TRUE(cl.isHelp());
  ASSERT_TRUE(cl.next());
  EXPECT_FALSE(cl.isHelp());
  try {
    cl.unknown();
    ADD_FAILURE() << "unknown() returned";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "unknown option --bogus");
  }
}

TEST(ReadCommandLine, HandsEveryOptionToTheToolAndGoesOn) {
  std::vector<const char*> argv{"tool", "--seed", "4", "--fast"};
  long long seed = 0;
  bool fast = false;
  const auto status =
      readCommandLine(4, argv.data(), "tool", "usage: tool\n", [&](CommandLine& cl) {
        if (cl.option() == "--seed") {
          seed = cl.integerIn(0, 9);
        } else if (cl.option() == "--fast") {
          fast = true;
        } else {
          cl.unknown();
        }
      });
  EXPECT_FALSE(status.has_value());
  EXPECT_EQ(seed, 4);
  EXPECT_TRUE(fast);
}

// The reset seed a SceneChoice reads from `args`, or its UsageError's message.
std::string sceneOf(const std::vector<const char*>& args) {
  SceneChoice scene;
  std::uint64_t seed = 0;
  const std::string error = errorOf(args, [&](CommandLine& cl) {
    if (!scene.read(cl)) {
      cl.unknown();
    }
  });
  if (!error.empty()) {
    return error;
  }
  try {
    seed = scene.resetSeed(77);
  } catch (const UsageError& e) {
    return e.what();
  }
  return (scene.given() ? "given " : "default ") + std::to_string(seed);
}

TEST(SceneChoice, NamesASceneBySeedOrByARunsFinalEvaluation) {
  EXPECT_EQ(sceneOf({}), "default 77");
  EXPECT_EQ(sceneOf({"--seed", "5"}), "given 5");
  EXPECT_EQ(sceneOf({"--run-seed", "3", "--final-scene", "7"}),
            "given " + std::to_string(finalEvaluationSeed(3, 7)));
  EXPECT_EQ(sceneOf({"--final-scene", "7", "--run-seed", "3"}),
            "given " + std::to_string(finalEvaluationSeed(3, 7)));
  EXPECT_NE(finalEvaluationSeed(3, 7), finalEvaluationSeed(3, 8));
  const std::string together = "--run-seed and --final-scene go together and replace --seed";
  EXPECT_EQ(sceneOf({"--run-seed", "3"}), together);
  EXPECT_EQ(sceneOf({"--final-scene", "0"}), together);
  EXPECT_EQ(sceneOf({"--seed", "1", "--run-seed", "3", "--final-scene", "0"}), together);
  EXPECT_EQ(sceneOf({"--final-scene", "-1"}), "option --final-scene: -1 is outside [0, 100000]");
  EXPECT_EQ(sceneOf({"--seed", "x"}), "option --seed: 'x' is not a whole number");
  EXPECT_EQ(sceneOf({"--scale", "2"}), "unknown option --scale");
}

TEST(ReadCommandLine, RunsTheCheckAfterTheLastOptionAndReportsItsError) {
  std::vector<const char*> argv{"tool", "--seed", "4"};
  std::vector<std::string> order;
  testing::internal::CaptureStderr();
  const auto status = readCommandLine(
      3, argv.data(), "coder_tool", "usage: coder_tool\n",
      [&](CommandLine& cl) {
        order.push_back(cl.option());
        cl.integerIn(0, 9);
      },
      [&] {
        order.push_back("check");
        throw UsageError("--seed wants --task");
      });
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "coder_tool: --seed wants --task\nusage: coder_tool\n");
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  EXPECT_EQ(order, (std::vector<std::string>{"--seed", "check"}));
  EXPECT_FALSE(readCommandLine(3, argv.data(), "coder_tool", "", [](CommandLine& cl) {
                 cl.integerIn(0, 9);
               }).has_value());
}

TEST(ReadCommandLine, PrintsTheUsageForHelpAndExitsZero) {
  std::vector<const char*> argv{"tool", "--seed", "4", "--help", "--bogus"};
  int calls = 0;
  testing::internal::CaptureStdout();
  const auto status =
      readCommandLine(5, argv.data(), "tool", "usage: tool [--seed S]\n", [&](CommandLine& cl) {
        ++calls;
        cl.integerIn(0, 9);
      });
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "usage: tool [--seed S]\n");
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0);
  EXPECT_EQ(calls, 1);  // nothing after --help is read
}

TEST(ReadCommandLine, NamesTheToolAndTheErrorAndExitsTwo) {
  std::vector<const char*> argv{"tool", "--bogus"};
  testing::internal::CaptureStderr();
  const auto status = readCommandLine(2, argv.data(), "coder_tool", "usage: coder_tool\n",
                                      [](CommandLine& cl) { cl.unknown(); });
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "coder_tool: unknown option --bogus\nusage: coder_tool\n");
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
}

}  // namespace
}  // namespace core
}  // namespace coder
