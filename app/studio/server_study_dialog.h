// File > Open server study: where a study on a PostgreSQL server is, as a postgresql:// URI in
// libpq's conventions. A location that carries a password is refused in the dialog (it says
// where the password belongs), so one never reaches the recent list or a log.
#pragma once

#include <QDialog>

class QDialogButtonBox;
class QLabel;
class QLineEdit;

namespace pairlab::studio {

class ServerStudyDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ServerStudyDialog(QWidget* parent = nullptr);
  QString location() const;
  QLineEdit* locationEdit() const { return edit_; }
  // Why the location cannot be opened; empty when it can.
  QString problem() const;

 private:
  void check();
  QLineEdit* edit_;
  QLabel* problem_;
  QDialogButtonBox* buttons_;
};

}  // namespace pairlab::studio
