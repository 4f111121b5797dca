// Clips: annotating takes. A take table with filters (participant, hands, height, status,
// flags, annotator, disagreement; interrupted takes hidden unless asked for) and columns for the
// suggested and the annotated contact frame; for the selected take the skeleton viewer, the
// timeline and the hand-to-hand distance plot with the contact marker and trim handles to drag;
// buttons and keys for hands, flags, trim and accept/reject; undo and redo of every edit before it
// is saved; the annotator's name asked at the first edit ever, remembered (QSettings) and
// switchable.
//
// Keys: Left/Right one frame, Shift+Left/Right ten, Space play (the timeline's keys);
// J jump to the suggested contact; C contact here; 1 2 3 hand of A L R B; 7 8 9 hand of B
// L R B; [ ] trim start/end here; G O S N T flags glitch, occlusion, swapped, incomplete,
// other; A accept, X reject; Ctrl+Z undo, Ctrl+Y or Ctrl+Shift+Z redo, Ctrl+S save; Down / Up
// next / previous clip; Enter save and next. They work while the clip list has the focus (it
// keeps only Up/Down and Page Up/Down); each clip opens at its contact frame (the draft's, else
// the suggestion's). The list of keys the Help sheet shows is shortcuts.cpp.
//
// The page is a view: what it shows and the rules of the drafts are the clip review workspace's
// (annotate/clip_review.h: an annotate::AnnotationDraft per take until saved, so moving to
// another take and back keeps its edits and undo; the filters; the review state), the list is
// a ClipTableModel over it. Saving appends one version through the library's validation, and
// only when something changed; a version the same annotator saved elsewhere meanwhile is shown
// as a conflict, never silently superseded. Takes with unsaved edits are marked "●". Unsaved
// drafts are kept in the study file as the annotator works (DraftKeeper), offered back when the
// study opens again after a crash, and Close, Open and Quit ask to save or discard them
// (maybeSave). Rows and frames load on workers; saves, discards and adjudications are written
// by a StudyWriter (a worker with its own connection) while the window keeps answering.
//
// Its sources: clips_page.cpp (the study, the list, the shown clip), clips_page_layout.cpp (the
// widgets), clips_page_writes.cpp (save, conflicts, adjudication, discard, kept drafts),
// clips_page_keys.cpp (the edits behind the buttons and keys, the keys).
#pragma once

#include <QString>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "annotate/clip_review.h"
#include "annotate/draft.h"
#include "app/studio/clip_table_model.h"
#include "app/studio/page.h"
#include "dataset/study.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QTableView;

namespace pairlab::studio {

class BackgroundTask;
class DraftKeeper;
class StudyWriter;
class DistancePlot;
class SkeletonView;
class Timeline;

class ClipsPage : public Page {
  Q_OBJECT
 public:
  // The list's columns (ClipsPage::Key, ...).
  using Column = ClipTableModel::Column;
  static constexpr Column Key = ClipTableModel::Key;
  static constexpr Column Status = ClipTableModel::Status;
  static constexpr Column Unsaved = ClipTableModel::Unsaved;
  static constexpr Column Disagree = ClipTableModel::Disagree;
  static constexpr Column Flags = ClipTableModel::Flags;
  static constexpr Column Hands = ClipTableModel::Hands;
  static constexpr Column Annotated = ClipTableModel::Annotated;
  static constexpr Column Suggested = ClipTableModel::Suggested;
  static constexpr Column Persons = ClipTableModel::Persons;
  static constexpr Column Height = ClipTableModel::Height;

  explicit ClipsPage(QWidget* parent = nullptr);
  ~ClipsPage() override;
  void setDocument(StudyDocument* document) override;
  // Save / Discard / Cancel for the unsaved drafts, if any (a modal box "unsavedDraftsBox").
  bool maybeSave() override;

  // The annotator name remembered across restarts (QSettings "clips/annotator"); a page takes
  // it when a study opens. Empty: asked with a dialog at the first edit.
  static QString rememberedAnnotator();
  // A frame number, "-" for none: the page's way to show a contact or trim frame.
  static QString frameText(const std::optional<int>& frame);
  static void setRememberedAnnotator(const QString& name);
  QString annotator() const { return me(); }
  // Asks to save or discard the current annotator's unsaved drafts first (false on Cancel),
  // then every take's draft starts again from the new annotator's saved version and that
  // annotator's kept drafts are offered back. The name is remembered.
  bool switchAnnotator(const QString& name);

  QTableView* table() const { return table_; }
  ClipTableModel* model() const { return model_; }
  const annotate::ClipReviewWorkspace& workspace() const { return workspace_; }
  QComboBox* participantFilter() const { return participant_; }
  QComboBox* handsFilter() const { return hands_; }
  QComboBox* heightFilter() const { return height_; }
  QComboBox* statusFilter() const { return status_; }
  QComboBox* flagFilter() const { return flag_; }
  QComboBox* annotatorFilter() const { return annotator_; }
  QCheckBox* disagreementFilter() const { return disagreement_; }
  // Unchecked by default: interrupted takes are not in the annotator's list (the count is).
  QCheckBox* interruptedFilter() const { return interrupted_; }
  SkeletonView* skeletonView() const { return view_; }
  Timeline* timeline() const { return timeline_; }
  DistancePlot* plot() const { return plot_; }
  QLabel* editState() const { return edit_state_; }
  int visibleRows() const;

