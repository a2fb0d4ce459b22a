#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coder/core/error.h"

namespace coder {
namespace replay {

/// The replay log on disk is unreadable: corrupt, of another version, or an
/// I/O error. The message names the file and, for records, the byte offset.
class StorageError : public Error {
 public:
  explicit StorageError(const std::string& message) : Error(message) {}
};

/// An append-only log of checksummed records in numbered segment files
/// `<prefix>-<NNNNNN>.log` inside one directory.
///
/// File: 16-byte header (magic "CODERRB", version u32, reserved u32), then
/// records of u32 payload length, u32 CRC-32C of the payload, payload
/// (little-endian). append() returns only after fdatasync. Segments of older
/// versions down to kOldestVersion are read; new records always go into a
/// segment of kVersion.
class SegmentLog {
 public:
  static constexpr std::uint32_t kVersion = 2;
  static constexpr std::uint32_t kOldestVersion = 1;
  static constexpr std::size_t kHeaderSize = 16;
  static constexpr std::size_t kRecordHeaderSize = 8;
  static constexpr std::uint32_t kMaxRecordBytes = 64U << 20;

  /// Called for every intact record during open(), oldest first. Returns
  /// false to cut the log there: that record and every later one (for which
  /// it must return false too) are dropped, and removed from disk by
  /// commitCut().
  using Visitor =
      std::function<bool(std::uint64_t segment, const std::uint8_t* payload, std::size_t size)>;

  /// One record's payload as pieces written back to back (no copy into one buffer).
  struct Piece {
    const void* data;
    std::size_t size;
  };
  using Record = std::vector<Piece>;

  /// Creates the directory if needed. Nothing is read until open().
  SegmentLog(std::string directory, std::string prefix, std::size_t segment_bytes);
  ~SegmentLog();
  SegmentLog(const SegmentLog&) = delete;
  SegmentLog& operator=(const SegmentLog&) = delete;

  /// Reads every segment, calling `visit` per record. A torn last record of
  /// the newest segment (a crash mid-write) is truncated and described in
  /// `report`. @throws StorageError naming file and offset for a corrupt or
  /// truncated record anywhere else, and for a header of another version.
  /// A cut the visitor asks for leaves the files as they are until
  /// commitCut(): the log behaves as cut already, but an error before the
  /// commit loses nothing. @throws StorageError too when the visitor keeps a
  /// record after one it cut.
  void open(const Visitor& visit, std::vector<std::string>* report);

  /// Removes the records open() cut from disk (truncating the segment the
  /// cut starts in, deleting every later one) and describes it in `report`.
  /// Needed before the first append after such an open(); does nothing when
  /// there was no cut. @return the number of records removed.
  std::size_t commitCut(std::vector<std::string>* report);

  /// Appends records durably; all land in one segment (a new one is started
  /// first when the current one is full). @return that segment's number.
  std::uint64_t append(const std::vector<Record>& records);

  /// Whether an append of `bytes` (record headers included) lands in the
  /// current segment rather than starting a new one.
  bool fitsInCurrentSegment(std::size_t bytes) const {
    return current_bytes_ <= kHeaderSize || current_bytes_ + bytes <= segment_bytes_;
  }

  /// Deletes a segment that is not the one being written.
  void removeSegment(std::uint64_t segment);

  std::uint64_t currentSegment() const { return current_; }
  std::uint64_t diskBytes() const { return disk_bytes_; }

  /// Path of a segment file.
  std::string segmentPath(std::uint64_t segment) const;

  /// Whether `name` (a file name, no directory) is a segment of the log with
  /// `prefix`, `<prefix>-<NNNNNN>.log`; its number goes to `segment` if given.
  static bool isSegmentName(const std::string& name, const std::string& prefix,
                            std::uint64_t* segment = nullptr);

 private:
  std::vector<std::uint64_t> listSegments() const;
  void startSegment(std::uint64_t segment);

  std::string directory_;
  std::string prefix_;
  std::size_t segment_bytes_;
  int fd_ = -1;
  std::uint64_t current_ = 0;
  std::uint64_t current_bytes_ = 0;
  std::uint64_t disk_bytes_ = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> sizes_;  // segment, bytes
  // A cut found by open() and not yet committed: where it starts, the later
  // segments to delete, how many records it drops.
  struct PendingCut {
    std::uint64_t segment = 0;
    std::uint64_t offset = 0;
    std::vector<std::uint64_t> later_segments;
    std::size_t records = 0;
  };
  std::unique_ptr<PendingCut> cut_;
};

}  // namespace replay
}  // namespace coder
