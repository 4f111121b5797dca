#include "dataset/recording_owner.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

namespace pairlab {
namespace {

// Never destroyed: a Study held in a static (a std::optional filled after start-up, say) is
// closed after every function-local static built before it is gone, and closing releases its
// token here.
std::mutex& registry_mutex() {
  static auto* mutex = new std::mutex;
  return *mutex;
}

std::set<std::string>& registry() {
  static auto* tokens = new std::set<std::string>;
  return *tokens;
}

std::string host_name() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown-host";
  return buffer;
}

// Field 22 of /proc/<pid>/stat; 0 when the process does not exist or cannot be read.
long long process_start(long long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return 0;
  // The command name (field 2) may hold spaces and parentheses: fields resume after the last ')'.
  const auto close = line.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream rest(line.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22; ++i) {
    if (!(rest >> field)) return 0;
  }
  try {
    return std::stoll(field);
  } catch (...) {
    return 0;
  }
}

}  // namespace

std::string register_connection_token() {
  static std::mt19937_64 generator{std::random_device{}()};
  std::lock_guard lock(registry_mutex());
  std::ostringstream token;
  token << std::hex << generator() << generator();
  registry().insert(token.str());
  return token.str();
}

void release_connection_token(const std::string& token) {
  std::lock_guard lock(registry_mutex());
  registry().erase(token);
}

RecordingWriter this_writer(const std::string& token) {
  // Not cached: a forked child is another writer than its parent.
  const long long pid = ::getpid();
  return {host_name(), pid, process_start(pid), token};
}

bool writer_alive(const RecordingWriter& writer) {
  if (writer.host.empty()) return false;  // written before writers were kept: long gone
  if (writer.host != host_name()) return true;
  const RecordingWriter self = this_writer("");
  if (writer.pid == self.pid && writer.start == self.start) {
    std::lock_guard lock(registry_mutex());
    return registry().count(writer.token) > 0;
  }
  if (writer.pid <= 0) return false;
  if (::kill(static_cast<pid_t>(writer.pid), 0) != 0 && errno == ESRCH) return false;
  const long long start = process_start(writer.pid);
  // Unreadable /proc (start 0): the pid exists, so assume it is the writer.
  return start == 0 || writer.start == 0 || start == writer.start;
}

}  // namespace pairlab
