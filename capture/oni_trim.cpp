#include "capture/oni_trim.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <vector>

#include "capture/oni_file_records.h"
#include "dataset/export_folder.h"

namespace pairlab::capture {
namespace {

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

bool zeros_at(int fd, off_t from, off_t to) {
  std::vector<char> buffer(1 << 16);  // not on the stack: the capture thread's may be small
  while (from < to) {
    const auto want =
        static_cast<std::size_t>(std::min<off_t>(to - from, static_cast<off_t>(buffer.size())));
    const ssize_t n = ::pread(fd, buffer.data(), want, from);
    if (n <= 0) return false;
    if (std::any_of(buffer.begin(), buffer.begin() + n, [](char c) { return c != 0; }))
      return false;
    from += n;
  }
  return true;
}

// Only the parts of [from, size) the disk holds are read: the hole OpenNI2's ftruncate leaves
// reads as zeros without being read, so a long take costs no read of its padding.
bool only_zeros_after(int fd, off_t from, off_t size) {
  while (from < size) {
    off_t data = ::lseek(fd, from, SEEK_DATA);
    if (data < 0) {
      if (errno == ENXIO) return true;  // nothing but a hole up to the end
      data = from;                      // no holes on this disk: read it all
    }
    if (data >= size) return true;
    off_t hole = ::lseek(fd, data, SEEK_HOLE);
    if (hole < 0 || hole > size) hole = size;
    if (!zeros_at(fd, data, hole)) return false;
    from = hole;
  }
  return true;
}

}  // namespace

std::size_t trim_closed_recording(const std::filesystem::path& file) noexcept {
  try {
    const auto records = oni::complete_records(file.string());
    if (records.empty() || records.back().type != oni::kEnd) return 0;
    const auto end = static_cast<off_t>(records.back().at + records.back().size);
    const Fd fd(::open(file.c_str(), O_RDWR | O_CLOEXEC));
    if (fd.get() < 0) return 0;
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0 || st.st_size <= end) return 0;
    if (!only_zeros_after(fd.get(), end, st.st_size)) return 0;
    // Not synced: were the cut lost to a power cut, the file would be padded as before and
    // play as before; the records themselves are as durable as the recorder left them.
    if (::ftruncate(fd.get(), end) != 0) return 0;
    return static_cast<std::size_t>(st.st_size - end);
  } catch (...) {
    return 0;
  }
}

void sync_closed_recording(const std::filesystem::path& file) noexcept {
  const Fd fd(::open(file.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) return;
  ::fsync(fd.get());
  sync_folder(file.has_parent_path() ? file.parent_path() : std::filesystem::path("."));
}

}  // namespace pairlab::capture
