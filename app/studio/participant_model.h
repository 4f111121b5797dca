// The study's participants as a read-only Qt table: code, height, handedness, consent date,
// note. Edits go through the Participants page (dialog, rules, Study), which then resets the
// model with the stored list.
#pragma once

#include <QAbstractTableModel>
#include <vector>

#include "dataset/types.h"

namespace pairlab::studio {

class ParticipantModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Code, HeightM, Handedness, ConsentDate, Note, ColumnCount };
  // The participant of a row, for views and proxies.
  static constexpr int ParticipantIdRole = Qt::UserRole + 1;

  explicit ParticipantModel(QObject* parent = nullptr);

  void setParticipants(std::vector<Participant> participants);
  const std::vector<Participant>& participants() const { return participants_; }
  const Participant& participantAt(int row) const { return participants_.at(row); }
  int rowOf(Id id) const;  // -1 when absent

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  std::vector<Participant> participants_;
};

QString handednessName(pairlab::Handedness handedness);

}  // namespace pairlab::studio
