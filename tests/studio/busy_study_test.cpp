#include "tests/studio/busy_study_test.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <vector>

#include "app/studio/clips_page.h"
#include "app/studio/draft_keeper.h"
#include "app/studio/participant_model.h"
#include "app/studio/participants_page.h"
#include "app/studio/session_page.h"
#include "app/studio/study_writer.h"
#include "app/studio/timeline.h"
#include "app/studio/train_page.h"
#include "dataset/study.h"
#include "tests/studio/write_lock.h"
#include "tests/support/simulated_study.h"

namespace pairlab::studio::testing {
namespace {

constexpr int kWaitMs = 20000;
// How long the lock is held once the page's write is waiting on it: long enough that the write
// is surely inside SQLite's busy wait, far below its 10 s busy timeout.
constexpr int kHoldMs = 400;

}  // namespace

void BusyStudyTest::init() {
  showFixtureWindow(fixture_, window_);
}

void BusyStudyTest::cleanup() {
  window_.reset();
  fixture_.reset();
}

void BusyStudyTest::openFixture() {
  QVERIFY(openInWindow(*window_, fixture_->path));
}

void BusyStudyTest::
    aClipSavedWhileAnotherWriterHoldsTheStudyWaitsWithTheWindowAnsweringThenLands() {
  openFixture();
  const Id take = fixture_->first_take;
  window_->showPage(QStringLiteral("clips"));
  auto* page = window_->page<ClipsPage>(QStringLiteral("clips"));
  QVERIFY(page);
  QTRY_VERIFY_WITH_TIMEOUT(page->model()->rowCount() > 0 && !page->loading(), kWaitMs);
  QVERIFY(page->selectTake(take));
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == take && !page->loading(), kWaitMs);
  page->setContact(kContactFrame);
  page->setAccepted(true);
  QVERIFY(page->hasUnsavedDraft(take));
  // The draft is kept in the file first (its keep would otherwise wait on the lock too).
  QTRY_VERIFY_WITH_TIMEOUT(page->keeper()->idle(), kWaitMs);

  WriteLock lock(fixture_->path);
  QVERIFY(lock.held());
  struct WhileWaiting {
    bool fired = false;
    bool writing = false;
    bool filter_answered = false;
    bool timeline_answered = false;
    bool edit_refused = false;
    bool nothing_written_yet = false;
  } seen;
  QTimer::singleShot(kHoldMs, page, [&] {
    seen.fired = true;
    seen.writing = page->writer() && page->writer()->busy();
    // A checkbox answers a click and the list follows it.
    QCheckBox* interrupted = page->interruptedFilter();
    QTest::mouseClick(interrupted, Qt::LeftButton, {}, QPoint(8, interrupted->height() / 2));
    seen.filter_answered = interrupted->isChecked() && interrupted->text().contains("shown");
    // The page's keys that do not write still work: one frame on.
    const int frame = page->timeline()->frame();
    QTest::keyClick(page, frame > 0 ? Qt::Key_Left : Qt::Key_Right);
    seen.timeline_answered = page->timeline()->frame() != frame;
    // An edit waits for the save instead of changing the draft being saved.
    QTest::keyClick(page, Qt::Key_X);
    seen.edit_refused = page->draftOf(take)->annotation().accepted == true &&
                        page->editState()->text().contains("Still saving");
    seen.nothing_written_yet =
        !Study::open(fixture_->path, StudyAccess::ReadOnly).current_annotation(take, "tester");
    lock.release();
  });
  const bool saved = page->save();
  QVERIFY(seen.fired);  // the event loop ran while the save waited
  QVERIFY(seen.writing);
  QVERIFY(seen.filter_answered);
  QVERIFY(seen.timeline_answered);
  QVERIFY(seen.edit_refused);
  QVERIFY(seen.nothing_written_yet);
  QVERIFY(saved);
  QVERIFY(!page->hasUnsavedDraft(take));
  QVERIFY(!page->writer()->busy());

  const Study study = Study::open(fixture_->path, StudyAccess::ReadOnly);
  const auto version = study.current_annotation(take, "tester");
  QVERIFY(version);
  QCOMPARE(version->contact_frame, std::optional<int>(kContactFrame));
  QCOMPARE(version->accepted, std::optional<bool>(true));
  // The kept draft went with the save.
  for (const KeptDraft& k : study.kept_drafts()) QVERIFY(k.annotation.take_id != take);
}

