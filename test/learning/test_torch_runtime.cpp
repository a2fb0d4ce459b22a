#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "coder/core/error.h"
#include "coder/learning/torch_runtime.h"

namespace coder {
namespace learning {
namespace {

TEST(TorchRuntime, SetsTheThreadCount) {
  TorchRuntime::configure(1);
  EXPECT_EQ(TorchRuntime::threads(), 1);
  TorchRuntime::configure(2);
  EXPECT_EQ(TorchRuntime::threads(), 2);
}

TEST(TorchRuntime, RejectsZeroThreads) { EXPECT_THROW(TorchRuntime::configure(0), InvalidInput); }

TEST(TorchRuntime, DescribesTheLibTorchBuild) {
  const std::string d = TorchRuntime::describe();
  EXPECT_NE(d.find("LibTorch 1."), std::string::npos) << d;
  EXPECT_NE(d.find(TorchRuntime::nativeBf16() ? "bf16 native" : "bf16 emulated"), std::string::npos)
      << d;
}

// The kernel's view of the CPU: the "flags" line of /proc/cpuinfo holds avx512_bf16 where
// the CPU computes bfloat16 natively (AMX-BF16 CPUs have it too).
TEST(TorchRuntime, NativeBf16AgreesWithTheKernelsCpuFlags) {
  std::ifstream cpuinfo("/proc/cpuinfo");
  if (!cpuinfo) {
    GTEST_SKIP() << "no /proc/cpuinfo here";
  }
  std::string line;
  bool have_flags = false;
  bool avx512_bf16 = false;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("flags", 0) != 0) {
      continue;
    }
    have_flags = true;
    std::istringstream words(line.substr(line.find(':') + 1));
    for (std::string flag; words >> flag;) {
      avx512_bf16 = avx512_bf16 || flag == "avx512_bf16";
    }
    break;
  }
  if (!have_flags) {
    GTEST_SKIP() << "/proc/cpuinfo lists no CPU flags here";
  }
  EXPECT_EQ(TorchRuntime::nativeBf16(), avx512_bf16);
}

TEST(TorchRuntime, ReadsTheCpuModelFromCpuinfoText) {
  EXPECT_EQ(TorchRuntime::cpuModelFrom("processor\t: 0\nvendor_id\t: AuthenticAMD\n"
                                       "model name\t: AMD EPYC 9R14 96-Core Processor  \n"
                                       "flags\t\t: fpu avx512_bf16\n\nprocessor\t: 1\n"
                                       "model name\t: second core\n"),
            "AMD EPYC 9R14 96-Core Processor");
  EXPECT_EQ(TorchRuntime::cpuModelFrom("model name: Intel(R) Xeon(R) CPU @ 2.90GHz\r\n"),
            "Intel(R) Xeon(R) CPU @ 2.90GHz");
  // aarch64 kernels write no model name line; an empty one says nothing either.
  EXPECT_EQ(TorchRuntime::cpuModelFrom("processor\t: 0\nFeatures\t: fp asimd\n"), "unknown");
  EXPECT_EQ(TorchRuntime::cpuModelFrom("model name\t:   \n"), "unknown");
  // x86 kernels add family, model and stepping, which tell apart CPUs that
  // virtual machines all name "AMD EPYC"; only the first block counts.
  EXPECT_EQ(TorchRuntime::cpuModelFrom("processor\t: 0\ncpu family\t: 26\nmodel\t\t: 2\n"
                                       "model name\t: AMD EPYC\nstepping\t: 1\n\n"
                                       "processor\t: 1\ncpu family\t: 25\nmodel\t\t: 17\n"),
            "AMD EPYC (family 26, model 2, stepping 1)");
  EXPECT_EQ(TorchRuntime::cpuModelFrom("cpu family\t: 6\nmodel\t\t: 143\n"),
            "unknown (family 6, model 143)");
  EXPECT_EQ(TorchRuntime::cpuModelFrom("model name\t: Xeon\n\ncpu family\t: 6\nmodel\t: 143\n"),
            "Xeon");
  EXPECT_EQ(TorchRuntime::cpuModelFrom(""), "unknown");
  EXPECT_FALSE(TorchRuntime::cpuModel().empty());
}

TEST(TorchRuntime, NamesItsVersion) {
  const std::string v = TorchRuntime::version();
  EXPECT_TRUE(std::regex_match(v, std::regex("[0-9]+\\.[0-9]+\\.[0-9]+"))) << v;
  EXPECT_NE(TorchRuntime::describe().find("LibTorch " + v), std::string::npos);
}

TEST(TorchRuntime, WarnsOnlyForBf16WhereItIsEmulated) {
  EXPECT_EQ(TorchRuntime::precisionWarning("fp32"), "");
  EXPECT_EQ(TorchRuntime::precisionWarning("auto"), "");  // auto never picks emulated bf16
  const std::string w = TorchRuntime::precisionWarning("bf16");
  if (TorchRuntime::nativeBf16()) {
    EXPECT_EQ(w, "");
  } else {
    EXPECT_NE(w.find("no native bf16"), std::string::npos) << w;
    EXPECT_NE(w.find("fp32 is faster here"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace learning
}  // namespace coder
