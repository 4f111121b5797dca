// Table 1 of the Train page: a table model over the train workspace's rows
// (trainer::TrainWorkspace::results(), trainer::report_table: one per split, method and
// configuration, grouped by split). Each cell's text is trainer::report_cells', the one `pairlab
// report` prints; the model only adapts it: our mean ± sd with the paper's number under it in each
// metric cell (the table reads at 1280 px wide without a horizontal scroll), the numbers right
// aligned. The page calls reset() after it gave the workspace new rows.
#pragma once

#include <QAbstractTableModel>
#include <QVariantList>
#include <vector>

#include "trainer/report.h"

namespace pairlab::trainer {
class TrainWorkspace;
}

namespace pairlab::studio {

// Column order of the table.
enum ResultColumn {
  kResultSplit,
  kResultMethod,
  kResultRuns,
  kResultLabels,
  kResultConfiguration,
  kResultRmse,
  kResultBone,
  kResultFrame,
  kResultHand,
  kResultJerk,
  kResultColumns
};

// Data of the method cell: the method code (Qt::UserRole) and the runs' ids, newest last
// (kRunIdsRole, a QVariantList).
constexpr int kRunIdsRole = Qt::UserRole + 1;

class ResultsModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  explicit ResultsModel(const trainer::TrainWorkspace& workspace, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

  // The workspace's rows were read again.
  void reset();

 private:
  // A row as of the last reset: the view may ask between the workspace's new rows and reset().
  struct Row {
    trainer::ReportCells cells;
    QString method_code;
    QVariantList run_ids;
  };
  QString text(const Row& row, int column) const;

  const trainer::TrainWorkspace& workspace_;
  std::vector<Row> rows_;
};

}  // namespace pairlab::studio
