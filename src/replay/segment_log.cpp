#include "coder/replay/segment_log.h"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "coder/replay/crc32c.h"

namespace coder {
namespace replay {

namespace {

constexpr char kMagic[8] = {'C', 'O', 'D', 'E', 'R', 'R', 'B', '\0'};

[[noreturn]] void ioFail(const std::string& path, const std::string& what) {
  throw StorageError(path + ": " + what + ": " + std::strerror(errno));
}

void writeAll(int fd, const std::string& path, const char* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      ioFail(path, "write failed");
    }
    done += static_cast<std::size_t>(n);
  }
}

std::uint32_t readU32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  std::memcpy(&v, p, 4);
  return v;
}

void putU32(std::string* out, std::uint32_t v) {
  out->append(reinterpret_cast<const char*>(&v), 4);
}

// Writes all of `pieces`, resuming after partial writes.
void writevAll(int fd, const std::string& path, std::vector<iovec> pieces) {
  std::size_t first = 0;
  while (first < pieces.size()) {
    const int count = static_cast<int>(std::min<std::size_t>(pieces.size() - first, IOV_MAX));
    ssize_t n = ::writev(fd, pieces.data() + first, count);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      ioFail(path, "write failed");
    }
    while (n > 0 && first < pieces.size()) {
      const auto taken = std::min<std::size_t>(static_cast<std::size_t>(n), pieces[first].iov_len);
      pieces[first].iov_base = static_cast<char*>(pieces[first].iov_base) + taken;
      pieces[first].iov_len -= taken;
      n -= static_cast<ssize_t>(taken);
      if (pieces[first].iov_len == 0) {
        ++first;
      }
    }
  }
}

