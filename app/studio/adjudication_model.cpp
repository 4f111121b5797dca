#include "app/studio/adjudication_model.h"

#include "annotate/records.h"

namespace pairlab::studio {
namespace {

QString frameText(const std::optional<int>& f) {
  return f ? QString::number(*f) : QStringLiteral("-");
}
QString handText(const std::optional<Hand>& h) {
  return h ? QString(hand_code(*h)) : QStringLiteral("-");
}

}  // namespace

AdjudicationVersionsModel::AdjudicationVersionsModel(std::vector<Annotation> versions,
                                                     QObject* parent)
    : QAbstractTableModel(parent), versions_(std::move(versions)) {}

QString AdjudicationVersionsModel::statusText(const std::optional<bool>& accepted) {
  return !accepted ? tr("undecided") : *accepted ? tr("accepted") : tr("rejected");
}

int AdjudicationVersionsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(versions_.size());
}

int AdjudicationVersionsModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumns;
}

QVariant AdjudicationVersionsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole) return {};
  const Annotation& a = version(index.row());
  switch (index.column()) {
    case kAnnotator:
      return QString::fromStdString(a.annotator) + (a.adjudicated ? tr(" (adjudicated)") : "");
    case kContact:
      return frameText(a.contact_frame);
    case kHands:
      return handText(a.hand_a) + QLatin1Char(' ') + handText(a.hand_b);
    case kTrim:
      return a.trim_start || a.trim_end
                 ? frameText(a.trim_start) + QLatin1Char(':') + frameText(a.trim_end)
                 : QString();
    case kFlags:
      return QString::fromStdString(annotate::flags_text(a.flags));
    case kStatus:
      return statusText(a.accepted);
    case kSaved:
      return QString::fromStdString(a.created_at);
    default:
      return {};
  }
}

QVariant AdjudicationVersionsModel::headerData(int section, Qt::Orientation orientation,
                                               int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  static const char* const names[] = {
      QT_TR_NOOP("annotator"), QT_TR_NOOP("contact"), QT_TR_NOOP("hands"), QT_TR_NOOP("trim"),
      QT_TR_NOOP("flags"),     QT_TR_NOOP("status"),  QT_TR_NOOP("saved")};
  if (section < 0 || section >= kColumns) return {};
  return tr(names[section]);
}

}  // namespace pairlab::studio
