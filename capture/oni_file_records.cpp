#include "capture/oni_file_records.h"

#include <cstring>
#include <fstream>
#include <stdexcept>

namespace pairlab::capture {
namespace oni {
namespace {

std::uint32_t u32(const char* bytes) {
  std::uint32_t v;
  std::memcpy(&v, bytes, sizeof v);
  return v;
}

}  // namespace

std::vector<Record> complete_records(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the .oni file");
  in.seekg(0, std::ios::end);
  const auto file_size = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  std::vector<Record> out;
  if (file_size < kFileHeader) return out;  // the header is not written yet
  char magic[4];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, "NI10", 4) != 0)
    throw std::runtime_error(path + ": not an OpenNI2 .oni file (no NI10 header)");
  char header[kRecordHeader];
  std::size_t at = kFileHeader;
  while (at + kRecordHeader <= file_size) {
    in.seekg(static_cast<std::streamoff>(at));
    in.read(header, sizeof header);
    if (!in) break;
    if (std::memcmp(header, "NIR", 4) != 0) break;  // the seek table's tail, or zeros
    Record r;
    r.at = at;
    r.type = u32(header + 4);
    r.node = u32(header + 8);
    r.size =
        static_cast<std::size_t>(u32(header + 12)) + static_cast<std::size_t>(u32(header + 16));
    if (r.size < kRecordHeader || at + r.size > file_size) break;  // still being written
    out.push_back(r);
    if (r.type == kEnd) break;
    at += r.size;
  }
  return out;
}

}  // namespace oni

OniFileRecords read_oni_records(const std::string& path) {
  OniFileRecords out;
  for (const oni::Record& r : oni::complete_records(path)) {
    if (r.type == oni::kNodeAdded) ++out.streams_added;
    if (r.type == oni::kNodeDataBegin) ++out.streams_begun;
    if (r.type == oni::kNewData) ++out.frames;
    if (r.type == oni::kEnd) out.complete = true;
  }
  return out;
}

}  // namespace pairlab::capture
