// What `pairlab devices` and the studio's pre-flight show: every OpenNI2 device with its modes,
// and the USB probe's view of Kinect hardware.
#pragma once

#include <string>
#include <vector>

#include "capture/sensor.h"
#include "capture/usb_probe.h"

namespace pairlab::capture {

struct DeviceListing {
  std::vector<DeviceInfo> devices;
  UsbReport usb;
  std::string openni_error;  // OpenNI2 could not start (then `devices` is empty)
};

// Never throws: failures become text in the listing.
DeviceListing list_devices(bool probe_usb_too = true);
std::string format_device_listing(const DeviceListing& listing);

}  // namespace pairlab::capture
