#include "app/studio/study_document.h"

namespace pairlab::studio {

StudySnapshot read_snapshot(const Study& study) {
  StudySnapshot s;
  s.info = study.info();
  s.participants = study.participants();
  s.pairings = study.pairings();
  s.conditions = study.conditions();
  s.cells = study.plan_cells();
  s.takes = study.takes();
  return s;
}

StudyDocument::StudyDocument(Study study, StudySnapshot snapshot, QObject* parent)
    : QObject(parent), study_(std::move(study)), snapshot_(std::move(snapshot)) {}

QString StudyDocument::displayName() const {
  const QString name = QString::fromStdString(snapshot_.info.name);
  return name + QStringLiteral(" — ") + QString::fromStdString(path().filename().string());
}

QString StudyDocument::participantCode(Id id) const {
  for (const Participant& p : snapshot_.participants) {
    if (p.id == id) return QString::fromStdString(p.code);
  }
  return QStringLiteral("?");
}

void StudyDocument::reloadParticipants() {
  snapshot_.participants = study_.participants();
  emit participantsChanged();
}

void StudyDocument::reloadPlan() {
  snapshot_.pairings = study_.pairings();
  snapshot_.cells = study_.plan_cells();
  emit planChanged();
}

void StudyDocument::reloadTakes() {
  snapshot_.takes = study_.takes();
  snapshot_.cells = study_.plan_cells();
  emit takesChanged();
  emit planChanged();
}

}  // namespace pairlab::studio