void syncDirectory(const std::string& directory) {
  const int dir = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace

SegmentLog::SegmentLog(std::string directory, std::string prefix, std::size_t segment_bytes)
    : directory_(std::move(directory)), prefix_(std::move(prefix)), segment_bytes_(segment_bytes) {
  // Create the directory and any missing parents.
  for (std::size_t slash = directory_.find('/', 1);; slash = directory_.find('/', slash + 1)) {
    const std::string part = directory_.substr(0, slash);
    if (!part.empty() && ::mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) {
      ioFail(part, "cannot create replay directory");
    }
    if (slash == std::string::npos) {
      break;
    }
  }
}

SegmentLog::~SegmentLog() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

std::string SegmentLog::segmentPath(std::uint64_t segment) const {
  char name[64];
  std::snprintf(name, sizeof(name), "%s-%06llu.log", prefix_.c_str(),
                static_cast<unsigned long long>(segment));
  return directory_ + "/" + name;
}

bool SegmentLog::isSegmentName(const std::string& name, const std::string& prefix,
                               std::uint64_t* segment) {
  const std::string head = prefix + "-";
  if (name.size() != head.size() + 10 || name.compare(0, head.size(), head) != 0 ||
      name.compare(name.size() - 4, 4, ".log") != 0) {
    return false;
  }
  const std::string digits = name.substr(head.size(), 6);
  if (!std::all_of(digits.begin(), digits.end(), ::isdigit)) {
    return false;
  }
  if (segment != nullptr) {
    *segment = std::stoull(digits);
  }
  return true;
}

std::vector<std::uint64_t> SegmentLog::listSegments() const {
  std::vector<std::uint64_t> out;
  DIR* dir = ::opendir(directory_.c_str());
  if (dir == nullptr) {
    ioFail(directory_, "cannot list replay directory");
  }
  while (dirent* entry = ::readdir(dir)) {
    std::uint64_t segment = 0;
    if (isSegmentName(entry->d_name, prefix_, &segment)) {
      out.push_back(segment);
    }
  }
  ::closedir(dir);
  std::sort(out.begin(), out.end());
  return out;
}

void SegmentLog::open(const Visitor& visit, std::vector<std::string>* report) {
  const std::vector<std::uint64_t> segments = listSegments();
  cut_.reset();
  std::uint32_t newest_version = kVersion;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const bool newest = s + 1 == segments.size();
    const std::string path = segmentPath(segments[s]);
    if (cut_) {
      // Past the cut: every record of this segment goes; they are still read
      // (a corrupt one is an error whatever happens to it) and shown.
      cut_->later_segments.push_back(segments[s]);
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      ioFail(path, "cannot open replay segment");
    }
    const std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
    std::size_t keep = data.size();
    std::uint32_t version = kVersion;
    auto torn = [&](std::size_t offset, const std::string& why) {
      if (!newest) {
        throw StorageError(path + ": " + why + " at offset " + std::to_string(offset) +
                           " in a segment that is not the newest; the log is corrupt");
      }
      report->push_back(path + ": torn record at offset " + std::to_string(offset) + " (" + why +
                        ", " + std::to_string(data.size() - offset) +
                        " bytes), truncated: the last write did not complete");
      keep = offset;
    };
    if (data.size() < kHeaderSize) {
      torn(0, "incomplete file header");
    } else {
      if (std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0) {
        throw StorageError(path + ": not a coder replay segment (bad magic at offset 0)");
      }
      version = readU32(data.data() + 8);
      if (version < kOldestVersion || version > kVersion) {
        throw StorageError(path + ": replay format version " + std::to_string(version) +
                           ", this build reads versions " + std::to_string(kOldestVersion) +
                           " to " + std::to_string(kVersion));
      }
      std::size_t offset = kHeaderSize;
      while (offset < data.size()) {
        const std::size_t left = data.size() - offset;
        if (left < kRecordHeaderSize) {
          torn(offset, "incomplete record header");
          break;
        }
        const std::uint32_t length = readU32(data.data() + offset);
        const std::uint32_t crc = readU32(data.data() + offset + 4);
        if (length > kMaxRecordBytes || length > left - kRecordHeaderSize) {
          torn(offset, "record of " + std::to_string(length) + " bytes runs past the end");
          break;
        }
        const std::uint8_t* payload = data.data() + offset + kRecordHeaderSize;
        if (crc32c(payload, length) != crc) {
          if (offset + kRecordHeaderSize + length == data.size()) {
            torn(offset, "checksum mismatch in the last record");
            break;
          }
          throw StorageError(path + ": checksum mismatch in the record at offset " +
                             std::to_string(offset) + "; the log is corrupt");
        }
        const bool kept = visit(segments[s], payload, length);
        if (!kept && !cut_) {
          cut_ = std::make_unique<PendingCut>(PendingCut{segments[s], offset, {}, 0});
        } else if (kept && cut_) {
          throw StorageError(path + ": the record at offset " + std::to_string(offset) +
                             " is kept after the cut at offset " + std::to_string(cut_->offset) +
                             " of " + segmentPath(cut_->segment));
        }
        if (cut_) {
          ++cut_->records;
        }
        offset += kRecordHeaderSize + length;
      }
    }
    if (keep < data.size()) {
      if (::truncate(path.c_str(), static_cast<off_t>(keep)) != 0) {
        ioFail(path, "cannot truncate torn tail");
      }
    }
    if (cut_ && cut_->segment != segments[s]) {
      continue;  // deleted by commitCut(); not part of the log from here on
    }
    const std::uint64_t live = cut_ ? cut_->offset : keep;
    sizes_.emplace_back(segments[s], live);
    disk_bytes_ += live;
    newest_version = version;
  }
  if (segments.empty()) {
    startSegment(1);
    return;
  }
  current_ = sizes_.back().first;
  current_bytes_ = sizes_.back().second;
  if (newest_version != kVersion && current_bytes_ >= kHeaderSize) {
    // Records of this version never go into an older segment. Numbered past
    // every file there, a segment a cut deletes included.
    startSegment(segments.back() + 1);
    return;
  }
  fd_ = ::open(segmentPath(current_).c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) {
    ioFail(segmentPath(current_), "cannot open for appending");
  }
  if (current_bytes_ < kHeaderSize) {  // the header itself was torn
    if (::ftruncate(fd_, 0) != 0) {
      ioFail(segmentPath(current_), "cannot reset torn header");
    }
    disk_bytes_ -= current_bytes_;
    ::close(fd_);
    fd_ = -1;
    sizes_.pop_back();
    startSegment(current_);
  }
}

