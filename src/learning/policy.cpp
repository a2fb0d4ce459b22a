#include "coder/learning/policy.h"

#include <torch/serialize/input-archive.h>

#include "coder/core/atomic_file.h"
#include "coder/core/error.h"
#include "coder/learning/image_crop.h"
#include "coder/learning/torch_runtime.h"
#include "networks.h"
#include "policy_archive.h"

namespace coder {
namespace learning {

struct Policy::Impl {
  core::CoderConfig cfg;
  std::uint64_t version = 0;
  ConvTrunk trunk{nullptr};
  Actor actor{nullptr};
  std::vector<std::uint8_t> crop;
  std::string precision = "fp32";
};

namespace {

// Stores the weights of a bf16 policy as bfloat16 once, so that acting reads
// half the bytes and autocast has nothing left to cast. The LayerNorm stays
// fp32: the encoder's output and everything after its Linear keep fp32 inputs.
void storeAsBf16(ConvTrunkImpl* trunk, ActorImpl* actor) {
  torch::NoGradGuard no_grad;
  trunk->to(torch::kBFloat16);
  for (auto& p : actor->named_parameters()) {
    if (p.key().rfind("proj.norm.", 0) != 0) {
      p.value().set_data(p.value().to(torch::kBFloat16));
    }
  }
}

}  // namespace

Policy::Policy(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Policy::~Policy() = default;
Policy::Policy(Policy&& other) noexcept = default;
Policy& Policy::operator=(Policy&& other) noexcept = default;

Policy Policy::fromBytes(const std::vector<std::uint8_t>& bytes, const std::string& source) {
  torch::serialize::InputArchive archive = openArchive(bytes, source, kPolicyFormat, torch::kCPU);
  auto impl = std::make_unique<Impl>();
  c10::IValue precision;
  if (archive.try_read(kPolicyPrecisionKey, precision)) {
    if (!precision.isString() ||
        (precision.toStringRef() != "fp32" && precision.toStringRef() != "bf16")) {
      throw Error(source + ": entry '" + kPolicyPrecisionKey + "' is " +
                  (precision.isString() ? "'" + precision.toStringRef() + "'" : "not a string") +
                  ", expected fp32 or bf16");
    }
    // Emulated bf16 would be slower than fp32: the weights are fp32 masters
    // either way, so a CPU without native bf16 acts in fp32.
    impl->precision =
        precision.toStringRef() == "bf16" && TorchRuntime::nativeBf16() ? "bf16" : "fp32";
  }
  readShape(&archive, &impl->cfg, source);
  try {
    c10::IValue version;
    archive.read("version", version);
    impl->version = static_cast<std::uint64_t>(version.toInt());
    const int channels = 3 * impl->cfg.observation.cameras;
    impl->trunk = ConvTrunk(channels, impl->cfg.observation.crop_size, impl->cfg.encoder);
    impl->actor = Actor(impl->trunk->outFeatures(), 4, impl->cfg);
    torch::serialize::InputArchive trunk_archive;
    archive.read("trunk", trunk_archive);
    impl->trunk->load(trunk_archive);
    torch::serialize::InputArchive actor_archive;
    archive.read("actor", actor_archive);
    impl->actor->load(actor_archive);
  } catch (const c10::Error& e) {
    throw Error(source + ": policy does not load: " + e.what_without_backtrace());
  }
  impl->trunk->eval();
  impl->actor->eval();
  if (impl->precision == "bf16") {
    storeAsBf16(impl->trunk.get(), impl->actor.get());
  }
  return Policy(std::move(impl));
}

Policy Policy::fromFile(const std::string& path) {
  const std::string data = core::AtomicFile::read(path);
  return fromBytes(std::vector<std::uint8_t>(data.begin(), data.end()), path);
}

std::array<float, 4> Policy::act(const std::vector<std::uint8_t>& obs, bool sample) {
  Impl& m = *impl_;
  const int side = m.cfg.observation.image_size;
  const int crop = m.cfg.observation.crop_size;
  const std::size_t expected = static_cast<std::size_t>(channels()) * side * side;
  if (obs.size() != expected) {
    throw InvalidInput("policy observation: expected " + std::to_string(channels()) + " x " +
                       std::to_string(side) + " x " + std::to_string(side) + " = " +
                       std::to_string(expected) + " bytes, got " + std::to_string(obs.size()));
  }
  m.crop.resize(static_cast<std::size_t>(channels()) * crop * crop);
  ImageCrop::center(obs.data(), 1, channels(), side, side, crop, m.crop.data());
  torch::NoGradGuard no_grad;
  const torch::Tensor x = imagesToTensor(&m.crop, 1, channels(), crop, torch::kCPU);
  ActorOutput out;
  if (m.precision == "bf16") {
    Bf16Autocast bf16;
    out = m.actor->forward(m.trunk->forward(x.to(torch::kBFloat16)), sample);
  } else {
    out = m.actor->forward(m.trunk->forward(x), sample);
  }
  const torch::Tensor a = (sample ? out.pi : out.mu).contiguous();
  std::array<float, 4> action{};
  std::copy(a.data_ptr<float>(), a.data_ptr<float>() + 4, action.begin());
  return action;
}

std::uint64_t Policy::version() const { return impl_->version; }
const std::string& Policy::precision() const { return impl_->precision; }
int Policy::imageSize() const { return impl_->cfg.observation.image_size; }
int Policy::channels() const { return 3 * impl_->cfg.observation.cameras; }

}  // namespace learning
}  // namespace coder
