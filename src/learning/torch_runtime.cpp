#include "coder/learning/torch_runtime.h"

#include <ATen/Context.h>
#include <ATen/Parallel.h>
#include <torch/version.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "coder/core/error.h"
#include "coder/core/memory_tuning.h"

namespace coder {
namespace learning {

void TorchRuntime::configure(int threads) {
  if (threads < 1) {
    throw InvalidInput("torch threads: " + std::to_string(threads) + ", expected at least 1");
  }
  core::tuneMalloc();
  at::set_num_threads(threads);
}

int TorchRuntime::threads() { return at::get_num_threads(); }

bool TorchRuntime::nativeBf16() {
#if defined(__x86_64__)
  // Every CPU with AMX-BF16 (Intel Sapphire Rapids and later) also has AVX512-BF16, so one
  // check covers both; clang 14 does not know the "amx-bf16" feature string at all.
  return __builtin_cpu_supports("avx512bf16") != 0;
#else
  return false;
#endif
}

std::string TorchRuntime::cpuModel() {
  std::ifstream file("/proc/cpuinfo");
  if (!file) {
    return "unknown";
  }
  std::ostringstream text;
  text << file.rdbuf();
  return cpuModelFrom(text.str());
}

namespace {

// The trimmed value of `key` in the first processor block of /proc/cpuinfo
// text (the block ends at the first blank line); empty where it is absent.
std::string firstCpuField(const std::string& cpuinfo, const std::string& key) {
  std::istringstream lines(cpuinfo);
  constexpr const char* kBlank = " \t\r";
  for (std::string line; std::getline(lines, line);) {
    if (line.find_first_not_of(kBlank) == std::string::npos) {
      return "";  // the first block has ended
    }
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) {
      continue;
    }
    std::string name = line.substr(0, colon);
    name.erase(name.find_last_not_of(kBlank) + 1);
    if (name != key) {
      continue;
    }
    std::string value = line.substr(colon + 1);
    const std::size_t first = value.find_first_not_of(kBlank);
    if (first == std::string::npos) {
      return "";
    }
    value.erase(0, first);
    value.erase(value.find_last_not_of(kBlank) + 1);
    return value;
  }
  return "";
}

}  // namespace

std::string TorchRuntime::cpuModelFrom(const std::string& cpuinfo) {
  std::string model = firstCpuField(cpuinfo, "model name");
  if (model.empty()) {
    model = "unknown";
  }
  // Virtual machines often report a bare "AMD EPYC" for several CPU
  // generations; family, model and stepping tell them apart.
  const std::string family = firstCpuField(cpuinfo, "cpu family");
  const std::string number = firstCpuField(cpuinfo, "model");
  if (family.empty() || number.empty()) {
    return model;
  }
  model += " (family " + family + ", model " + number;
  const std::string stepping = firstCpuField(cpuinfo, "stepping");
  if (!stepping.empty()) {
    model += ", stepping " + stepping;
  }
  return model + ")";
}

std::string TorchRuntime::version() {
  return std::to_string(TORCH_VERSION_MAJOR) + "." + std::to_string(TORCH_VERSION_MINOR) + "." +
         std::to_string(TORCH_VERSION_PATCH);
}

std::string TorchRuntime::resolvePrecision(const std::string& precision,
                                           const std::string& device) {
  if (precision != "auto") {
    return precision;
  }
  return device == "cpu" && nativeBf16() ? "bf16" : "fp32";
}

std::string TorchRuntime::precisionWarning(const std::string& precision) {
  if (precision != "bf16" || nativeBf16()) {
    return "";
  }
  return "precision bf16, but this CPU has no native bf16 (avx512_bf16 or AMX): fp32 is "
         "faster here";
}

std::string TorchRuntime::describe() {
  const char* wait_policy = std::getenv("OMP_WAIT_POLICY");
  return "LibTorch " + version() + (at::hasCUDA() ? " with CUDA" : " (CPU only)") +
         ", OpenMP wait policy " +
         (wait_policy != nullptr
              ? wait_policy
              : "default (spins; set OMP_WAIT_POLICY=PASSIVE when other processes share the "
                "cores)") +
         (nativeBf16() ? ", bf16 native" : ", bf16 emulated (precision bf16 would be slow)");
}

}  // namespace learning
}  // namespace coder
