// coder_experiment: one seeded, resumable CoDER / RAD / BC run on the
// simulator, in-process (the same loop and libraries as the ROS nodes).
//
//   coder_experiment --task pickup --method coder --demos 10 --seed 0 --episodes 80
//                    [--no-pretrain] [--no-aug] [--precision bf16] [--updates-per-step 4]
//                    [--demo-fraction 0.5] [--critic-lr 5e-4] [--critic-tau 0.005]
//                    [--actor-lr 5e-4] [--critic-target-max 100] [--actor-bc-weight 0.4]
//                    [--actor-bc-decay-updates 12000] [--actor-bc-demos-only]
//                    [--actor-bc-rewarded-only] [--actor-bc-unfiltered] [--actor-bc-keep-demos]
//                    [--critic-layer-norm]
//                    [--grasp-hold-steps 0] (pickup and move: how long the scripted
//                    expert of the demos holds the closed gripper still before lifting)
//                    (each such override also names the default run dir)
//                    [--run-dir runs/pickup_coder_s0]
//                    [--eval-every 10] [--eval-episodes 10] [--final-eval 30]
//                    [--config config/coder.yaml] [--checkpoint-every 5] [--threads 2]
//
// The run directory holds episodes.csv, evals.csv, train.csv, pretrain.csv,
// command.txt and machine.txt (a line per start: its command; its CPU, bf16 and
// LibTorch), the replay log, checkpoint.pt + loop_state.txt (+ log_rows.txt: how many rows
// each CSV had at that checkpoint), and summary.yaml at the end. Running the
// same command again resumes an interrupted run; the CSVs lose the rows logged
// after the checkpoint, whose episodes the run plays again. A finished CoDER or
// RAD run given more --episodes than it trained goes on training from its last
// checkpoint to the new count and evaluates its final policy again (evals.csv
// then holds both final evaluations; summary.yaml is the later one's). A
// resume or extension learns with the settings run_settings.yaml recorded at
// the start, or is refused.
// SIGINT or SIGTERM stops a run at the end of its current training episode,
// with a checkpoint there (a second signal ends it at once): resumed, it
// goes on exactly as if it had not stopped.
//
// The periodic evaluations (after every --eval-every episodes, the last
// included) play scenes of their own; the policy that did best in them (the
// later one on a tie) is kept as best_checkpoint.pt, recorded in
// best_policy.txt, and given the final evaluation's scenes too at the end
// (best_episodes.csv; summary.yaml's best_policy_* lines). The final policy
// remains the run's result; the best one shows whether a run learned its
// task and then lost part of it (coder_sim_view --checkpoint replays it).
#include <sys/stat.h>

#include <csignal>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "coder/core/atomic_file.h"
#include "coder/core/best_policy.h"
#include "coder/core/coder_config.h"
#include "coder/core/command_line.h"
#include "coder/core/critic_watch.h"
#include "coder/core/csv_log.h"
#include "coder/core/error.h"
#include "coder/core/metrics.h"
#include "coder/core/training_loop.h"
#include "coder/learning/sac_agent.h"
#include "coder/learning/torch_runtime.h"
#include "coder/replay/replay_buffer.h"
#include "coder/sim/sim_env.h"
#include "coder/sim/task.h"
#include "coder/sim/xarm_sim.h"

