#include "coder/core/env.h"

#include "coder/core/error.h"

namespace coder {
namespace core {

Action Env::expertAction() {
  throw Error("this environment has no expert: demonstrations need teleoperation");
}

}  // namespace core
}  // namespace coder
