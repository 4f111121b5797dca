#include "capture/depth_copy.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>

#include "capture/retrack.h"
#include "dataset/errors.h"
#include "dataset/export_folder.h"

namespace pairlab::capture {
namespace {

namespace fs = std::filesystem;

bool same_bytes(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::file_size(a, ec) != fs::file_size(b, ec) || ec) return false;
  std::ifstream left(a, std::ios::binary);
  std::ifstream right(b, std::ios::binary);
  std::array<char, 1 << 16> one{};
  std::array<char, 1 << 16> two{};
  while (left && right) {
    left.read(one.data(), one.size());
    right.read(two.data(), two.size());
    if (left.gcount() != right.gcount()) return false;
    if (std::memcmp(one.data(), two.data(), static_cast<std::size_t>(left.gcount())) != 0)
      return false;
  }
  return !left.bad() && !right.bad() && left.eof() && right.eof();
}

[[noreturn]] void fail(const std::string& what, int error) {
  throw Error(kind_of_errno(error), what + ": " + std::strerror(error));
}

// `from` into `partial`, every byte on disk before it returns.
std::uintmax_t write_durably(const fs::path& from, const fs::path& partial) {
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) fail("cannot read " + from.string(), errno);
  // As private as the source (a private study's depth stays private).
  struct stat source {};
  const mode_t mode = ::fstat(in, &source) == 0 ? (source.st_mode & 0777) : 0600;
  const int out = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, mode);
  if (out < 0) {
    const int error = errno;
    ::close(in);
    fail("cannot write " + partial.string(), error);
  }
  std::array<char, 1 << 16> buffer{};
  std::uintmax_t bytes = 0;
  int error = 0;
  for (;;) {
    const ssize_t got = ::read(in, buffer.data(), buffer.size());
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      error = errno;
      break;
    }
    if (got == 0) break;
    for (ssize_t done = 0; done < got;) {
      const ssize_t put = ::write(out, buffer.data() + done, static_cast<std::size_t>(got - done));
      if (put < 0 && errno == EINTR) continue;
      if (put < 0) {
        error = errno;
        break;
      }
      done += put;
    }
    if (error != 0) break;
    bytes += static_cast<std::uintmax_t>(got);
  }
  if (error == 0 && ::fsync(out) != 0) error = errno;
  if (::close(out) != 0 && error == 0) error = errno;
  ::close(in);
  if (error != 0) {
    std::error_code ignored;
    fs::remove(partial, ignored);
    fail("cannot write " + partial.string(), error);
  }
  return bytes;
}

}  // namespace

DepthCopyPlan plan_depth_copy(const fs::path& source, const fs::path& copy,
                              const std::vector<Take>& takes) {
  DepthCopyPlan plan;
  std::error_code ec;
  const fs::path from_folder = fs::absolute(source).parent_path();
  const fs::path to_folder = fs::absolute(copy).parent_path();
  plan.shared = fs::equivalent(from_folder, to_folder, ec) && !ec;
  std::set<fs::path> folders;
  for (const Take& take : takes) {
    if (take.oni_path.empty() || fs::path(take.oni_path).is_absolute()) continue;
    const fs::path from = take_depth_file(source, take);
    if (!fs::is_regular_file(from, ec)) {
      plan.gone.push_back(take.key);
      continue;
    }
    ++plan.takes_with_depth;
    const fs::path to = take_depth_file(copy, take);
    folders.insert(to.parent_path());
    if (plan.shared) continue;
    if (fs::exists(to, ec)) {
      if (!same_bytes(from, to)) {
        throw RefusedInput("take " + take.key + "'s depth: " + to.string() +
                           " already exists and is not " + from.string() +
                           " (the depth of another copy's take?); nothing is written over it: "
                           "back up into another folder");
      }
      ++plan.already_there;
      continue;
    }
    plan.to_copy.push_back({from, to});
  }
  plan.folder = folders.size() == 1 ? *folders.begin() : to_folder;
  return plan;
}

std::uintmax_t copy_depth(const DepthCopyPlan& plan) {
  std::uintmax_t bytes = 0;
  std::set<fs::path> folders;
  for (const auto& file : plan.to_copy) {
    std::error_code ec;
    fs::create_directories(file.to.parent_path(), ec);
    if (ec) fail("cannot make " + file.to.parent_path().string(), ec.value());
    if (folders.insert(file.to.parent_path()).second)
      sync_folder(file.to.parent_path().parent_path());
    const fs::path partial = file.to.string() + ".partial";
    bytes += write_durably(file.from, partial);
    // Never over a file that appeared since the plan was made.
    if (::renameat2(AT_FDCWD, partial.c_str(), AT_FDCWD, file.to.c_str(), RENAME_NOREPLACE) != 0) {
      const int error = errno;
      fs::remove(partial, ec);
      if (error == EEXIST) {
        throw RefusedInput(file.to.string() +
                           " appeared while the depth was copied; nothing is "
                           "written over it");
      }
      fail("cannot name " + file.to.string(), error);
    }
  }
  for (const auto& folder : folders) sync_folder(folder);
  return bytes;
}

}  // namespace pairlab::capture
