#pragma once

// Internal to coder_learning: archive helpers shared by checkpoints and policies.

#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include <cstdint>
#include <string>
#include <vector>

#include "coder/core/coder_config.h"
#include "networks.h"

namespace coder {
namespace learning {

constexpr const char* kPolicyFormat = "coder-policy-1";
/// Optional policy entry: the precision the policy acts in ("fp32" when absent,
/// as in files written before it existed).
constexpr const char* kPolicyPrecisionKey = "act_precision";

/// Network dimensions that a file must share with the agent loading it.
void writeShape(torch::serialize::OutputArchive* archive, const core::CoderConfig& config);

/// @throws Error naming `source` and the first dimension that differs.
void checkShape(torch::serialize::InputArchive* archive, const core::CoderConfig& config,
                const std::string& source);

/// Overwrites the shape fields of `config` with those stored in the archive.
void readShape(torch::serialize::InputArchive* archive, core::CoderConfig* config,
               const std::string& source);

/// Loads a file or bytes and checks its format tag. Every tensor is mapped
/// onto `device`, whichever device wrote it: a checkpoint saved by a CUDA
/// learner resumes on a CPU one, and its policies load in CPU actors.
/// @throws Error naming `source`: unreadable, corrupt, or another format.
torch::serialize::InputArchive openArchive(const std::string& path, const char* format,
                                           const torch::Device& device);
torch::serialize::InputArchive openArchive(const std::vector<std::uint8_t>& bytes,
                                           const std::string& source, const char* format,
                                           const torch::Device& device);

std::vector<std::uint8_t> writePolicyArchive(const core::CoderConfig& config, ConvTrunkImpl& trunk,
                                             ActorImpl& actor, std::uint64_t version);

}  // namespace learning
}  // namespace coder
