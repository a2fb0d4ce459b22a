// coder_policy_act: loads an exported policy and prints its action for one raw
// observation (channels x height x width uint8 bytes, as the actor sees it).
// Usage: coder_policy_act <policy file> <observation file>
// Prints: version <N> action <dx> <dy> <dz> <gripper> (hex floats, exact)
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "coder/core/atomic_file.h"
#include "coder/learning/policy.h"
#include "coder/learning/torch_runtime.h"

int main(int argc, char** argv) {
  const char* const usage = "usage: coder_policy_act <policy file> <observation file>\n";
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s", usage);
    return 0;
  }
  if (argc != 3) {
    std::fprintf(stderr, "coder_policy_act: expected 2 arguments, got %d\n%s", argc - 1, usage);
    return 2;
  }
  try {
    coder::learning::TorchRuntime::configure(1);
    coder::learning::Policy policy = coder::learning::Policy::fromFile(argv[1]);
    const std::string raw = coder::core::AtomicFile::read(argv[2]);
    const auto action = policy.act(std::vector<std::uint8_t>(raw.begin(), raw.end()));
    std::printf("version %llu action %a %a %a %a\n",
                static_cast<unsigned long long>(policy.version()), action[0], action[1], action[2],
                action[3]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coder_policy_act: %s\n", e.what());
    return 1;
  }
  return 0;
}
