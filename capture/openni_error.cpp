#include "capture/openni_error.h"

#include <OpenNI.h>

#include <mutex>

namespace pairlab::capture {

SensorError::SensorError(std::string call, std::string device, std::string detail)
    : std::runtime_error(call + " on " + (device.empty() ? std::string("OpenNI2") : device) +
                         " failed" + (detail.empty() ? std::string() : ": " + detail)),
      call_(std::move(call)),
      device_(std::move(device)),
      detail_(std::move(detail)) {}

std::string openni_status_name(int status) {
  switch (static_cast<openni::Status>(status)) {
    case openni::STATUS_OK:
      return "OK";
    case openni::STATUS_ERROR:
      return "ERROR";
    case openni::STATUS_NOT_IMPLEMENTED:
      return "NOT_IMPLEMENTED";
    case openni::STATUS_NOT_SUPPORTED:
      return "NOT_SUPPORTED";
    case openni::STATUS_BAD_PARAMETER:
      return "BAD_PARAMETER";
    case openni::STATUS_OUT_OF_FLOW:
      return "OUT_OF_FLOW";
    case openni::STATUS_NO_DEVICE:
      return "NO_DEVICE";
    case openni::STATUS_TIME_OUT:
      return "TIME_OUT";
  }
  return "status " + std::to_string(status);
}

void check_openni(int status, const std::string& call, const std::string& device) {
  if (status == openni::STATUS_OK) return;
  std::string detail = openni_status_name(status);
  std::string extended = openni::OpenNI::getExtendedError();
  while (!extended.empty() && (extended.back() == '\n' || extended.back() == ' '))
    extended.pop_back();
  for (char& c : extended)
    if (c == '\n') c = ';';
  if (!extended.empty()) detail += " (" + extended + ")";
  throw SensorError(call, device, detail);
}

void ensure_openni() {
  static std::once_flag once;
  static int status = openni::STATUS_OK;
  static std::string extended;
  std::call_once(once, [] {
    status = openni::OpenNI::initialize();
    extended = openni::OpenNI::getExtendedError();
  });
  if (status != openni::STATUS_OK)
    throw SensorError("OpenNI::initialize", "", openni_status_name(status) + " (" + extended + ")");
}

}  // namespace pairlab::capture
