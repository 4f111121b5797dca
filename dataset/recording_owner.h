// Who is recording a take, and whether that writer still lives. A take in status `recording`
// carries its writer's host, process id, process start time and connection token (columns
// take.writer_*). mark_stale_recordings_interrupted() asks writer_alive() for each:
//   - another host: alive (we cannot look; the take stays `recording` until that host checks);
//   - this process: alive while the writing Study connection is open (a registry of tokens),
//     so a recorder thread's take is safe from a studio connection in the same process;
//   - another process on this host: alive if the pid exists with the same start time (a dead
//     recorder's pid reused by a new process is not mistaken for it).
// No heartbeat is needed, so a slow or paused recording is never marked by mistake.
#pragma once

#include <string>

namespace pairlab {

struct RecordingWriter {
  std::string host;
  long long pid = 0;
  long long start = 0;  // process start, clock ticks since boot (/proc/<pid>/stat field 22)
  std::string token;    // the connection's
};

// A new token for a connection, registered as live until release_connection_token().
std::string register_connection_token();
void release_connection_token(const std::string& token);

// This process as a writer through the connection holding `token`.
RecordingWriter this_writer(const std::string& token);

bool writer_alive(const RecordingWriter& writer);

}  // namespace pairlab
