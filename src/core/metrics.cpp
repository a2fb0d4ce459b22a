#include "coder/core/metrics.h"

#include <algorithm>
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
  const std::string columns = kTrainLogColumns;
  std::size_t start = 0;
  while (start <= columns.size()) {
    const std::size_t comma = std::min(columns.find(',', start), columns.size());
    const std::string name = columns.substr(start, comma - start);
    if (start > 0) {
      row << ",";
    }
    if (name == "updates") {
      row << updates;
    } else if (name == "elapsed") {
      row << elapsed;
    } else {
      row << metric(metrics, name.c_str());
    }
    start = comma + 1;
  }
  row << "\n";
  return row.str();
}

}  // namespace core
}  // namespace coder
