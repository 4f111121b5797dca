// The open study as the pages see it: the GUI thread's Study connection plus a snapshot of the
// small tables (participants, pairings, conditions, plan cells, takes without frames). Pages
// read the snapshot, write through study(), then call the matching reload so every page sees
// the stored state (the file stays the truth; nothing is edited in memory only).
//
// Bulk reads (opening, frames of a take) happen on workers with their own Study connection
// (see BackgroundTask); the reloads here are single small queries.
#pragma once

#include <QObject>
#include <QString>
#include <filesystem>
#include <vector>

#include "dataset/study.h"

namespace pairlab::studio {

struct StudySnapshot {
  StudyInfo info;
  std::vector<Participant> participants;  // by code
  std::vector<Pairing> pairings;
  std::vector<Condition> conditions;
  std::vector<PlanCell> cells;  // in plan order
  std::vector<Take> takes;      // recorded and imported (generated takes left out), by id
};

// Reads every table of the snapshot through one connection.
StudySnapshot read_snapshot(const Study& study);

class StudyDocument : public QObject {
  Q_OBJECT
 public:
  StudyDocument(Study study, StudySnapshot snapshot, QObject* parent = nullptr);

  Study& study() { return study_; }
  const StudySnapshot& snapshot() const { return snapshot_; }
  const std::filesystem::path& path() const { return study_.path(); }
  QString displayName() const;

  // Code of a participant id, "?" when unknown.
  QString participantCode(Id id) const;

  void reloadParticipants();
  void reloadPlan();   // pairings, plan cells
  void reloadTakes();  // takes and the plan cells their status touches

 signals:
  void participantsChanged();
  void planChanged();
  void takesChanged();

 private:
  Study study_;
  StudySnapshot snapshot_;
};

}  // namespace pairlab::studio