namespace {

using coder::core::LoopState;
using coder::core::Metrics;

// The signal that asked the run to stop; 0 while none has.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void onStopSignal(int signal) { g_stop_signal = signal; }

// SIGINT and SIGTERM ask for a stop at the next checkpoint; the handler
// resets itself, so a second signal ends the process at once.
void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// A number in the config that one run may set from the command line: its
// option, the suffix it adds to the default run directory's name, the range
// the option accepts, and the field it replaces. The table's order is the
// order of the suffixes, so it only grows at the end (run directories of
// earlier runs keep their names).
struct Override {
  const char* option;
  const char* suffix;
  double min;
  double max;
  double& (*field)(coder::core::CoderConfig&);
};

const Override kOverrides[] = {
    {"--updates-per-step", "ups", 0.0, coder::core::SacConfig::kMaxUpdatesPerStep,
     [](coder::core::CoderConfig& c) -> double& { return c.sac.updates_per_step; }},
    {"--demo-fraction", "df", 0.0, 1.0,
     [](coder::core::CoderConfig& c) -> double& { return c.replay.demo_fraction; }},
    {"--critic-lr", "clr", 1e-7, 1.0,
     [](coder::core::CoderConfig& c) -> double& { return c.sac.critic_lr; }},
    {"--critic-tau", "ctau", 1e-5, 1.0,
     [](coder::core::CoderConfig& c) -> double& { return c.sac.critic_tau; }},
    {"--actor-lr", "alr", 1e-7, 1.0,
     [](coder::core::CoderConfig& c) -> double& { return c.sac.actor_lr; }},
    {"--critic-target-max", "qmax", 0.0, 1e12,
     [](coder::core::CoderConfig& c) -> double& { return c.sac.critic_target_max; }},
    {"--actor-bc-weight", "abc", 0.0, 1e6,
     [](coder::core::CoderConfig& c) -> double& { return c.sac.actor_bc_weight; }},
    {"--actor-bc-decay-updates", "abcd", 0.0, 1e12,
     [](coder::core::CoderConfig& c) -> double& { return c.sac.actor_bc_decay_updates; }},
};
constexpr std::size_t kOverrideCount = sizeof(kOverrides) / sizeof(kOverrides[0]);

// A yes/no setting of the config that one run may turn on from the command
// line: its option, the suffix it adds to the default run directory's name
// (after the numbers'), and the field it sets. Grows at the end, like
// kOverrides.
struct Switch {
  const char* option;
  const char* suffix;
  bool& (*field)(coder::core::CoderConfig&);
};

const Switch kSwitches[] = {
    {"--actor-bc-demos-only", "abcdemos",
     [](coder::core::CoderConfig& c) -> bool& { return c.sac.actor_bc_demos_only; }},
    {"--actor-bc-rewarded-only", "abcrew",
     [](coder::core::CoderConfig& c) -> bool& { return c.sac.actor_bc_rewarded_only; }},
    {"--actor-bc-unfiltered", "abcunf",
     [](coder::core::CoderConfig& c) -> bool& { return c.sac.actor_bc_unfiltered; }},
    {"--actor-bc-keep-demos", "abckeep",
     [](coder::core::CoderConfig& c) -> bool& { return c.sac.actor_bc_keep_demos; }},
    {"--critic-layer-norm", "cln",
     [](coder::core::CoderConfig& c) -> bool& { return c.critic.layer_norm; }},
};
constexpr std::size_t kSwitchCount = sizeof(kSwitches) / sizeof(kSwitches[0]);

struct Args {
  std::string task = "pickup";
  std::string method = "coder";
  int demos = 10;
  std::uint64_t seed = 0;
  int episodes = 80;
  bool pretrain = true;
  bool augment = true;
  std::vector<bool> switches;     // one per kSwitches entry; true: turned on
  std::string precision;          // empty: the config's
  std::vector<double> overrides;  // one per kOverrides entry; negative: the config's
  int threads = 0;                // 0: the config's
  int grasp_hold_steps = -1;      // negative: config/tasks/<task>.yaml's (pickup and move)
  std::string run_dir;
  int eval_every = 10;
  int eval_episodes = 10;
  int final_eval = 30;
  int checkpoint_every = 5;
  std::string config = std::string(CODER_SOURCE_DIR) + "/config/coder.yaml";
};

const char* const kUsage =
    "usage: coder_experiment --task T --method coder|rad|bc [--demos N] [--seed S] "
    "[--episodes N] [--no-pretrain] [--no-aug] [--precision fp32|bf16|auto] "
    "[--updates-per-step X] [--demo-fraction F] [--critic-lr X] [--critic-tau X] [--actor-lr X] "
    "[--critic-target-max X] [--actor-bc-weight X] [--actor-bc-decay-updates N] "
    "[--actor-bc-demos-only] [--actor-bc-rewarded-only] [--actor-bc-unfiltered] "
    "[--actor-bc-keep-demos] [--critic-layer-norm] [--grasp-hold-steps N] [--run-dir D] "
    "[--eval-every N] [--eval-episodes N] [--final-eval N] [--checkpoint-every N] [--config F] "
    "[--threads N]\n";

// The entry of kSwitches for an option, or null.
const Switch* findSwitch(const std::string& option) {
  for (const Switch& s : kSwitches) {
    if (option == s.option) {
      return &s;
    }
  }
  return nullptr;
}

// The entry of kOverrides for an option, or null.
const Override* findOverride(const std::string& option) {
  for (const Override& o : kOverrides) {
    if (option == o.option) {
      return &o;
    }
  }
  return nullptr;
}

// Reads the options; exits with the usage text on --help (0) or a bad one (2).
Args parse(int argc, char** argv) {
  Args a;
  a.overrides.assign(kOverrideCount, -1.0);
  a.switches.assign(kSwitchCount, false);
  const auto status = coder::core::readCommandLine(
      argc, argv, "coder_experiment", kUsage, [&](coder::core::CommandLine& cl) {
        const std::string& key = cl.option();
        if (key == "--task") {
          a.task = cl.value();
        } else if (key == "--method") {
          a.method = cl.value();
        } else if (key == "--demos") {
          a.demos = static_cast<int>(cl.integerIn(0, 1000));
        } else if (key == "--seed") {
          a.seed = static_cast<std::uint64_t>(cl.integerIn(0, 4294967295LL));
        } else if (key == "--episodes") {
          a.episodes = static_cast<int>(cl.integerIn(0, 1000000));
        } else if (key == "--no-pretrain") {
          a.pretrain = false;
        } else if (key == "--no-aug") {
          a.augment = false;
        } else if (const Switch* sw = findSwitch(key)) {
          a.switches[static_cast<std::size_t>(sw - kSwitches)] = true;
        } else if (key == "--precision") {
          a.precision = cl.checkedValue(coder::core::CoderConfig::precisionError);
        } else if (const Override* o = findOverride(key)) {
          a.overrides[static_cast<std::size_t>(o - kOverrides)] = cl.realIn(o->min, o->max);
        } else if (key == "--grasp-hold-steps") {
          a.grasp_hold_steps = static_cast<int>(cl.integerIn(0, 20));
        } else if (key == "--threads") {
          a.threads = static_cast<int>(cl.integerIn(1, coder::core::CoderConfig::kMaxThreads));
        } else if (key == "--run-dir") {
          a.run_dir = cl.value();
        } else if (key == "--eval-every") {
          a.eval_every = static_cast<int>(cl.integerIn(0, 1000000));
        } else if (key == "--eval-episodes") {
          a.eval_episodes = static_cast<int>(cl.integerIn(0, 100000));
        } else if (key == "--final-eval") {
          a.final_eval = static_cast<int>(cl.integerIn(0, 100000));
        } else if (key == "--checkpoint-every") {
          a.checkpoint_every = static_cast<int>(cl.integerIn(1, 1000000));
        } else if (key == "--config") {
          a.config = cl.value();
        } else {
          cl.unknown();
        }
      });
  if (status) {
    std::exit(*status);
  }
  if (a.method == "rad") {
    a.demos = 0;
    a.pretrain = false;
  }
  if (a.run_dir.empty()) {
    a.run_dir = "runs/" + a.task + "_" + a.method + "_d" + std::to_string(a.demos) +
                (a.pretrain ? "" : "_nopre") + (a.augment ? "" : "_noaug") +
                (a.precision.empty() ? "" : "_" + a.precision);
    for (std::size_t i = 0; i < kOverrideCount; ++i) {
      if (a.overrides[i] >= 0.0) {
        char value[40];
        std::snprintf(value, sizeof(value), "_%s%g", kOverrides[i].suffix, a.overrides[i]);
        a.run_dir += value;
      }
    }
    for (std::size_t i = 0; i < kSwitchCount; ++i) {
      if (a.switches[i]) {
        a.run_dir += std::string("_") + kSwitches[i].suffix;
      }
    }
    if (a.grasp_hold_steps >= 0) {
      a.run_dir += "_ghs" + std::to_string(a.grasp_hold_steps);
    }
    a.run_dir += "_s" + std::to_string(a.seed);
  }
  return a;
}

void makeDirectories(const std::string& path) {
  std::string partial;
  for (std::size_t i = 0; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      if (!partial.empty()) {
        ::mkdir(partial.c_str(), 0755);
      }
    }
    if (i < path.size()) {
      partial += path[i];
    }
  }
}

