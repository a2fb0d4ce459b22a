#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "coder/core/episode_runner.h"
#include "coder/core/error.h"
#include "coder/core/training_loop.h"

namespace coder {
namespace core {
namespace {

// A 1-D corridor seen as a 6 x 4 x 4 image: the expert walks right and
// succeeds after 3 steps; the time limit is 5 steps.
class FakeEnv : public Env {
 public:
  void reset(std::uint64_t seed) override {
    position_ = 0;
    steps_ = 0;
    seeds.push_back(seed);
    render();
  }
  StepResult step(const Action& a) override {
    a.validate();
    position_ += a.dx > 0 ? 1 : 0;
    ++steps_;
    render();
    StepResult r;
    r.success = position_ >= 3;
    r.reward = r.success ? 1.0F : 0.0F;
    r.terminal = r.success;
    r.done = r.success || steps_ >= 5;
    return r;
  }
  const std::vector<std::uint8_t>& observation() override { return obs_; }
  int channels() const override { return 6; }
  int height() const override { return 4; }
  int width() const override { return 4; }
  bool hasExpert() const override { return true; }
  Action expertAction() override { return {1, 0, 0, 0}; }
  std::vector<std::uint64_t> seeds;

 private:
  void render() { obs_.assign(96, static_cast<std::uint8_t>(position_ * 10)); }
  int position_ = 0;
  int steps_ = 0;
  std::vector<std::uint8_t> obs_;
};

// Counts what the loop asks of it; acts "right" in eval mode only.
class FakeAgent : public Agent {
 public:
  std::array<float, 4> act(const std::vector<std::uint8_t>&, bool eval) override {
    ++(eval ? eval_acts : train_acts);
    return {eval && good ? 1.0F : -1.0F, 0, 0, 0};
  }
  Metrics update(const Batch& b) override {
    EXPECT_EQ(b.size, 8);
    ++updates_;
    return {{"critic_loss", 1.0}};
  }
  Metrics pretrainStep(const Batch& frames) override {
    EXPECT_EQ(frames.size, 4);
    ++pretrain_steps;
    return {{"contrastive_loss", 1.0}, {"contrastive_accuracy", 0.5}};
  }
  void finishPretraining() override { pretrained_ = true; }
  Metrics behaviourCloningStep(const Batch&) override {
    ++bc_steps;
    return {{"bc_loss", 0.1}};
  }
  void save(const std::string&) const override {}
  void load(const std::string&) override {}
  std::int64_t updates() const override { return updates_; }
  bool pretrained() const override { return pretrained_; }

  bool good = true;
  int eval_acts = 0, train_acts = 0, pretrain_steps = 0, bc_steps = 0;

