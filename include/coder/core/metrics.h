#pragma once

#include <map>
#include <string>

namespace coder {
namespace core {

/// Named scalars an update or an episode reports for the caller to log.
using Metrics = std::map<std::string, double>;

}  // namespace core
}  // namespace coder
