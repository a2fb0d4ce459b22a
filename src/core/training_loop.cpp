#include "coder/core/training_loop.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "coder/core/error.h"
#include "coder/core/random_state.h"

namespace coder {
namespace core {

namespace {

// Seeds of the different episode streams never overlap.
constexpr std::uint64_t kDemoSeeds = 100000;
constexpr std::uint64_t kTrainSeeds = 200000;
constexpr std::uint64_t kEvalSeeds = 300000;
constexpr std::uint64_t kFinalSeeds = 400000;
constexpr std::uint64_t kSeedStride = 1000003;

Action toAction(const std::array<float, 4>& a) { return {a[0], a[1], a[2], a[3]}; }

}  // namespace

void LoopOptions::validate() const {
  if (method != "coder" && method != "rad" && method != "bc") {
    throw InvalidInput("method '" + method + "' is not one of: coder, rad, bc");
  }
  if (demo_episodes < 0 || episodes < (learn ? 0 : -1) || eval_every < 0 || eval_episodes < 0 ||
      final_eval_episodes < 0 || max_episode_steps < 1) {
    throw InvalidInput(
        "loop options: demo_episodes, episodes (or -1 for an acting-only loop that runs until "
        "stopped), eval_every, eval_episodes and final_eval_episodes must be >= 0 and "
        "max_episode_steps >= 1");
  }
  if (method == "bc" && demo_episodes < 1) {
    throw InvalidInput("method bc needs demo_episodes >= 1");
  }
  if (method == "coder" && pretrain && learn && demo_episodes < 1) {
    throw InvalidInput(
        "method coder pre-trains its encoder on the demonstrations and needs demo_episodes >= 1, "
        "or pre-training off");
  }
  if (episode_id_stride < 1 || episode_id_offset >= episode_id_stride) {
    throw InvalidInput("loop options: episode_id_offset (" + std::to_string(episode_id_offset) +
                       ") must be below episode_id_stride (" + std::to_string(episode_id_stride) +
                       "), which must be at least 1");
  }
}

std::string LoopState::toText() const {
  std::ostringstream out;
  out.precision(17);
  out << "demos_collected " << demos_collected << "\n"
      << "pretrained " << (pretrained ? 1 : 0) << "\n"
      << "bc_trained " << (bc_trained ? 1 : 0) << "\n"
      << "episode " << episode << "\n"
      << "env_steps " << env_steps << "\n"
      << "next_episode_id " << next_episode_id << "\n"
      << "update_credit " << update_credit << "\n"
      << "finished " << (finished ? 1 : 0) << "\n"
      << "wall_time " << wall_time << "\n"
      << "first_success_episode " << first_success_episode << "\n"
      << "first_success_wall_time " << first_success_wall_time << "\n";
  if (!rng.empty()) {
    out << "rng " << rng << "\n";
  }
  return out.str();
}

LoopState LoopState::fromText(const std::string& text, const std::string& source) {
  LoopState s;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) {
      continue;
    }
    std::istringstream fields(line);
    std::string key;
    double value = 0;
    if (line.compare(0, 4, "rng ") == 0) {
      s.rng = line.substr(4);
      randomStateFromText(s.rng, source + ": line " + std::to_string(number) + ": rng");
      continue;
    }
    if (!(fields >> key >> value)) {
      throw Error(source + ": line " + std::to_string(number) + " is not '<key> <number>'");
    }
    if (key == "demos_collected") {
      s.demos_collected = static_cast<int>(value);
    } else if (key == "pretrained") {
      s.pretrained = value != 0;
    } else if (key == "bc_trained") {
      s.bc_trained = value != 0;
    } else if (key == "episode") {
      s.episode = static_cast<int>(value);
    } else if (key == "env_steps") {
      s.env_steps = static_cast<std::uint64_t>(value);
    } else if (key == "next_episode_id") {
      s.next_episode_id = static_cast<std::uint32_t>(value);
    } else if (key == "update_credit") {
      s.update_credit = value;
    } else if (key == "finished") {
      s.finished = value != 0;
    } else if (key == "wall_time") {
      s.wall_time = value;
    } else if (key == "first_success_episode") {
      s.first_success_episode = static_cast<int>(value);
    } else if (key == "first_success_wall_time") {
      s.first_success_wall_time = value;
    } else {
      throw Error(source + ": line " + std::to_string(number) + ": unknown key '" + key + "'");
    }
  }
  return s;
}

