#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace coder {
namespace learning {

/// A deployed policy: the encoder convs and the actor exported by
/// SacAgent::exportPolicy, acting deterministically (tanh of the mean) on the
/// center crop. This is what an actor process loads.
///
/// A policy exported by a learner that trains in bf16 acts in bf16 too, on a
/// CPU with native bf16 (elsewhere in fp32): its weights are stored as
/// bfloat16 once at load, which halves the bytes each action reads (about 2x
/// faster on one thread) and moves the action by about 1e-3 from the
/// learner's own fp32 SacAgent::act. An fp32 export acts bit-for-bit like
/// SacAgent::act.
class Policy {
 public:
  /// @throws Error naming `source` when the bytes are corrupt or of another format.
  static Policy fromBytes(const std::vector<std::uint8_t>& bytes, const std::string& source);
  /// @throws Error naming the file.
  static Policy fromFile(const std::string& path);

  ~Policy();
  Policy(Policy&& other) noexcept;
  Policy& operator=(Policy&& other) noexcept;

  /// Deterministic (tanh of the mean) unless `sample`, which draws from the
  /// policy for exploration. @throws InvalidInput when obs is not
  /// channels x image_size x image_size bytes.
  std::array<float, 4> act(const std::vector<std::uint8_t>& obs, bool sample = false);

  std::uint64_t version() const;
  /// "fp32" or "bf16": the arithmetic act() runs in.
  const std::string& precision() const;
  int imageSize() const;
  int channels() const;

 private:
  struct Impl;
  explicit Policy(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace learning
}  // namespace coder
