#include "app/studio/clip_table_model.h"

namespace pairlab::studio {

namespace {
const QString kUnsavedMark = QString::fromUtf8("\u25CF");  // ●
}

ClipTableModel::ClipTableModel(const annotate::ClipReviewWorkspace& workspace, QObject* parent)
    : QAbstractTableModel(parent), workspace_(workspace) {}

int ClipTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(cells_.size());
}

int ClipTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : Count;
}

QVariant ClipTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(cells_.size())) return {};
  if (role == kTakeIdRole) return QVariant::fromValue(takeAt(index.row()));
  if (role == Qt::ToolTipRole && index.column() == Unsaved) return tr("● edits not saved yet");
  if (role != Qt::DisplayRole) return {};
  const annotate::ClipCells& c = cells_[index.row()];
  auto text = [](const std::string& s) { return QString::fromStdString(s); };
  switch (index.column()) {
    case Key:
      return text(c.key);
    case Status:
      return text(c.status);
    case Unsaved:
      return c.unsaved ? kUnsavedMark : QString();
    case Disagree:
      return text(c.settlement);
    case Flags:
      return text(c.flags);
    case Hands:
      return text(c.hands);
    case Annotated:
      return text(c.annotated);
    case Suggested:
      return text(c.suggested);
    case Persons:
      return text(c.persons);
    case Height:
      return text(c.height);
    default:
      return {};
  }
}

QVariant ClipTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  // What the annotator decides by comes first: the status, flags and disagreement stay in view
  // beside the key at 1280 px; persons and height are last.
  if (role == Qt::DisplayRole) {
    switch (section) {
      case Key:
        return tr("take");
      case Status:
        return tr("status");
      case Unsaved:
        return kUnsavedMark;
      case Disagree:
        return tr("!");
      case Flags:
        return tr("flags");
      case Hands:
        return tr("hands");
      case Annotated:
        return tr("contact");
      case Suggested:
        return tr("sugg.");
      case Persons:
        return tr("persons");
      case Height:
        return tr("height");
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case Unsaved:
        return tr("● edits not saved yet");
      case Disagree:
        return tr("! people who annotated it disagree; = adjudicated (D)");
      case Annotated:
        return tr("annotated contact frame");
      case Suggested:
        return tr("suggested contact frame");
      case Hands:
        return tr("planned hands; LL≠BB: annotated BB on a take planned LL");
      default:
        return {};
    }
  }
  return {};
}

void ClipTableModel::reset() {
  beginResetModel();
  cells_.clear();
  for (const annotate::ClipRow& row : workspace_.rows()) cells_.push_back(workspace_.cells(row));
  endResetModel();
}

void ClipTableModel::takeChanged(Id take_id) {
  const int r = rowOf(take_id);
  if (r < 0 || r >= static_cast<int>(cells_.size())) return;
  cells_[r] = workspace_.cells(workspace_.rows()[r]);
  emit dataChanged(index(r, 0), index(r, Count - 1));
}

Id ClipTableModel::takeAt(int row) const {
  const auto& rows = workspace_.rows();
  return row >= 0 && row < static_cast<int>(rows.size()) ? rows[row].take.id : 0;
}

int ClipTableModel::rowOf(Id take_id) const {
  const auto& rows = workspace_.rows();
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    if (rows[r].take.id == take_id) return r;
  }
  return -1;
}

}  // namespace pairlab::studio
