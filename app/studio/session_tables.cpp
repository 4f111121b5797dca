#include "app/studio/session_tables.h"

#include <QBrush>
#include <QColor>
#include <QFont>

namespace pairlab::studio {
namespace {

QColor statusColour(CellStatus status) {
  switch (status) {
    case CellStatus::Accepted:
      return {190, 230, 190};
    case CellStatus::Recorded:
      return {250, 235, 170};
    case CellStatus::Rejected:
      return {245, 190, 190};
    case CellStatus::Pending:
      break;
  }
  return {};
}

}  // namespace

void PreflightModel::set(std::vector<capture::PreflightCheck> checks) {
  replaceRows(checks_, std::move(checks),
              [](const capture::PreflightCheck& a, const capture::PreflightCheck& b) {
                return a.name == b.name;
              });
}

int PreflightModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(checks_.size());
}

int PreflightModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumns;
}

QVariant PreflightModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const capture::PreflightCheck& check = checks_[static_cast<std::size_t>(index.row())];
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case kCheck:
        return QString::fromStdString(check.name);
      case kOk:
        return check.ok ? tr("ok") : tr("failed");
      case kDetail:
        return QString::fromStdString(check.detail);
      default:
        return {};
    }
  }
  if (role == Qt::ForegroundRole && index.column() == kOk)
    return QBrush(check.ok ? QColor(0, 130, 0) : QColor(190, 0, 0));
  if (role == Qt::ToolTipRole && index.column() == kDetail)
    return QString::fromStdString(check.detail);
  return {};
}

QVariant PreflightModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kCheck:
      return tr("Check");
    case kOk:
      return tr("OK");
    case kDetail:
      return tr("Detail");
    default:
      return {};
  }
}

void SessionCellsModel::set(std::vector<SessionCellRow> rows, Id current) {
  current_ = current;
  replaceRows(rows_, std::move(rows), [](const SessionCellRow& a, const SessionCellRow& b) {
    return a.cell_id == b.cell_id;
  });
}

int SessionCellsModel::currentRow() const {
  for (std::size_t i = 0; i < rows_.size(); ++i)
    if (current_ != 0 && rows_[i].cell_id == current_) return static_cast<int>(i);
  return -1;
}

int SessionCellsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int SessionCellsModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumns;
}

QVariant SessionCellsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const SessionCellRow& row = rows_[static_cast<std::size_t>(index.row())];
  const bool current = current_ != 0 && row.cell_id == current_;
  switch (role) {
    case Qt::DisplayRole:
      switch (index.column()) {
        case kNumber:
          return index.row() + 1;
        case kCondition:
          return QString::fromStdString(row.condition);
        case kRepetition:
          return row.repetition;
        case kStatus:
          // A skipped cell is pending in the plan, and skipped to the operator.
          return row.skipped ? tr("skipped") : QString::fromStdString(cell_status_code(row.status));
        case kTakes:
          return QVariant::fromValue<qlonglong>(row.takes);
        default:
          return {};
      }
    case Qt::UserRole:
      return QVariant::fromValue<qlonglong>(row.cell_id);
    case Qt::BackgroundRole: {
      const QColor colour = current       ? QColor(170, 200, 250)
                            : row.skipped ? QColor(215, 218, 240)
                                          : statusColour(row.status);
      return colour.isValid() ? QVariant(QBrush(colour)) : QVariant();
    }
    case Qt::FontRole:
      if (current) {
        QFont bold;
        bold.setBold(true);
        return bold;
      }
      return {};
    default:
      return {};
  }
}

QVariant SessionCellsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kNumber:
      return tr("#");
    case kCondition:
      return tr("Condition");
    case kRepetition:
      return tr("Repetition");
    case kStatus:
      return tr("Status");
    case kTakes:
      return tr("Takes");
    default:
      return {};
  }
}

}  // namespace pairlab::studio