// The run's CSV logs: the observer opens them in this order, and log_rows.txt
// names them.
enum LogId { kEpisodesLog, kEvalsLog, kTrainLog, kPretrainLog, kBestLog, kLogCount };
struct LogSpec {
  const char* file;
  const char* header;
};
const LogSpec kLogs[kLogCount] = {
    {"episodes.csv", "kind,index,success,return,steps,wall_time,env_steps,updates,elapsed"},
    {"evals.csv", "after_episode,successes,episodes,rate,final,updates,elapsed"},
    {"train.csv", coder::core::kTrainLogColumns},
    {"pretrain.csv", "iteration,loss,accuracy,elapsed"},
    // The best policy's final-evaluation episodes, as episodes.csv has them.
    {"best_episodes.csv", "kind,index,success,return,steps,wall_time,env_steps,updates,elapsed"},
};
const char* const kStateMark = "loop state:\n";

bool isLogName(const std::string& name) {
  return std::any_of(std::begin(kLogs), std::end(kLogs),
                     [&](const LogSpec& log) { return name == log.file; });
}

// log_rows.txt: the CSVs' row counts, then the loop state they belong to.
std::string logRowsText(const std::vector<coder::core::CsvLog>& logs,
                        const std::string& state_text) {
  std::string text;
  for (int i = 0; i < kLogCount; ++i) {
    text += std::string(kLogs[i].file) + " " + std::to_string(logs[i].rows()) + "\n";
  }
  return text + kStateMark + state_text;
}

// Cuts the CSVs back to what they held at the checkpoint being resumed, if
// log_rows.txt belongs to that checkpoint (a kill between writing it and
// loop_state.txt leaves the rows as they are). Prints what it dropped.
void dropRowsAfterCheckpoint(const std::string& run_dir, const std::string& state_text) {
  const std::string path = run_dir + "/log_rows.txt";
  if (!std::ifstream(path).good()) {
    return;
  }
  const std::string text = coder::core::AtomicFile::read(path);
  const std::size_t mark = text.find(kStateMark);
  if (mark == std::string::npos || text.substr(mark + std::strlen(kStateMark)) != state_text) {
    std::printf(
        "resuming: %s is not from the checkpoint in loop_state.txt; the logs keep "
        "every row\n",
        path.c_str());
    return;
  }
  std::istringstream in(text.substr(0, mark));
  std::string name;
  std::size_t rows = 0;
  std::string dropped;
  while (in >> name >> rows) {
    if (!isLogName(name)) {
      throw coder::Error(path + ": unknown log '" + name + "'");
    }
    const std::size_t n = coder::core::CsvLog::keepRows(run_dir + "/" + name, rows);
    if (n > 0) {
      dropped += (dropped.empty() ? "" : ", ") + name + " " + std::to_string(n);
    }
  }
  if (!dropped.empty()) {
    std::printf("resuming: dropped the log rows written after the checkpoint (%s)\n",
                dropped.c_str());
  }
}

class RunObserver : public coder::core::LoopObserver {
 public:
  RunObserver(const Args& args, const coder::core::SacConfig& sac, coder::learning::SacAgent* agent,
              LoopState* state)
      : args_(args),
        agent_(agent),
        state_(state),
        critic_watch_(sac.critic_loss_window, sac.critic_loss_alarm),
        start_(std::chrono::steady_clock::now()),
        base_elapsed_(state->wall_time) {
    logs_.reserve(kLogCount);
    for (const LogSpec& log : kLogs) {
      logs_.emplace_back(args.run_dir + "/" + log.file, log.header);
    }
    const std::string best_path = args.run_dir + "/best_policy.txt";
    if (std::ifstream(best_path).good()) {
      best_ =
          coder::core::BestPolicy::fromText(coder::core::AtomicFile::read(best_path), best_path);
    }
  }

