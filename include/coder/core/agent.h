#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "coder/core/batch.h"
#include "coder/core/metrics.h"

namespace coder {
namespace core {

/// The learner as the loop sees it: two verbs, act and update, plus the
/// method's pre-training, behaviour cloning and persistence.
class Agent {
 public:
  virtual ~Agent() = default;
  virtual std::array<float, 4> act(const std::vector<std::uint8_t>& obs, bool eval) = 0;
  virtual Metrics update(const Batch& batch) = 0;
  virtual Metrics pretrainStep(const Batch& frames) = 0;
  virtual void finishPretraining() = 0;
  virtual Metrics behaviourCloningStep(const Batch& batch) = 0;
  virtual void save(const std::string& path) const = 0;
  virtual void load(const std::string& path) = 0;
  virtual std::int64_t updates() const = 0;
  virtual bool pretrained() const = 0;
};

}  // namespace core
}  // namespace coder
