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

  /// Whether this CPU computes bfloat16 natively (avx512_bf16 or AMX), so
  /// that `precision: bf16` is faster than fp32; elsewhere oneDNN emulates
  /// bf16 and it is slower.
  static bool nativeBf16();

  /// The precision a config's `precision` means on this machine: `auto` is
  /// bf16 on device cpu when nativeBf16(), fp32 otherwise; fp32 and bf16 stay.
  static std::string resolvePrecision(const std::string& precision, const std::string& device);

  /// The warning to print when a run asks for `precision` on this machine:
  /// for bf16 on a CPU without native bf16, that fp32 is faster here; empty
  /// otherwise (fp32, auto, or bf16 where it is native).
  static std::string precisionWarning(const std::string& precision);

  /// The CPU as the kernel reports it in /proc/cpuinfo (see cpuModelFrom),
  /// or "unknown" where the file cannot be read.
  static std::string cpuModel();

  /// The CPU in `cpuinfo`, text in /proc/cpuinfo's format, from its first
  /// processor block: the "model name" value, trimmed ("unknown" without
  /// one), followed by "(family F, model M, stepping S)" where x86 kernels
  /// give them, e.g. "AMD EPYC (family 26, model 2, stepping 1)".
  static std::string cpuModelFrom(const std::string& cpuinfo);

  /// LibTorch's version, e.g. "1.13.1".
  static std::string version();

  /// One line: LibTorch version, whether it was built with CUDA, the OpenMP
  /// wait policy and whether bf16 is native on this CPU.
  static std::string describe();
};

}  // namespace learning
}  // namespace coder