  double elapsed() const {
    return base_elapsed_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  void onEpisode(const std::string& kind, int index, const coder::core::EpisodeOutcome& o,
                 const LoopState& state, std::int64_t updates) override {
    logEpisode(kEpisodesLog, kind, index, o, updates);
    if (kind == "train" && o.success && state_->first_success_episode < 0) {
      state_->first_success_episode = state.episode;
      state_->first_success_wall_time = elapsed();
    }
    if (kind != "eval") {
      std::printf(
          "[%7.0f s] %-5s %3d  success %d  return %.0f  steps %2d  env_steps %6llu  "
          "updates %6lld\n",
          elapsed(), kind.c_str(), index, o.success ? 1 : 0, o.episode_return, o.steps,
          static_cast<unsigned long long>(state_->env_steps), static_cast<long long>(updates));
      std::fflush(stdout);
    }
  }

  void logEpisode(LogId log, const std::string& kind, int index,
                  const coder::core::EpisodeOutcome& o, std::int64_t updates) {
    logs_[log].row() << kind << "," << index << "," << (o.success ? 1 : 0) << ","
                     << o.episode_return << "," << o.steps << "," << o.wall_time << ","
                     << state_->env_steps << "," << updates << "," << elapsed() << "\n";
    logs_[log].flush();
  }

  // Plays the final evaluation's `episodes` scenes with the policy `best`
  // names, logging each with logEpisode(kBestLog, ...); returns the successes.
  using BestEvaluator = std::function<int(const coder::core::BestPolicy& best, int episodes)>;
  void setBestEvaluator(BestEvaluator evaluate) { evaluate_best_ = std::move(evaluate); }

  void onEvaluation(int after, int successes, int episodes, bool final) override {
    logs_[kEvalsLog].row() << after << "," << successes << "," << episodes << ","
                           << (episodes > 0 ? static_cast<double>(successes) / episodes : 0.0)
                           << "," << (final ? 1 : 0) << "," << agent_->updates() << "," << elapsed()
                           << "\n";
    logs_[kEvalsLog].flush();
    std::printf("[%7.0f s] %s evaluation after %d episodes: %d/%d successes\n", elapsed(),
                final ? "final" : "periodic", after, successes, episodes);
    std::fflush(stdout);
    if (final) {
      final_successes_ = successes;
      final_episodes_ = episodes;
      // Before the loop marks the run finished, so that a kill in between
      // resumes into both evaluations again.
      if (!best_.empty() && episodes > 0) {
        best_final_successes_ = best_.episode() == after ? successes
                                : evaluate_best_         ? evaluate_best_(best_, episodes)
                                                         : -1;
      }
    } else if (episodes > 0 && best_.offer(after, agent_->updates(), successes, episodes)) {
      // The checkpoint first: a kill between the two writes leaves a record
      // that names an older update count than the file, which the end of
      // the run notices instead of evaluating the wrong policy.
      agent_->save(args_.run_dir + "/best_checkpoint.pt");
      coder::core::AtomicFile::write(args_.run_dir + "/best_policy.txt", best_.toText());
    }
  }

  void onPretrain(int iteration, int total, const Metrics& m) override {
    loss_sum_ += coder::core::metric(m, "contrastive_loss");
    acc_sum_ += coder::core::metric(m, "contrastive_accuracy");
    if (++count_ == 20 || iteration == total) {
      logs_[kPretrainLog].row() << iteration << "," << loss_sum_ / count_ << ","
                                << acc_sum_ / count_ << "," << elapsed() << "\n";
      logs_[kPretrainLog].flush();
      if (iteration % 200 == 0 || iteration == total) {
        std::printf("[%7.0f s] pretrain %4d/%d  contrastive loss %.3f  accuracy %.2f\n", elapsed(),
                    iteration, total, loss_sum_ / count_, acc_sum_ / count_);
        std::fflush(stdout);
      }
      loss_sum_ = acc_sum_ = 0.0;
      count_ = 0;
    }
  }

  void onUpdate(std::int64_t updates, const Metrics& m) override {
    const std::string warning = critic_watch_.add(updates, coder::core::metric(m, "critic_loss"));
    if (!warning.empty()) {
      char line[600];
      std::snprintf(line, sizeof(line), "[%7.0f s] warning: %s\n", elapsed(), warning.c_str());
      std::fputs(line, stdout);
      std::fflush(stdout);
      // Kept beside the CSVs, across resumes, for whoever reads the run later.
      std::ofstream(args_.run_dir + "/warnings.log", std::ios::app) << line;
    }
    if (updates % 50 == 0) {
      logs_[kTrainLog].row() << coder::core::trainLogRow(updates, m, elapsed());
      logs_[kTrainLog].flush();
    }
  }

  bool stopRequested() override { return g_stop_signal != 0; }

  void onCheckpoint(const LoopState& state) override {
    const bool phase_end = state.episode == 0 || state.finished || g_stop_signal != 0;
    if (!phase_end && state.episode % args_.checkpoint_every != 0) {
      return;
    }
    LoopState saved = state;
    saved.wall_time = elapsed();
    saved.first_success_episode = state_->first_success_episode;
    saved.first_success_wall_time = state_->first_success_wall_time;
    agent_->save(args_.run_dir + "/checkpoint.pt");
    coder::core::AtomicFile::write(args_.run_dir + "/log_rows.txt",
                                   logRowsText(logs_, saved.toText()));
    coder::core::AtomicFile::write(args_.run_dir + "/loop_state.txt", saved.toText());
  }

  int finalSuccesses() const { return final_successes_; }
  int finalEpisodes() const { return final_episodes_; }
  const coder::core::BestPolicy& best() const { return best_; }
  /// The best policy's final-evaluation successes; -1 when none was evaluated.
  int bestFinalSuccesses() const { return best_final_successes_; }

 private:
  const Args& args_;
  coder::learning::SacAgent* agent_;
  LoopState* state_;
  coder::core::CriticWatch critic_watch_;
  std::vector<coder::core::CsvLog> logs_;  // indexed by LogId, opened from kLogs
  std::chrono::steady_clock::time_point start_;
  double base_elapsed_;
  double loss_sum_ = 0.0, acc_sum_ = 0.0;
  int count_ = 0;
  int final_successes_ = -1;
  int final_episodes_ = 0;
  coder::core::BestPolicy best_;
  BestEvaluator evaluate_best_;
  int best_final_successes_ = -1;
};

// Forwards the best policy's evaluation episodes to the run's best log.
class BestEvalObserver : public coder::core::LoopObserver {
 public:
  BestEvalObserver(RunObserver* run, std::int64_t updates) : run_(run), updates_(updates) {}
  void onEpisode(const std::string& kind, int index, const coder::core::EpisodeOutcome& o,
                 const LoopState& /*state*/, std::int64_t /*updates*/) override {
    run_->logEpisode(kBestLog, kind, index, o, updates_);
  }

