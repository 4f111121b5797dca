#include "app/studio/results_model.h"

#include "trainer/train_workspace.h"

namespace pairlab::studio {

ResultsModel::ResultsModel(const trainer::TrainWorkspace& workspace, QObject* parent)
    : QAbstractTableModel(parent), workspace_(workspace) {}

int ResultsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int ResultsModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kResultColumns;
}

QString ResultsModel::text(const Row& row, int column) const {
  const trainer::ReportCells& c = row.cells;
  const auto plain = [](const std::string& s) { return QString::fromStdString(s); };
  const auto metric = [](const trainer::MetricCell& m) {
    const QString ours = QString::fromStdString(m.ours);
    return m.paper.empty() ? ours : ours + tr("\npaper %1").arg(QString::fromStdString(m.paper));
  };
  switch (column) {
    case kResultSplit:
      return plain(c.split);
    case kResultMethod:
      return plain(c.method);
    case kResultRuns:
      return plain(c.runs);
    case kResultLabels:
      return plain(c.labels);
    case kResultConfiguration:
      return plain(c.configuration);
    case kResultRmse:
      return metric(c.rmse_cm);
    case kResultBone:
      return metric(c.bone_std_cm);
    case kResultFrame:
      return metric(c.contact_frame_error);
    case kResultHand:
      return metric(c.hand_error_cm);
    case kResultJerk:
      return metric(c.jerk_cm);
    default:
      return {};
  }
}

QVariant ResultsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount() || index.column() >= kResultColumns) return {};
  const Row& row = rows_[index.row()];
  const int column = index.column();
  switch (role) {
    case Qt::DisplayRole:
      return text(row, column);
    case Qt::TextAlignmentRole:
      if (column >= kResultRmse) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
      return {};
    case Qt::ToolTipRole:
      if (column == kResultRuns && !row.cells.runs_note.empty())
        return QString::fromStdString(row.cells.runs_note);
      return {};
    case Qt::UserRole:
      return column == kResultMethod ? QVariant(row.method_code) : QVariant();
    case kRunIdsRole:
      return column == kResultMethod ? QVariant(row.run_ids) : QVariant();
    default:
      return {};
  }
}

QVariant ResultsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kResultSplit:
      return tr("split");
    case kResultMethod:
      return tr("method");
    case kResultRuns:
      return tr("runs");
    case kResultLabels:
      return tr("labels");
    case kResultConfiguration:
      return tr("configuration");
    case kResultRmse:
      return tr("RMSE cm");
    case kResultBone:
      return tr("bone std cm");
    case kResultFrame:
      return tr("contact frame");
    case kResultHand:
      return tr("hand cm");
    case kResultJerk:
      return tr("jerk cm");
    default:
      return {};
  }
}

void ResultsModel::reset() {
  beginResetModel();
  rows_.clear();
  for (const trainer::ReportRow& r : workspace_.results()) {
    Row row{trainer::report_cells(r), QString::fromStdString(trainer::method_code(r.method)), {}};
    for (Id id : r.run_ids) row.run_ids << QVariant::fromValue<qlonglong>(id);
    rows_.push_back(std::move(row));
  }
  endResetModel();
}

}  // namespace pairlab::studio
