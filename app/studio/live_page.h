// The Live page: a stored model plays person B against the person in front of the sensor, at
// the sensor's rate, as `pairlab live` does (live::LiveRun over the live/ library): A as
// tracked and B as generated drawn together on the depth picture, the predicted contact as a
// countdown and a marker, latency and drop counters, every pose published over ZeroMQ for a
// robot (docs/live.md), and Record to store the live take.
//
// Threads: the run is built and stopped in BackgroundTasks (OpenNI2, binding the endpoint,
// joining the capture and partner threads); the GUI thread only pulls LiveRun::view() on a
// 33 ms timer and paints the latest message.
#pragma once

#include <QTimer>
#include <memory>
#include <optional>

#include "app/studio/page.h"
#include "live/live_run.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace pairlab::studio {

class BackgroundTask;
class LiveView;

class LivePage : public Page {
  Q_OBJECT
 public:
  explicit LivePage(QWidget* parent = nullptr);
  ~LivePage() override;
  void setDocument(StudyDocument* document) override;

  // Starts the live partner with the chosen model, cell and device; with `record`, the live
  // take is stored (needs a cell: its participants and condition). Refused (false) while
  // a run is on or being started or stopped.
  bool startLive(bool record);
  void stopLive();
  bool running() const { return run_ != nullptr; }
  bool busy() const;

  // Lists the study's stored models again (a run may have finished on the Train page).
  void fillModels();
  bool selectModel(Id model_id);

  const std::optional<live::LiveRunView>& lastView() const { return view_; }
  const std::optional<live::LiveRunResult>& lastResult() const { return result_; }
  LiveView* liveView() const { return live_; }
  QComboBox* modelBox() const { return model_; }
  QComboBox* cellBox() const { return cell_; }
  QLineEdit* uriEdit() const { return uri_; }
  QLineEdit* publishEdit() const { return publish_; }
  QPushButton* startButton() const { return start_; }
  QPushButton* recordButton() const { return record_; }
  QPushButton* stopButton() const { return stop_; }
  QLabel* contactLabel() const { return contact_; }
  QLabel* countersLabel() const { return counters_; }
  QLabel* statusLabel() const { return status_; }

  static constexpr const char* kDefaultPublish = "tcp://127.0.0.1:5555";

 signals:
  void started();
  void stopped();

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void fillCells();
  void cellChanged();
  void onTimer();
  void showView(const live::LiveRunView& view);
  void updateControls();
  // Empties the picture, the contact and the counters (after Stop, for another study).
  void clearShown();

  StudyDocument* document_ = nullptr;
  unsigned document_generation_ = 0;  // bumped when the study changes: late results check it
  std::shared_ptr<live::LiveRun> run_;
  std::optional<live::LiveRunView> view_;
  std::optional<live::LiveRunResult> result_;
  long long shown_seq_ = -1;
  const void* shown_depth_ = nullptr;
  QTimer timer_;
  BackgroundTask* starter_;
  BackgroundTask* stopper_;

  QComboBox* model_;
  QComboBox* cell_;
  QLineEdit* uri_;
  QLineEdit* publish_;
  QPushButton* start_;
  QPushButton* record_;
  QPushButton* stop_;
  LiveView* live_;
  QLabel* contact_;
  QLabel* counters_;
  QLabel* status_;
};

}  // namespace pairlab::studio
