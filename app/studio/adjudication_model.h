// The adjudication dialog's table of each annotator's version of a take, as a model over the
// versions themselves (Annotation, plain data), as the Clips and Train tables are.
#pragma once

#include <QAbstractTableModel>
#include <vector>

#include "dataset/types.h"

namespace pairlab::studio {

class AdjudicationVersionsModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { kAnnotator, kContact, kHands, kTrim, kFlags, kStatus, kSaved, kColumns };

  AdjudicationVersionsModel(std::vector<Annotation> versions, QObject* parent = nullptr);
  const Annotation& version(int row) const { return versions_[static_cast<std::size_t>(row)]; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  // "alice (adjudicated)", the contact frame ("-" for none), the hands of A and B, the trim
  // ("start:end", empty for none), the flags, the status, when it was saved.
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

  static QString statusText(const std::optional<bool>& accepted);

 private:
  std::vector<Annotation> versions_;
};

}  // namespace pairlab::studio
