// What an OpenNI2 .oni file being written holds so far, read from the file itself.
//
// openni::Recorder::start only queues a message: the recorder's own thread writes each stream's
// "state ready" and "data begin" records and only after that accepts frames; frames raised
// before are dropped without a word. Those records are the one observable sign that the
// recorder has started, so the Sensor waits for them instead of guessing with a delay.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pairlab::capture {

struct OniFileRecords {
  int streams_added = 0;  // node-added records
  int streams_begun = 0;  // node-data-begin records: written just before frames are accepted
  int frames = 0;         // new-data records
  bool complete = false;  // an end record closes the file
};

// Reads the records that are complete on disk; a record still being written is not counted.
// Throws std::runtime_error naming the file when it cannot be read or is not an .oni file.
OniFileRecords read_oni_records(const std::string& path);

// OpenNI's file format, as its recorder writes it and its player reads it: a 24-byte file
// header ("NI10", version, max time stamp, max node id), then records, each a 28-byte header
// (magic "NIR\0", type, node id, fields size counting the header, payload size, undo position)
// and its fields and payload. Little-endian, as every platform OpenNI2 runs on here.
namespace oni {
constexpr std::size_t kFileHeader = 24;
constexpr std::size_t kRecordHeader = 28;
enum RecordType : std::uint32_t {
  kIntProperty = 0x03,
  kRealProperty = 0x04,
  kStringProperty = 0x05,
  kGeneralProperty = 0x06,
  kNodeRemoved = 0x07,
  kNodeDataBegin = 0x08,
  kNewData = 0x0A,
  kEnd = 0x0B,
  kNodeAdded = 0x0D,
  kSeekTable = 0x0E,
};

struct Record {
  std::size_t at = 0;  // offset of its header in the file
  std::uint32_t type = 0;
  std::uint32_t node = 0;
  std::size_t size = 0;  // header, fields and payload
};

// The records complete on disk, in order, up to and including an end record; a record still
// being written (or cut off by a kill) and anything after it is left out. Only headers are
// read, so a long recording is never loaded. Throws std::runtime_error naming the file when it
// cannot be read or is not an .oni file; a file shorter than its header has no records.
std::vector<Record> complete_records(const std::string& path);
}  // namespace oni

}  // namespace pairlab::capture