  bool selectTake(Id take_id);
  // Selects the take (clearing filters that hide it) and gives the list the focus; the clip
  // opens at its contact frame. The way in from the Takes page.
  void openTake(Id take_id);
  // The next / previous visible clip in the list; false at the end.
  bool nextClip();
  bool previousClip();
  // Saves the shown clip (if changed) and moves to the next; false when the save failed.
  bool saveAndNext();
  QLabel* handsWarning() const { return hands_warning_; }
  Id shownTakeId() const { return shown_take_; }
  bool loading() const;
  // The draft of the shown take (nullptr when none).
  const annotate::AnnotationDraft* draft() const;
  const annotate::AnnotationDraft* draftOf(Id take_id) const;
  bool hasUnsavedDraft(Id take_id) const;
  int unsavedDrafts() const;
  // The keeper of this study's drafts (tests wait for it to be idle); nullptr without a study.
  const DraftKeeper* keeper() const { return keeper_.get(); }
  // The page's writes (tests see a save waiting); nullptr without a study.
  const StudyWriter* writer() const { return writer_.get(); }
  std::optional<int> suggestedContact() const { return suggested_contact_; }

  // The edits behind the buttons and keys. Each asks for the annotator's name first if needed.
  void setContact(int frame);
  void setContactHere();
  void jumpToSuggestedContact();
  void setHandA(Hand hand);
  void setHandB(Hand hand);
  void toggleFlag(QualityFlag flag);
  void setTrimStartHere();
  void setTrimEndHere();
  void setAccepted(std::optional<bool> accepted);
  void undo();
  void redo();
  // The shown clip's annotators' versions, one chosen (and amended) for training (D).
  void adjudicateShown();
  // Writes the shown take's draft as a new version if it changed; false (with an error dialog,
  // or after Cancel on the conflict box "draftConflictBox") when nothing was saved.
  bool save();

 signals:
  void takeShown(Id take_id);
  void rowsLoaded();
  void saved(Id take_id);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;
  // Arriving on the page (from the page list, a menu) gives the clip list the focus, so the
  // first J or C is the page's.
  void showEvent(QShowEvent* event) override;

 private:
  using Row = annotate::ClipRow;
  struct LoadedRows;
  struct LoadedTake;
  struct Written;
  void loadRows();
  void fillTable();
  void applyFilter();
  void onCurrentRowChanged();
  void startLoad();
  void showFrame(int frame);
  void showDraft();
  annotate::AnnotationDraft* editableDraft();
  void ensureShownDraft();
  void edit(const std::function<void(annotate::AnnotationDraft&)>& change);
  void draftChanged(Id take_id);
  void updateMarker(Id take_id);
  void updateAnnotatorLabel();
  void askAnnotatorName();
  bool saveTake(Id take_id);
  bool resolveConflict(Id take_id, const annotate::DraftConflict& conflict);
  bool saveAll();
  void discardAll();
  // While a write waits (StudyWriter) the window answers, but edits and writes wait: true (and
  // says so) then.
  bool refuseWhileWriting();
  void offerKeptDrafts(unsigned generation);
  QString takeKey(Id take_id) const;
  QString me() const { return QString::fromStdString(workspace_.annotator()); }
  // After the rows are read again: the shown clip is read again when the file has more of it.
  void reloadShownIfStale();
  // After a refresh: the take stays current, also when the filters now hide it.
  void keepCurrent(Id take_id);
  bool moveClip(int delta);
  // Tells the document which takes have unsaved edits (the Grid and Takes pages show them).
  void publishUnsaved();

  StudyDocument* document_ = nullptr;
  unsigned document_generation_ = 0;         // bumped by setDocument: late callbacks check it
  annotate::ClipReviewWorkspace workspace_;  // the rows, the drafts and their annotator
  std::unique_ptr<DraftKeeper> keeper_;
  std::unique_ptr<StudyWriter> writer_;  // every write of the page, off the GUI thread
  QTableView* table_;
  ClipTableModel* model_;
  QComboBox* participant_;
  QComboBox* hands_;
  QComboBox* height_;
  QComboBox* status_;
  QComboBox* flag_;
  QComboBox* annotator_;
  QCheckBox* disagreement_;
  QCheckBox* interrupted_;
  QLabel* count_;
  QLabel* info_;
  QLabel* edit_state_;
  QLabel* hands_warning_;
  QLabel* keep_state_;
  QLabel* me_label_;
  QPushButton* adjudicate_;
  SkeletonView* view_;
  Timeline* timeline_;
  DistancePlot* plot_;
  std::vector<QPushButton*> hand_a_buttons_;
  std::vector<QPushButton*> hand_b_buttons_;
  std::vector<QPushButton*> flag_buttons_;
  QPushButton* accept_;
  QPushButton* reject_;
  QPushButton* undo_;
  QPushButton* redo_;
  QPushButton* save_;
  BackgroundTask* row_loader_;
  // The takes changed while their rows were being read: read them again once that read ends.
  bool rows_again_ = false;
  BackgroundTask* loader_;
  Id wanted_take_ = 0;
  Id attempted_take_ = 0;
  Id shown_take_ = 0;
  std::vector<Frame> frames_;
  std::optional<int> suggested_contact_;
};

}  // namespace pairlab::studio
