#include "capture/session_capture.h"

namespace pairlab::capture {

LiveCapture::LiveCapture(TrackerFactory factory, LiveCaptureOptions options)
    : factory_(std::move(factory)), options_(std::move(options)), sinks_(options_.sinks) {
  thread_ = OpenniThreads::run([this] { run(); });
}

LiveCapture::~LiveCapture() {
  stop_ = true;
  wake_.notify_all();
  if (thread_) thread_->wait();
}

LiveSnapshot LiveCapture::snapshot() const {
  std::lock_guard lock(mutex_);
  LiveSnapshot s = snapshot_;
  if (last_frame_host_us_ > 0) {
    s.since_last_frame_s = static_cast<double>(host_now_us() - last_frame_host_us_) * 1e-6;
  }
  return s;
}

PreflightInput LiveCapture::preflight_input() const {
  const LiveSnapshot s = snapshot();
  PreflightInput in;
  in.sensor_open = s.sensor_open;
  in.sensor_error = s.error;
  in.since_last_frame_s = s.since_last_frame_s;
  in.tracker_running = s.sensor_open && s.frames > 0;
  in.bodies_in_view = s.bodies_in_view;
  in.a = s.a_centre;
  in.b = s.b_centre;
  return in;
}

void LiveCapture::attach(std::shared_ptr<Recorder> recorder,
                         const std::filesystem::path& depth_file) {
  std::lock_guard lock(mutex_);
  recorder_ = std::move(recorder);
  restart_ = true;
  snapshot_.recording = recorder_ != nullptr;
  depth_wanted_ = depth_file;
  depth_phase_ = depth_file.empty() ? DepthPhase::None : DepthPhase::Asked;
  depth_why_.clear();
  depth_outcome_ = {};
  if (!depth_file.empty() && !options_.depth) {
    depth_phase_ = DepthPhase::Abandoned;
    depth_why_ = "no depth stream of PairLab's to keep";
  }
}

std::shared_ptr<Recorder> LiveCapture::detach() {
  std::lock_guard lock(mutex_);
  snapshot_.recording = false;
  depth_outcome_ = {};
  if (!depth_wanted_.empty()) {
    if (depth_phase_ == DepthPhase::Kept) {
      depth_outcome_.file = depth_wanted_;
    } else {
      depth_outcome_.not_kept = depth_phase_ == DepthPhase::Abandoned
                                    ? depth_why_
                                    : "the take ended before its depth began";
    }
  }
  // The capture thread ends the file before its next read.
  depth_wanted_.clear();
  depth_phase_ = DepthPhase::None;
  return std::move(recorder_);
}

TakeDepth LiveCapture::take_depth() const {
  std::lock_guard lock(mutex_);
  if (depth_wanted_.empty()) return depth_outcome_;
  TakeDepth now;
  if (depth_phase_ == DepthPhase::Kept) now.file = depth_wanted_;
  if (depth_phase_ == DepthPhase::Abandoned) now.not_kept = depth_why_;
  return now;
}

void LiveCapture::add_sink(std::shared_ptr<FrameSink> sink) {
  std::lock_guard lock(mutex_);
  sinks_.push_back(std::move(sink));
}

void LiveCapture::remove_sink(const FrameSink* sink) {
  std::lock_guard lock(mutex_);
  std::erase_if(sinks_, [&](const auto& s) { return s.get() == sink; });
}

void LiveCapture::perform(const std::string& cell_query) {
  std::lock_guard lock(mutex_);
  perform_query_ = cell_query;
  perform_pending_ = true;
}

void LiveCapture::run_perform() {
  std::string query;
  {
    std::lock_guard lock(mutex_);
    if (!perform_pending_) return;
    perform_pending_ = false;
    query = perform_query_;
  }
  std::string performing;
  std::string error;
  try {
    if (tracker_->perform(query)) performing = query;
  } catch (const std::exception& e) {
    // A refused cell leaves the device streaming; a lost device shows at the next read.
    error = e.what();
  }
  std::lock_guard lock(mutex_);
  snapshot_.performing = performing;
  snapshot_.perform_error = error;
}

// Under mutex_. Whether the take must wait for a later frame, so that its first frame is the
// depth file's first.
bool LiveCapture::take_waits_for_depth() {
  switch (depth_phase_) {
    case DepthPhase::Asked:
      return true;  // the file has not begun: this frame is not in it
    case DepthPhase::Begun:
      depth_phase_ = DepthPhase::Kept;
      depth_open_kept_ = true;
      return false;
    case DepthPhase::None:
    case DepthPhase::Kept:
    case DepthPhase::Abandoned:
      return false;
  }
  return false;
}

void LiveCapture::handle(const BodyFrame& frame) {
  bool restart;
  std::shared_ptr<Recorder> recorder;
  std::vector<std::shared_ptr<FrameSink>> sinks;
  {
    std::lock_guard lock(mutex_);
    // A frame read while a perform request waits was made before the performers were told:
    // it belongs to the last performance, not to the take the request starts.
    const bool before_performance = perform_pending_;
    const bool not_yet = before_performance || (recorder_ && take_waits_for_depth());
    restart = restart_ && !not_yet;
    if (restart) restart_ = false;
    if (!not_yet) recorder = recorder_;
    sinks = sinks_;
  }
  if (restart) assigner_->restart_take();
  PairedFrame paired = assigner_->assign(frame);
  if (recorder || !sinks.empty()) {
    CapturedFrame captured{paired, frame.sequence, frame.device_time_us, frame.host_time_us,
                           frame.bodies};
    if (recorder) recorder->offer(captured);
    for (const auto& sink : sinks) sink->offer(captured);
  }
  {
    std::lock_guard lock(mutex_);
    ++snapshot_.frames;
    last_frame_host_us_ = frame.host_time_us > 0 ? frame.host_time_us : host_now_us();
    snapshot_.bodies_in_view = static_cast<int>(frame.bodies.size());
    snapshot_.a_centre = body_centre(paired.frame.a);
    snapshot_.b_centre = body_centre(paired.frame.b);
    snapshot_.take_report = assigner_->report();
    snapshot_.depth = frame.depth;
    snapshot_.latest = std::move(paired);
  }
  if (options_.on_frame) options_.on_frame();
}

void LiveCapture::run_depth() {
  if (!options_.depth) return;
  std::filesystem::path wanted;
  DepthPhase phase;
  bool perform_waits;
  {
    std::lock_guard lock(mutex_);
    wanted = depth_wanted_;
    phase = depth_phase_;
    perform_waits = perform_pending_;
  }
  // The file no take wants any more ends; deleted unless a take kept it.
  if (!depth_open_.empty() && (wanted != depth_open_ || phase == DepthPhase::Abandoned)) {
    options_.depth->stop(!depth_open_kept_);
    depth_open_.clear();
    depth_open_kept_ = false;
  }
  // Not before the performers are told: every frame of the file is of the take's performance.
  if (phase != DepthPhase::Asked || wanted.empty() || perform_waits || !tracker_) return;
  std::string why;
  try {
    options_.depth->start(wanted);
  } catch (const std::exception& e) {
    why = e.what();
  }
  std::lock_guard lock(mutex_);
  if (why.empty()) {
    depth_open_ = wanted;
    depth_open_kept_ = false;
  }
  if (depth_wanted_ != wanted || depth_phase_ != DepthPhase::Asked) return;  // detached meanwhile
  if (!why.empty()) {
    depth_phase_ = DepthPhase::Abandoned;
    depth_why_ = why;
    return;
  }
  depth_phase_ = DepthPhase::Begun;
}

void LiveCapture::give_up_depth(const std::string& why) {
  std::lock_guard lock(mutex_);
  if (depth_phase_ == DepthPhase::Asked || depth_phase_ == DepthPhase::Begun) {
    depth_phase_ = DepthPhase::Abandoned;
    depth_why_ = why;
  }
}

void LiveCapture::read_frame() {
  try {
    if (auto frame = tracker_->next_frame(options_.frame_wait)) handle(*frame);
  } catch (const std::exception& e) {
    const std::string why = e.what();
    tracker_.reset();  // a depth file under way ends with its stream
    give_up_depth("the device was lost before the take's depth began: " + why);
    {
      std::lock_guard lock(mutex_);
      snapshot_.sensor_open = false;
      snapshot_.error = why;
      snapshot_.bodies_in_view = 0;
      snapshot_.a_centre.reset();
      snapshot_.b_centre.reset();
      ++snapshot_.disconnects;
    }
    if (options_.on_device_lost) options_.on_device_lost(why);
  }
}

void LiveCapture::run() {
  while (!stop_) {
    if (!tracker_) {
      run_depth();  // a file that ended with its stream is still to be let go of
      try {
        tracker_ = factory_();
        // Who is who survives a reconnect when the layout is the same.
        if (!assigner_ || assigner_->layout().name != tracker_->layout().name) {
          assigner_ = std::make_unique<PairAssigner>(tracker_->layout(), options_.pairing);
        }
        std::lock_guard lock(mutex_);
        perform_pending_ = !perform_query_.empty();
        snapshot_.sensor_open = true;
        snapshot_.description = tracker_->description();
        snapshot_.tracker = tracker_->name();
        snapshot_.layout = tracker_->layout().name;
        snapshot_.error.clear();
      } catch (const std::exception& e) {
        {
          std::lock_guard lock(mutex_);
          snapshot_.sensor_open = false;
          snapshot_.error = e.what();
        }
        std::unique_lock lock(wake_mutex_);
        wake_.wait_for(lock, options_.reconnect_every, [&] { return stop_.load(); });
        continue;
      }
    }
    run_perform();
    run_depth();
    read_frame();
  }
  tracker_.reset();
  // Nothing comes after the capture: a file no take kept goes (a take under way was detached
  // first by its session; otherwise its recorder ends with the frames it has).
  if (!depth_open_.empty()) options_.depth->stop(!depth_open_kept_);
}

}  // namespace pairlab::capture
