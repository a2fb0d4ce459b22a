#include "coder/core/csv_log.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <iterator>

#include "coder/core/atomic_file.h"
#include "coder/core/error.h"

namespace coder {
namespace core {

namespace {

std::size_t columns(const std::string& header) {
  return static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
}

// `text` (the contents of the file at `path`) under `header`, migrated as the
// CsvLog constructor says.
std::string withHeader(const std::string& path, const std::string& text,
                       const std::string& header) {
  const std::size_t eol = text.find('\n');
  const std::string old = text.substr(0, eol);
  if (old == header) {
    return text;
  }
  if (old.empty() || header.compare(0, old.size() + 1, old + ",") != 0) {
    throw Error(path + ": its columns '" + old + "' are not '" + header +
                "' (written by another version?); move it aside to start a new log");
  }
  // Columns added at the end since the file was written: the rows it has get
  // "nan" for them, and the file is replaced in one step.
  std::string pad;
  for (std::size_t i = columns(old); i < columns(header); ++i) {
    pad += ",nan";
  }
  std::string migrated = header + "\n";
  std::size_t begin = eol == std::string::npos ? text.size() : eol + 1;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    migrated.append(text, begin, end - begin).append(pad).append("\n");
    begin = end + 1;
  }
  AtomicFile::write(path, migrated);
  return migrated;
}

}  // namespace

CsvLog::CsvLog(const std::string& path, const std::string& header) {
  std::string existing;
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      existing.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  }
  if (!existing.empty()) {
    existing = withHeader(path, existing, header);
  }
  out_.open(path, std::ios::app);
  if (!out_) {
    throw Error(path + ": cannot open for writing");
  }
  if (existing.empty()) {
    out_ << header << "\n";
    out_.flush();
    return;
  }
  if (existing.back() != '\n') {  // a row cut short: end it so the next one starts clean
    out_ << "\n";
    out_.flush();
    existing += '\n';
  }
  const auto lines = static_cast<std::size_t>(std::count(existing.begin(), existing.end(), '\n'));
  rows_ = lines - 1;  // the header
}

namespace {

// Replaces the file with the first `end` bytes of its `text` when that drops
// anything; returns the lines dropped (a last one without "\n" included).
std::size_t cutAt(const std::string& path, const std::string& text, std::size_t end) {
  if (end >= text.size()) {
    return 0;
  }
  const auto tail = text.begin() + static_cast<std::ptrdiff_t>(end);
  const std::size_t dropped =
      static_cast<std::size_t>(std::count(tail, text.end(), '\n')) + (text.back() == '\n' ? 0 : 1);
  AtomicFile::write(path, text.substr(0, end));
  return dropped;
}

}  // namespace

std::size_t CsvLog::keepRows(const std::string& path, std::size_t rows) {
  if (!std::ifstream(path).good()) {
    return 0;
  }
  const std::string text = AtomicFile::read(path);
  // The end of the header and the first `rows` complete rows.
  std::size_t end = 0;
  for (std::size_t line = 0; line <= rows; ++line) {
    const std::size_t newline = text.find('\n', end);
    if (newline == std::string::npos) {
      break;
    }
    end = newline + 1;
  }
  return cutAt(path, text, end);
}

std::size_t CsvLog::keepRowsUpTo(const std::string& path, double limit) {
  if (!std::ifstream(path).good()) {
    return 0;
  }
  const std::string text = AtomicFile::read(path);
  // The end of the header, then of each complete row whose first field is a
  // number no greater than `limit`.
  std::size_t end = text.find('\n');
  if (end == std::string::npos) {
    return cutAt(path, text, 0);
  }
  ++end;
  for (;;) {
    const std::size_t newline = text.find('\n', end);
    if (newline == std::string::npos) {  // the end, or a last row cut short
      break;
    }
    const std::string row = text.substr(end, newline - end);
    char* after = nullptr;
    const double first = std::strtod(row.c_str(), &after);
    if (after == row.c_str() || (*after != ',' && *after != '\0') || !(first <= limit)) {
      break;
    }
    end = newline + 1;
  }
  return cutAt(path, text, end);
}

}  // namespace core
}  // namespace coder
