// The Clips page's list: a table model over the clip review workspace (annotate/clip_review.h),
// one row per listed take, in the order the workspace lists them. The page hides the rows its
// filters leave out (the view's rows, so the clip being annotated can stay current while hidden)
// and tells the model when the workspace changed: reset() after the rows were read again,
// takeChanged() after one take's draft or versions changed.
#pragma once

#include <QAbstractTableModel>
#include <vector>

#include "annotate/clip_review.h"

namespace pairlab::studio {

class ClipTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column {
    Key,
    Status,
    Unsaved,  // "●" while the take has edits not saved as a version
    Disagree,
    Flags,
    Hands,  // planned; "LL≠BB" when the annotation's hands differ
    Annotated,
    Suggested,
    Persons,
    Height,
    Count
  };
  // Every cell answers it with the take's id.
  static constexpr int kTakeIdRole = Qt::UserRole + 1;

  explicit ClipTableModel(const annotate::ClipReviewWorkspace& workspace,
                          QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

  void reset();
  void takeChanged(Id take_id);
  Id takeAt(int row) const;
  int rowOf(Id take_id) const;  // -1 when not listed

 private:
  const annotate::ClipReviewWorkspace& workspace_;
  std::vector<annotate::ClipCells> cells_;  // of workspace_.rows(), as of the last change
};

}  // namespace pairlab::studio
