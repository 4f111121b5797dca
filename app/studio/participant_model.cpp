#include "app/studio/participant_model.h"

namespace pairlab::studio {

QString handednessName(pairlab::Handedness handedness) {
  switch (handedness) {
    case pairlab::Handedness::Right:
      return QObject::tr("right");
    case pairlab::Handedness::Left:
      return QObject::tr("left");
    case pairlab::Handedness::Mixed:
      return QObject::tr("mixed");
  }
  return {};
}

ParticipantModel::ParticipantModel(QObject* parent) : QAbstractTableModel(parent) {}

void ParticipantModel::setParticipants(std::vector<Participant> participants) {
  beginResetModel();
  participants_ = std::move(participants);
  endResetModel();
}

int ParticipantModel::rowOf(Id id) const {
  for (std::size_t i = 0; i < participants_.size(); ++i) {
    if (participants_[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

int ParticipantModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(participants_.size());
}

int ParticipantModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant ParticipantModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Participant& p = participants_[index.row()];
  if (role == ParticipantIdRole) return QVariant::fromValue(p.id);
  if (role == Qt::TextAlignmentRole && index.column() == HeightM)
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
  switch (index.column()) {
    case Code:
      return QString::fromStdString(p.code);
    case HeightM:
      return QString::number(p.height_m, 'f', 2);
    case Handedness:
      return handednessName(p.handedness);
    case ConsentDate:
      return p.consent_date.empty() ? tr("not recorded") : QString::fromStdString(p.consent_date);
    case Note:
      return QString::fromStdString(p.note);
    default:
      return {};
  }
}

QVariant ParticipantModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Code:
      return tr("Code");
    case HeightM:
      return tr("Height (m)");
    case Handedness:
      return tr("Handedness");
    case ConsentDate:
      return tr("Consent date");
    case Note:
      return tr("Note");
    default:
      return {};
  }
}

}  // namespace pairlab::studio