std::size_t SegmentLog::commitCut(std::vector<std::string>* report) {
  if (!cut_) {
    return 0;
  }
  const std::string path = segmentPath(cut_->segment);
  if (::truncate(path.c_str(), static_cast<off_t>(cut_->offset)) != 0) {
    ioFail(path, "cannot cut the log");
  }
  for (const std::uint64_t segment : cut_->later_segments) {
    if (::unlink(segmentPath(segment).c_str()) != 0 && errno != ENOENT) {
      ioFail(segmentPath(segment), "cannot delete a segment past the cut");
    }
  }
  syncDirectory(directory_);
  std::string deleted;
  if (!cut_->later_segments.empty()) {
    deleted = ", and " + std::to_string(cut_->later_segments.size()) + " later segment(s) deleted";
  }
  report->push_back(path + ": cut at offset " + std::to_string(cut_->offset) + ", " +
                    std::to_string(cut_->records) + " record(s) removed" + deleted);
  const std::size_t records = cut_->records;
  cut_.reset();
  return records;
}

void SegmentLog::startSegment(std::uint64_t segment) {
  if (fd_ >= 0) {
    ::close(fd_);
  }
  const std::string path = segmentPath(segment);
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    ioFail(path, "cannot create replay segment");
  }
  std::string header(kMagic, sizeof(kMagic));
  putU32(&header, kVersion);
  putU32(&header, 0);
  writeAll(fd_, path, header.data(), header.size());
  if (::fdatasync(fd_) != 0) {
    ioFail(path, "fdatasync failed");
  }
  syncDirectory(directory_);
  current_ = segment;
  current_bytes_ = kHeaderSize;
  disk_bytes_ += kHeaderSize;
  sizes_.emplace_back(segment, kHeaderSize);
}

std::uint64_t SegmentLog::append(const std::vector<Record>& records) {
  if (cut_) {
    throw StorageError(segmentPath(cut_->segment) +
                       ": append before the cut open() found was committed");
  }
  std::string headers;  // every record's length and checksum, pointed into below
  headers.reserve(kRecordHeaderSize * records.size());
  std::size_t bytes = 0;
  for (const auto& record : records) {
    std::size_t size = 0;
    std::uint32_t crc = 0;
    for (const auto& piece : record) {
      size += piece.size;
      crc = crc32c(piece.data, piece.size, crc);
    }
    if (size > kMaxRecordBytes) {
      throw StorageError("replay record of " + std::to_string(size) +
                         " bytes exceeds the limit of " + std::to_string(kMaxRecordBytes));
    }
    putU32(&headers, static_cast<std::uint32_t>(size));
    putU32(&headers, crc);
    bytes += kRecordHeaderSize + size;
  }
  std::vector<iovec> pieces;
  for (std::size_t r = 0; r < records.size(); ++r) {
    pieces.push_back({&headers[r * kRecordHeaderSize], kRecordHeaderSize});
    for (const auto& piece : records[r]) {
      if (piece.size > 0) {
        pieces.push_back({const_cast<void*>(piece.data), piece.size});
      }
    }
  }
  if (!fitsInCurrentSegment(bytes)) {
    startSegment(current_ + 1);
  }
  const std::string path = segmentPath(current_);
  writevAll(fd_, path, std::move(pieces));
  if (::fdatasync(fd_) != 0) {
    ioFail(path, "fdatasync failed");
  }
  current_bytes_ += bytes;
  disk_bytes_ += bytes;
  sizes_.back().second = current_bytes_;
  return current_;
}

void SegmentLog::removeSegment(std::uint64_t segment) {
  if (segment == current_) {
    return;
  }
  const std::string path = segmentPath(segment);
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) {
    ioFail(path, "cannot delete evicted segment");
  }
  for (auto it = sizes_.begin(); it != sizes_.end(); ++it) {
    if (it->first == segment) {
      disk_bytes_ -= it->second;
      sizes_.erase(it);
      break;
    }
  }
}

}  // namespace replay
}  // namespace coder
