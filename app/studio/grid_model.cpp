#include "app/studio/grid_model.h"

#include <QFont>
#include <QStringList>

namespace pairlab::studio {

QColor statusColor(CellStatus status) {
  switch (status) {
    case CellStatus::Pending:
      return QColor(224, 224, 224);
    case CellStatus::Recorded:
      return QColor(255, 214, 102);
    case CellStatus::Accepted:
      return QColor(129, 199, 132);
    case CellStatus::Rejected:
      return QColor(229, 115, 115);
  }
  return {};
}

QString statusName(CellStatus status) {
  return QString::fromStdString(cell_status_code(status));
}

QColor skippedColor() {
  return QColor(197, 202, 233);
}

QString CellReview::marks(int takes) const {
  QString m;
  if (takes > 0 && accepted == takes) m += QString::fromUtf8("\u2713");  // ✓
  if (rejected > 0) m += QString::fromUtf8("\u2717");                    // ✗
  if (disagreements > 0) {
    m += QStringLiteral("!");
  } else if (adjudicated > 0) {
    m += QStringLiteral("=");
  }
  if (unsaved > 0) m += QString::fromUtf8("\u25CF");  // ●
  return m;
}

QString CellReview::text() const {
  QStringList parts;
  if (accepted) parts << QObject::tr("%1 accepted").arg(accepted);
  if (rejected) parts << QObject::tr("%1 rejected").arg(rejected);
  if (undecided) parts << QObject::tr("%1 undecided").arg(undecided);
  QString line = parts.isEmpty() ? QObject::tr("not annotated") : parts.join(QStringLiteral(", "));
  if (disagreements) line += QObject::tr("; %1 with disagreement").arg(disagreements);
  if (adjudicated) line += QObject::tr("; %1 adjudicated").arg(adjudicated);
  if (unsaved) line += QObject::tr("; %1 with unsaved edits").arg(unsaved);
  return line;
}

GridModel::GridModel(QObject* parent) : QAbstractTableModel(parent) {}

void GridModel::setReviews(std::map<Id, CellReview> reviews) {
  reviews_ = std::move(reviews);
  if (rowCount() > 0 && columnCount() > 0)
    emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

void GridModel::setSkipped(std::set<Id> skipped) {
  skipped_ = std::move(skipped);
  if (rowCount() > 0 && columnCount() > 0)
    emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

int GridModel::skippedAt(const GridCell& cell) const {
  int n = 0;
  for (Id id : cell.plan_cell_ids) n += skipped_.count(id) ? 1 : 0;
  return n;
}

CellReview GridModel::reviewAt(int row, int column) const {
  CellReview sum;
  if (row < 0 || row >= rowCount() || column < 0 || column >= columnCount()) return sum;
  for (Id id : summary_.cells[row][column].plan_cell_ids) {
    auto it = reviews_.find(id);
    if (it == reviews_.end()) continue;
    sum.accepted += it->second.accepted;
    sum.rejected += it->second.rejected;
    sum.undecided += it->second.undecided;
    sum.disagreements += it->second.disagreements;
    sum.adjudicated += it->second.adjudicated;
    sum.unsaved += it->second.unsaved;
  }
  return sum;
}

void GridModel::setSummary(GridSummary summary) {
  beginResetModel();
  summary_ = std::move(summary);
  endResetModel();
}

int GridModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(summary_.rows.size());
}

int GridModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(summary_.columns.size());
}

QVariant GridModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount() || index.column() >= columnCount()) return {};
  const GridCell& cell = summary_.cells[index.row()][index.column()];
  const int skipped = skippedAt(cell);
  // Waiting for nothing: every repetition still to record was skipped.
  const bool all_skipped = cell.planned() && cell.shown_status() == CellStatus::Pending &&
                           skipped > 0 && skipped >= cell.counts.of(CellStatus::Pending);
  switch (role) {
    case Qt::DisplayRole:
      if (!cell.planned()) return QString();
      if (cell.counts.takes == 0) return all_skipped ? tr("skip") : QStringLiteral("·");
      return QString::number(cell.counts.takes) +
             reviewAt(index.row(), index.column()).marks(cell.counts.takes);
    case SkippedRole:
      return all_skipped;
    case PlanCellsRole: {
      QList<qint64> ids;
      for (Id id : cell.plan_cell_ids) ids << id;
      return QVariant::fromValue(ids);
    }
    case LabelRole:
      return QString::fromStdString(summary_.rows[index.row()].label + " " +
                                    summary_.columns[index.column()].code()) +
             (all_skipped ? tr(", skipped") : QString());
    case Qt::BackgroundRole:
      if (all_skipped) return skippedColor();
      return cell.planned() ? statusColor(cell.shown_status()) : QColor(255, 255, 255);
    case Qt::TextAlignmentRole:
      return QVariant(Qt::AlignCenter);
    case StatusRole:
      return cell.planned() ? QVariant(static_cast<int>(cell.shown_status())) : QVariant();
    case TakeCountRole:
      return cell.counts.takes;
    case Qt::ToolTipRole: {
      if (!cell.planned()) return tr("not in the plan");
      QStringList parts;
      for (CellStatus s : {CellStatus::Pending, CellStatus::Recorded, CellStatus::Accepted,
                           CellStatus::Rejected}) {
        // Skipped repetitions are pending in the plan, and said as skipped.
        const int n = cell.counts.of(s) - (s == CellStatus::Pending ? skipped : 0);
        if (n > 0) parts << QStringLiteral("%1 %2").arg(n).arg(statusName(s));
        if (s == CellStatus::Pending && skipped > 0) parts << tr("%1 skipped").arg(skipped);
      }
      return tr("%1, %2\n%3 repetition(s): %4\n%5 take(s): %6\nDouble-click or Enter: its takes")
          .arg(QString::fromStdString(summary_.rows[index.row()].label))
          .arg(QString::fromStdString(summary_.columns[index.column()].code()))
          .arg(cell.plan_cell_ids.size())
          .arg(parts.join(QStringLiteral(", ")))
          .arg(cell.counts.takes)
          .arg(reviewAt(index.row(), index.column()).text());
    }
    default:
      return {};
  }
}

