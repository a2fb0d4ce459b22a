#pragma once

#include <string>

namespace coder {
namespace learning {

/// Process-wide LibTorch settings that decide CPU speed on small machines.
struct TorchRuntime {
  /// Sets intra-op and inter-op threads and tunes glibc malloc so that the
  /// large, short-lived activation buffers of an update are reused instead of
  /// being mapped and unmapped each time (that made step times jump 3x).
  /// @throws InvalidInput when threads < 1.
  static void configure(int threads);

  /// Intra-op threads LibTorch uses now.
  static int threads();

  /// One line: LibTorch version and whether it was built with CUDA.
  static std::string describe();
};

}  // namespace learning
}  // namespace coder
