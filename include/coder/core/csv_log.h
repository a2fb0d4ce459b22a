#pragma once

#include <cstddef>
#include <fstream>
#include <string>

namespace coder {
namespace core {

/// An append-only CSV file: the header is written when the file is new, so a
/// resumed run continues the same file. Rows are flushed by the caller.
class CsvLog {
 public:
  /// An existing file whose header lacks columns at the end of `header` (a
  /// log written before they were added) is rewritten with `header`, its rows
  /// holding "nan" in the new columns.
  /// @throws Error naming the path when it cannot be opened, or when its
  ///         header is another one: nothing is then written to it.
  CsvLog(const std::string& path, const std::string& header);

  /// Starts the next row; the caller writes its fields and the "\n".
  std::ofstream& row() {
    ++rows_;
    return out_;
  }
  void flush() { out_.flush(); }

  /// Data rows in the file: those it held when opened and those started since.
  std::size_t rows() const { return rows_; }

  /// Cuts the CSV at `path` back to its header and first `rows` complete data
  /// rows, replacing the file atomically: a resumed run drops this way what it
  /// logged after the checkpoint it resumes from, and a row a kill cut short.
  /// A missing file, or one with no more than that, is left as it is.
  /// @return the data rows dropped. @throws Error naming the file when it
  ///         cannot be read or written.
  static std::size_t keepRows(const std::string& path, std::size_t rows);

  /// keepRows() up to the last of the leading rows whose first field is a
  /// number no greater than `limit`: a log keyed by an increasing count (a
  /// learner's train.csv by updates) cut back to a checkpoint at that count.
  static std::size_t keepRowsUpTo(const std::string& path, double limit);

 private:
  std::ofstream out_;
  std::size_t rows_ = 0;
};

}  // namespace core
}  // namespace coder
