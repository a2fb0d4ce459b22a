#pragma once

#include <memory>

#include "coder/core/env.h"
#include "coder/sim/xarm_sim.h"

namespace coder {
namespace sim {

/// The simulator as the learning loop's Env, with its scripted expert as the
/// demonstrator.
class SimEnv : public core::Env {
 public:
  explicit SimEnv(std::unique_ptr<XarmSim> sim) : sim_(std::move(sim)) {}

  void reset(std::uint64_t seed) override { sim_->reset(seed); }
  core::StepResult step(const core::Action& action) override {
    const SimStep s = sim_->step(action);
    return {s.reward, s.success, s.done, s.terminal};
  }
  const std::vector<std::uint8_t>& observation() override { return sim_->observation(); }
  int channels() const override { return 6; }
  int height() const override { return sim_->config().image_size; }
  int width() const override { return sim_->config().image_size; }
  bool hasExpert() const override { return true; }
  core::Action expertAction() override { return sim_->expertAction(); }

  XarmSim& sim() { return *sim_; }

 private:
  std::unique_ptr<XarmSim> sim_;
};

}  // namespace sim
}  // namespace coder
