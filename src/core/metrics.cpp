#include "coder/core/metrics.h"

#include <cmath>
#include <sstream>

namespace coder {
namespace core {

std::string trainLogRow(std::int64_t updates, const Metrics& metrics, double elapsed) {
  const auto value = [&](const char* key) {
    const auto it = metrics.find(key);
    return it == metrics.end() ? NAN : it->second;
  };
  std::ostringstream row;
  row << updates << "," << value("critic_loss") << "," << value("actor_loss") << ","
      << value("alpha") << "," << value("entropy") << "," << value("mean_q") << ","
      << value("bc_loss") << "," << elapsed << "," << value("policy_entropy") << "\n";
  return row.str();
}

}  // namespace core
}  // namespace coder
