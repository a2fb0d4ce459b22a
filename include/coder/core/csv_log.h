#pragma once

#include <fstream>
#include <string>

namespace coder {
namespace core {

/// An append-only CSV file: the header is written when the file is new, so a
/// resumed run continues the same file. Rows are flushed by the caller.
class CsvLog {
 public:
  /// @throws Error naming the path when it cannot be opened.
  CsvLog(const std::string& path, const std::string& header);
  std::ofstream& row() { return out_; }
  void flush() { out_.flush(); }

 private:
  std::ofstream out_;
};

}  // namespace core
}  // namespace coder
