// The real `pairlab` program from the build tree, run as a user would: to the end with its
// output captured, or as a child process whose output is read line by line while the test
// signals it (Ctrl-C, a crash).
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace pairlab::test_support {

inline std::filesystem::path build_dir() {
  const char* build = std::getenv("PAIRLAB_BUILD_DIR");
  return build ? build : "build";
}

inline std::filesystem::path pairlab_program() {
  return build_dir() / "app" / "cli" / "pairlab";
}

inline std::filesystem::path studio_program() {
  return build_dir() / "app" / "studio" / "pairlab-studio";
}

struct ProgramRun {
  int exit_code = -1;   // -1: killed by a signal
  std::string output;   // stdout and stderr together
  int wait_status = 0;  // as waitpid gave it (run_pairlab_prepared), for the signal's number
};

// `pairlab arguments...` (no shell) to the end, with `prepare` called in the child between fork
// and exec: a file-size limit (a full disk), another user (a reader without write rights).
// `prepare` may only make async-signal-safe calls; returning false ends the child with 126.
inline ProgramRun run_pairlab_prepared(const std::vector<std::string>& arguments,
                                       const std::function<bool()>& prepare) {
  ProgramRun run;
  int out[2];
  if (::pipe(out) != 0) return run;
  const std::string program = pairlab_program().string();
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::dup2(out[1], STDERR_FILENO);
    ::close(out[0]);
    ::close(out[1]);
    if (!prepare()) ::_exit(126);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(out[1]);
  char buffer[4096];
  for (ssize_t n; (n = ::read(out[0], buffer, sizeof buffer)) > 0;) {
    run.output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(out[0]);
  ::waitpid(child, &run.wait_status, 0);
  run.exit_code = WIFEXITED(run.wait_status) ? WEXITSTATUS(run.wait_status) : -1;
  return run;
}

// `arguments` go through the shell, so quote paths with spaces.
inline ProgramRun run_pairlab(const std::string& arguments) {
  const std::string command = pairlab_program().string() + " " + arguments + " 2>&1";
  ProgramRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, n);
  const int status = ::pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

class PairlabProcess {
 public:
  enum class Stream { Stdout, Stderr, Both };

  // Starts `pairlab arguments...`; `stream` is the output read_line() reads. `environment`
  // ("NAME=value") is added to the child's environment only.
  // With `input`, the child's stdin is a pipe that write_line() feeds (an operator's keys);
  // without, it inherits the test's stdin.
  PairlabProcess(const std::vector<std::string>& arguments, Stream stream,
                 const std::vector<std::string>& environment = {}, bool input = false)
      : PairlabProcess(pairlab_program(), arguments, stream, environment, input) {}

  // Starts another program of the build (the studio, say) the same way.
  PairlabProcess(const std::filesystem::path& program_path,
                 const std::vector<std::string>& arguments, Stream stream,
                 const std::vector<std::string>& environment = {}, bool input = false) {
    int out[2];
    int in[2] = {-1, -1};
    if (::pipe(out) != 0) return;
    if (input && ::pipe(in) != 0) return;
    // Built before fork: the child may only call async-signal-safe functions.
    const std::string program = program_path.string();
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::vector<char*> envp;
    // A variable given in `environment` replaces the inherited one (getenv finds the first).
    const auto given = [&environment](const char* entry) {
      for (const auto& e : environment) {
        const auto name = e.find('=');
        if (name != std::string::npos && std::strncmp(entry, e.c_str(), name + 1) == 0) return true;
      }
      return false;
    };
    for (char** e = environ; *e; ++e) {
      if (!given(*e)) envp.push_back(*e);
    }
    for (const auto& e : environment) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      if (stream != Stream::Stderr) ::dup2(out[1], STDOUT_FILENO);
      if (stream != Stream::Stdout) ::dup2(out[1], STDERR_FILENO);
      if (input) {
        ::dup2(in[0], STDIN_FILENO);
        ::close(in[0]);
        ::close(in[1]);
      }
      ::close(out[0]);
      ::close(out[1]);
      ::execve(program.c_str(), argv.data(), envp.data());
      ::_exit(127);
    }
    ::close(out[1]);
    fd_ = out[0];
    if (input) {
      ::close(in[0]);
      input_fd_ = in[1];
    }
  }
  PairlabProcess(const PairlabProcess&) = delete;
  PairlabProcess& operator=(const PairlabProcess&) = delete;
  ~PairlabProcess() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
    if (fd_ >= 0) ::close(fd_);
    close_input();
  }

  bool started() const { return pid_ > 0 && fd_ >= 0; }

  // The next line of the stream; false at its end (the child closed it or exited).
  bool read_line(std::string& line) {
    while (true) {
      const auto newline = buffer_.find('\n');
      if (newline != std::string::npos) {
        line = buffer_.substr(0, newline);
        buffer_.erase(0, newline + 1);
        return true;
      }
      char chunk[4096];
      const ssize_t n = ::read(fd_, chunk, sizeof chunk);
      if (n <= 0) return false;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  // One line on the child's stdin (needs `input`); false when the child no longer reads it.
  bool write_line(const std::string& text) {
    if (input_fd_ < 0) return false;
    ::signal(SIGPIPE, SIG_IGN);  // a child that has exited gives EPIPE, not a dead test
    const std::string line = text + "\n";
    return ::write(input_fd_, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  }
  void close_input() {
    if (input_fd_ >= 0) ::close(input_fd_);
    input_fd_ = -1;
  }

  void send(int signal_number) { ::kill(pid_, signal_number); }
  pid_t pid() const { return pid_; }

  // The raw wait status (WIFEXITED, WTERMSIG...).
  int wait() {
    if (!waited_) {
      ::waitpid(pid_, &status_, 0);
      waited_ = true;
    }
    return status_;
  }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  int input_fd_ = -1;
  int status_ = 0;
  bool waited_ = false;
  std::string buffer_;
};

// `pid` sleeps in a system call: SQLite's busy handler waiting for the write lock (nanosleep
// or clock_nanosleep on x86-64 Linux, the first field of /proc/PID/syscall).
inline bool sleeping(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/syscall");
  long number = -1;
  in >> number;
  return number == 35 || number == 230;
}

}  // namespace pairlab::test_support
