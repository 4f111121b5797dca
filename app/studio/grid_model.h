// Qt tables over a GridSummary: the matrix (pairings x conditions, background = status colour,
// text = number of takes) and the small totals table (per hand combination, per height, all).
#pragma once

#include <QAbstractTableModel>
#include <QColor>

#include "app/studio/grid_summary.h"

namespace pairlab::studio {

QColor statusColor(CellStatus status);
QString statusName(CellStatus status);

class GridModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  static constexpr int StatusRole = Qt::UserRole + 1;  // CellStatus as int; empty if unplanned
  static constexpr int TakeCountRole = Qt::UserRole + 2;

  explicit GridModel(QObject* parent = nullptr);
  void setSummary(GridSummary summary);
  const GridSummary& summary() const { return summary_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  GridSummary summary_;
};

class GridTotalsModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Cells, Pending, Recorded, Accepted, Rejected, Takes, ColumnCount };

  explicit GridTotalsModel(QObject* parent = nullptr);
  void setSummary(const GridSummary& summary);
  // Rows: RR RL LR LL BB, high middle low, all.
  const std::vector<GridTotal>& totals() const { return rows_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  std::vector<GridTotal> rows_;
};

}  // namespace pairlab::studio
