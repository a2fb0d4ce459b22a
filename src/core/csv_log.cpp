#include "coder/core/csv_log.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <iterator>
#include <sstream>

#include "coder/core/atomic_file.h"
#include "coder/core/error.h"

namespace coder {
namespace core {

CsvLog::CsvLog(const std::string& path, const std::string& header) {
  std::string existing;
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      existing.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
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
  if (end == text.size()) {
    return 0;
  }
  const auto tail = text.begin() + static_cast<std::ptrdiff_t>(end);
  const std::size_t dropped =
      static_cast<std::size_t>(std::count(tail, text.end(), '\n')) + (text.back() == '\n' ? 0 : 1);
  AtomicFile::write(path, text.substr(0, end));
  return dropped;
}

std::size_t CsvLog::keepRowsUpTo(const std::string& path, double limit) {
  if (!std::ifstream(path).good()) {
    return 0;
  }
  std::istringstream in(AtomicFile::read(path));
  std::string line;
  std::getline(in, line);  // the header
  std::size_t rows = 0;
  while (std::getline(in, line) && !in.eof()) {  // a last line without "\n" is cut short
    char* end = nullptr;
    const double first = std::strtod(line.c_str(), &end);
    if (end == line.c_str() || (*end != ',' && *end != '\0') || !(first <= limit)) {
      break;
    }
    ++rows;
  }
  return keepRows(path, rows);
}

}  // namespace core
}  // namespace coder
