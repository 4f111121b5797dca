// pairlab devices: the OpenNI2 devices this machine can record from (the virtual Kinect is
// always among them) with their stream modes, and the USB pre-flight for Kinect hardware.
#include <iostream>
#include <memory>

#include "app/cli/command.h"
#include "capture/device_list.h"

namespace pairlab::cli {
namespace {

void register_devices(CLI::App& root) {
  auto* cmd = root.add_subcommand("devices", "List OpenNI2 devices and probe USB for Kinects");
  auto skip_usb = std::make_shared<bool>(false);
  cmd->add_flag("--no-usb", *skip_usb, "Skip the USB probe");
  cmd->callback([skip_usb] {
    const capture::DeviceListing listing = capture::list_devices(!*skip_usb);
    std::cout << capture::format_device_listing(listing);
    if (!listing.openni_error.empty()) throw UsageError("OpenNI2 is not usable here");
  });
}

}  // namespace
PAIRLAB_COMMAND(register_devices);
}  // namespace pairlab::cli
