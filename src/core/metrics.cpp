#include "coder/core/metrics.h"

#include <cmath>
#include <cstring>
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
  const char* column = kTrainLogColumns;
  while (true) {
    const std::size_t length = std::strcspn(column, ",");
    const std::string name(column, length);
    if (column != kTrainLogColumns) row << ",";
    if (name == "updates") {
      row << updates;
    } else if (name == "elapsed") {
      row << elapsed;
    } else {
      row << metric(metrics, name.c_str());
    }
    if (column[length] == '\0') break;
    column += length + 1;
  }
  row << "\n";
  return row.str();
}

}  // namespace core
}  // namespace coder
