// The demo study from simulated performers, for `pairlab simulate` and any program that wants
// one (the studio). On a missing file it creates the paper's study (22 simulated participants,
// the default plan, 636 cells); on a study with a plan it fills the pending cells.
//
// By default every take is recorded the way a recording day records it: the virtual Kinect
// (through the real OpenNI2 runtime) plays the cell in lockstep without depth, the virtual
// tracker reads the bodies, pair assignment finds A and B, and the crash-safe recorder writes
// the take. Several cells record at once, each on its own device and pooled OpenNI2 thread.
// `direct` keeps the in-process path: the simulator's frames straight into the study, one
// transaction per take (decision:
// docs/decisions/2026-12-13-simulate-through-the-virtual-kinect.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "dataset/errors.h"
#include "sim/pilot.h"

namespace pairlab::capture {

// What to simulate and how. A plain aggregate: a new option is one more field with its default.
struct SimulateOptions {
  std::string study;             // a study file or location; a missing file is created
  int takes = 0;                 // at most this many takes; 0: every pending cell
  std::uint64_t seed = 1;        // the simulator seed of a new study (a study keeps its own)
  int threads = 0;               // takes at once; 0: twice the cores (direct: the cores)
  bool direct = false;           // the simulator's frames straight in, without the virtual Kinect
  std::string virtual_options;   // extra scenario keys (faults, noise) for the virtual Kinect
  std::string sensor = "ideal";  // sim::NoiseModel::from_mode
  std::optional<sim::PilotStudy> pilot;  // a new study is a lab's pilot (sim/pilot.h): direct only
  // Empty: the joints are the virtual Kinect's ground truth. Else PairLab's tracker from this
  // file finds them in the rendered depth (with `virtual_options` bodies=off&body=clothed: the
  // depth-only session of a sensor without NiTE2); the truth annotation is still the simulator's.
  std::filesystem::path tracker_file;
  // With tracker_file: each take keeps its depth (.oni) as a session's does, beside a study
  // file (capture/take_depth.h), so `pairlab retrack` can track it again; a server keeps none.
  bool keep_depth = true;
};

struct SimulateReport {
  std::size_t takes = 0;
  long long frames = 0;
  double seconds = 0.0;
  std::uint64_t seed = 1;  // the study's simulator seed
};

// Options that cannot be used together or on this study (nothing was written): refused input,
// exit 1 from the CLI.
struct SimulateRefused : RefusedInput {
  using RefusedInput::RefusedInput;
};

// Takes that failed while the rest of the study stayed consistent: their cells stay pending, a
// second run fills them. The message lists them. Its kind is the first failed take's: the
// device (a virtual Kinect lost or not opened; exit 5 from the CLI), the disk or the server
// that did not take the frames (as `pairlab record` says), a bug when the virtual Kinect
// performed another take than the simulator's.
struct SimulatedTakesFailed : Error {
  using Error::Error;
};

// Called after each stored take with (stored, of).
using SimulateProgress = std::function<void(std::size_t done, std::size_t total)>;

SimulateReport simulate_study(const SimulateOptions& options,
                              const SimulateProgress& progress = {});

}  // namespace pairlab::capture
