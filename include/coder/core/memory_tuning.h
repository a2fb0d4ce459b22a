#pragma once

namespace coder {
namespace core {

/// Process-wide glibc malloc settings for programs that move many large image
/// buffers (the learner, the replay buffer). Large blocks stay in the heap
/// instead of being mapped and unmapped per allocation: fresh pages fault
/// expensively here (a 128-transition sample took 200 ms instead of a few).
/// Idempotent.
void tuneMalloc();

}  // namespace core
}  // namespace coder