 private:
  RunObserver* run_;
  std::int64_t updates_;
};

// The final evaluation's successes of the policy in best_checkpoint.pt, on
// the final policy's scenes; -1, with the reason on stderr, when the file is
// not the policy best_policy.txt names.
int evaluateBestPolicy(const Args& args, const coder::core::CoderConfig& config,
                       const coder::core::LoopOptions& options, coder::sim::SimEnv* env,
                       coder::replay::ReplayBuffer* buffer, RunObserver* observer,
                       const coder::core::BestPolicy& best, int episodes) {
  const std::string path = args.run_dir + "/best_checkpoint.pt";
  coder::learning::SacAgent agent(config);
  agent.load(path);
  if (agent.updates() != best.updates()) {
    std::fprintf(stderr,
                 "coder_experiment: %s holds the policy of update %lld but best_policy.txt names "
                 "update %lld (a run killed between the two writes); the best policy is not "
                 "evaluated\n",
                 path.c_str(), static_cast<long long>(agent.updates()),
                 static_cast<long long>(best.updates()));
    return -1;
  }
  BestEvalObserver log(observer, best.updates());
  coder::core::TrainingLoop loop(env, &agent, buffer, config, options, &log);
  const int successes = loop.evaluate(episodes, coder::core::finalEvaluationSeed(options.seed, 0),
                                      best.episode(), true);
  std::printf(
      "[%7.0f s] best policy (after %d episodes, %d/%d in the periodic evaluations): "
      "%d/%d final successes\n",
      observer->elapsed(), best.episode(), best.successes(), best.episodes(), successes, episodes);
  std::fflush(stdout);
  return successes;
}

// `text` as a double-quoted YAML scalar (a CPU model name may hold ": " or "#").
std::string yamlQuoted(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      quoted += '\\';
    }
    quoted += c;
  }
  return quoted + "\"";
}

// A run trains on one simulator scene revision from start to end: a new run
// records this build's revision in sim_revision.txt, and a resumed run that
// will train on must name the same one there. A run directory without the
// file was started before revisions were recorded (revision 2 or earlier).
std::string sceneRevisionPath(const std::string& run_dir) { return run_dir + "/sim_revision.txt"; }

void recordSceneRevision(const std::string& run_dir) {
  coder::core::AtomicFile::write(sceneRevisionPath(run_dir),
                                 std::to_string(coder::sim::kSceneRevision) + "\n");
}

void checkSceneRevision(const std::string& run_dir) {
  const std::string path = sceneRevisionPath(run_dir);
  const int here = coder::sim::kSceneRevision;
  const std::string advice = ", this coder_experiment simulates revision " + std::to_string(here) +
                             "; finish it with the build it started with, or give a new --run-dir";
  std::ifstream in(path);
  if (!in.good()) {
    throw coder::Error("resuming " + run_dir +
                       ": it was started before simulator revisions were recorded (revision 2 "
                       "or earlier; no sim_revision.txt)" +
                       advice);
  }
  int theirs = -1;
  if (!(in >> theirs) || theirs < 1) {
    throw coder::Error(path + ": not a simulator revision (a whole number >= 1)");
  }
  if (theirs != here) {
    throw coder::Error("resuming " + run_dir + ": it was started on simulator revision " +
                       std::to_string(theirs) + advice);
  }
}

