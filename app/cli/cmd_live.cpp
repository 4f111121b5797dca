// pairlab live STUDY --model M: a stored model plays B live against the tracked person. Frames
// go from the capture thread to the live partner (and nowhere else unless --record), each
// generated pose is published over ZeroMQ (docs/live.md), and with --record the take (A as
// tracked, B as generated) is stored as a live take naming its model.
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "capture/session_capture.h"
#include "capture/session_order.h"
#include "capture/virtual_tracker.h"
#include "live/live_partner.h"
#include "trainer/method.h"
#include "trainer/model_file.h"

namespace pairlab::cli {
namespace {

volatile std::sig_atomic_t g_stop_requested = 0;
void request_stop(int) {
  g_stop_requested = 1;
}

struct LiveArgs {
  std::string study;
  long long model = 0;
  Id cell = 0;
  std::string uri;
  std::string virtual_options = "b=untracked";
  std::string publish = "tcp://127.0.0.1:5555";
  int hwm = 256;
  bool record = false;
  double duration_s = 0.0;
  std::string side = "left";
  int body = -1;
  std::string start = "partner";
  int wait_subscribers = 0;
  unsigned seed = 0;
};

struct CellPeople {
  Participant a, b;
  Condition condition;
  PlanCell cell;
};

void live(const LiveArgs& args) {
  using namespace capture;
  Study study = open_study(args.study);
  const trainer::Model model = trainer::deserialize_model(
      study.model_blob(args.model), "model " + std::to_string(args.model) + " of " + args.study);
  live::LivePartnerOptions options;
  try {
    options.start = live::parse_partner_start(args.start);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--start: ") + e.what());
  }
  options.human.body_id = args.body;

  std::optional<CellPeople> people;
  if (args.cell != 0) {
    CellPeople p;
    try {
      p.cell = study.plan_cell(args.cell);
    } catch (const StudyError& e) {
      throw UsageError("--cell " + std::to_string(args.cell) + ": " + e.what());
    }
    const Pairing pairing = study.pairing(p.cell.pairing_id);
    p.a = study.participant(pairing.participant_a);
    p.b = study.participant(pairing.participant_b);
    p.condition = study.condition(p.cell.condition_id);
    people = p;
  } else if (args.record) {
    throw UsageError("--record needs --cell N: the live take names its participants and condition");
  }
  std::string uri = args.uri;
  if (uri.empty()) {
    uri = people
              ? virtual_kinect_uri(people->a, people->b, people->condition, people->cell.repetition,
                                   args.seed != 0 ? args.seed : static_cast<unsigned>(args.cell),
                                   args.virtual_options)
              : "pairlab-virtual://kinect/0?" + args.virtual_options;
  }

  // The tracker's layout must be the model's before anything is started or written.
  auto first = open_tracker(uri);
  const std::string layout = first->layout().name;
  const std::string description = first->description();
  if (layout != model.layout) {
    throw UsageError("model " + std::to_string(args.model) + " is for the " + model.layout +
                     " layout; " + uri + " gives " + layout);
  }

  auto publisher = std::make_shared<live::ZmqPublisher>(args.publish, args.hwm);
  std::cout << "publishing on " << publisher->endpoint() << std::endl;
  if (args.wait_subscribers > 0) {
    const int n = publisher->wait_for_subscribers(args.wait_subscribers, std::chrono::seconds(30));
    std::cout << n << " subscriber(s)" << std::endl;
  }

  std::shared_ptr<Recorder> recorder;
  if (args.record) {
    Take take;
    take.participant_a = people->a.id;
    take.participant_b = people->b.id;
    take.hands = people->condition.hands;
    take.height = people->condition.height;
    take.layout = layout;
    take.source = TakeSource::Live;
    take.source_detail = std::string(kLivePartnerDetail) + "B by " +
                         trainer::method_code(model.method) + " model " +
                         std::to_string(args.model) + ", start " + live::describe(options.start) +
                         ", A from " + description;
    const std::string base = take_key(people->a.code, people->b.code, people->condition.code(),
                                      people->cell.repetition, 1) +
                             "-live-m" + std::to_string(args.model);
    take.key = base;
    for (int n = 2; study.find_take(take.key); ++n) take.key = base + "-" + std::to_string(n);
    recorder = std::make_shared<Recorder>(args.study, take);
    std::cout << "recording take " << recorder->take_id() << " " << take.key << std::endl;
  }

  PairAssignmentOptions pairing;
  pairing.a_side = args.side == "left" ? +1 : -1;
  LiveCaptureOptions capture_options;
  capture_options.pairing = pairing;
  std::atomic<int> lost{0};
  capture_options.on_device_lost = [&](const std::string& why) {
    ++lost;
    std::cerr << "device lost: " << why << "; reconnecting" << std::endl;
  };
  auto partner = std::make_shared<live::LivePartner>(model, layout, options, publisher, recorder);
  capture_options.sinks.push_back(partner->sink());
  // The tracker of the layout check is closed: the capture thread opens its own (and reopens
  // it after a device loss), since OpenNI2 objects belong to the thread that made them.
  first.reset();
  TrackerFactory factory = [uri] { return open_tracker(uri); };

  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const auto began = std::chrono::steady_clock::now();
  {
    LiveCapture capture(factory, capture_options);
    while (!g_stop_requested) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
      if (args.duration_s > 0 && elapsed >= args.duration_s) break;
    }
    capture.remove_sink(partner->sink().get());
  }
  partner->stop();
  const live::LiveStats s = partner->stats();
  std::cout << "live: " << s.frames << " frames generated, " << s.dropped << " dropped, "
            << s.published << " published, " << s.segments << " start(s), " << lost.load()
            << " device loss(es), step median " << format_fixed(s.step_median_us, 1) << " us p99 "
            << format_fixed(s.step_p99_us, 1) << " us" << std::endl;
  if (recorder) {
    const TakeStatus status = s.error.empty() ? recorder->finish() : recorder->interrupt(s.error);
    const RecorderStats r = recorder->stats();
    std::cout << "take " << recorder->take_id() << ": " << take_status_code(status) << ", "
              << r.committed << " frames, " << r.dropped << " dropped" << std::endl;
  }
  if (!s.error.empty()) throw std::runtime_error(s.error);
}

void register_live(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "live", "Play B live with a stored model against the tracked person, published over ZeroMQ");
  auto args = std::make_shared<LiveArgs>();
  cmd->add_option("study", args->study, "Study file")->required();
  cmd->add_option("--model", args->model, "Model id (see the run's model)")->required();
  cmd->add_option("--cell", args->cell,
                  "Plan cell: the participants and condition of the live take and the default "
                  "URI's scene");
  cmd->add_option("--uri", args->uri,
                  "Device URI; default: the virtual Kinect (of --cell, if given) with --virtual");
  cmd->add_option("--virtual", args->virtual_options,
                  "Virtual Kinect scenario keys for the default URI")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Simulator seed for the default URI (default: cell id)");
  cmd->add_option("--publish", args->publish, "ZeroMQ endpoint to bind")->capture_default_str();
  cmd->add_option("--hwm", args->hwm, "Messages queued per subscriber before it loses some")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--wait-subscribers", args->wait_subscribers,
                  "Wait (up to 30 s) for this many subscribers before starting");
  cmd->add_flag("--record", args->record, "Store the live take (A tracked, B generated)");
  cmd->add_option("--duration", args->duration_s, "Seconds to run; 0: until Ctrl-C")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  cmd->add_option("--side", args->side, "With two bodies in view, the human is on this side")
      ->check(CLI::IsMember({"left", "right"}))
      ->capture_default_str();
  cmd->add_option("--body", args->body, "The human is the body with this tracker id");
  cmd->add_option("--start", args->start,
                  "Where B starts: partner | partner-mean | mean | x,y,z (metres)")
      ->capture_default_str();
  cmd->callback([args] { live(*args); });
}

}  // namespace
PAIRLAB_COMMAND(register_live);
}  // namespace pairlab::cli
