// Participants: the study's table of pseudonymous participants, with add, edit and delete (of a
// participant no take names). Every change goes through the participant rules (dialog), then
// Study on the page's StudyWriter (a worker with its own connection: the window answers while a
// busy study makes the write wait); a refusal by the store (e.g. a code another program added
// meanwhile) becomes an error dialog and nothing changes.
#pragma once

#include <memory>

#include "app/studio/page.h"
#include "dataset/types.h"

class QPushButton;
class QTableView;

namespace pairlab::studio {

class ParticipantDialog;
class ParticipantModel;
class StudyWriter;

class ParticipantsPage : public Page {
  Q_OBJECT
 public:
  explicit ParticipantsPage(QWidget* parent = nullptr);
  ~ParticipantsPage() override;
  void setDocument(StudyDocument* document) override;

  ParticipantModel* model() const { return model_; }
  QTableView* view() const { return view_; }

  // Open the dialog (non-blocking); accepting it stores the participant. Returns the dialog,
  // which deletes itself when closed.
  ParticipantDialog* openAddDialog();
  ParticipantDialog* openEditDialog(int row);

  // Stores a participant (id 0: new) through the Study; false (with an error dialog) when
  // the store refuses it.
  bool store(const Participant& participant);
  // Delete…: asks (a modal question), then remove().
  void askRemove(int row);
  // Deletes a participant with their plan cells through the Study; false (with an error
  // dialog naming the takes) when a take names them.
  bool remove(Id participant);
  // "Make plan…", shown once two participants exist; "Extend plan…" once there is a plan.
  QPushButton* planButton() const { return plan_; }
  QPushButton* addButton() const { return add_; }
  QPushButton* deleteButton() const { return remove_; }

 signals:
  void planRequested();

 private:
  void refresh();
  ParticipantDialog* openDialog(const Participant& initial);

  StudyDocument* document_ = nullptr;
  std::unique_ptr<StudyWriter> writer_;
  ParticipantModel* model_;
  QTableView* view_;
  QPushButton* add_;
  QPushButton* edit_;
  QPushButton* remove_;
  QPushButton* plan_;
};

}  // namespace pairlab::studio
