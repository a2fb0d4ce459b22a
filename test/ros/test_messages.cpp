#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <coder/ArmState.h>
#include <coder/ClearError.h>
#include <coder/EpisodeResult.h>
#include <coder/Insert.h>
#include <coder/PackedBatch.h>
#include <coder/PolicyWeights.h>
#include <coder/ReplayStats.h>
#include <coder/Reset.h>
#include <coder/Sample.h>
#include <coder/Stats.h>
#include <coder/Step.h>
#include <coder/Stop.h>
#include <coder/TrainingStats.h>
#include <coder/Transition.h>

#include <cmath>
#include <limits>

#include "coder/core/error.h"
#include "coder/ros/conversions.h"
#include "training_stats_fields.h"

namespace coder {
namespace {

template <typename T>
T roundTrip(const T& in) {
  const uint32_t size = ros::serialization::serializationLength(in);
  std::vector<uint8_t> buffer(size);
  ros::serialization::OStream out(buffer.data(), size);
  ros::serialization::serialize(out, in);
  T result;
  ros::serialization::IStream is(buffer.data(), size);
  ros::serialization::deserialize(is, result);
  return result;
}

coder::Transition makeTransition() {
  coder::Transition t;
  t.header.stamp = ros::Time(12, 34);
  t.height = 4;
  t.width = 5;
  t.channels = 6;
  t.obs.assign(6 * 4 * 5, 7);
  t.next_obs.assign(6 * 4 * 5, 9);
  t.action.dx = 0.25F;
  t.action.gripper = -1.0F;
  t.reward = 1.0F;
  t.done = true;
  t.terminal = true;
  t.is_demo = true;
  t.episode_id = 3;
  t.step = 49;
  return t;
}

TEST(Messages, TransitionRoundTrips) {
  const coder::Transition t = makeTransition();
  const coder::Transition r = roundTrip(t);
  EXPECT_EQ(r, t);
  EXPECT_EQ(r.obs.size(), 120U);
  EXPECT_FLOAT_EQ(r.action.dx, 0.25F);
}

TEST(Messages, ArmStateAndResultsRoundTrip) {
  coder::ArmState s;
  s.header.frame_id = "link_base";
  s.ee_position.x = 0.3;
  s.ee_position.z = 0.12;
  s.gripper_aperture = 0.04F;
  s.moving = true;
  s.error_code = 35;
  s.error_text = "safety boundary";
  EXPECT_EQ(roundTrip(s), s);

  coder::EpisodeResult e;
  e.task = "pickup";
  e.success = true;
  e.episode_return = 1.0F;
  e.steps = 50;
  e.wall_time = 12.5F;
  e.policy_version = 7;
  EXPECT_EQ(roundTrip(e), e);

  coder::TrainingStats st;
  st.phase = "training";
  st.updates = 1000;
  st.contrastive_loss = std::numeric_limits<float>::quiet_NaN();
  const coder::TrainingStats str = roundTrip(st);
  EXPECT_EQ(str.updates, 1000U);
  EXPECT_TRUE(std::isnan(str.contrastive_loss));

  coder::PolicyWeights w;
  w.version = 3;
  w.format = "coder-policy-1";
  w.data = {1, 2, 3, 4};
  EXPECT_EQ(roundTrip(w), w);

  coder::ReplayStats rs;
  rs.demo_transitions = 500;
  rs.capacity = 100000;
  EXPECT_EQ(roundTrip(rs), rs);
}

TEST(Messages, ServicesRoundTrip) {
  coder::Insert insert;
  insert.request.transitions = {makeTransition(), makeTransition()};
  insert.response.ok = true;
  insert.response.stored = 2;
  EXPECT_EQ(roundTrip(insert.request), insert.request);
  EXPECT_EQ(roundTrip(insert.response), insert.response);

  coder::Sample sample;
  sample.request.batch_size = 128;
  sample.request.demo_fraction = -1.0F;
  sample.response.batch.batch_size = 2;
  sample.response.batch.actions = {0.1F, 0.2F, 0.3F, 0.4F, 0.5F, 0.6F, 0.7F, 0.8F};
  sample.response.batch.terminals = {0, 1};
  EXPECT_EQ(roundTrip(sample.request), sample.request);
  EXPECT_EQ(roundTrip(sample.response), sample.response);

  coder::Step step;
  step.request.action.dz = -0.5F;
  step.response.ok = false;
  step.response.message = "action.dz: value is NaN";
  EXPECT_EQ(roundTrip(step.request), step.request);
  EXPECT_EQ(roundTrip(step.response), step.response);

  coder::Reset reset;
  reset.request.task = "drawer";
  reset.request.seed = -1;
  EXPECT_EQ(roundTrip(reset.request), reset.request);

  coder::Stop stop;
  stop.response.ok = true;
  EXPECT_EQ(roundTrip(stop.response), stop.response);
  coder::ClearError clear;
  clear.response.message = "motion enable failed: error 21";
  EXPECT_EQ(roundTrip(clear.response), clear.response);
  coder::Stats stats;
  stats.response.stats.online_episodes = 4;
  EXPECT_EQ(roundTrip(stats.response), stats.response);
}

TEST(Conversions, ActionRoundTripsAndRejectsBadValues) {
  const core::Action a{0.1F, -0.2F, 0.3F, 1.0F};
  const core::Action b = bridge::fromMsg(bridge::toMsg(a));
  EXPECT_EQ(b.toArray(), a.toArray());

  coder::Action bad = bridge::toMsg(a);
  bad.dy = std::numeric_limits<float>::quiet_NaN();
  try {
    bridge::fromMsg(bad);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("action.dy"), std::string::npos);
  }
}

// trainingStats stamps its message with ros::Time, which needs initialising
// outside a node.
class LearnerStats : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ros::Time::init(); }
};

