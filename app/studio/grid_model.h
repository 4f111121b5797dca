// Qt tables over a GridSummary: the matrix (pairings x conditions, background = status colour,
// text = number of takes) and the small totals table (per hand combination, per height, all).
#pragma once

#include <QAbstractTableModel>
#include <QColor>
#include <map>
#include <set>

#include "dataset/grid_summary.h"

namespace pairlab::studio {

QColor statusColor(CellStatus status);
QString statusName(CellStatus status);
// A cell whose pending repetitions a recording session skipped: not waiting, skipped.
QColor skippedColor();

// Where the takes of one grid cell stand in annotation (annotate/review.h, counted per take).
struct CellReview {
  int accepted = 0;
  int rejected = 0;
  int undecided = 0;
  int disagreements = 0;  // not adjudicated (annotate::Settlement::Disagreement)
  int adjudicated = 0;
  int unsaved = 0;  // takes with edits in Clips not saved yet
  // Appended to the cell's number: ✓ every take accepted, ✗ one rejected, ! people disagree,
  // = adjudicated (and no disagreement left), ● unsaved edits: the Clips page's marks.
  QString marks(int takes) const;
  QString text() const;  // "1 accepted, 1 undecided; 1 disagreement" for the tooltip
};

class GridModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  static constexpr int StatusRole = Qt::UserRole + 1;  // CellStatus as int; empty if unplanned
  static constexpr int TakeCountRole = Qt::UserRole + 2;

  static constexpr int PlanCellsRole = Qt::UserRole + 3;  // QList<qint64> of the repetitions
  static constexpr int LabelRole = Qt::UserRole + 4;      // "P01–P02 RR-high" (", skipped")
  static constexpr int SkippedRole = Qt::UserRole + 5;    // bool: every pending one skipped

  explicit GridModel(QObject* parent = nullptr);
  void setSummary(GridSummary summary);
  // Per plan cell id.
  void setReviews(std::map<Id, CellReview> reviews);
  // The pending plan cells a session skipped (StudySnapshot::isSkipped).
  void setSkipped(std::set<Id> skipped);
  CellReview reviewAt(int row, int column) const;
  const GridSummary& summary() const { return summary_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  GridSummary summary_;
  std::map<Id, CellReview> reviews_;
  std::set<Id> skipped_;
  int skippedAt(const GridCell& cell) const;
};

class GridTotalsModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Cells, Pending, Recorded, Accepted, Rejected, Takes, Complete, ColumnCount };

  explicit GridTotalsModel(QObject* parent = nullptr);
  void setSummary(const GridSummary& summary);
  // Rows: RR RL LR LL BB, high middle low, all. Complete: complete takes of that hand
  // combination / height (the coverage `pairlab info` prints against the cells).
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
