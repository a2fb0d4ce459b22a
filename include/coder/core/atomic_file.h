#pragma once

#include <string>

namespace coder {
namespace core {

/// Whole-file writes that a crash can never leave half done.
class AtomicFile {
 public:
  /// Writes `data` to `path` + ".tmp", fsyncs it, renames it over `path` and
  /// fsyncs the directory: afterwards `path` holds either the old or the new
  /// contents. @throws Error naming the file and the system error.
  static void write(const std::string& path, const std::string& data);

  /// Reads a whole file. @throws Error naming the file when it cannot be read.
  static std::string read(const std::string& path);
};

}  // namespace core
}  // namespace coder
