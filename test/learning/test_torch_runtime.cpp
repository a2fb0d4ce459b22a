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

}  // namespace
}  // namespace learning
}  // namespace coder