void BusyStudyTest::
    aParticipantAddedWhileAnotherWriterHoldsTheStudyWaitsWithTheWindowAnsweringThenLands() {
  openFixture();
  window_->showPage(QStringLiteral("participants"));
  auto* page = window_->page<ParticipantsPage>(QStringLiteral("participants"));
  QVERIFY(page);
  const int before = page->model()->rowCount();
  QVERIFY(before >= 2);
  page->view()->setFocus();
  page->view()->setCurrentIndex(page->model()->index(0, 0));

  WriteLock lock(fixture_->path);
  QVERIFY(lock.held());
  bool fired = false;
  bool list_answered = false;
  bool nothing_written_yet = false;
  QTimer::singleShot(kHoldMs, page, [&] {
    fired = true;
    QTest::keyClick(page->view(), Qt::Key_Down);
    list_answered = page->view()->currentIndex().row() == 1;
    nothing_written_yet =
        Study::open(fixture_->path, StudyAccess::ReadOnly).participants().size() ==
        static_cast<std::size_t>(before);
    lock.release();
  });
  Participant newcomer;
  newcomer.code = "P09";
  const bool stored = page->store(newcomer);
  QVERIFY(fired);
  QVERIFY(list_answered);
  QVERIFY(nothing_written_yet);
  QVERIFY(stored);
  QCOMPARE(page->model()->rowCount(), before + 1);
  bool found = false;
  for (const Participant& p : Study::open(fixture_->path, StudyAccess::ReadOnly).participants())
    found = found || p.code == "P09";
  QVERIFY(found);
}

void BusyStudyTest::
    aRunStartedWhileAnotherWriterHoldsTheStudyWaitsWithTheWindowAnsweringThenTrains() {
  // 12 simulated takes with their ground truth and a split "main", as TrainTest's study.
  const auto path = std::filesystem::path(fixture_->dir.path().toStdString()) / "train.pairlab";
  {
    Study study = Study::create(path, StudyInfo{});
    pairlab::test_support::add_simulated_takes(study, 12, 7);
  }
  QVERIFY(openInWindow(*window_, path));
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* page = window_->page<TrainPage>(QStringLiteral("train"));
  QVERIFY(page);
  page->labelsBox()->setCurrentIndex(page->labelsBox()->findData(QStringLiteral("simulator")));
  page->hiddenBox()->setValue(8);
  page->epochsBox()->setValue(1);
  page->batchBox()->setValue(4);
  page->patienceBox()->setValue(1);
  QSignalSpy finished(page, &TrainPage::runFinished);

  auto lock = std::make_unique<WriteLock>(path);
  QVERIFY(lock->held());
  QVERIFY(page->startButton()->isEnabled());
  QTest::mouseClick(page->startButton(), Qt::LeftButton);
  QVERIFY(page->training());
  // The run's first write (its row, before the first epoch) waits; the window meanwhile
  // answers: another tab is shown on a click.
  QTest::qWait(kHoldMs);
  QTabWidget* tabs = page->tabs();
  const int other = tabs->currentIndex() == 0 ? 1 : 0;
  tabs->setCurrentIndex(other);
  QCOMPARE(tabs->currentIndex(), other);
  QVERIFY(page->training());
  QCOMPARE(finished.count(), 0);
  QVERIFY(Study::open(path, StudyAccess::ReadOnly).runs().empty());
  lock.reset();  // released
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
  const auto runs = Study::open(path, StudyAccess::ReadOnly).runs();
  QCOMPARE(runs.size(), std::size_t{1});
  QCOMPARE(runs[0].status, RunStatus::Complete);
}

