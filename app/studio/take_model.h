// The study's takes as a Qt table, and the filter the Takes page puts over it. The filter uses
// the library's TakeFilter, with the same meaning as Study::takes(filter), but runs over the
// loaded list so typing in the filter never touches the file.
#pragma once

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "annotate/review.h"
#include "dataset/study.h"

namespace pairlab::studio {

// Same rule as the store's filter: a participant matches as either person.
bool take_matches(const TakeFilter& filter, const Take& take);

class TakeModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  // Review: where the take stands in annotation (accepted, rejected, undecided, "-"), with
  // "!" when people disagree and "●" for edits in Clips not saved yet.
  enum Column {
    Key,
    Review,  // beside the key: the list is narrow at 1280 px
    PersonA,
    PersonB,
    Hands,
    HeightCol,
    Status,
    Source,
    Frames,
    ColumnCount
  };
  static constexpr int TakeIdRole = Qt::UserRole + 1;
  static constexpr int SortRole = Qt::UserRole + 2;  // numbers sort as numbers

  explicit TakeModel(QObject* parent = nullptr);
  // `codes`: participant id -> code, for the A/B columns.
  void setTakes(std::vector<Take> takes, std::map<Id, QString> codes);
  const std::vector<Take>& takes() const { return takes_; }
  const Take& takeAt(int row) const { return takes_.at(row); }
  void setReviews(std::map<Id, annotate::TakeReview> reviews, std::set<Id> unsaved);
  // "accepted", "rejected !", "undecided ●", "-".
  QString reviewText(Id take_id) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  std::vector<Take> takes_;
  std::map<Id, QString> codes_;
  std::map<Id, annotate::TakeReview> reviews_;
  std::set<Id> unsaved_;
};

class TakeFilterModel : public QSortFilterProxyModel {
  Q_OBJECT
 public:
  explicit TakeFilterModel(QObject* parent = nullptr);
  void setTakeFilter(const TakeFilter& filter);
  const TakeFilter& takeFilter() const { return filter_; }
  // Only the takes of these plan cells (a grid cell's repetitions); nullopt: every cell.
  void setPlanCells(std::optional<std::set<Id>> cells);
  const std::optional<std::set<Id>>& planCells() const { return cells_; }

 protected:
  bool filterAcceptsRow(int source_row, const QModelIndex& source_parent) const override;

 private:
  TakeFilter filter_;
  std::optional<std::set<Id>> cells_;
};

}  // namespace pairlab::studio
