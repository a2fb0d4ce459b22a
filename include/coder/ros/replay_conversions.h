#pragma once

#include <coder/PackedBatch.h>
#include <coder/ReplayStats.h>
#include <coder/Transition.h>

#include "coder/core/batch.h"
#include "coder/core/transition.h"
#include "coder/replay/replay_buffer.h"

namespace coder {
namespace bridge {

coder::Transition toMsg(const core::Transition& t);
/// @throws InvalidInput naming the field (image sizes, action values).
core::Transition fromMsg(const coder::Transition& msg);

coder::PackedBatch toMsg(const core::Batch& batch);
/// @throws InvalidInput when the array lengths do not match batch_size.
core::Batch fromMsg(const coder::PackedBatch& msg);

coder::ReplayStats toMsg(const replay::ReplayCounts& counts);

}  // namespace bridge
}  // namespace coder
