#include "app/cli/failure_report.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstring>

#include "capture/body_tracker.h"
#include "capture/openni_error.h"
#include "dataset/errors.h"
#include "dataset/progress.h"
#include "schema/version.h"

namespace pairlab::cli {
namespace {

int exit_code_of(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::RefusedInput:
      return kExitRefused;
    case ErrorKind::Usage:
      return kExitUsage;
    case ErrorKind::Disk:
      return kExitDisk;
    case ErrorKind::Server:
      return kExitServer;
    case ErrorKind::Device:
      return kExitDevice;
    case ErrorKind::Internal:
      return kExitInternal;
  }
  return kExitInternal;
}

// What the user can do about an environment failure; the message itself says what failed.
std::string advice_for(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Disk:
      return " (the disk failed: make room or check the drive, then run the command again)";
    case ErrorKind::Server:
      return " (the server failed: check that it runs and is reachable, then run the command "
             "again)";
    case ErrorKind::Device:
      return " (the device failed: check its cable and driver, then run the command again)";
    default:
      return "";
  }
}

Failure of_kind(ErrorKind kind, const std::string& what) {
  if (kind == ErrorKind::Internal) return {kExitInternal, internal_error_message(what)};
  return {exit_code_of(kind), what + advice_for(kind)};
}

// A sensor's or tracker's failure is the device's unless it says otherwise (the virtual
// Kinect refusing a URI's options is the input's: capture/virtual_tracker.cpp).
ErrorKind device_unless_kinded(const std::exception& e) {
  return dynamic_cast<const Kinded*>(&e) ? kind_of(e) : ErrorKind::Device;
}

// Written by the crash handler with write(2) only: composed before any crash.
char crash_line[512];
std::size_t crash_line_size = 0;

void on_crash(int signal) {
  if (crash_line_size > 0) {
    [[maybe_unused]] const auto written = ::write(2, crash_line, crash_line_size);
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

std::string internal_error_message(const std::string& what) {
  return "internal error in " + code_version() + ": " + what +
         "; this is a bug, not your input: please report it with this line and the command "
         "that caused it";
}

Failure failure_of(std::exception_ptr failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const capture::SensorError& e) {
    return of_kind(device_unless_kinded(e), e.what());
  } catch (const capture::TrackerError& e) {
    return of_kind(device_unless_kinded(e), e.what());
  } catch (const Cancelled& e) {
    return {kExitRefused, e.what()};
  } catch (const std::exception& e) {
    return of_kind(kind_of(e), e.what());
  } catch (...) {
    return of_kind(ErrorKind::Internal, "an exception of no known type");
  }
}

void report_crashes() {
  const std::string line =
      "pairlab: " + internal_error_message("it crashed (a fatal signal)") + "\n";
  crash_line_size = std::min(line.size(), sizeof crash_line);
  std::memcpy(crash_line, line.data(), crash_line_size);
  for (int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(signal, on_crash);
}

}  // namespace pairlab::cli