void BusyStudyTest::
    aTakeStoppedWhileAnotherWriterHoldsTheStudyWaitsWithTheWindowAnsweringThenLands() {
  using capture::SessionEvent;
  using capture::SessionState;
  openFixture();
  QVERIFY(window_->showPage(QStringLiteral("session")));
  auto* page = window_->page<SessionPage>(QStringLiteral("session"));
  QVERIFY(page);
  capture::SessionOptions options;
  options.countdown_s = 0.3;
  options.duration_s = 0.0;  // until Stop
  options.min_take_s = SessionPage::kDefaultMinTakeS;
  page->setSessionOptions(options);
  page->setDeviceUri(QString::fromLatin1(SessionPage::kDefaultUri));
  page->keepDepthBox()->setChecked(false);
  auto* begin = page->findChild<QPushButton*>(QStringLiteral("beginButton"));
  QTRY_VERIFY_WITH_TIMEOUT(begin->isEnabled(), kWaitMs);
  QTest::mouseClick(begin, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(page->sessionOpen(), kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView() && page->lastView()->state == SessionState::Preparing &&
                               page->lastView()->preflight.ok(),
                           kWaitMs);
  QTest::keyClick(page, Qt::Key_Space);  // record
  // Past the minimum length, so the Stop makes a complete take.
  QTRY_VERIFY_WITH_TIMEOUT(
      page->lastView()->state == SessionState::Recording &&
          page->lastView()->recording_elapsed_s > SessionPage::kDefaultMinTakeS + 0.5,
      kWaitMs);
  QVERIFY(page->lastView()->prompt);
  const Id cell = page->lastView()->prompt->cell_id;
  // The cell's takes complete before this one (the fixture's, say).
  const auto completeTakes = [&] {
    std::vector<Id> ids;
    for (const Take& t : Study::open(fixture_->path, StudyAccess::ReadOnly).takes_of_cell(cell))
      if (t.status == TakeStatus::Complete) ids.push_back(t.id);
    return ids;
  };
  const std::vector<Id> complete_before = completeTakes();

  WriteLock lock(fixture_->path);
  QVERIFY(lock.held());
  struct WhileWaiting {
    bool fired = false;
    bool waiting = false;
    bool tab_answered = false;
    bool second_key_refused = false;
    bool still_recording_shown = false;
    bool nothing_complete_yet = false;
  } seen;
  QTimer::singleShot(kHoldMs, page, [&] {
    seen.fired = true;
    seen.waiting = page->waitingForTheSession();
    // A click on another tab answers.
    auto* tabs = page->findChild<QTabWidget*>(QStringLiteral("sessionTabs"));
    const int other = tabs->currentIndex() == 2 ? 0 : 2;
    tabs->setCurrentIndex(other);
    seen.tab_answered = tabs->currentIndex() == other;
    // A key pressed meanwhile is not sent inside the Stop still being written.
    QTest::keyClick(page, Qt::Key_Space);
    seen.second_key_refused =
        page->findChild<QLabel*>(QStringLiteral("sessionStatus"))->text().contains("Still writing");
    seen.still_recording_shown = page->lastView()->state == SessionState::Recording;
    seen.nothing_complete_yet = completeTakes() == complete_before;
    lock.release();
  });
  QTest::keyClick(page, Qt::Key_Space);  // stop: waits for the lock
  QVERIFY(seen.fired);                   // the event loop ran while the Stop waited
  QVERIFY(seen.waiting);
  QVERIFY(seen.tab_answered);
  QVERIFY(seen.second_key_refused);
  QVERIFY(seen.still_recording_shown);
  QVERIFY(seen.nothing_complete_yet);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView()->state == SessionState::Review, kWaitMs);
  const auto take = page->lastView()->last_take;
  QVERIFY(take);
  QCOMPARE(take->status, TakeStatus::Complete);
  QVERIFY(take->frames > 0);
  QVERIFY(std::find(complete_before.begin(), complete_before.end(), take->take_id) ==
          complete_before.end());

  // Every frame the page reported is in the file, and the accept lands too.
  QTest::keyClick(page, Qt::Key_A);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView()->state != SessionState::Review, kWaitMs);
  page->endSession();
  QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), kWaitMs);
  const Study study = Study::open(fixture_->path, StudyAccess::ReadOnly);
  QCOMPARE(study.take(take->take_id).status, TakeStatus::Complete);
  QCOMPARE(static_cast<int>(study.frames(take->take_id).size()), take->frames);
  bool accepted = false;
  for (const PlanCell& c : study.plan_cells())
    if (c.id == cell) accepted = c.status == CellStatus::Accepted;
  QVERIFY(accepted);
}

}  // namespace pairlab::studio::testing
