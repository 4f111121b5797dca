// A new file an export writes, every byte of it checked. Library writers forget this: tinyxml2's
// SaveFile ignores what fwrite and fclose say, an ofstream's failure shows only if asked for,
// so a full disk gave "exported 20 annotations" and files of 0 bytes. Here every write, the
// fsync and the close are checked, and a failure throws StudyError naming the file and the
// system's reason ("writing T1.eaf failed: No space left on device").
//
// Creates the file with O_EXCL | O_NOFOLLOW: never an existing file, never through a link.
// What is written goes into a buffer first and to the disk in large writes.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace pairlab {

class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& path);
  // Without close() the bytes may not be on disk; an export that fails removes the file with
  // its work folder (dataset/export_folder.h).
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view bytes);
  void write(const void* bytes, std::size_t size) {
    write(std::string_view(static_cast<const char*>(bytes), size));
  }
  // Writes what is buffered, then fsync and close, each checked.
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  void flush();
  [[noreturn]] void fail(int error) const;

  std::filesystem::path path_;
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace pairlab
