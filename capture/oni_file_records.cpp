#include "capture/oni_file_records.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace pairlab::capture {
namespace {

// OpenNI's file format: a 24-byte file header ("NI10"...), then records, each with a header of
// magic "NIR\0", type, node id, fields size, payload size and an undo position.
constexpr std::size_t kFileHeader = 24;
constexpr std::size_t kRecordHeader = 28;
constexpr std::uint32_t kNodeDataBegin = 0x08;
constexpr std::uint32_t kNewData = 0x0A;
constexpr std::uint32_t kEnd = 0x0B;
constexpr std::uint32_t kNodeAdded = 0x0D;

std::uint32_t u32(const std::vector<char>& bytes, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  return v;  // the format is little-endian, as is every platform OpenNI2 runs on here
}

}  // namespace

OniFileRecords read_oni_records(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the .oni file");
  in.seekg(0, std::ios::end);
  const auto file_size = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  OniFileRecords out;
  if (file_size < kFileHeader) return out;  // the header is not written yet
  char magic[4];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, "NI10", 4) != 0)
    throw std::runtime_error(path + ": not an OpenNI2 .oni file (no NI10 header)");
  // Only the records' headers are read, the frames skipped: a long recording is never loaded.
  std::vector<char> header(kRecordHeader);
  std::size_t at = kFileHeader;
  while (at + kRecordHeader <= file_size) {
    in.seekg(static_cast<std::streamoff>(at));
    in.read(header.data(), static_cast<std::streamsize>(header.size()));
    if (!in) break;
    if (std::memcmp(header.data(), "NIR", 4) != 0)
      break;  // the seek table and whatever follows the end record
    const std::uint32_t type = u32(header, 4);
    const std::size_t size =
        static_cast<std::size_t>(u32(header, 12)) + static_cast<std::size_t>(u32(header, 16));
    if (size < kRecordHeader || at + size > file_size) break;  // still being written
    if (type == kNodeAdded) ++out.streams_added;
    if (type == kNodeDataBegin) ++out.streams_begun;
    if (type == kNewData) ++out.frames;
    if (type == kEnd) {
      out.complete = true;
      break;
    }
    at += size;
  }
  return out;
}

}  // namespace pairlab::capture
