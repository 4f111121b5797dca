// Add or edit one participant. OK runs the participant rules against the study's current
// participants; problems are listed in the dialog, which stays open until they are fixed or
// the user cancels. Nothing is written here: the page writes the accepted participant.
#pragma once

#include <QDialog>
#include <vector>

#include "dataset/types.h"

class QCheckBox;
class QComboBox;
class QDateEdit;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace pairlab::studio {

class ParticipantDialog : public QDialog {
  Q_OBJECT
 public:
  // `existing`: the study's participants, for the unique-code rule.
  ParticipantDialog(const Participant& initial, std::vector<Participant> existing,
                    QWidget* parent = nullptr);

  Participant participant() const;  // what the fields say now
  QString problemText() const;      // empty when none shown

  // Widgets, for tests driving the dialog like a user.
  QLineEdit* codeEdit() const { return code_; }
  QDoubleSpinBox* heightEdit() const { return height_; }
  QComboBox* handednessEdit() const { return handedness_; }
  QCheckBox* consentRecordedEdit() const { return consent_recorded_; }
  QDateEdit* consentDateEdit() const { return consent_date_; }
  QLineEdit* noteEdit() const { return note_; }

 public slots:
  void accept() override;

 private:
  Participant initial_;
  std::vector<Participant> existing_;
  QLineEdit* code_;
  QDoubleSpinBox* height_;
  QComboBox* handedness_;
  QCheckBox* consent_recorded_;
  QDateEdit* consent_date_;
  QLineEdit* note_;
  QLabel* problems_;
};

}  // namespace pairlab::studio
