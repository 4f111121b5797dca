#include "dataset/side_files.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <mutex>

namespace pairlab::study_file {
namespace {

constexpr const char* kDeleted = " (deleted)";

// What /proc/self/fd/N points at, or "" when it cannot be read.
std::string link_target(const std::string& link) {
  char buffer[4096];
  const ssize_t n = ::readlink(link.c_str(), buffer, sizeof buffer - 1);
  return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
}

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

SideFiles::SideFiles(const std::filesystem::path& study) {
  std::error_code ec;
  const std::string base = std::filesystem::canonical(study, ec).string();
  if (ec) return;
  DIR* fds = ::opendir("/proc/self/fd");
  if (!fds) return;
  while (const dirent* entry = ::readdir(fds)) {
    if (entry->d_name[0] == '.') continue;
    const std::string link = std::string("/proc/self/fd/") + entry->d_name;
    std::string target = link_target(link);
    Held held;
    held.deleted = ends_with(target, kDeleted);
    if (held.deleted) target.resize(target.size() - std::strlen(kDeleted));
    if (target != base + "-wal" && target != base + "-shm") continue;
    struct stat file {};
    if (::stat(link.c_str(), &file) != 0) continue;  // the open file itself, not its name
    held.name = target;
    held.device = file.st_dev;
    held.inode = file.st_ino;
    held.deleted = held.deleted || file.st_nlink == 0;
    held_.push_back(held);
  }
  ::closedir(fds);
}

std::string SideFiles::changed() const {
  for (const Held& held : held_) {
    const std::string what = ends_with(held.name, "-shm") ? "-shm" : "-wal";
    struct stat now {};
    if (held.deleted || ::stat(held.name.c_str(), &now) != 0) {
      return "its " + what + " file '" + held.name +
             "' was deleted by another program while the study was open";
    }
    if (now.st_dev != held.device || now.st_ino != held.inode) {
      return "its " + what + " file '" + held.name +
             "' was replaced by another program while the study was open";
    }
  }
  return {};
}

namespace {

struct sigaction previous_bus_action {};

void write_text(const char* text) {
  std::size_t left = std::strlen(text);
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, text, left);
    if (n <= 0) return;
    text += n;
    left -= static_cast<std::size_t>(n);
  }
}

unsigned long parse_hex(const char*& p) {
  unsigned long value = 0;
  for (;; ++p) {
    const char c = *p;
    if (c >= '0' && c <= '9') {
      value = value * 16 + static_cast<unsigned long>(c - '0');
    } else if (c >= 'a' && c <= 'f') {
      value = value * 16 + static_cast<unsigned long>(c - 'a' + 10);
    } else {
      return value;
    }
  }
}

// One line of /proc/self/maps: whether it maps `address` from a file named "...-shm", and then
// its name without "-shm" in `study` (NUL-terminated). Async-signal-safe.
bool shm_mapping_of(const char* line, unsigned long address, char* study, std::size_t room) {
  const char* p = line;
  const unsigned long start = parse_hex(p);
  if (*p != '-') return false;
  ++p;
  const unsigned long end = parse_hex(p);
  if (address < start || address >= end) return false;
  for (int field = 0; field < 4; ++field) {  // permissions, offset, device, inode
    while (*p == ' ') ++p;
    while (*p && *p != ' ') ++p;
  }
  while (*p == ' ') ++p;
  std::size_t length = std::strlen(p);
  const std::size_t deleted = std::strlen(kDeleted);
  if (length >= deleted && std::strcmp(p + length - deleted, kDeleted) == 0) length -= deleted;
  if (length < 5 || std::strncmp(p + length - 4, "-shm", 4) != 0) return false;
  length -= 4;
  if (length >= room) length = room - 1;
  std::memcpy(study, p, length);
  study[length] = '\0';
  return true;
}

void on_bus_error(int signal_number, siginfo_t* info, void* context) {
  const auto address = reinterpret_cast<unsigned long>(info->si_addr);
  static char line[8192];
  static char study[4096];
  bool found = false;
  const int maps = ::open("/proc/self/maps", O_RDONLY | O_CLOEXEC);
  if (maps >= 0) {
    char chunk[4096];
    std::size_t used = 0;
    ssize_t n;
    while (!found && (n = ::read(maps, chunk, sizeof chunk)) > 0) {
      for (ssize_t i = 0; i < n && !found; ++i) {
        if (chunk[i] != '\n') {
          if (used + 1 < sizeof line) line[used++] = chunk[i];
          continue;
        }
        line[used] = '\0';
        used = 0;
        found = shm_mapping_of(line, address, study, sizeof study);
      }
    }
    ::close(maps);
  }
  if (found) {
    write_text("pairlab: the study '");
    write_text(study);
    write_text(
        "' stopped: its -shm file was truncated by another program while the study was open "
        "(bus error); what was reported saved before stays in the study, nothing after it was "
        "saved. Close every program using the study, then run 'pairlab check ");
    write_text(study);
    write_text("'\n");
    ::_exit(1);
  }
  // Not ours: the default action, as if no handler had been installed.
  ::sigaction(signal_number, &previous_bus_action, nullptr);
  (void)context;
}

}  // namespace

void report_bus_errors_on_shm() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction action {};
    action.sa_sigaction = on_bus_error;
    action.sa_flags = SA_SIGINFO;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGBUS, &action, &previous_bus_action);
  });
}

}  // namespace pairlab::study_file