// What a run learns with, as `key: value` lines: the options and config
// values summary.yaml reports, less the ones a later start may change
// (--episodes, --threads, the evaluation and checkpoint schedules).
std::string runSettingsText(const Args& args, const coder::core::CoderConfig& config,
                            const coder::core::LoopOptions& options,
                            const coder::sim::TaskConfig& task_config, bool grasps) {
  const auto yes = [](bool b) { return std::string(b ? "true" : "false"); };
  std::ostringstream out;
  out << "task: " << args.task << "\nmethod: " << args.method << "\ndemos: " << args.demos
      << "\npretrain: " << yes(options.pretrain) << "\naugmentation: " << yes(args.augment)
      << "\nprecision: " << config.precision
      << "\nupdates_per_step: " << config.sac.updates_per_step
      << "\ndemo_fraction: " << config.replay.demo_fraction
      << "\ncritic_lr: " << config.sac.critic_lr << "\ncritic_tau: " << config.sac.critic_tau
      << "\nactor_lr: " << config.sac.actor_lr
      << "\ncritic_target_max: " << config.sac.critic_target_max
      << "\nactor_bc_weight: " << config.sac.actor_bc_weight
      << "\nactor_bc_decay_updates: " << config.sac.actor_bc_decay_updates
      << "\nactor_bc_demos_only: " << yes(config.sac.actor_bc_demos_only)
      << "\nactor_bc_rewarded_only: " << yes(config.sac.actor_bc_rewarded_only)
      << "\nactor_bc_unfiltered: " << yes(config.sac.actor_bc_unfiltered)
      << "\nactor_bc_keep_demos: " << yes(config.sac.actor_bc_keep_demos)
      << "\ncritic_layer_norm: " << yes(config.critic.layer_norm)
      << (grasps ? "\ngrasp_hold_steps: " + std::to_string(task_config.grasp_hold_steps)
                 : std::string())
      << "\nseed: " << args.seed << "\n";
  return out.str();
}

// The tasks whose scripted expert grasps an object and holds it
// (--grasp-hold-steps), as "pickup and move".
std::string tasksWithScriptedGrasp() {
  std::vector<std::string> names;
  for (const auto& name : coder::sim::Task::names()) {
    if (coder::sim::Task::make(name, coder::sim::TaskConfig{})->hasScriptedGrasp()) {
      names.push_back(name);
    }
  }
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return list;
}

std::string runSettingsPath(const std::string& run_dir) { return run_dir + "/run_settings.yaml"; }

// The `key: value` lines of settings text, in order.
std::vector<std::pair<std::string, std::string>> settingLines(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos) {
      lines.emplace_back(line, "");
    } else {
      lines.emplace_back(line.substr(0, colon), line.substr(colon + 2));
    }
  }
  return lines;
}

// Settings that run_settings.yaml gained after runs began to record it,
// each with the value every run started before then learned with: such a
// run resumes under a command that gives that value.
const std::pair<const char*, const char*> kLaterSettings[] = {
    {"actor_bc_keep_demos", "false"},
    {"critic_layer_norm", "false"},
};

// A resumed run that will train on must learn with what it started with:
// run_settings.yaml, written when it started, against this command's
// settings. A run started before the record was kept is resumed unchecked.
void checkRunSettings(const std::string& run_dir, const std::string& settings) {
  const std::string path = runSettingsPath(run_dir);
  if (!std::ifstream(path).good()) {
    std::printf(
        "resuming %s: it has no run_settings.yaml (started before runs recorded "
        "them), so its options are not checked against this command's\n",
        run_dir.c_str());
    return;
  }
  const auto theirs = settingLines(coder::core::AtomicFile::read(path));
  const auto ours = settingLines(settings);
  const std::map<std::string, std::string> started(theirs.begin(), theirs.end());
  const std::map<std::string, std::string> now(ours.begin(), ours.end());
  std::string differences;
  for (const auto& [key, value] : ours) {
    const auto it = started.find(key);
    if (it == started.end() &&
        std::any_of(std::begin(kLaterSettings), std::end(kLaterSettings), [&](const auto& later) {
          return key == later.first && value == later.second;
        })) {
      continue;  // recorded before the setting existed, and learning as it did then
    }
    const std::string then = it == started.end() ? "(not recorded)" : it->second;
    if (then != value) {
      differences += "; " + key + " " + then + " at its start, " + value + " now";
    }
  }
  for (const auto& [key, value] : theirs) {
    if (now.count(key) == 0) {
      differences += "; " + key + " " + value + " at its start, not set now";
    }
  }
  if (!differences.empty()) {
    throw coder::InvalidInput("resuming " + run_dir +
                              ": this command learns with other settings "
                              "than the run started with (" +
                              path + ")" + differences +
                              "; give the options it started with (command.txt, first line), "
                              "or a new --run-dir (nothing was changed)");
  }
}

// A fresh run cuts every episode from its replay, the transitions a run
// killed before its first checkpoint stored. Such a run recorded its
// simulator revision before storing any; replay files in a run directory
// without that record are not a run's, and are refused, not cut.
void refuseForeignReplay(const std::string& run_dir) {
  if (std::ifstream(sceneRevisionPath(run_dir)).good()) {
    return;
  }
  const std::string replay = run_dir + "/replay";
  std::error_code error;
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(replay, error)) {
    files += entry.is_regular_file() ? 1 : 0;
  }
  if (files > 0) {
    throw coder::Error(replay + " holds " + std::to_string(files) +
                       " file(s) that no run started in " + run_dir +
                       " wrote (it has no loop_state.txt or sim_revision.txt); a new run "
                       "there would remove their transitions: move them away or give "
                       "another --run-dir (nothing was removed)");
  }
}

