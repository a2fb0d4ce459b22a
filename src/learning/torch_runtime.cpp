#include "coder/learning/torch_runtime.h"

#include <ATen/Context.h>
#include <ATen/Parallel.h>
#include <malloc.h>
#include <torch/version.h>

#include <mutex>

#include "coder/core/error.h"

namespace coder {
namespace learning {

void TorchRuntime::configure(int threads) {
  if (threads < 1) {
    throw InvalidInput("torch threads: " + std::to_string(threads) + ", expected at least 1");
  }
  static std::once_flag malloc_tuned;
  std::call_once(malloc_tuned, [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 256 << 20);
  });
  at::set_num_threads(threads);
}

int TorchRuntime::threads() { return at::get_num_threads(); }

std::string TorchRuntime::describe() {
  return "LibTorch " + std::to_string(TORCH_VERSION_MAJOR) + "." +
         std::to_string(TORCH_VERSION_MINOR) + "." + std::to_string(TORCH_VERSION_PATCH) +
         (at::hasCUDA() ? " with CUDA" : " (CPU only)");
}

}  // namespace learning
}  // namespace coder
