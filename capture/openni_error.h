// Every OpenNI2 call that can fail goes through check(): a failure becomes a SensorError that
// names the call, the device and OpenNI's extended error text.
#pragma once

#include <stdexcept>
#include <string>

namespace pairlab::capture {

class SensorError : public std::runtime_error {
 public:
  SensorError(std::string call, std::string device, std::string detail);
  const std::string& call() const { return call_; }
  const std::string& device() const { return device_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string call_;
  std::string device_;
  std::string detail_;
};

// Throws SensorError when `status` (an openni::Status) is not STATUS_OK.
void check_openni(int status, const std::string& call, const std::string& device);
std::string openni_status_name(int status);

// OpenNI2 is initialised once per process and never shut down: its runtime keeps driver threads
// whose teardown at exit is not safe to order against static destructors. Throws SensorError.
void ensure_openni();

}  // namespace pairlab::capture