// Every metric the learner can report, each a finite value.
core::Metrics allMetrics() {
  return {{"critic_loss", 0.5},
          {"actor_loss", -3.0},
          {"alpha", 0.08},
          {"entropy", 4.2},
          {"policy_entropy", 1.1},
          {"mean_q", 12.0},
          {"max_target", 30.5},
          {"bc_loss", 0.2},
          {"actor_bc_share", 0.25},
          {"contrastive_loss", 2.5},
          {"contrastive_accuracy", 0.4}};
}

using stats_fields::contrastiveAllNan;
using stats_fields::sacAllNan;

TEST_F(LearnerStats, WaitingForDemosReportsNoMetric) {
  const coder::TrainingStats s = bridge::trainingStats("waiting_for_demos", 0, 0, allMetrics());
  EXPECT_EQ(s.phase, "waiting_for_demos");
  EXPECT_TRUE(sacAllNan(s));
  EXPECT_TRUE(contrastiveAllNan(s));
  EXPECT_TRUE(std::isnan(s.actor_bc_share)) << s.actor_bc_share;
  EXPECT_TRUE(std::isnan(s.updates_per_second));
}

TEST_F(LearnerStats, PretrainingReportsOnlyTheContrastiveMetrics) {
  const coder::TrainingStats s = bridge::trainingStats("pretraining", 0, 0, allMetrics());
  EXPECT_EQ(s.phase, "pretraining");
  EXPECT_TRUE(sacAllNan(s)) << "critic_loss " << s.critic_loss << ", alpha " << s.alpha;
  EXPECT_TRUE(std::isnan(s.actor_bc_share)) << s.actor_bc_share;
  EXPECT_FLOAT_EQ(s.contrastive_loss, 2.5F);
  EXPECT_FLOAT_EQ(s.contrastive_accuracy, 0.4F);
}

TEST_F(LearnerStats, TrainingReportsTheSacMetricsAndNaNForMissingOnes) {
  coder::TrainingStats s = bridge::trainingStats("training", 400, 100, allMetrics());
  EXPECT_EQ(s.updates, 400U);
  EXPECT_EQ(s.env_steps, 100U);
  EXPECT_FLOAT_EQ(s.critic_loss, 0.5F);
  EXPECT_FLOAT_EQ(s.actor_loss, -3.0F);
  EXPECT_FLOAT_EQ(s.alpha, 0.08F);
  EXPECT_FLOAT_EQ(s.entropy, 4.2F);
  EXPECT_FLOAT_EQ(s.policy_entropy, 1.1F);
  EXPECT_FLOAT_EQ(s.mean_q, 12.0F);
  EXPECT_FLOAT_EQ(s.max_target, 30.5F);
  EXPECT_FLOAT_EQ(s.actor_bc_share, 0.25F);
  EXPECT_TRUE(std::isnan(s.contrastive_loss));
  EXPECT_TRUE(std::isnan(s.contrastive_accuracy));
  core::Metrics partial = allMetrics();
  partial.erase("mean_q");
  partial.erase("actor_bc_share");  // the agent's metrics without the cloning term
  s = bridge::trainingStats("training", 400, 100, partial);
  EXPECT_TRUE(std::isnan(s.mean_q));
  EXPECT_TRUE(std::isnan(s.actor_bc_share));
  EXPECT_FLOAT_EQ(s.alpha, 0.08F);
}

TEST_F(LearnerStats, AnotherPhaseIsRefusedByName) {
  try {
    bridge::trainingStats("bc", 0, 0, {});
    FAIL() << "no error for phase 'bc'";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'bc'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace coder
