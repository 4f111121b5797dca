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
#include <map>
#include <set>
#include <vector>

#include "annotate/review.h"
#include "dataset/study.h"

namespace pairlab::studio {

struct StudySnapshot {
  StudyInfo info;
  std::vector<Participant> participants;  // by code
  std::vector<Pairing> pairings;
  std::vector<Condition> conditions;
  std::vector<PlanCell> cells;  // in plan order
  std::vector<Take> takes;      // recorded and imported (generated takes left out), by id
  // Pending cells a recording session skipped (capture::skipped_cells): "skipped" on the Grid,
  // Takes and Session pages, not "pending".
  std::set<Id> skipped;
  bool isSkipped(const PlanCell& cell) const {
    return cell.status == CellStatus::Pending && skipped.count(cell.id) > 0;
  }
};

// Reads every table of the snapshot through one connection.
StudySnapshot read_snapshot(const Study& study);

class BackgroundTask;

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
  // reloadTakes() after another connection (a recorder) wrote, where no one could answer an
  // error: when the study cannot be read (its server went away) what is shown stays as it
  // was, and false; the status bar says why (ServerConnection).
  bool refreshTakes() noexcept;

  // Where each take stands in annotation (annotate/review.h), as the Grid, Takes and Clips
  // pages show it. Read on a worker after open, after reloadTakes and reloadReviews; empty
  // until the first read is done (reviewsChanged).
  const std::map<Id, annotate::TakeReview>& reviews() const { return reviews_; }
  const annotate::TakeReview* review(Id take_id) const;
  // Reads the reviews again (the latest request wins; one read at a time).
  void reloadReviews();
  bool reviewsLoading() const;
  // Whose own version speaks for a take (the Clips page's annotator); reloads the reviews.
  void setAnnotator(const QString& name);
  QString annotator() const { return annotator_; }
  // Takes with edits in the Clips page not saved as a version yet.
  void setUnsavedTakes(std::set<Id> takes);
  bool unsaved(Id take_id) const { return unsaved_.count(take_id) > 0; }

 signals:
  void participantsChanged();
  void planChanged();
  void takesChanged();
  void reviewsChanged();

 private:
  Study study_;
  StudySnapshot snapshot_;
  QString annotator_;
  std::map<Id, annotate::TakeReview> reviews_;
  std::set<Id> unsaved_;
  BackgroundTask* review_loader_;
  bool review_again_ = false;
};

}  // namespace pairlab::studio
