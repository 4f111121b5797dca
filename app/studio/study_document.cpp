#include "app/studio/study_document.h"

#include "app/studio/background_task.h"
#include "capture/session_order.h"
#include "dataset/study_location.h"

namespace pairlab::studio {

StudySnapshot read_snapshot(const Study& study) {
  StudySnapshot s;
  s.info = study.info();
  s.participants = study.participants();
  s.pairings = study.pairings();
  s.conditions = study.conditions();
  s.cells = study.plan_cells();
  s.takes = study.takes();
  s.skipped = capture::skipped_cells(study);
  return s;
}

StudyDocument::StudyDocument(Study study, StudySnapshot snapshot, QObject* parent)
    : QObject(parent),
      study_(std::move(study)),
      snapshot_(std::move(snapshot)),
      review_loader_(new BackgroundTask(this)) {
  connect(review_loader_, &BackgroundTask::finished, this, [this] {
    if (review_again_) reloadReviews();
  });
  reloadReviews();
}

const annotate::TakeReview* StudyDocument::review(Id take_id) const {
  auto it = reviews_.find(take_id);
  return it == reviews_.end() ? nullptr : &it->second;
}

bool StudyDocument::reviewsLoading() const {
  return review_loader_->running() || review_again_;
}

void StudyDocument::reloadReviews() {
  if (review_loader_->running()) {
    review_again_ = true;
    return;
  }
  review_again_ = false;
  const auto path = study_.path();
  const std::vector<Take> takes = snapshot_.takes;
  const std::string me = annotator_.toStdString();
  review_loader_->run<std::map<Id, annotate::TakeReview>>(
      [path, takes, me](TaskContext& ctx) {
        const Study study = Study::open(path, StudyAccess::ReadOnly);
        return annotate::review_takes(study, takes, me, ctx.stop_token());
      },
      [this](std::map<Id, annotate::TakeReview> reviews) {
        if (review_again_) return;  // stale: the next read follows
        reviews_ = std::move(reviews);
        emit reviewsChanged();
      });
}

void StudyDocument::setAnnotator(const QString& name) {
  if (name == annotator_) return;
  annotator_ = name;
  reloadReviews();
}

void StudyDocument::setUnsavedTakes(std::set<Id> takes) {
  if (takes == unsaved_) return;
  unsaved_ = std::move(takes);
  emit reviewsChanged();
}

QString StudyDocument::displayName() const {
  const QString name = QString::fromStdString(snapshot_.info.name);
  if (StudyLocation::is_server_text(path().string())) return name + QObject::tr(" — on the server");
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
  snapshot_.skipped = capture::skipped_cells(study_);
  emit planChanged();
}

bool StudyDocument::refreshTakes() noexcept {
  try {
    reloadTakes();
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

void StudyDocument::reloadTakes() {
  snapshot_.takes = study_.takes();
  snapshot_.cells = study_.plan_cells();
  // A session skips (and undoes skips) through its own connection, as it records.
  snapshot_.skipped = capture::skipped_cells(study_);
  emit takesChanged();
  emit planChanged();
  reloadReviews();
}

}  // namespace pairlab::studio
