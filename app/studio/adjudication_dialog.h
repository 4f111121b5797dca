// Adjudication of one clip: the annotators' current versions side by side, one of them chosen
// (and amended where the adjudicator decides otherwise) as the version training uses. The
// page saves it through annotate::adjudicate, as `pairlab annotate adjudicate` does.
#pragma once

#include <QDialog>
#include <map>
#include <optional>
#include <string>

#include "dataset/types.h"

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QTableView;

namespace pairlab::studio {

class AdjudicationVersionsModel;

class AdjudicationDialog : public QDialog {
  Q_OBJECT
 public:
  // `current`: each annotator's latest version of the take (suggestions and the simulator's
  // truth are not listed: they are nobody's decision); `frame_count` bounds the contact.
  AdjudicationDialog(const QString& take_name, const std::map<std::string, Annotation>& current,
                     int frame_count, const QString& adjudicator, QWidget* parent = nullptr);

  // The chosen version with the amendments; empty until a version is chosen.
  std::optional<Annotation> chosen() const;
  QString adjudicator() const;

  QTableView* versions() const { return table_; }
  QSpinBox* contact() const { return contact_; }
  QComboBox* status() const { return status_; }

 private:
  void choose(int row);
  void check();

  std::vector<Annotation> people_;
  QTableView* table_;
  AdjudicationVersionsModel* model_;
  QSpinBox* contact_;
  QComboBox* hand_a_;
  QComboBox* hand_b_;
  QComboBox* status_;
  QLineEdit* name_;
  QLabel* problem_;
  QDialogButtonBox* buttons_;
};

}  // namespace pairlab::studio