 private:
  std::int64_t updates_ = 0;
  bool pretrained_ = false;
};

class FakeStore : public TransitionStore {
 public:
  std::size_t insert(const std::vector<Transition>& ts) override {
    for (const auto& t : ts) {
      t.validate(6, 4, 4);
      all.push_back(t);
    }
    return ts.size();
  }
  Batch sample(std::size_t n, double demo_fraction, std::mt19937_64* rng) const override {
    ++shares[demo_fraction];
    draws.push_back((*rng)());
    Batch b;
    b.size = static_cast<int>(n);
    return b;
  }
  Batch sampleDemoFrames(std::size_t n, std::mt19937_64*) const override {
    Batch b;
    b.size = static_cast<int>(n);
    return b;
  }
  std::uint64_t demoEpisodes() const override {
    std::map<std::uint32_t, int> ids;
    for (const auto& t : all) {
      if (t.is_demo) {
        ++ids[t.episode_id];
      }
    }
    return ids.size();
  }
  std::uint64_t demoTransitions() const override {
    std::uint64_t n = 0;
    for (const auto& t : all) {
      n += t.is_demo ? 1 : 0;
    }
    return n;
  }
  std::uint64_t size() const override { return all.size(); }
  std::uint32_t maxEpisodeId() const override {
    std::uint32_t m = 0;
    for (const auto& t : all) {
      m = std::max(m, t.episode_id);
    }
    return m;
  }
  std::vector<Transition> all;
  mutable std::map<double, int> shares;      ///< demo_fraction asked for -> samples
  mutable std::vector<std::uint64_t> draws;  ///< the loop's stream, one draw per sample
};

class Recorder : public LoopObserver {
 public:
  void onEpisode(const std::string& kind, int, const EpisodeOutcome&, const LoopState&,
                 std::int64_t) override {
    ++episodes[kind];
  }
  void onEvaluation(int after, int successes, int n, bool final) override {
    evaluations.push_back({after, successes, n, final ? 1 : 0});
  }
  void onCheckpoint(const LoopState& state) override {
    ++checkpoints;
    saved.push_back(state);
  }
  std::vector<LoopState> saved;  ///< every checkpoint's state, in order
  std::map<std::string, int> episodes;
  std::vector<std::array<int, 4>> evaluations;
  int checkpoints = 0;
};

CoderConfig smallConfig() {
  CoderConfig c;
  c.sac.batch_size = 8;
  c.pretrain.batch_size = 4;
  c.pretrain.iterations = 7;
  c.bc.batch_size = 8;
  c.bc.epochs = 3;
  return c;
}

// One loop's fakes and state. loop() builds a TrainingLoop on them (the
// recorder observing unless another observer is given); run() runs one on
// `state`, so running again resumes where the last run left off.
struct Rig {
  TrainingLoop loop(const LoopOptions& o, LoopObserver* observer = nullptr) {
    return TrainingLoop(&env, &agent, &store, config, o, observer ? observer : &recorder);
  }
  void run(const LoopOptions& o, LoopObserver* observer = nullptr) {
    loop(o, observer).run(&state);
  }
  FakeEnv env;
  FakeAgent agent;
  FakeStore store;
  Recorder recorder;
  LoopState state;
  CoderConfig config = smallConfig();
};

LoopOptions options(const std::string& method) {
  LoopOptions o;
  o.method = method;
  o.demo_episodes = 2;
  o.episodes = 4;
  o.eval_every = 2;
  o.eval_episodes = 3;
  o.final_eval_episodes = 5;
  return o;
}

TEST(TrainingLoop, CoderCollectsDemosPretrainsTrainsAndEvaluates) {
  Rig rig;
  rig.run(options("coder"));
  const FakeStore& store = rig.store;
  const FakeAgent& agent = rig.agent;
  const LoopState& state = rig.state;
  Recorder& recorder = rig.recorder;

  EXPECT_EQ(store.demoEpisodes(), 2U);
  EXPECT_EQ(store.demoTransitions(), 6U);  // the expert needs 3 steps
  EXPECT_EQ(agent.pretrain_steps, 7);
  EXPECT_TRUE(state.pretrained);
  EXPECT_EQ(state.episode, 4);
  // Online episodes time out after 5 steps; one update per step once the
  // store holds a batch (8 transitions).
  EXPECT_EQ(store.size(), 6U + 4 * 5);
  EXPECT_EQ(agent.updates(), static_cast<std::int64_t>(store.size()) - 7);
  EXPECT_EQ(recorder.episodes["demo"], 2);
  EXPECT_EQ(recorder.episodes["train"], 4);
  // Periodic evaluations after episodes 2 and 4 (the last, on the same
  // scenes as the earlier ones), then the final one on its own scenes.
  ASSERT_EQ(recorder.evaluations.size(), 3U);
  EXPECT_EQ(recorder.evaluations[0], (std::array<int, 4>{2, 3, 3, 0}));
  EXPECT_EQ(recorder.evaluations[1], (std::array<int, 4>{4, 3, 3, 0}));
  EXPECT_EQ(recorder.evaluations[2], (std::array<int, 4>{4, 5, 5, 1}));
  EXPECT_TRUE(state.finished);
  // Transitions carry episode ids and steps; the last of an episode is done.
  const Transition& last_demo = store.all[2];
  EXPECT_TRUE(last_demo.is_demo && last_demo.done && last_demo.terminal);
  EXPECT_EQ(last_demo.step, 2U);
  EXPECT_FALSE(store.all.back().terminal);
  EXPECT_TRUE(store.all.back().done);
  EXPECT_NE(store.all.front().episode_id, store.all.back().episode_id);
}

TEST(TrainingLoop, RadSkipsDemosAndPretraining) {
  Rig rig;
  rig.run(options("rad"));
  EXPECT_EQ(rig.store.demoEpisodes(), 0U);
  EXPECT_EQ(rig.agent.pretrain_steps, 0);
  EXPECT_EQ(rig.store.size(), 20U);
  EXPECT_EQ(rig.agent.updates(), 20 - 7);
}

// The loop asks every SAC sample for the config's demo share, so a replay
// node with its own (or no) default cannot change what the config says.
TEST(TrainingLoop, SacSamplesAskForTheConfigsDemoShare) {
  for (const double share : {0.0, 0.5}) {
    Rig rig;
    rig.config.replay.demo_fraction = share;
    rig.run(options("coder"));
    const auto& shares = rig.store.shares;
    ASSERT_EQ(shares.size(), 1U) << "share " << share;
    EXPECT_EQ(shares.begin()->first, share);
    EXPECT_EQ(shares.begin()->second, rig.agent.updates());
  }
}

TEST(TrainingLoop, BehaviourCloningTrainsOnDemosOnly) {
  Rig rig;
  rig.run(options("bc"));
  // 6 demo transitions, batch 8: one step per epoch, 3 epochs, each batch all demos.
  EXPECT_EQ(rig.agent.bc_steps, 3);
  EXPECT_EQ(rig.store.shares, (std::map<double, int>{{1.0, 3}}));
  EXPECT_EQ(rig.agent.updates(), 0);
  EXPECT_EQ(rig.state.episode, 0);
  EXPECT_EQ(rig.store.size(), 6U);
  EXPECT_EQ(rig.recorder.evaluations.back(), (std::array<int, 4>{0, 5, 5, 1}));
}

TEST(TrainingLoop, ResumesWithoutRepeatingFinishedPhases) {
  Rig rig;
  rig.state.demos_collected = 2;
  rig.state.pretrained = true;
  rig.state.episode = 3;
  rig.state.next_episode_id = 10;
  rig.run(options("coder"));
  EXPECT_EQ(rig.recorder.episodes["demo"], 0);
  EXPECT_EQ(rig.agent.pretrain_steps, 0);
  EXPECT_EQ(rig.recorder.episodes["train"], 1);
  EXPECT_EQ(rig.store.all.front().episode_id, 10U);
  rig.run(options("coder"));  // finished: nothing happens
  EXPECT_EQ(rig.recorder.episodes["train"], 1);
}

// A run resumed from a checkpoint draws its batches from where the
// interrupted one stood, not again from the seed.
TEST(TrainingLoop, AResumedRunDrawsWhatAnUninterruptedOneDraws) {
  Rig whole;
  whole.run(options("coder"));

  Rig cut;
  cut.run(options("coder"));
  // The checkpoint after training episode 2, read back as a new process would.
  const std::vector<LoopState>& saved = cut.recorder.saved;
  const auto at2 =
      std::find_if(saved.begin(), saved.end(), [](const LoopState& s) { return s.episode == 2; });
  ASSERT_NE(at2, saved.end());
  ASSERT_FALSE(at2->rng.empty());
  cut.state = LoopState::fromText(at2->toText(), "loop_state.txt");
  // The store as it stood then: two demos of 3 steps, two episodes of 5.
  cut.store.all.resize(6 + 2 * 5);
  cut.store.draws.clear();
  cut.run(options("coder"));
  // One batch a step from the 8th transition on: 9 drawn before the checkpoint.
  ASSERT_EQ(whole.store.draws.size(), 6U + 4 * 5 - 7);
  const std::vector<std::uint64_t> rest(whole.store.draws.begin() + 9, whole.store.draws.end());
  EXPECT_EQ(cut.store.draws, rest);
}

// An observer that asks to stop after training episode 2.
class StopAfterTwo : public Recorder {
 public:
  bool stopRequested() override { return !saved.empty() && saved.back().episode >= 2; }
};

TEST(TrainingLoop, StopsAtTheCheckpointTheObserverAsksToStopAt) {
  Rig rig;
  StopAfterTwo recorder;
  rig.run(options("coder"), &recorder);
  EXPECT_EQ(rig.state.episode, 2);
  EXPECT_FALSE(rig.state.finished);
  EXPECT_EQ(recorder.saved.back().episode, 2);
  ASSERT_EQ(recorder.evaluations.size(), 1U);  // the periodic one after 2; no final one
  EXPECT_EQ(recorder.evaluations[0][3], 0);
}

// An acting-only loop (an actor process) of `episodes` training episodes.
LoopOptions actingOptions(const std::string& method, int episodes) {
  LoopOptions o = options(method);
  o.learn = false;
  o.episodes = episodes;
  o.final_eval_episodes = 0;
  return o;
}

// A fresh loop with a fresh state run to its end on `store`, as a new actor
// process on a buffer that outlived the last one.
void runFresh(FakeStore* store, const LoopOptions& o) {
  Rig rig;
  rig.store = *store;
  rig.state.demos_collected = static_cast<int>(store->demoEpisodes());
  rig.run(o);
  *store = rig.store;
}

// Episode ids of the stored transitions, in order of first appearance.
std::vector<std::uint32_t> episodeIds(const FakeStore& store) {
  std::vector<std::uint32_t> ids;
  for (const auto& t : store.all) {
    if (ids.empty() || ids.back() != t.episode_id) {
      ids.push_back(t.episode_id);
    }
  }
  return ids;
}

TEST(TrainingLoop, ARestartedActorNeverReusesAStoredEpisodeId) {
  FakeStore store;
  LoopOptions o = actingOptions("coder", 1);
  o.demo_episodes = 1;
  runFresh(&store, o);
  // A new actor process (a fresh LoopState) on the same buffer, one more demo.
  o.demo_episodes = 2;
  runFresh(&store, o);
  EXPECT_EQ(episodeIds(store), (std::vector<std::uint32_t>{1, 2, 3, 4}));
  // Had the second actor started again at id 1, the buffer would count 1 demo episode, not 2.
  EXPECT_EQ(store.demoEpisodes(), 2U);
}

TEST(TrainingLoop, ActorsSharingABufferTakeDisjointEpisodeIds) {
  FakeStore store;
  LoopOptions o = actingOptions("rad", 2);
  o.episode_id_stride = 3;
  o.episode_id_offset = 2;
  runFresh(&store, o);
  EXPECT_EQ(episodeIds(store), (std::vector<std::uint32_t>{2, 5}));
  o.episode_id_offset = 1;
  runFresh(&store, o);
  EXPECT_EQ(episodeIds(store), (std::vector<std::uint32_t>{2, 5, 7, 10}));

  o.episode_id_offset = 3;  // not below the stride
  try {
    runFresh(&store, o);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(
        std::string(e.what()).find("episode_id_offset (3) must be below episode_id_stride (3)"),
        std::string::npos)
        << e.what();
  }
}

TEST(TrainingLoop, ActingOnlyLoopCollectsDemosAndNeverLearns) {
  Rig rig;
  rig.run(actingOptions("coder", 0));  // demonstrations only
  EXPECT_EQ(rig.store.demoEpisodes(), 2U);
  EXPECT_EQ(rig.store.size(), 6U);
  EXPECT_EQ(rig.agent.pretrain_steps, 0);
  EXPECT_EQ(rig.agent.updates(), 0);
}

TEST(TrainingLoop, FinalEvaluationRunsOnTheSeedsFinalEvaluationSeedGives) {
  Rig rig;
  LoopOptions o = options("rad");
  o.seed = 7;
  rig.run(o);
  const std::vector<std::uint64_t>& seeds = rig.env.seeds;
  ASSERT_GE(seeds.size(), 5U);
  const std::vector<std::uint64_t> last(seeds.end() - 5, seeds.end());
  std::vector<std::uint64_t> expected;
  for (int e = 0; e < 5; ++e) {
    expected.push_back(finalEvaluationSeed(7, e));
  }
  EXPECT_EQ(last, expected);
  EXPECT_NE(finalEvaluationSeed(8, 0), expected[0]);
  EXPECT_THROW(finalEvaluationSeed(7, -1), InvalidInput);
}

TEST(TrainingLoop, EvaluationSeedsAreFixedAndDistinctFromTraining) {
  Rig rig;
  TrainingLoop loop = rig.loop(options("rad"));
  loop.evaluate(3, 500, 0, false);
  loop.evaluate(3, 500, 0, false);
  const std::vector<std::uint64_t>& seeds = rig.env.seeds;
  EXPECT_EQ(std::vector<std::uint64_t>(seeds.begin(), seeds.begin() + 3),
            std::vector<std::uint64_t>(seeds.begin() + 3, seeds.end()));
  EXPECT_EQ(rig.recorder.evaluations[0][1], 3);
  rig.agent.good = false;
  EXPECT_EQ(loop.evaluate(3, 500, 0, false), 0);
}

TEST(TrainingLoop, RejectsBadOptions) {
  Rig rig;
  LoopOptions o = options("sac");
  EXPECT_THROW(rig.loop(o), InvalidInput);
  o = options("bc");
  o.demo_episodes = 0;
  EXPECT_THROW(rig.loop(o), InvalidInput);
  o = options("coder");
  o.demo_episodes = 0;  // nothing to pre-train the encoder on
  EXPECT_THROW(rig.loop(o), InvalidInput);
  o.pretrain = false;
  EXPECT_NO_THROW(rig.loop(o));
  o = options("coder");
  o.episodes = -1;  // only an acting-only loop may run until stopped
  EXPECT_THROW(rig.loop(o), InvalidInput);
  o.learn = false;
  EXPECT_NO_THROW(rig.loop(o));
}

// A FakeEnv whose operator takes over on the second and third step.
class InterveningEnv : public FakeEnv {
 public:
  bool intervene(Action* action) override {
    ++asked_;
    if (asked_ == 2 || asked_ == 3) {
      *action = Action{1.0F, 0.0F, 0.0F, 0.5F};
      return true;
    }
    return false;
  }

