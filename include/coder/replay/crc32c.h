#pragma once

#include <cstddef>
#include <cstdint>

namespace coder {
namespace replay {

/// CRC-32C (Castagnoli), the checksum of every replay log record.
///
/// Uses the SSE4.2 crc32 instruction when the CPU has it and a table otherwise;
/// both give the same value. `crc32c(data, n, crc32c(prefix, m))` continues a
/// running checksum.
std::uint32_t crc32c(const void* data, std::size_t size, std::uint32_t previous = 0);

/// The table implementation, exposed so tests can compare both paths.
std::uint32_t crc32cPortable(const void* data, std::size_t size, std::uint32_t previous = 0);

}  // namespace replay
}  // namespace coder
