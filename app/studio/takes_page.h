// Takes: the study's takes in a filterable table (participant, hands, height, status, source)
// and, for the selected take, the skeleton viewer and the timeline. Frames load on a worker
// with its own Study connection; when the selection moves on during a load, only the latest
// selection is loaded next (the window never waits for a stale one). Each take's versions of its
// frames (as recorded, and each retrack: which tracker, when) are listed above the viewer; the
// user switches the version in use there (written on the StudyWriter's worker) and runs
// "Retrack…" (capture::retrack_take) as a long job with progress and cancel.
#pragma once

#include <QList>
#include <memory>
#include <vector>

#include "app/studio/page.h"
#include "dataset/study.h"

class QComboBox;
class QLabel;
class QLayout;
class QProgressBar;
class QPushButton;
class QTableView;
class QToolButton;

namespace pairlab::studio {

class BackgroundTask;
class SkeletonView;
class StudyWriter;
class TakeFilterModel;
class TakeModel;
class Timeline;

class TakesPage : public Page {
  Q_OBJECT
 public:
  explicit TakesPage(QWidget* parent = nullptr);
  ~TakesPage() override;
  void setDocument(StudyDocument* document) override;

  TakeModel* takeModel() const { return takes_; }
  TakeFilterModel* filterModel() const { return filter_; }
  QTableView* tableView() const { return table_; }
  SkeletonView* skeletonView() const { return view_; }
  Timeline* timeline() const { return timeline_; }
  QComboBox* participantFilter() const { return participant_; }
  QComboBox* handsFilter() const { return hands_; }
  QComboBox* heightFilter() const { return height_; }
  QComboBox* statusFilter() const { return status_; }
  QComboBox* sourceFilter() const { return source_; }

  // Selects a take in the table (clearing filters that hide it); loading follows.
  bool selectTake(Id take_id);
  // Only the takes of these plan cells (a grid cell), labelled "P01–P02 RR-high"; the other
  // filters are cleared. The first of them is selected.
  void showCells(const std::vector<Id>& plan_cells, const QString& label);
  void clearCells();
  QString cellLabel() const;
  // Enter, a double-click or "Open in Clips": openInClipsRequested for the selected take.
  void openSelectedInClips();
  QPushButton* openInClipsButton() const { return open_in_clips_; }
  // The take whose frames are shown (0: none yet) and its frames.
  Id shownTakeId() const { return shown_take_; }
  const std::vector<Frame>& frames() const { return frames_; }
  // True while frames are being read.
  bool loading() const;

  // The shown take's versions of its frames (data: the version number), the one in use current.
  QComboBox* frameVersions() const { return versions_; }
  const std::vector<FrameVersion>& shownVersions() const { return versions_shown_; }
  // Makes `version` the one the shown take reads (on the writer's worker); its frames reload.
  bool useFrameVersion(int version);
  QPushButton* retrackButton() const { return retrack_; }
  QPushButton* cancelRetrackButton() const { return cancel_retrack_; }
  // Tracks the shown take's recorded depth again (a long job; the new version is not in use).
  void retrackShownTake();
  bool retracking() const;
  // What the last retrack said, under the versions (the takes it marked interrupted, the depth
  // it finished, the frames without depth, the version stored, or why it stopped), kept until
  // the user retracks again, chooses a version or moves to another take; empty: nothing.
  QString retrackResultText() const;
  QLabel* retrackResult() const { return retrack_result_; }

 signals:
  // After the frames of a take are on screen (tests, screenshots wait for it).
  void takeShown(Id take_id);
  // A retrack ended: stored a new version (true) or failed or was cancelled (false).
  void retrackEnded(bool stored);
  void openInClipsRequested(Id take_id);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  // The table keeps Up/Down (previous/next take); the page's keys (frames, play, Enter) reach
  // the page even while the table has the focus.
  bool eventFilter(QObject* watched, QEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void refresh();
  // Gives the list the width its columns need (within the page), so none is cut off.
  void fitListToColumns();
  void fillFilterControls();
  void applyFilter();
  void onCurrentRowChanged();
  void requestTake(Id take_id);
  void startLoad();
  void showFrame(int frame);
  void refreshReviews();
  void showVersions(std::vector<FrameVersion> versions, const Take& take);
  // The versions row (takes_page_retrack.cpp): the box, Retrack…, its progress and Cancel, and
  // the line of what the retrack said.
  QLayout* buildVersionsRow();
  struct RetrackSaid;
  void retrackDone(const QString& failure);
  // The shown take's versions read again (the study changed: another window or program may
  // have retracked it or chosen other frames); its frames load again when those in use changed.
  void refreshShownVersions();
  void clearRetrackResult();
  bool handlePageKey(int key, Qt::KeyboardModifiers modifiers);

  StudyDocument* document_ = nullptr;
  TakeModel* takes_;
  TakeFilterModel* filter_;
  QTableView* table_;
  QComboBox* participant_;
  QComboBox* hands_;
  QComboBox* height_;
  QComboBox* status_;
  QComboBox* source_;
  QLabel* count_;
  QLabel* cell_label_;
  QToolButton* clear_cells_;
  QPushButton* open_in_clips_;
  QLabel* info_;
  SkeletonView* view_;
  Timeline* timeline_;
  BackgroundTask* loader_;
  QComboBox* versions_;
  QPushButton* retrack_;
  QPushButton* cancel_retrack_;
  QProgressBar* retrack_progress_;
  BackgroundTask* retracker_;
  QLabel* retrack_result_;
  BackgroundTask* versions_loader_;
  bool versions_stale_ = false;
  std::shared_ptr<RetrackSaid> retrack_said_;  // the job under way's
  Id retrack_said_take_ = 0;                   // the take the line is about
  std::unique_ptr<StudyWriter> writer_;
  std::vector<FrameVersion> versions_shown_;
  Id wanted_take_ = 0;     // the selection
  Id attempted_take_ = 0;  // the last one a load was started for
  Id shown_take_ = 0;
  std::vector<Frame> frames_;
};

}  // namespace pairlab::studio