 private:
  int asked_ = 0;
};

TEST(EpisodeRunner, HumanTakeoverIsExecutedAndStoredAsDemonstration) {
  InterveningEnv env;
  EpisodeRunner runner(&env, 5);
  std::vector<Transition> stored;
  const EpisodeOutcome o = runner.run(
      7,
      [](const std::vector<std::uint8_t>&) {
        return Action{-1.0F, 0.0F, 0.0F, 0.0F};
      },
      false, 3, [&](const Transition& t) { stored.push_back(t); });
  ASSERT_EQ(stored.size(), 5U);  // the policy never walks right: time limit
  EXPECT_EQ(o.interventions, 2);
  EXPECT_FALSE(stored[0].is_demo);
  EXPECT_FLOAT_EQ(stored[0].action.dx, -1.0F);
  EXPECT_TRUE(stored[1].is_demo);
  EXPECT_TRUE(stored[2].is_demo);
  EXPECT_FLOAT_EQ(stored[1].action.dx, 1.0F);  // the executed action, not the policy's
  EXPECT_FLOAT_EQ(stored[1].action.gripper, 0.5F);
  EXPECT_FALSE(stored[3].is_demo);
  EXPECT_EQ(stored[2].next_obs, std::vector<std::uint8_t>(96, 20));  // two steps right
}

TEST(LoopState, RoundTripsAndRejectsGarbage) {
  LoopState s;
  s.demos_collected = 10;
  s.pretrained = true;
  s.episode = 42;
  s.env_steps = 1234;
  s.next_episode_id = 53;
  s.update_credit = 0.25;
  s.wall_time = 99.5;
  s.first_success_episode = 7;
  const LoopState r = LoopState::fromText(s.toText(), "state");
  EXPECT_EQ(r.toText(), s.toText());
  std::mt19937_64 rng(5);
  rng.discard(3);
  std::ostringstream text;
  text << rng;
  s.rng = text.str();
  EXPECT_EQ(LoopState::fromText(s.toText(), "state").rng, s.rng);
  try {
    LoopState::fromText("episode 3\nrng 1 2 x\n", "state.txt");
    ADD_FAILURE() << "a malformed rng line was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "state.txt: line 2: rng is not the state of a random number generator"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(LoopState::fromText("episode twelve\n", "state.txt"), Error);
  EXPECT_THROW(LoopState::fromText("episodes 3\n", "state.txt"), Error);
}

TEST(UpdateSchedule, KeepsTheRatioAndWaitsForData) {
  UpdateSchedule half(0.5, 4);
  int total = 0;
  for (std::uint64_t stored = 1; stored <= 12; ++stored) {
    total += half.onStep(stored);
  }
  EXPECT_EQ(total, 4);  // 9 steps with data at 0.5 per step
  UpdateSchedule ten(10.0, 0);
  EXPECT_EQ(ten.onStep(1), 10);
  EXPECT_THROW(UpdateSchedule(-1.0, 0), InvalidInput);
}

}  // namespace
}  // namespace core
}  // namespace coder
