#include "dataset/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "dataset/study.h"
#include "dataset/study_failure.h"

namespace pairlab {
namespace {

constexpr std::size_t kWriteChunk = 1 << 20;

}  // namespace

OutputFile::OutputFile(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    const int error = errno;
    throw_study_error(kind_of_errno(error),
                      "cannot write " + path_.filename().string() + ": " + std::strerror(error));
  }
  buffer_.reserve(kWriteChunk);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::fail(int error) const {
  std::string reason = std::strerror(error);
  if (error == EFBIG || error == ENOSPC || error == EDQUOT) {
    reason += " (the disk is full or the file is larger than this process may write)";
  }
  // The file's own name: the folder it is written in is the export's hidden work folder,
  // which is gone by the time the message is read.
  throw_study_error(kind_of_errno(error),
                    "writing " + path_.filename().string() + " failed: " + reason);
}

void OutputFile::write(std::string_view bytes) {
  if (fd_ < 0) {
    throw InternalError("writing " + path_.filename().string() + " after it was closed");
  }
  if (buffer_.size() + bytes.size() > kWriteChunk) flush();
  if (bytes.size() >= kWriteChunk) {
    buffer_.assign(bytes);
    flush();
    return;
  }
  buffer_.append(bytes);
}

void OutputFile::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(errno);
    if (n == 0) fail(ENOSPC);  // write(2) making no progress on a regular file: no room
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void OutputFile::close() {
  if (fd_ < 0) return;
  flush();
  if (::fsync(fd_) != 0) fail(errno);
  const int fd = fd_;
  fd_ = -1;
  // Linux closes the descriptor even when close reports an error: never retried.
  if (::close(fd) != 0 && errno != EINTR) fail(errno);
}

}  // namespace pairlab
