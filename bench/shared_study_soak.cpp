// One shared study under a recording day's load, on each study location given: a recorder at
// 30 fps with two persons (capture::Recorder, as `pairlab record` runs it) and four
// annotators, each with a connection of their own, saving annotation versions back to back,
// for SECONDS. Afterwards everything is read back through a fresh connection: every frame the
// recorder acknowledged and every annotation version add_annotation() returned must be there.
// Prints per location: frames and annotation versions acknowledged, lost, dropped, and p50/p99
// of frame commit latency (arrival -> commit) and of an annotation write.
//
//   shared_study_soak SECONDS LOCATION...   (bench/shared_study_soak.sh runs it: file + server)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "capture/body_tracker.h"
#include "capture/recorder.h"
#include "dataset/study.h"
#include "dataset/study_location.h"

namespace {

using namespace pairlab;
using Clock = std::chrono::steady_clock;

constexpr int kAnnotators = 4;
constexpr int kJoints = 25;

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto at = static_cast<std::size_t>(p * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(at, values.size() - 1)];
}

Pose moving_pose(int frame, int person) {
  Pose pose(kJoints);
  for (int j = 0; j < kJoints; ++j) {
    pose.position.col(j) = Eigen::Vector3f(0.1f * j + 0.001f * frame - 0.5f * person,
                                           1.0f + 0.03f * j, 2.5f - 0.02f * j + 0.0001f * frame);
    pose.state[j] = JointState::Tracked;
  }
  return pose;
}

Take a_take(const std::string& key, Id a, Id b) {
  Take take;
  take.key = key;
  take.participant_a = a;
  take.participant_b = b;
  take.hands = HandCombination{Hand::Right, Hand::Left};
  take.height = Height::High;
  take.source = TakeSource::Virtual;
  take.source_detail = "shared_study_soak";
  return take;
}

struct Result {
  long long frames_acknowledged = 0, frames_stored = 0, frames_dropped = 0;
  long long annotations_acknowledged = 0, annotations_lost = 0;
  double frame_p50_ms = 0, frame_p99_ms = 0, frame_max_ms = 0;
  double annotation_p50_ms = 0, annotation_p99_ms = 0;
};

