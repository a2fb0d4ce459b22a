#pragma once

#include <coder/Action.h>

#include "coder/core/action.h"

namespace coder {
namespace bridge {

/// Message form of an action.
coder::Action toMsg(const core::Action& action);

/// Core form of an action message. @throws InvalidInput naming the field when
/// a value is NaN/inf or outside [-1, 1].
core::Action fromMsg(const coder::Action& msg);

}  // namespace bridge
}  // namespace coder
