// What an OpenNI2 .oni file being written holds so far, read from the file itself.
//
// openni::Recorder::start only queues a message: the recorder's own thread writes each stream's
// "state ready" and "data begin" records and only after that accepts frames; frames raised
// before are dropped without a word. Those records are the one observable sign that the
// recorder has started, so the Sensor waits for them instead of guessing with a delay.
#pragma once

#include <string>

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

}  // namespace pairlab::capture
