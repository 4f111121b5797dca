// A file PairLab reads that someone else made: a CSV folder's files, NTU and ELAN files, model
// files. Only a regular file is read. A FIFO would block the reader for ever (nobody writes to
// it), a device such as /dev/zero never ends, a folder reads as "empty": each is refused when
// opened, with what it is, and a FIFO is opened without waiting for a writer (O_NONBLOCK).
// The type is checked on the opened descriptor, so a file swapped after a check cannot slip in.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace pairlab {

class InputFile {
 public:
  // Never throws: is_open() is false and problem() says why ("not a regular file but a FIFO",
  // "cannot open it: No such file or directory"); each reader wraps that in its own error,
  // naming the file as it calls it.
  explicit InputFile(const std::filesystem::path& path);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  bool is_open() const { return fd_ >= 0; }
  const std::string& problem() const { return problem_; }
  // The size when it was opened, in bytes.
  std::size_t size() const { return size_; }

  // Up to `capacity` bytes into `into`; 0 at the end. Throws std::runtime_error with the
  // system's reason when reading fails (an I/O error of the disk).
  std::size_t read(char* into, std::size_t capacity);
  // The next line without its '\n' (a '\r' before it stays); false at the end of the file.
  bool read_line(std::string& line);
  // The rest of the file.
  std::string read_all();

 private:
  bool fill();

  int fd_ = -1;
  std::size_t size_ = 0;
  std::string problem_;
  std::vector<char> buffer_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
};

// What `mode` (st_mode) is, in words: "a FIFO", "a folder", "a character device", ...
std::string file_kind(unsigned mode);

}  // namespace pairlab
