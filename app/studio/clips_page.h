// Clips: annotating takes. A take table with filters (participant, hands, height, status,
// flags, annotator, disagreement) and columns for the suggested and the annotated contact
// frame; for the selected take the skeleton viewer, the timeline and the hand-to-hand distance
// plot with the contact marker and trim handles to drag; buttons and keys for hands, flags,
// trim and accept/reject; undo and redo of every edit before it is saved; the annotator's name
// asked once per session.
//
// Keys: Left/Right one frame, Shift+Left/Right ten, Space play (the timeline's keys);
// J jump to the suggested contact; C contact here; 1 2 3 hand of A L R B; 7 8 9 hand of B
// L R B; [ ] trim start/end here; G O S N T flags glitch, occlusion, swapped, incomplete,
// other; A accept, X reject; Ctrl+Z undo, Ctrl+Y or Ctrl+Shift+Z redo, Ctrl+S save.
//
// Edits live in an annotate::AnnotationDraft per take until saved, so moving to another take
// and back keeps them (and their undo). Saving appends one version through the library's
// validation; nothing else is written. Rows and frames load on workers.
#pragma once

#include <QString>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "annotate/draft.h"
#include "app/studio/page.h"
#include "dataset/study.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace pairlab::studio {

class BackgroundTask;
class DistancePlot;
class SkeletonView;
class Timeline;

class ClipsPage : public Page {
  Q_OBJECT
 public:
  enum Column { Key, Persons, Hands, Height, Suggested, Annotated, Status, Flags, Disagree, Count };

  explicit ClipsPage(QWidget* parent = nullptr);
  ~ClipsPage() override;
  void setDocument(StudyDocument* document) override;

  // The annotator of this session; asked with a dialog at the first edit when empty.
  static QString sessionAnnotator();
  static void setSessionAnnotator(const QString& name);

  QTableWidget* table() const { return table_; }
  QComboBox* participantFilter() const { return participant_; }
  QComboBox* handsFilter() const { return hands_; }
  QComboBox* heightFilter() const { return height_; }
  QComboBox* statusFilter() const { return status_; }
  QComboBox* flagFilter() const { return flag_; }
  QComboBox* annotatorFilter() const { return annotator_; }
  QCheckBox* disagreementFilter() const { return disagreement_; }
  SkeletonView* skeletonView() const { return view_; }
  Timeline* timeline() const { return timeline_; }
  DistancePlot* plot() const { return plot_; }
  int visibleRows() const;

  bool selectTake(Id take_id);
  Id shownTakeId() const { return shown_take_; }
  bool loading() const;
  // The draft of the shown take (nullptr when none).
  const annotate::AnnotationDraft* draft() const;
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
  // Writes the shown take's draft as a new version; false (with an error dialog) when refused.
  bool save();

 signals:
  void takeShown(Id take_id);
  void rowsLoaded();
  void saved(Id take_id);

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 private:
  struct Row;
  struct LoadedTake;
  void loadRows();
  void fillTable();
  void applyFilter();
  void onCurrentRowChanged();
  void startLoad();
  void showFrame(int frame);
  void showDraft();
  annotate::AnnotationDraft* editableDraft();
  const Row* rowOf(Id take_id) const;
  QString statusText(const Row& row) const;
  std::optional<Annotation> shownAnnotation(const Row& row) const;

  StudyDocument* document_ = nullptr;
  std::vector<Row> rows_;
  std::map<Id, annotate::AnnotationDraft> drafts_;
  QTableWidget* table_;
  QComboBox* participant_;
  QComboBox* hands_;
  QComboBox* height_;
  QComboBox* status_;
  QComboBox* flag_;
  QComboBox* annotator_;
  QCheckBox* disagreement_;
  QLabel* count_;
  QLabel* info_;
  QLabel* edit_state_;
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
  BackgroundTask* loader_;
  Id wanted_take_ = 0;
  Id attempted_take_ = 0;
  Id shown_take_ = 0;
  std::vector<Frame> frames_;
  std::optional<int> suggested_contact_;
};

}  // namespace pairlab::studio
