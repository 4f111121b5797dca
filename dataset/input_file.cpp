#include "dataset/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace pairlab {
namespace {

constexpr std::size_t kChunk = 1 << 20;

}  // namespace

std::string file_kind(unsigned mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

InputFile::InputFile(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    problem_ = std::string("cannot open it: ") + std::strerror(errno);
    return;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    problem_ = std::string("cannot read it: ") + std::strerror(errno);
    ::close(fd);
    return;
  }
  if (!S_ISREG(st.st_mode)) {
    problem_ = "not a regular file but " + file_kind(st.st_mode);
    ::close(fd);
    return;
  }
  // Blocking from here on: a regular file never waits, and plain reads are what readers expect.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  fd_ = fd;
  size_ = static_cast<std::size_t>(st.st_size);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t InputFile::read(char* into, std::size_t capacity) {
  if (pos_ < end_) {
    const std::size_t n = std::min(capacity, end_ - pos_);
    std::memcpy(into, buffer_.data() + pos_, n);
    pos_ += n;
    return n;
  }
  if (fd_ < 0) return 0;
  while (true) {
    const ssize_t n = ::read(fd_, into, capacity);
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno != EINTR)
      throw std::runtime_error(std::string("cannot read: ") + std::strerror(errno));
  }
}

bool InputFile::fill() {
  if (buffer_.empty()) buffer_.resize(kChunk);
  pos_ = 0;
  end_ = 0;
  end_ = read(buffer_.data(), buffer_.size());
  return end_ > 0;
}

bool InputFile::read_line(std::string& line) {
  line.clear();
  bool any = false;
  while (true) {
    if (pos_ == end_ && !fill()) return any;
    any = true;
    const char* start = buffer_.data() + pos_;
    const void* newline = std::memchr(start, '\n', end_ - pos_);
    if (newline) {
      const auto n = static_cast<std::size_t>(static_cast<const char*>(newline) - start);
      line.append(start, n);
      pos_ += n + 1;
      return true;
    }
    line.append(start, end_ - pos_);
    pos_ = end_;
  }
}

std::string InputFile::read_all() {
  std::string text;
  if (pos_ < end_) text.assign(buffer_.data() + pos_, end_ - pos_);
  pos_ = end_;
  text.reserve(text.size() + size_);
  char chunk[1 << 16];
  for (std::size_t n; (n = read(chunk, sizeof chunk)) > 0;) text.append(chunk, n);
  return text;
}

}  // namespace pairlab
