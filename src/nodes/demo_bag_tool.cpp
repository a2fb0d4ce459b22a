// coder_demo_bag: moves demonstrations between a replay directory and a bag.
//   coder_demo_bag export <replay dir> <demos.bag> [image size]
//   coder_demo_bag import <demos.bag> <replay dir> [image size]
#include <cstdio>
#include <string>

#include "coder/ros/demo_bag.h"

int main(int argc, char** argv) {
  if (argc < 4 || (std::string(argv[1]) != "export" && std::string(argv[1]) != "import")) {
    std::fprintf(stderr,
                 "usage: %s export <replay dir> <demos.bag> [image size]\n"
                 "       %s import <demos.bag> <replay dir> [image size]\n",
                 argv[0], argv[0]);
    return 2;
  }
  const bool exporting = std::string(argv[1]) == "export";
  try {
    coder::replay::ReplayOptions options;
    options.directory = exporting ? argv[2] : argv[3];
    if (argc > 4) {
      options.height = options.width = std::stoi(argv[4]);
    }
    coder::replay::ReplayBuffer buffer(options);
    if (exporting) {
      const std::size_t n = coder::bridge::DemoBag::exportDemos(buffer, argv[3]);
      std::printf("exported %zu demo transitions (%llu episodes) to %s\n", n,
                  static_cast<unsigned long long>(buffer.counts().demo_episodes), argv[3]);
    } else {
      const std::size_t n = coder::bridge::DemoBag::importDemos(argv[2], &buffer);
      std::printf("imported %zu demo transitions into %s (%llu demo episodes now)\n", n, argv[3],
                  static_cast<unsigned long long>(buffer.counts().demo_episodes));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coder_demo_bag: %s\n", e.what());
    return 1;
  }
  return 0;
}