Result soak(const std::string& location, double seconds) {
  Id a = 0, b = 0;
  std::vector<Id> annotated;  // takes the annotators work on, recorded before
  {
    Study study = Study::create(location, {});
    Participant p;
    p.code = "P01";
    p.height_m = 1.62;
    a = study.add_participant(p);
    p.code = "P02";
    p.height_m = 1.85;
    b = study.add_participant(p);
    for (int t = 0; t < 8; ++t) {
      std::vector<Frame> frames(150);
      for (int f = 0; f < 150; ++f) {
        frames[f].index = f;
        frames[f].time_s = f / 30.0;
        frames[f].a = moving_pose(f, 0);
        frames[f].b = moving_pose(f, 1);
      }
      annotated.push_back(study.add_take(a_take("earlier-" + std::to_string(t), a, b), frames));
    }
  }

  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::vector<long long> arrivals;  // host_time_us of each pushed frame, in push order
  std::vector<double> frame_ms;
  long long seen_committed = 0;
  capture::RecorderOptions options;
  options.fps = 30.0;
  options.on_commit = [&](const capture::RecorderStats& stats) {
    const long long now = capture::host_now_us();
    std::lock_guard lock(mutex);
    // Frames commit in push order (a dropped frame, reported as such, would shift this).
    for (long long i = seen_committed;
         i < stats.committed && i < static_cast<long long>(arrivals.size()); ++i) {
      frame_ms.push_back(static_cast<double>(now - arrivals[static_cast<std::size_t>(i)]) * 1e-3);
    }
    seen_committed = stats.committed;
  };
  capture::Recorder recorder(location, a_take("live", a, b), options);

  struct Annotator {
    std::vector<double> write_ms;
    std::map<Id, int> versions;  // take -> versions acknowledged
    std::string error;
  };
  std::vector<Annotator> annotators(kAnnotators);
  std::vector<std::thread> threads;
  for (int n = 0; n < kAnnotators; ++n) {
    threads.emplace_back([&, n] {
      Annotator& me = annotators[static_cast<std::size_t>(n)];
      try {
        Study study = Study::open(location);
        for (int i = 0; !stop; ++i) {
          Annotation note;
          note.take_id = annotated[static_cast<std::size_t>((n * 3 + i) % annotated.size())];
          note.annotator = "annotator-" + std::to_string(n);
          note.contact_frame = 20 + (i * 7 + n) % 100;
          note.hand_a = Hand::Right;
          note.hand_b = Hand::Left;
          const auto start = Clock::now();
          study.add_annotation(note);
          me.write_ms.push_back(
              std::chrono::duration<double, std::milli>(Clock::now() - start).count());
          ++me.versions[note.take_id];
        }
      } catch (const std::exception& e) {
        me.error = e.what();
      }
    });
  }

  // The sensor: a frame every 1/30 s on the steady clock, whatever the writers do.
  const auto begin = Clock::now();
  const auto period = std::chrono::microseconds(33333);
  for (int f = 0; Clock::now() - begin < std::chrono::duration<double>(seconds); ++f) {
    std::this_thread::sleep_until(begin + f * period);
    Frame frame;
    frame.index = f;
    frame.time_s = f / 30.0;
    frame.host_time_us = capture::host_now_us();
    frame.a = moving_pose(f, 0);
    frame.b = moving_pose(f, 1);
    {
      std::lock_guard lock(mutex);
      arrivals.push_back(frame.host_time_us);
    }
    recorder.push(frame);
  }
  recorder.finish();
  stop = true;
  for (auto& t : threads) t.join();
  for (const auto& annotator : annotators) {
    if (!annotator.error.empty()) {
      std::fprintf(stderr, "shared_study_soak: an annotator failed: %s\n", annotator.error.c_str());
      std::exit(1);
    }
  }

  Result r;
  const capture::RecorderStats stats = recorder.stats();
  r.frames_acknowledged = stats.committed;
  r.frames_dropped = stats.dropped;
  std::vector<double> annotation_ms;
  for (const auto& annotator : annotators) {
    annotation_ms.insert(annotation_ms.end(), annotator.write_ms.begin(), annotator.write_ms.end());
  }
  // Read back through a connection of its own, as any other station would.
  Study reader = Study::open(location, StudyAccess::ReadOnly);
  r.frames_stored = static_cast<long long>(reader.frames(recorder.take_id()).size());
  for (int n = 0; n < kAnnotators; ++n) {
    for (const auto& [take, count] : annotators[static_cast<std::size_t>(n)].versions) {
      r.annotations_acknowledged += count;
      const auto current = reader.current_annotation(take, "annotator-" + std::to_string(n));
      const int stored = current ? current->version : 0;
      r.annotations_lost += std::max(0, count - stored);
    }
  }
  {
    std::lock_guard lock(mutex);
    r.frame_p50_ms = percentile(frame_ms, 0.50);
    r.frame_p99_ms = percentile(frame_ms, 0.99);
    r.frame_max_ms = frame_ms.empty() ? 0 : *std::max_element(frame_ms.begin(), frame_ms.end());
  }
  r.annotation_p50_ms = percentile(annotation_ms, 0.50);
  r.annotation_p99_ms = percentile(annotation_ms, 0.99);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: shared_study_soak SECONDS LOCATION...\n");
    return 2;
  }
  const double seconds = std::atof(argv[1]);
  if (seconds <= 0) {
    std::fprintf(stderr, "shared_study_soak: SECONDS must be a positive number\n");
    return 2;
  }
  std::printf("%-8s %10s %6s %7s %12s %12s %12s %6s %14s %14s\n", "engine", "frames", "lost",
              "dropped", "frame p50", "frame p99", "frame max", "ann.", "ann. lost",
              "ann. p50/p99");
  bool ok = true;
  for (int i = 2; i < argc; ++i) {
    const std::string location = argv[i];
    const bool server = StudyLocation::is_server_text(location);
    try {
      const Result r = soak(location, seconds);
      const long long frames_lost = r.frames_acknowledged - r.frames_stored;
      std::printf(
          "%-8s %10lld %6lld %7lld %9.1f ms %9.1f ms %9.1f ms %6lld %14lld %6.1f/%5.1f ms\n",
          server ? "server" : "file", r.frames_acknowledged, frames_lost, r.frames_dropped,
          r.frame_p50_ms, r.frame_p99_ms, r.frame_max_ms, r.annotations_acknowledged,
          r.annotations_lost, r.annotation_p50_ms, r.annotation_p99_ms);
      std::fflush(stdout);
      ok = ok && frames_lost == 0 && r.annotations_lost == 0 && r.frames_dropped == 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "shared_study_soak: %s: %s\n", location.c_str(), e.what());
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