// Says on stderr that a number given on the command line does not apply to
// this run (why: the reason), which sets it to 0 instead. A default run
// directory's name still carries the option, as it carries every option
// given.
void warnUnused(const Args& args, const std::string& option, const std::string& why) {
  for (std::size_t i = 0; i < kOverrideCount; ++i) {
    if (option == kOverrides[i].option && args.overrides[i] > 0.0) {
      std::fprintf(stderr,
                   "coder_experiment: warning: %s %g does not apply to this run (%s); it uses 0\n",
                   option.c_str(), args.overrides[i], why.c_str());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  try {
    coder::core::CoderConfig config = coder::core::CoderConfig::load(args.config);
    config.seed = static_cast<int>(args.seed);
    config.augmentation.random_crop = args.augment;
    for (std::size_t i = 0; i < kSwitchCount; ++i) {
      if (args.switches[i]) {
        kSwitches[i].field(config) = true;
      }
    }
    if (!args.precision.empty()) {
      config.precision = args.precision;
    }
    for (std::size_t i = 0; i < kOverrideCount; ++i) {
      if (args.overrides[i] >= 0.0) {
        kOverrides[i].field(config) = args.overrides[i];
      }
    }
    // The demo share applies only where SAC samples demos: not to RAD or a
    // run without demos (the buffer then samples uniformly anyway) nor to BC
    // (no SAC batches), so their config, and summary.yaml, say 0.
    if (args.method != "coder" || args.demos == 0) {
      warnUnused(args, "--demo-fraction",
                 args.method == "bc"    ? "BC trains on no SAC batches"
                 : args.method == "rad" ? "RAD has no demos"
                                        : "--demos 0");
      config.replay.demo_fraction = 0.0;
    }
    // The cloning term is CoDER's: RAD is the paper's SAC baseline (its
    // actor loss is SAC's own) and BC has no SAC actor loss, so both run
    // without it whatever the config says, and summary.yaml says 0.
    if (args.method != "coder") {
      warnUnused(args, "--actor-bc-weight",
                 "the cloning term is CoDER's; --method " + args.method + " runs without it");
      config.sac.actor_bc_weight = 0.0;
    }
    // BC trains no critic: its summary.yaml says the critic's LayerNorm is off.
    if (args.method == "bc" && config.critic.layer_norm) {
      std::fprintf(stderr,
                   "coder_experiment: warning: the critic's LayerNorm (--critic-layer-norm or "
                   "critic.layer_norm) does not apply to BC, which trains no critic\n");
      config.critic.layer_norm = false;
    }
    if (args.threads > 0) {
      config.threads = args.threads;
    }
    coder::learning::TorchRuntime::configure(config.threads);
    config.precision =
        coder::learning::TorchRuntime::resolvePrecision(config.precision, config.device);
    const std::string warning = coder::learning::TorchRuntime::precisionWarning(config.precision);
    if (!warning.empty()) {
      std::fprintf(stderr, "coder_experiment: warning: %s\n", warning.c_str());
    }
    coder::core::LoopOptions options;
    options.method = args.method;
    options.demo_episodes = args.demos;
    // Only CoDER pre-trains its encoder; BC and RAD never do.
    options.pretrain = args.pretrain && config.pretrain.enabled && args.method == "coder";
    options.episodes = args.episodes;
    options.eval_every = args.eval_every;
    options.eval_episodes = args.eval_episodes;
    options.final_eval_episodes = args.final_eval;
    options.seed = args.seed;
    options.validate();

    coder::sim::TaskConfig task_config =
        coder::sim::XarmSim::taskConfigFromPackage(CODER_SOURCE_DIR, args.task);
    if (args.grasp_hold_steps >= 0) {
      task_config.grasp_hold_steps = args.grasp_hold_steps;
    }
    coder::sim::SimEnv env(
        coder::sim::XarmSim::fromPackage(CODER_SOURCE_DIR, args.task, task_config));
    const bool grasps = env.sim().task().hasScriptedGrasp();
    if (args.grasp_hold_steps >= 0 && !grasps) {
      throw coder::InvalidInput("--grasp-hold-steps: the " + args.task +
                                " task has no scripted grasp (" + tasksWithScriptedGrasp() +
                                " have one)");
    }
    makeDirectories(args.run_dir);  // only once the task and options are known to be good
    coder::learning::SacAgent agent(config);
    LoopState state;
    const std::string state_path = args.run_dir + "/loop_state.txt";
    const bool resuming = std::ifstream(state_path).good();
    std::string state_text;
    if (resuming) {
      state_text = coder::core::AtomicFile::read(state_path);
      state = LoopState::fromText(state_text, state_path);
    }
    const bool extending =
        resuming && state.finished && args.method != "bc" && args.episodes > state.episode;
    // A finished run that is only looked up is left as it is: its checkpoint
    // is not read, so a command with other network settings may look it up.
    const bool training_on = resuming && (!state.finished || extending);
    const std::string settings = runSettingsText(args, config, options, task_config, grasps);
    if (training_on) {
      checkSceneRevision(args.run_dir);  // before the replay is opened, and maybe cut
      checkRunSettings(args.run_dir, settings);
      agent.load(args.run_dir + "/checkpoint.pt");
    }
    if (!resuming) {
      refuseForeignReplay(args.run_dir);
    }
    coder::replay::ReplayOptions replay;
    replay.directory = args.run_dir + "/replay";
    replay.capacity = static_cast<std::size_t>(config.replay.capacity);
    replay.demo_fraction = config.replay.demo_fraction;
    replay.height = replay.width = env.height();
    // The replay as it stood at the checkpoint: a crash after it leaves the
    // transitions of the episode it interrupted (or, before the first
    // checkpoint, of every episode so far) stored, which the resumed run
    // would otherwise learn from on top of its own.
    replay.cut_from_episode = resuming ? state.next_episode_id : 1;
    coder::replay::ReplayBuffer buffer(replay);
    for (const auto& line : buffer.recoveryReport()) {
      std::printf("replay recovery: %s\n", line.c_str());
    }
    if (resuming) {
      if (training_on) {
        std::printf("resuming %s: episode %d, %lld updates, %llu transitions in the replay\n",
                    args.run_dir.c_str(), state.episode, static_cast<long long>(agent.updates()),
                    static_cast<unsigned long long>(buffer.size()));
      }
      if (extending) {
        std::printf(
            "extending %s: it finished after %d training episodes; training on to %d, then a "
            "second final evaluation\n",
            args.run_dir.c_str(), state.episode, args.episodes);
        state.finished = false;
      }
      dropRowsAfterCheckpoint(args.run_dir, state_text);
    } else {
      recordSceneRevision(args.run_dir);
      coder::core::AtomicFile::write(runSettingsPath(args.run_dir), settings);
    }
    {
      std::ofstream cmd(args.run_dir + "/command.txt", std::ios::app);
      for (int i = 0; i < argc; ++i) {
        cmd << (i ? " " : "") << argv[i];
      }
      cmd << "\n";
    }
    // Which machine this start runs on, read once: machine.txt gets a line a start (the
    // same lines as command.txt) and summary.yaml the start that finishes the run. Runs are
    // seeded, but their numerics follow the CPU (native or emulated bf16).
    const std::string cpu_model = coder::learning::TorchRuntime::cpuModel();
    const bool bf16_native = coder::learning::TorchRuntime::nativeBf16();
    {
      std::ofstream machine(args.run_dir + "/machine.txt", std::ios::app);
      machine << "cpu: " << cpu_model << "; bf16: " << (bf16_native ? "native" : "emulated")
              << "; LibTorch " << coder::learning::TorchRuntime::version() << "\n";
    }
    std::printf(
        "run %s: task %s, method %s, demos %d, pretrain %d, augmentation %d, seed %llu, "
        "%s, %d threads\n",
        args.run_dir.c_str(), args.task.c_str(), args.method.c_str(), args.demos,
        options.pretrain ? 1 : 0, args.augment ? 1 : 0, static_cast<unsigned long long>(args.seed),
        coder::learning::TorchRuntime::describe().c_str(),
        coder::learning::TorchRuntime::threads());
    RunObserver observer(args, config.sac, &agent, &state);
    coder::core::TrainingLoop loop(&env, &agent, &buffer, config, options, &observer);
    const bool was_finished = state.finished;
    observer.setBestEvaluator([&](const coder::core::BestPolicy& best, int episodes) {
      return evaluateBestPolicy(args, config, options, &env, &buffer, &observer, best, episodes);
    });
    installStopHandlers();
    loop.run(&state);
    if (!state.finished) {
      std::printf(
          "stopped by signal %d after training episode %d, at a checkpoint; the same command "
          "resumes the run\n",
          static_cast<int>(g_stop_signal), state.episode);
      return 128 + static_cast<int>(g_stop_signal);
    }
    if (!was_finished) {
      const coder::core::BestPolicy& best = observer.best();
      const int best_final = observer.bestFinalSuccesses();
      std::ofstream summary(args.run_dir + "/summary.yaml");
      summary << settings << "sim_revision: " << coder::sim::kSceneRevision
              << "\nthreads: " << config.threads << "\ncpu: " << yamlQuoted(cpu_model)
              << "\nbf16_native: " << (bf16_native ? "true" : "false")
              << "\nlibtorch: " << yamlQuoted(coder::learning::TorchRuntime::version())
              << "\ntraining_episodes: " << state.episode << "\nenv_steps: " << state.env_steps
              << "\nupdates: " << agent.updates()
              << "\nfinal_successes: " << observer.finalSuccesses()
              << "\nfinal_episodes: " << observer.finalEpisodes()
              << "\nfirst_success_episode: " << state.first_success_episode
              << "\nfirst_success_wall_time: " << state.first_success_wall_time
              << "\nwall_time: " << observer.elapsed()
              << "\nbest_policy_episode: " << best.episode()
              << "\nbest_policy_validation_successes: " << best.successes()
              << "\nbest_policy_validation_episodes: " << best.episodes()
              << "\nbest_policy_final_successes: " << best_final << "\n";
      if (observer.finalEpisodes() > 0) {
        std::printf("done: %d/%d final successes, %.0f s\n", observer.finalSuccesses(),
                    observer.finalEpisodes(), observer.elapsed());
        if (best_final >= 0) {
          std::printf(
              "best policy: after %d episodes (%d/%d in the periodic evaluations), %d/%d "
              "final successes\n",
              best.episode(), best.successes(), best.episodes(), best_final,
              observer.finalEpisodes());
        }
      } else {
        std::printf("done: no final evaluation (--final-eval 0), %.0f s\n", observer.elapsed());
      }
    } else {
      std::printf("%s already finished; see summary.yaml\n", args.run_dir.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coder_experiment: %s\n", e.what());
    return 1;
  }
  return 0;
}
