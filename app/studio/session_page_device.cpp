// The Session page's device and preview: the devices listed, the preflight, the live view and
// its counters, and a take replayed.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QShowEvent>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include "app/studio/background_task.h"
#include "app/studio/live_view.h"
#include "app/studio/prompt_view.h"
#include "app/studio/session_page.h"
#include "app/studio/session_tables.h"
#include "app/studio/study_document.h"
#include "app/studio/study_settings.h"
#include "capture/device_list.h"
#include "capture/virtual_tracker.h"
#include "dataset/errors.h"
#include "dataset/study.h"

namespace pairlab::studio {

using capture::SessionState;

void SessionPage::setDeviceUri(const QString& uri) {
  uri_->setCurrentText(uri);
}

QString SessionPage::deviceUri() const {
  return uri_->currentText().trimmed();
}

bool SessionPage::listingDevices() const {
  return lister_->running();
}

void SessionPage::refreshDevices() {
  if (lister_->running() || worker_ || opener_->running()) return;
  lister_->run<capture::DeviceListing>(
      [](TaskContext&) { return capture::list_devices(true); },
      [this](capture::DeviceListing listing) {
        const QString current = uri_->currentText();
        uri_->clear();
        uri_->addItem(QString::fromLatin1(kDefaultUri));
        for (const auto& device : listing.devices) {
          const QString uri = QString::fromStdString(device.uri);
          if (uri_->findText(uri) < 0) {
            uri_->addItem(uri);
            uri_->setItemData(uri_->count() - 1,
                              QString::fromStdString(device.vendor + " " + device.name),
                              Qt::ToolTipRole);
          }
        }
        uri_->setCurrentText(current);
        if (!listing.openni_error.empty())
          status_->setText(tr("OpenNI2: %1").arg(QString::fromStdString(listing.openni_error)));
        else if (!worker_)
          status_->setText(
              tr("%1 OpenNI2 device(s), %2 Kinect(s) on USB%3")
                  .arg(listing.devices.size())
                  .arg(listing.usb.kinects.size())
                  .arg(listing.usb.warnings.empty()
                           ? QString()
                           : QStringLiteral(": ") +
                                 QString::fromStdString(listing.usb.warnings.front())));
        emit devicesListed(static_cast<int>(listing.devices.size()));
      });
  updateControls();
}

bool SessionPage::replayTake() {
  if (!worker_ || !view_ || view_->state != SessionState::Review || !view_->last_take ||
      !document_ || replayer_->running())
    return false;
  const Id take_id = view_->last_take->take_id;
  const std::filesystem::path path = document_->path();
  struct Loaded {
    std::vector<Frame> frames;
    std::string layout;
    std::string key;
    double fps = 30.0;
  };
  replayer_->run<Loaded>(
      [path, take_id](TaskContext&) {
        const Study study = Study::open(path);
        const Take take = study.take(take_id);
        return Loaded{study.frames(take_id), take.layout, take.key, take.fps > 0 ? take.fps : 30.0};
      },
      [this](Loaded loaded) {
        if (!view_ || view_->state != SessionState::Review || loaded.frames.empty()) return;
        replay_frames_ = std::move(loaded.frames);
        replay_layout_ = loaded.layout;
        replay_key_ = QString::fromStdString(loaded.key);
        replay_index_ = 0;
        replayed_frames_ = 0;
        replay_->setText(tr("Stop replay  [P]"));
        replay_timer_.start(static_cast<int>(std::lround(1000.0 / loaded.fps)));
        onReplayTimer();
      });
  return true;
}

bool SessionPage::replaying() const {
  return replay_timer_.isActive() || replayer_->running();
}

void SessionPage::stopReplay() {
  const bool was = replay_timer_.isActive();
  replay_timer_.stop();
  replay_frames_.clear();
  replay_index_ = -1;
  replay_->setText(tr("Replay  [P]"));
  live_->setCaption({});
  if (was) {
    shown_depth_ = nullptr;
    dirty_ = true;
    emit replayFinished();
  }
}

void SessionPage::onReplayTimer() {
  if (replay_index_ < 0 || replay_index_ >= static_cast<int>(replay_frames_.size())) {
    stopReplay();
    return;
  }
  const Layout* layout = nullptr;
  try {
    layout = &layout_by_name(replay_layout_);
  } catch (const RefusedInput&) {
    stopReplay();
    return;
  }
  const Frame& frame = replay_frames_[static_cast<std::size_t>(replay_index_)];
  live_->setDepth(nullptr);
  live_->setNoSignal({});
  live_->setSkeletons(projectSkeleton(*layout, frame.a, 512, 424),
                      projectSkeleton(*layout, frame.b, 512, 424));
  live_->setCaption(tr("Replay of %1 · frame %2 / %3")
                        .arg(replay_key_)
                        .arg(replay_index_ + 1)
                        .arg(replay_frames_.size()));
  replayed_frames_ = ++replay_index_;
}

void SessionPage::showPreflight(const capture::PreflightReport& report) {
  preflight_model_->set(report.checks);
}

void SessionPage::showCounters(const capture::SessionView& view) {
  const auto& r = view.live.take_report;
  counters_->setText(
      tr("Frames: %1 from the sensor · recorded %2 · <b>dropped %3</b> · queued %4<br>"
         "Tracking lost: <b>A %5</b> frames, <b>B %6</b> frames · id changes %7 · "
         "extra bodies %8 frames · disconnects %9")
          .arg(view.live.frames)
          .arg(view.recorder.committed)
          .arg(view.recorder.dropped)
          .arg(view.recorder.queued)
          .arg(r.frames_a_absent)
          .arg(r.frames_b_absent)
          .arg(r.id_changes)
          .arg(r.frames_with_extra_bodies)
          .arg(view.live.disconnects));
}

void SessionPage::showLive(const capture::SessionView& view) {
  const auto* depth = view.live.depth.get();
  if (depth != shown_depth_) {
    shown_depth_ = depth;
    live_->setDepth(depth);
  }
  // A sensor that stopped (or a picture older than half a second) is not live: say so over the
  // last picture rather than leave skeletons that look as if someone stood still.
  if (!view.live.sensor_open || view.live.since_last_frame_s > 0.5) {
    live_->setNoSignal(
        !view.live.sensor_open ? tr("NO SIGNAL\nthe sensor is not streaming")
        : view.live.frames == 0
            ? tr("NO SIGNAL\nwaiting for the first frame")
            : tr("NO SIGNAL\nno frame for %1 s").arg(view.live.since_last_frame_s, 0, 'f', 1));
    live_->setSkeletons({}, {});
    return;
  }
  live_->setNoSignal({});
  if (!view.live.latest || view.live.layout.empty()) {
    live_->setSkeletons({}, {});
    return;
  }
  const Layout* layout = nullptr;
  try {
    layout = &layout_by_name(view.live.layout);
  } catch (const RefusedInput&) {
    live_->setSkeletons({}, {});
    return;
  }
  const int width = depth ? depth->width : 512;
  const int height = depth ? depth->height : 424;
  const Frame& frame = view.live.latest->frame;
  live_->setSkeletons(projectSkeleton(*layout, frame.a, width, height),
                      projectSkeleton(*layout, frame.b, width, height));
}

}  // namespace pairlab::studio