TrainingLoop::TrainingLoop(Env* env, Agent* agent, TransitionStore* store,
                           const CoderConfig& config, LoopOptions options, LoopObserver* observer)
    : env_(env),
      agent_(agent),
      store_(store),
      config_(config),
      options_(std::move(options)),
      observer_(observer),
      runner_(env, options_.max_episode_steps),
      rng_(options_.seed * kSeedStride + 7) {
  options_.validate();
}

void TrainingLoop::run(LoopState* state) {
  if (state->finished) {
    return;
  }
  if (!state->rng.empty()) {
    rng_ = randomStateFromText(state->rng, "loop state: rng");
  }
  // Past every stored episode (a resumed run's interrupted episode, another
  // actor's, an earlier actor process's), then onto this loop's residue.
  const std::uint64_t stride = options_.episode_id_stride;
  std::uint64_t id = std::max<std::uint64_t>(
      {state->next_episode_id, static_cast<std::uint64_t>(store_->maxEpisodeId()) + 1, 1});
  id += (options_.episode_id_offset + stride - id % stride) % stride;
  state->next_episode_id = static_cast<std::uint32_t>(id);
  if (options_.method != "rad") {
    collectDemos(state);
  }
  if (options_.method == "bc" && options_.learn) {
    trainBehaviourCloning(state);
  } else if (options_.method != "bc") {
    if (options_.method == "coder" && options_.pretrain && options_.learn) {
      pretrainEncoder(state);
    }
    if (!trainOnline(state)) {
      return;
    }
  }
  if (options_.final_eval_episodes > 0) {
    evaluate(options_.final_eval_episodes, finalEvaluationSeed(options_.seed, 0), state->episode,
             true);
  }
  state->finished = true;
  checkpoint(state);
}

void TrainingLoop::collectDemos(LoopState* state) {
  if (state->demos_collected >= options_.demo_episodes) {
    return;
  }
  if (!env_->hasExpert()) {
    throw Error("demonstrations are needed but this environment has no expert");
  }
  while (state->demos_collected < options_.demo_episodes) {
    std::vector<Transition> episode;
    const std::uint32_t id = state->next_episode_id;
    state->next_episode_id += options_.episode_id_stride;
    const EpisodeOutcome outcome = runner_.run(
        kDemoSeeds + options_.seed * kSeedStride +
            static_cast<std::uint64_t>(state->demos_collected),
        [this](const std::vector<std::uint8_t>&) { return env_->expertAction(); }, true, id,
        [&episode](const Transition& t) { episode.push_back(t); });
    // A demo episode is stored whole, so a crash never leaves half of one.
    store_->insert(episode);
    state->env_steps += static_cast<std::uint64_t>(outcome.steps);
    observer_->onEpisode("demo", state->demos_collected, outcome, *state, agent_->updates());
    ++state->demos_collected;
  }
  checkpoint(state);
}

void TrainingLoop::pretrainEncoder(LoopState* state) {
  if (state->pretrained || agent_->pretrained()) {
    state->pretrained = true;
    return;
  }
  const int total = config_.pretrain.iterations;
  for (int i = 0; i < total; ++i) {
    const Metrics m = agent_->pretrainStep(
        store_->sampleDemoFrames(static_cast<std::size_t>(config_.pretrain.batch_size), &rng_));
    observer_->onPretrain(i + 1, total, m);
  }
  agent_->finishPretraining();
  state->pretrained = true;
  checkpoint(state);
}

