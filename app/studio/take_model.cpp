#include "app/studio/take_model.h"

namespace pairlab::studio {

bool take_matches(const TakeFilter& filter, const Take& take) {
  if (!filter.include_generated && take.source == TakeSource::Generated) return false;
  if (filter.participant && take.participant_a != *filter.participant &&
      take.participant_b != *filter.participant)
    return false;
  if (filter.hands && take.hands != filter.hands) return false;
  if (filter.height && take.height != filter.height) return false;
  if (filter.status && take.status != *filter.status) return false;
  if (filter.source && take.source != *filter.source) return false;
  return true;
}

TakeModel::TakeModel(QObject* parent) : QAbstractTableModel(parent) {}

void TakeModel::setTakes(std::vector<Take> takes, std::map<Id, QString> codes) {
  beginResetModel();
  takes_ = std::move(takes);
  codes_ = std::move(codes);
  endResetModel();
}

void TakeModel::setReviews(std::map<Id, annotate::TakeReview> reviews, std::set<Id> unsaved) {
  reviews_ = std::move(reviews);
  unsaved_ = std::move(unsaved);
  if (rowCount() > 0) emit dataChanged(index(0, Review), index(rowCount() - 1, Review));
}

QString TakeModel::reviewText(Id take_id) const {
  QString text = QStringLiteral("-");
  auto it = reviews_.find(take_id);
  if (it != reviews_.end()) {
    text = QString::fromStdString(annotate::review_state_text(it->second.state));
    // The Clips page's marks, by the same rule: "!" people disagree, "=" adjudicated.
    const std::string mark = annotate::settlement_mark(it->second.settlement);
    if (!mark.empty()) text += QStringLiteral(" ") + QString::fromStdString(mark);
  }
  if (unsaved_.count(take_id)) text += QString::fromUtf8(" \u25CF");
  return text;
}

int TakeModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(takes_.size());
}

int TakeModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant TakeModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Take& t = takes_[index.row()];
  if (role == TakeIdRole) return QVariant::fromValue(t.id);
  if (role == SortRole) {
    if (index.column() == Frames) return t.frame_count;
    if (index.column() == Key) return QVariant::fromValue(t.id);
    return data(index, Qt::DisplayRole);
  }
  if (role == Qt::ToolTipRole && index.column() == Review)
    return tr(
        "annotation: accepted / rejected / undecided; ! people disagree; = adjudicated; "
        "● unsaved edits");
  if (role == Qt::TextAlignmentRole && index.column() == Frames)
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole) return {};
  auto code = [this](Id id) {
    auto it = codes_.find(id);
    return it == codes_.end() ? QStringLiteral("?") : it->second;
  };
  switch (index.column()) {
    case Key:
      return QString::fromStdString(t.key);
    case PersonA:
      return code(t.participant_a);
    case PersonB:
      return code(t.participant_b);
    case Hands:
      return t.hands ? QString::fromStdString(t.hands->code()) : QStringLiteral("–");
    case HeightCol:
      return t.height ? QString::fromStdString(height_code(*t.height)) : QStringLiteral("–");
    case Status:
      return QString::fromStdString(take_status_code(t.status));
    case Review:
      return reviewText(t.id);
    case Source:
      return QString::fromStdString(take_source_code(t.source));
    case Frames:
      return t.frame_count;
    default:
      return {};
  }
}

QVariant TakeModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  static const char* names[] = {"Take",   "Review", "A",      "B",     "Hands",
                                "Height", "Status", "Source", "Frames"};
  if (section < 0 || section >= ColumnCount) return {};
  return tr(names[section]);
}

TakeFilterModel::TakeFilterModel(QObject* parent) : QSortFilterProxyModel(parent) {
  setSortRole(TakeModel::SortRole);
}

void TakeFilterModel::setTakeFilter(const TakeFilter& filter) {
  filter_ = filter;
  invalidateFilter();
}

void TakeFilterModel::setPlanCells(std::optional<std::set<Id>> cells) {
  cells_ = std::move(cells);
  invalidateFilter();
}

bool TakeFilterModel::filterAcceptsRow(int source_row, const QModelIndex&) const {
  const auto* model = qobject_cast<const TakeModel*>(sourceModel());
  if (!model || source_row >= model->rowCount()) return false;
  const Take& take = model->takeAt(source_row);
  if (cells_ && (!take.plan_cell_id || !cells_->count(*take.plan_cell_id))) return false;
  return take_matches(filter_, take);
}

}  // namespace pairlab::studio
