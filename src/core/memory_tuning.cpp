#include "coder/core/memory_tuning.h"

#include <malloc.h>

#include <mutex>

namespace coder {
namespace core {

void tuneMalloc() {
  static std::once_flag tuned;
  std::call_once(tuned, [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 256 << 20);
  });
}

}  // namespace core
}  // namespace coder