QVariant GridModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Horizontal) {
    if (section < 0 || section >= columnCount()) return {};
    const Condition& c = summary_.columns[section];
    // Two lines keep 15 columns narrow: "RR" over "high".
    return QString::fromStdString(c.hands.code() + "\n" + height_code(c.height));
  }
  if (section < 0 || section >= rowCount()) return {};
  return QString::fromStdString(summary_.rows[section].label);
}

GridTotalsModel::GridTotalsModel(QObject* parent) : QAbstractTableModel(parent) {}

void GridTotalsModel::setSummary(const GridSummary& summary) {
  beginResetModel();
  rows_ = summary.by_hands;
  rows_.insert(rows_.end(), summary.by_height.begin(), summary.by_height.end());
  rows_.push_back(summary.total);
  endResetModel();
}

int GridTotalsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int GridTotalsModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant GridTotalsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const StatusCounts& c = rows_[index.row()].counts;
  if (role == Qt::DisplayRole && index.column() == Complete)
    return rows_[index.row()].complete_takes;
  if (role == Qt::ToolTipRole && index.column() == Complete)
    return tr("complete takes (recorded or imported), as `pairlab info` counts coverage");
  if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role == Qt::FontRole && index.row() == rowCount() - 1) {
    QFont bold;
    bold.setBold(true);
    return bold;
  }
  if (role == Qt::BackgroundRole && index.column() >= Pending && index.column() <= Rejected) {
    return statusColor(static_cast<CellStatus>(index.column() - Pending)).lighter(115);
  }
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case Cells:
      return c.cells();
    case Pending:
      return c.of(CellStatus::Pending);
    case Recorded:
      return c.of(CellStatus::Recorded);
    case Accepted:
      return c.of(CellStatus::Accepted);
    case Rejected:
      return c.of(CellStatus::Rejected);
    case Takes:
      return c.takes;
    default:
      return {};
  }
}

QVariant GridTotalsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) {
    if (section < 0 || section >= rowCount()) return {};
    return QString::fromStdString(rows_[section].label);
  }
  static const char* names[] = {"cells",    "pending", "recorded", "accepted",
                                "rejected", "takes",   "complete"};
  if (section < 0 || section >= ColumnCount) return {};
  return tr(names[section]);
}

}  // namespace pairlab::studio
