#include "coder/core/metrics.h"

#include <cmath>
#include <sstream>
#include <string>

namespace coder {
namespace core {

double metric(const Metrics& metrics, const char* key) {
  const auto it = metrics.find(key);
  return it == metrics.end() ? NAN : it->second;
}

std::string trainLogRow(std::int64_t updates, const Metrics& metrics, double elapsed) {
  std::ostringstream row;
  std::istringstream columns(kTrainLogColumns);
  std::string name;
  for (bool first = true; std::getline(columns, name, ','); first = false) {
    if (!first) {
      row << ",";
    }
    if (name == "updates") {
      row << updates;
    } else if (name == "elapsed") {
      row << elapsed;
    } else {
      row << metric(metrics, name.c_str());
    }
  }
  row << "\n";
  return row.str();
}

}  // namespace core
}  // namespace coder