void TrainingLoop::trainBehaviourCloning(LoopState* state) {
  if (!state->bc_trained) {
    const std::uint64_t demos = store_->demoTransitions();
    const auto batch = static_cast<std::uint64_t>(config_.bc.batch_size);
    const std::uint64_t per_epoch = std::max<std::uint64_t>(1, (demos + batch - 1) / batch);
    const std::uint64_t steps = per_epoch * static_cast<std::uint64_t>(config_.bc.epochs);
    for (std::uint64_t i = 0; i < steps; ++i) {
      const Metrics m = agent_->behaviourCloningStep(
          store_->sample(static_cast<std::size_t>(config_.bc.batch_size), 1.0, &rng_));
      observer_->onUpdate(static_cast<std::int64_t>(i + 1), m);
    }
    state->bc_trained = true;
    checkpoint(state);
  }
}

bool TrainingLoop::trainOnline(LoopState* state) {
  UpdateSchedule schedule(config_.sac.updates_per_step,
                          static_cast<std::uint64_t>(config_.sac.batch_size));
  schedule.setCredit(state->update_credit);
  std::uniform_real_distribution<float> uniform(-1.0F, 1.0F);
  Metrics latest;
  // An acting-only loop with episodes -1 runs until its Env stops it.
  const bool forever = !options_.learn && options_.episodes < 0;
  while (forever || state->episode < options_.episodes) {
    const std::uint32_t id = state->next_episode_id;
    state->next_episode_id += options_.episode_id_stride;
    const EpisodeOutcome outcome = runner_.run(
        kTrainSeeds + options_.seed * kSeedStride + static_cast<std::uint64_t>(state->episode),
        [&](const std::vector<std::uint8_t>& obs) {
          if (state->env_steps < static_cast<std::uint64_t>(config_.sac.warmup_steps)) {
            return Action{uniform(rng_), uniform(rng_), uniform(rng_), uniform(rng_)};
          }
          return toAction(agent_->act(obs, false));
        },
        false, id,
        [&](const Transition& t) {
          store_->insert({t});
          ++state->env_steps;
          const int due = options_.learn ? schedule.onStep(store_->size()) : 0;
          for (int u = 0; u < due; ++u) {
            // Actor metrics come every other update; report the latest of each.
            // The config's demo share, not the store's own default: a replay
            // node started without one would otherwise sample uniformly.
            const Metrics m =
                agent_->update(store_->sample(static_cast<std::size_t>(config_.sac.batch_size),
                                              config_.replay.demo_fraction, &rng_));
            for (const auto& kv : m) {
              latest[kv.first] = kv.second;
            }
            observer_->onUpdate(agent_->updates(), latest);
          }
        });
    state->update_credit = schedule.credit();
    ++state->episode;
    observer_->onEpisode("train", state->episode, outcome, *state, agent_->updates());
    // The last episode is evaluated on these scenes too, so that the final
    // policy can be set against the earlier ones (BestPolicy).
    if (options_.eval_every > 0 && state->episode % options_.eval_every == 0 &&
        state->episode <= options_.episodes) {
      evaluate(options_.eval_episodes, kEvalSeeds + options_.seed * kSeedStride, state->episode,
               false);
    }
    checkpoint(state);
    if (observer_->stopRequested()) {
      return false;
    }
  }
  return true;
}

void TrainingLoop::checkpoint(LoopState* state) {
  state->rng = randomStateToText(rng_);
  observer_->onCheckpoint(*state);
}

int TrainingLoop::evaluate(int episodes, std::uint64_t seed_base, int after_episode, bool final) {
  int successes = 0;
  for (int e = 0; e < episodes; ++e) {
    const EpisodeOutcome outcome = runner_.run(
        seed_base + static_cast<std::uint64_t>(e),
        [this](const std::vector<std::uint8_t>& obs) { return toAction(agent_->act(obs, true)); },
        false, 0, {});
    successes += outcome.success ? 1 : 0;
    LoopState none;
    observer_->onEpisode("eval", e, outcome, none, agent_->updates());
  }
  observer_->onEvaluation(after_episode, successes, episodes, final);
  return successes;
}

std::uint64_t finalEvaluationSeed(std::uint64_t run_seed, int scene) {
  if (scene < 0) {
    throw InvalidInput("final evaluation scene " + std::to_string(scene) + " is negative");
  }
  return kFinalSeeds + run_seed * kSeedStride + static_cast<std::uint64_t>(scene);
}

}  // namespace core
}  // namespace coder
