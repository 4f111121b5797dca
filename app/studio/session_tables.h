// The Session page's two tables as models over plain data, as the Clips and Train tables are:
// the pre-flight checks (capture::PreflightCheck, as the session reported them) and this
// session's cells (SessionCellRow, made by the page from the study's snapshot). Each set()
// keeps the view where it is when the rows stay the same ones (a session updates them on every
// event), and starts the table again when they are other rows.
#pragma once

#include <QAbstractTableModel>
#include <string>
#include <utility>
#include <vector>

#include "capture/preflight.h"
#include "dataset/types.h"

namespace pairlab::studio {

// Rows that are the same ones again only change their cells (the view keeps its scroll); other
// rows start the table again.
class RowsModel : public QAbstractTableModel {
 public:
  using QAbstractTableModel::QAbstractTableModel;

 protected:
  template <typename Row, typename Same>
  void replaceRows(std::vector<Row>& mine, std::vector<Row> rows, Same same) {
    bool kept = mine.size() == rows.size();
    for (std::size_t i = 0; kept && i < rows.size(); ++i) kept = same(mine[i], rows[i]);
    if (!kept) {
      beginResetModel();
      mine = std::move(rows);
      endResetModel();
      return;
    }
    mine = std::move(rows);
    if (!mine.empty())
      emit dataChanged(index(0, 0), index(static_cast<int>(mine.size()) - 1, columnCount() - 1));
  }
};

class PreflightModel : public RowsModel {
  Q_OBJECT
 public:
  using RowsModel::RowsModel;
  enum Column { kCheck, kOk, kDetail, kColumns };

  void set(std::vector<capture::PreflightCheck> checks);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  std::vector<capture::PreflightCheck> checks_;
};

// A plan cell of the session's pairing as the operator follows it.
struct SessionCellRow {
  Id cell_id = 0;
  std::string condition;  // its code, "?" when the condition is unknown
  int repetition = 0;
  CellStatus status = CellStatus::Pending;
  bool skipped = false;  // pending in the plan, skipped in this session
  long long takes = 0;
};

class SessionCellsModel : public RowsModel {
  Q_OBJECT
 public:
  using RowsModel::RowsModel;
  enum Column { kNumber, kCondition, kRepetition, kStatus, kTakes, kColumns };

  // `current`: the cell the prompt shows (highlighted, bold), 0 for none.
  void set(std::vector<SessionCellRow> rows, Id current);
  // The row of the current cell, -1 for none.
  int currentRow() const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  // Display: the cell's number in the session, condition, repetition, status ("skipped" for a
  // skipped cell), takes. Background: the status's colour, the current cell's blue; Qt::UserRole:
  // the cell id.
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  std::vector<SessionCellRow> rows_;
  Id current_ = 0;
};

}  // namespace pairlab::studio
