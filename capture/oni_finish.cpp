#include "capture/oni_finish.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "capture/oni_file_records.h"
#include "dataset/errors.h"
#include "dataset/export_folder.h"
#include "dataset/output_file.h"

namespace pairlab::capture {
namespace {

using oni::kRecordHeader;
using oni::Record;

template <typename T>
T read_at(const std::vector<char>& bytes, std::size_t at) {
  T v;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  return v;
}

template <typename T>
void write_at(std::vector<char>& bytes, std::size_t at, T v) {
  std::memcpy(bytes.data() + at, &v, sizeof v);
}

template <typename T>
void append(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

std::string record_header(std::uint32_t type, std::uint32_t node, std::uint32_t payload,
                          std::uint64_t undo) {
  std::string out("NIR\0", 4);
  append(out, type);
  append(out, node);
  append(out, static_cast<std::uint32_t>(kRecordHeader));  // no fields beyond the header
  append(out, payload);
  append(out, undo);
  return out;
}

struct FrameRecord {
  std::size_t at = 0;
  std::uint64_t time = 0;
  std::uint32_t number = 0;
  std::uint32_t configuration = 0;  // property records since the stream's data began
};

struct Stream {
  const Record* added = nullptr;
  bool begun = false;
  std::uint32_t properties = 0;
  std::vector<FrameRecord> frames;
  std::size_t seek_table_at = 0;  // in the finished file
};

class Source {
 public:
  explicit Source(const std::filesystem::path& file) : in_(file, std::ios::binary), file_(file) {
    if (!in_) throw RefusedInput(file.string() + ": cannot open the recording");
  }
  std::vector<char> read(std::size_t at, std::size_t size) {
    std::vector<char> bytes(size);
    in_.seekg(static_cast<std::streamoff>(at));
    in_.read(bytes.data(), static_cast<std::streamsize>(size));
    if (!in_) throw RefusedInput(file_.string() + ": cannot read the recording");
    return bytes;
  }

 private:
  std::ifstream in_;
  std::filesystem::path file_;
};

// Two finishes of one file at once (two studio windows, or a window and `pairlab retrack`,
// retracking a killed take together) would share "<file>.finishing": one could remove or
// rename the other's half-written file over the recording. Each finish holds the folder's
// lock from its first read to its rename, so the second one finds the file finished.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& file) {
    const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
    fd_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    // A folder that cannot be opened cannot take the finished file either: that write fails
    // with its own error.
    if (fd_ >= 0) {
      while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
      }
    }
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

std::optional<FinishedRecording> finish_unclosed_recording(const std::filesystem::path& file) {
  const std::string name = file.string();
  const FolderLock lock(file);
  std::vector<Record> records;
  try {
    records = oni::complete_records(name);
  } catch (const std::runtime_error& e) {
    throw RefusedInput(e.what());
  }
  if (!records.empty() && records.back().type == oni::kEnd) return std::nullopt;

  // Each stream's frames, in the order the recorder wrote them.
  Source source(file);
  std::map<std::uint32_t, Stream> streams;
  std::uint32_t max_node = 0;
  for (const Record& r : records) {
    max_node = std::max(max_node, r.node);
    Stream& s = streams[r.node];
    if (r.type == oni::kNodeAdded) s.added = &r;
    if (r.type == oni::kNodeDataBegin) s.begun = true;
    if (s.begun && (r.type == oni::kIntProperty || r.type == oni::kRealProperty ||
                    r.type == oni::kStringProperty || r.type == oni::kGeneralProperty))
      ++s.properties;
    if (r.type == oni::kNodeRemoved || r.type == oni::kSeekTable) {
      throw RefusedInput(name +
                         ": the recording was never closed but has a closing record; "
                         "it is left as it is");
    }
    if (r.type != oni::kNewData) continue;
    if (s.added == nullptr || r.size < kRecordHeader + 12)
      throw RefusedInput(name + ": a frame at byte " + std::to_string(r.at) +
                         " is not as OpenNI2 records one; the recording is left as it is");
    const auto fields = source.read(r.at + kRecordHeader, 12);
    FrameRecord f;
    f.at = r.at;
    f.time = read_at<std::uint64_t>(fields, 0);
    f.number = read_at<std::uint32_t>(fields, 8);
    f.configuration = s.properties;
    if (f.number != s.frames.size() + 1) {
      throw RefusedInput(name + ": frame " + std::to_string(s.frames.size() + 1) + " is numbered " +
                         std::to_string(f.number) +
                         ", not as OpenNI2 records them; the recording is left as it is");
    }
    s.frames.push_back(f);
  }
  int frames = 0;
  for (const auto& [node, s] : streams) frames += static_cast<int>(s.frames.size());
  if (frames == 0) {
    throw RefusedInput(name +
                       ": the recording was never closed and holds no complete frame; there "
                       "is nothing to play");
  }

  // Where each stream's closing records go: after every complete record, in node order.
  const std::size_t end = records.back().at + records.back().size;
  std::size_t at = end;
  for (auto& [node, s] : streams) {
    if (s.added == nullptr) continue;
    at += kRecordHeader;  // stream removed
    s.seek_table_at = at;
    at += kRecordHeader + (s.frames.size() + 1) * 20;
  }

  const std::filesystem::path finishing = name + ".finishing";
  std::error_code ignored;
  std::filesystem::remove(finishing, ignored);  // what an earlier finish that was killed left
  try {
    OutputFile out(finishing);
    // The file header with the highest node id, as the recorder patches it on close.
    std::vector<char> header = source.read(0, oni::kFileHeader);
    write_at<std::uint32_t>(header, 20, max_node);
    out.write(header.data(), header.size());
    std::size_t copied = oni::kFileHeader;
    constexpr std::size_t kChunk = 1 << 20;
    for (const auto& [node, s] : streams) {
      if (s.added == nullptr) continue;
      const Record& added = *s.added;
      while (copied < added.at) {
        const std::size_t n = std::min(kChunk, added.at - copied);
        const auto bytes = source.read(copied, n);
        out.write(bytes.data(), n);
        copied += n;
      }
      // The stream-added record with the frame count, last time stamp and seek table filled in:
      // name (size and text), type, codec, frames, first and last time stamp, seek table.
      std::vector<char> bytes = source.read(added.at, added.size);
      const auto name_size = read_at<std::uint32_t>(bytes, kRecordHeader);
      const std::size_t fields = kRecordHeader + 4 + name_size;
      if (fields + 36 > read_at<std::uint32_t>(bytes, 12)) {
        throw RefusedInput(name + ": its stream record at byte " + std::to_string(added.at) +
                           " is not as OpenNI2 records one; the recording is left as it is");
      }
      write_at<std::uint32_t>(bytes, fields + 8, static_cast<std::uint32_t>(s.frames.size()));
      write_at<std::uint64_t>(bytes, fields + 12, 0);
      write_at<std::uint64_t>(bytes, fields + 20, s.frames.empty() ? 0 : s.frames.back().time);
      write_at<std::uint64_t>(bytes, fields + 28, s.frames.empty() ? 0 : s.seek_table_at);
      out.write(bytes.data(), bytes.size());
      copied += bytes.size();
    }
    while (copied < end) {
      const std::size_t n = std::min(kChunk, end - copied);
      const auto bytes = source.read(copied, n);
      out.write(bytes.data(), n);
      copied += n;
    }
    for (const auto& [node, s] : streams) {
      if (s.added == nullptr) continue;
      std::string closing = record_header(oni::kNodeRemoved, node, 0, s.added->at);
      const auto entries = static_cast<std::uint32_t>((s.frames.size() + 1) * 20);
      closing += record_header(oni::kSeekTable, node, entries, 0);
      closing.append(20, '\0');  // frame numbers start at 1
      for (const FrameRecord& f : s.frames) {
        append(closing, f.time);
        append(closing, f.configuration);
        append(closing, static_cast<std::uint64_t>(f.at));
      }
      out.write(closing);
    }
    out.write(record_header(oni::kEnd, 0, 0, 0));
    out.close();
  } catch (...) {
    std::filesystem::remove(finishing, ignored);
    throw;
  }

  // Checked before it replaces anything: read back, it ends, and every frame is where it was.
  // Not opened with OpenNI2's player here: Debian's OniFile driver now and then crashes when a
  // file is closed right after it was opened (tests/capture/sensor_oni_test.cpp), and the
  // retrack that follows plays it anyway. Nothing of the original is lost if it could not: the
  // finished file holds every byte of its complete records.
  try {
    const auto finished = oni::complete_records(finishing.string());
    std::vector<std::size_t> frame_at;
    for (const Record& r : finished)
      if (r.type == oni::kNewData) frame_at.push_back(r.at);
    std::vector<std::size_t> expected;
    for (const auto& [node, s] : streams)
      for (const FrameRecord& f : s.frames) expected.push_back(f.at);
    std::sort(expected.begin(), expected.end());
    if (finished.empty() || finished.back().type != oni::kEnd || frame_at != expected) {
      throw RefusedInput(name + ": the finished recording " + finishing.string() +
                         " did not read back as written; the recording is left as it is");
    }
  } catch (...) {
    std::filesystem::remove(finishing, ignored);
    throw;
  }
  std::error_code ec;
  const auto original_size = std::filesystem::file_size(file, ec);
  FinishedRecording result;
  result.frames = frames;
  result.cut_bytes = ec ? 0 : static_cast<std::size_t>(original_size) - end;
  std::filesystem::rename(finishing, file, ec);
  if (ec) {
    std::filesystem::remove(finishing, ignored);
    throw EnvironmentFailed(ErrorKind::Disk, name +
                                                 ": cannot put the finished recording in its "
                                                 "place: " +
                                                 ec.message() + "; the recording is left as it is");
  }
  sync_folder(file.has_parent_path() ? file.parent_path() : std::filesystem::path("."));
  return result;
}

}  // namespace pairlab::capture
