#include <gtest/gtest.h>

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
