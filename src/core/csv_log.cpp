#include "coder/core/csv_log.h"

#include "coder/core/error.h"

namespace coder {
namespace core {

CsvLog::CsvLog(const std::string& path, const std::string& header) {
  const bool fresh = !std::ifstream(path).good();
  out_.open(path, std::ios::app);
  if (!out_) {
    throw Error(path + ": cannot open for writing");
  }
  if (fresh) {
    out_ << header << "\n";
    out_.flush();
  }
}

}  // namespace core
}  // namespace coder
