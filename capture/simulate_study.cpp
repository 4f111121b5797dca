#include "capture/simulate_study.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "capture/openni_threads.h"
#include "capture/pair_assignment.h"
#include "capture/pairlab_tracker.h"
#include "capture/recorder.h"
#include "capture/take_depth.h"
#include "capture/virtual_tracker.h"
#include "dataset/cell_take.h"
#include "dataset/plan.h"
#include "dataset/study.h"
#include "sim/body.h"
#include "sim/performer.h"
#include "sim/pilot.h"

namespace pairlab::capture {
namespace {

constexpr int kPaperParticipants = 22;
// Lockstep without depth: as fast as the chain takes frames, and nothing rendered that no one
// looks at (docs/virtual-kinect.md).
constexpr const char* kBatchPlayback = "speed=0&depth=off";
// A lockstep device that sends nothing for this long is stuck, not slow.
constexpr std::chrono::seconds kFrameWait{5};

// The paper's participants and plan, in the study being built.
void add_paper_plan(Study& study, std::uint64_t seed) {
  study.transaction([&] {
    std::vector<Participant> people = sim::simulated_participants(kPaperParticipants, seed);
    std::vector<Id> ids;
    for (const auto& p : people) ids.push_back(study.add_participant(p));
    write_plan(study, ids, PlanRule{});
    study.set_setting("simulator.seed", std::to_string(seed));
  });
}

// A pilot's participants, pairs of them and one condition repeated: every cell of the plan.
void add_pilot_plan(Study& study, std::uint64_t seed, const sim::PilotStudy& pilot) {
  study.transaction([&] {
    const auto people = sim::simulated_participants(2 * pilot.pairs, seed);
    std::vector<Id> ids;
    for (const auto& p : people) ids.push_back(study.add_participant(p));
    const Condition condition = study.condition(pilot.hands, pilot.height);
    int position = 0;
    for (int pair = 0; pair < pilot.pairs; ++pair) {
      const Id pairing = study.add_pairing(ids[2 * pair], ids[2 * pair + 1]);
      for (int r = 1; r <= pilot.repetitions; ++r) {
        PlanCell cell;
        cell.pairing_id = pairing;
        cell.condition_id = condition.id;
        cell.repetition = r;
        cell.position = position++;
        study.add_plan_cell(cell);
      }
    }
    study.set_setting("simulator.seed", std::to_string(seed));
    study.set_setting("simulator.choreography", sim::choreography_code(true));
  });
}

// --virtual: keys that change how the device plays, never what it plays; the plan decides the
// cell, the study the seed. Returns whether the sensor model's noise stays on.
bool check_virtual_options(const std::string& options) {
  static const std::set<std::string> cell_keys = {
      "seed",         "a_code",       "b_code", "a_height", "b_height",
      "a_handedness", "b_handedness", "hands",  "height",   "repetition"};
  bool noise = true;
  std::stringstream in(options);
  std::string pair;
  while (std::getline(in, pair, '&')) {
    const auto eq = pair.find('=');
    const std::string key = pair.substr(0, eq);
    if (cell_keys.count(key)) {
      throw SimulateRefused(
          "--virtual " + options + ": '" + key +
          "' is the plan cell's, not an option (the plan and the study's seed say "
          "what the performers do)");
    }
    if (key == "noise" && eq != std::string::npos) {
      const std::string value = pair.substr(eq + 1);
      noise = !(value == "off" || value == "0");
    }
  }
  return noise;
}

// The cell's next take row (dataset/cell_take.h) as both paths write it: the plan's key, hands,
// height and participants; the simulator's rate and layout.
Take simulated_take(const Study& study, const CellPeople& c) {
  Take take = cell_take(study, c);
  take.fps = 30.0;
  take.layout = "kinect_v2";
  take.source = TakeSource::Virtual;
  return take;
}

// One take recorded through the virtual Kinect, as the worker saw it.
struct RecordedCell {
  Id take_id = 0;  // 0: no take was begun (the device did not open)
  std::string key;
  TakeStatus status = TakeStatus::Interrupted;
  long long frames = 0;
  std::optional<Annotation> truth;     // complete takes: in the recorded frame numbering
  std::string failure;                 // empty when complete
  ErrorKind kind = ErrorKind::Device;  // whose failure it was
};

// Runs on a pooled OpenNI2 thread: the device, the tracker and the recorder of one cell.
RecordedCell record_cell(const std::string& study_path, const CellPeople& c, Take take,
                         std::uint64_t seed, const std::string& extra, bool noise,
                         const std::string& sensor, const std::filesystem::path& tracker_file,
                         const std::string& depth_beside) {
  RecordedCell out;
  out.key = take.key;
  try {
    // PairLab's tracker made the joints from the depth: kept, so a better one can redo them.
    std::filesystem::path depth;
    if (!tracker_file.empty() && !depth_beside.empty()) {
      const DepthFile file = new_depth_file(depth_beside, take.key);
      depth = file.file;
      take.oni_path = file.stored;
    }
    // PairLab's tracker needs the depth the batch playback leaves out; the user's keys win.
    const std::string playback = tracker_file.empty() ? kBatchPlayback : "speed=0&depth=on";
    const std::string uri =
        virtual_kinect_uri(c.a, c.b, c.condition, c.cell.repetition, static_cast<unsigned>(seed),
                           playback + "&sensor=" + sensor + (extra.empty() ? "" : "&" + extra));
    auto device = std::make_unique<VirtualTracker>(uri, StreamRequest{}, depth);
    const VirtualTracker& device_truth = *device;  // where the take is, whoever tracks
    std::unique_ptr<BodyTracker> tracker = std::move(device);
    if (!tracker_file.empty()) tracker = open_pairlab_tracker(std::move(tracker), tracker_file);
    take.source_detail = tracker->description();
    take.tracker = tracker->name();
    take.tracker_detail = take.source_detail;
    Recorder recorder(study_path, take);
    out.take_id = recorder.take_id();
    PairAssigner assigner(tracker->layout());

    // The device streams the cell's take and then its next repetition; only the first is the
    // take. Recorded frame 0 is the first frame that arrived, whatever the driver skipped.
    std::optional<sim::VirtualBodies> first;
    int before_contact = 0;  // recorded frames earlier in the take than the true contact
    std::string lost;
    while (true) {
      std::optional<BodyFrame> frame;
      try {
        frame = tracker->next_frame(kFrameWait);
      } catch (const TrackerError& e) {
        lost = e.what();
        break;
      }
      if (!frame) {
        lost = "no frame from " + uri + " within " + std::to_string(kFrameWait.count()) + " s";
        break;
      }
      const std::optional<sim::VirtualBodies>& truth = device_truth.last_truth();
      if (!truth) {
        lost = "a frame without the virtual Kinect's ground truth from " + uri;
        break;
      }
      if (!first) first = truth;
      if (truth->take_cycle != first->take_cycle) break;  // the take's last frames were dropped
      recorder.push(assigner.assign(*frame).frame);
      if (truth->contact_frame && truth->frame_in_take < *truth->contact_frame) ++before_contact;
      if (truth->frame_in_take + 1 >= truth->take_frames) break;
    }
    if (!lost.empty()) {
      out.status = recorder.interrupt("device lost: " + lost);
      out.failure = "device lost: " + lost;
    } else {
      try {
        out.status = recorder.finish();
      } catch (const RecorderError& e) {
        out.status = TakeStatus::Interrupted;
        out.failure = e.what();
      }
    }
    // A write that failed is the disk's or the server's, whatever else happened (as `pairlab
    // record` says it).
    if (const auto write_error = recorder.error()) {
      out.status = TakeStatus::Interrupted;
      out.failure = *write_error;
      out.kind = recorder.error_kind();
    }
    const RecorderStats stats = recorder.stats();
    out.frames = stats.committed;
    if (out.status != TakeStatus::Complete) {
      if (out.failure.empty()) out.failure = "the take ended " + take_status_code(out.status);
      return out;
    }
    if (stats.dropped > 0) {
      out.failure = "the recorder dropped " + std::to_string(stats.dropped) +
                    " frames, so the true contact frame cannot be placed in the recording";
      return out;
    }

    // The truth annotation is the simulator's, of the take the driver performed: the same
    // scenario rebuilt here, checked against what the device said of it.
    sim::NoiseModel noise_model = sim::NoiseModel::from_mode(sensor);
    noise_model.enabled = noise;
    const sim::SimulatedTake performed = sim::simulate_take(sim::performed_cell_scenario(
        sim::cell_scenario(c.a, c.b, c.condition.hands, c.condition.height, c.cell.repetition, seed,
                           noise_model),
        first->frame_index - first->frame_in_take));
    if (static_cast<int>(performed.frames.size()) != first->take_frames ||
        first->contact_frame != performed.contact_frame) {
      out.kind = ErrorKind::Internal;  // both are PairLab's: one of them broke the promise
      out.failure = "the take the virtual Kinect performed (" + std::to_string(first->take_frames) +
                    " frames, contact at " + std::to_string(first->contact_frame.value_or(-1)) +
                    ") is not the simulator's (" + std::to_string(performed.frames.size()) +
                    " frames, contact at " + std::to_string(performed.contact_frame) + ")";
      return out;
    }
    Annotation truth = sim::truth_annotation(performed);
    truth.take_id = out.take_id;
    truth.contact_frame = before_contact;
    out.truth = truth;
  } catch (const TrackerError& e) {
    out.failure = e.what();  // the virtual Kinect did not open (kind: the device)
  } catch (const std::exception& e) {
    out.failure = e.what();
    out.kind = kind_of(e);  // the study refusing the take, its disk or server
  }
  return out;
}

struct Pending {
  std::vector<CellPeople> cells;
  std::uint64_t seed = 1;
  sim::ChoreographyStyle style;  // the study's ("simulator.choreography")
};

Pending pending_cells(Study& study, const SimulateOptions& args) {
  Pending out;
  // The seed that made a study's bodies stays with the study, so later fills match them.
  out.seed = args.seed;
  if (auto stored = study.setting("simulator.seed")) {
    out.seed = std::stoull(*stored);
  } else {
    study.set_setting("simulator.seed", std::to_string(out.seed));
  }
  if (auto choreography = study.setting("simulator.choreography")) {
    out.style = sim::choreography_from_code(*choreography);
    // The virtual Kinect plays the simulator's own choreography only.
    if (*choreography != sim::choreography_code(false) && !args.direct)
      throw SimulateRefused(args.study + " is a pilot study (choreography " + *choreography +
                            "): fill it with --direct");
  }
  std::map<Id, Participant> people;
  for (const auto& p : study.participants()) people[p.id] = p;
  std::map<Id, Pairing> pairings;
  for (const auto& p : study.pairings()) pairings[p.id] = p;
  for (const auto& cell : study.plan_cells()) {
    if (cell.status != CellStatus::Pending) continue;
    const Pairing& pairing = pairings.at(cell.pairing_id);
    out.cells.push_back({cell, people.at(pairing.participant_a), people.at(pairing.participant_b),
                         study.condition(cell.condition_id)});
  }
  if (out.cells.empty()) {
    throw SimulateRefused(args.study + " has no pending plan cells (see: pairlab plan " +
                          args.study + ")");
  }
  if (args.takes > 0 && static_cast<std::size_t>(args.takes) < out.cells.size()) {
    out.cells.resize(args.takes);
  }
  return out;
}

// The in-process path: simulated on worker threads, written by this thread.
long long simulate_direct(Study& study, const Pending& pending, int threads,
                          const std::string& sensor, const SimulateProgress& progress) {
  std::deque<std::future<sim::SimulatedTake>> inflight;
  std::size_t next = 0, written = 0;
  long long frames = 0;
  auto launch = [&] {
    const CellPeople c = pending.cells[next++];
    inflight.push_back(
        std::async(std::launch::async, [c, seed = pending.seed, sensor, style = pending.style] {
          sim::TakeScenario scenario =
              sim::cell_scenario(c.a, c.b, c.condition.hands, c.condition.height, c.cell.repetition,
                                 seed, sim::NoiseModel::from_mode(sensor));
          scenario.style = style;
          return sim::simulate_take(scenario);
        }));
  };
  while (next < pending.cells.size() && inflight.size() < static_cast<std::size_t>(threads)) {
    launch();
  }
  while (!inflight.empty()) {
    sim::SimulatedTake simulated = inflight.front().get();
    inflight.pop_front();
    const CellPeople& c = pending.cells[written];
    if (next < pending.cells.size()) launch();
    Take take = simulated_take(study, c);
    take.source_detail = "performer simulator, take seed " + std::to_string(simulated.seed);
    // No tracker made these joints: they are the simulator's own.
    take.tracker = "simulator";
    take.tracker_detail = take.source_detail;
    study.transaction([&] {
      take.id = study.add_take(take, simulated.frames);
      Annotation truth = sim::truth_annotation(simulated);
      truth.take_id = take.id;
      study.add_annotation(truth, /*allow_reserved=*/true);
    });
    frames += static_cast<long long>(simulated.frames.size());
    ++written;
    if (progress) progress(written, pending.cells.size());
  }
  return frames;
}

// Through the virtual Kinect: `threads` cells record at once; this thread stores each truth and
// marks its cell, in plan order. After a failed take no further cell is started.
// `depth_beside`: the study's own name, whose folder keeps the takes' depth (a new study is
// recorded under a temporary name); empty: none kept.
long long simulate_virtual(Study& study, const SimulateOptions& args,
                           const std::string& depth_beside, const Pending& pending, int threads,
                           bool noise, const SimulateProgress& progress) {
  struct Slot {
    std::shared_ptr<OpenniThreads::Ticket> ticket;
    std::shared_ptr<RecordedCell> result;
    std::size_t index = 0;
  };
  std::deque<Slot> inflight;
  std::size_t next = 0, done = 0;
  long long frames = 0;
  std::vector<std::string> failures;
  std::optional<ErrorKind> failed_kind;  // the first failure's
  auto launch = [&] {
    Slot slot;
    slot.index = next;
    slot.result = std::make_shared<RecordedCell>();
    const CellPeople c = pending.cells[next++];
    const Take take = simulated_take(study, c);
    slot.ticket = OpenniThreads::run([result = slot.result, c, take, path = args.study,
                                      seed = pending.seed, extra = args.virtual_options, noise,
                                      sensor = args.sensor, tracker_file = args.tracker_file,
                                      depth_beside] {
      *result = record_cell(path, c, take, seed, extra, noise, sensor, tracker_file, depth_beside);
    });
    inflight.push_back(std::move(slot));
  };
  while (next < pending.cells.size() && inflight.size() < static_cast<std::size_t>(threads)) {
    launch();
  }
  while (!inflight.empty()) {
    Slot slot = std::move(inflight.front());
    inflight.pop_front();
    slot.ticket->wait();
    const RecordedCell& r = *slot.result;
    // The next cell records while this thread writes the truth.
    if (failures.empty() && r.failure.empty() && next < pending.cells.size()) launch();
    frames += r.frames;
    if (r.failure.empty() && r.truth) {
      // The recorder's complete take has made its cell recorded (Study::set_take_status).
      study.add_annotation(*r.truth, /*allow_reserved=*/true);
      ++done;
      if (progress) progress(done, pending.cells.size());
    } else {
      if (!failed_kind) failed_kind = r.kind;
      failures.push_back("take " + r.key +
                         (r.take_id != 0 ? " " + take_status_code(r.status) : " not recorded") +
                         ": " + r.failure);
    }
  }
  if (!failures.empty()) {
    std::ostringstream message;
    message << failures.size() << " of " << (done + failures.size())
            << " simulated takes failed (the cells stay pending; " << done << " recorded)";
    for (const auto& f : failures) message << "\n  " << f;
    throw SimulatedTakesFailed(*failed_kind, message.str());
  }
  return frames;
}

// The virtual Kinect's scenario key holds 32 bits; --direct takes any seed.
void check_seed(const SimulateOptions& args, std::uint64_t seed) {
  if (!args.direct && seed > 0xFFFFFFFFull) {
    throw SimulateRefused("simulator seed " + std::to_string(seed) +
                          " is larger than the virtual Kinect takes (4294967295); use --direct");
  }
}

// Fills the pending cells of `study` (at `path`, where the recorders open it too).
SimulateReport fill(Study& study, const std::string& path, const SimulateOptions& args,
                    const SimulateProgress& progress) {
  if (!args.direct) study.mark_stale_recordings_interrupted();
  const Pending pending = pending_cells(study, args);
  check_seed(args, pending.seed);
  SimulateOptions at = args;
  at.study = path;

  // A lockstep take spends most of its time handing each frame between the driver, the reader,
  // its worker and the writer, so twice as many takes as cores keep the cores busy (measured:
  // docs/decisions/2026-12-13-simulate-through-the-virtual-kinect.md).
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = args.threads > 0 ? args.threads : args.direct ? cores : 2 * cores;
  const auto started = std::chrono::steady_clock::now();
  SimulateReport report;
  report.frames =
      args.direct
          ? simulate_direct(study, pending, threads, args.sensor, progress)
          : simulate_virtual(study, at, args.keep_depth ? args.study : std::string(), pending,
                             threads, check_virtual_options(args.virtual_options), progress);
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  report.takes = pending.cells.size();
  report.seed = pending.seed;
  return report;
}

}  // namespace

SimulateReport simulate_study(const SimulateOptions& args, const SimulateProgress& progress) {
  if (args.direct && !args.virtual_options.empty()) {
    throw SimulateRefused("--virtual is for the virtual Kinect; --direct does not use it");
  }
  if (args.direct && !args.tracker_file.empty()) {
    throw SimulateRefused(
        "--tracker pairlab tracks the virtual Kinect's depth; --direct renders none");
  }
  check_virtual_options(args.virtual_options);
  check_seed(args, args.seed);
  if (args.pilot && !args.direct)
    throw SimulateRefused(
        "--pilot records in process: add --direct (the virtual Kinect plays the "
        "simulator's own choreography only)");
  if (Study::holds_study(args.study)) {
    if (args.pilot)
      throw SimulateRefused("--pilot makes a new study; " + args.study +
                            " exists (fill it without --pilot, its plan and choreography are "
                            "kept)");
    Study study = Study::open(args.study);
    return fill(study, args.study, args, progress);
  }
  // A new study is made whole or not at all: built under a temporary name beside it (its
  // takes recorded there) and given its name when every take is in. A killed simulate leaves
  // nothing at the name, and the next command making it removes what the killed one left.
  // Takes that failed (a device lost) leave a consistent study, named as the others are: their
  // takes interrupted, their cells pending for the next run.
  StudyInfo info;
  info.name = "fist bump (simulated performers)";
  std::optional<SimulatedTakesFailed> failed;
  SimulateReport report;
  // The takes' depth goes beside the study's name; a study that is never made keeps none.
  const std::filesystem::path depth =
      !args.tracker_file.empty() && args.keep_depth ? depth_folder(args.study) : "";
  std::error_code ec;
  const bool depth_there = !depth.empty() && std::filesystem::exists(depth, ec);
  try {
    Study::build(args.study, info, [&](Study& study) {
      if (args.pilot) {
        add_pilot_plan(study, args.seed, *args.pilot);
      } else {
        add_paper_plan(study, args.seed);
      }
      try {
        report = fill(study, study.path().string(), args, progress);
      } catch (const SimulatedTakesFailed& e) {
        failed = e;
      }
    });
  } catch (...) {
    if (!depth.empty() && !depth_there) std::filesystem::remove_all(depth, ec);
    throw;
  }
  if (failed) throw *failed;
  return report;
}

}  // namespace pairlab::capture
