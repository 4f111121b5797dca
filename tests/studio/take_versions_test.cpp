#include "tests/studio/take_versions_test.h"

#include <QComboBox>
#include <QLabel>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "app/studio/takes_page.h"
#include "app/studio/timeline.h"
#include "capture/oni_file_records.h"
#include "capture/retrack.h"
#include "dataset/study.h"

namespace pairlab::studio::testing {
namespace {

constexpr int kWaitMs = 30000;
QString pairlabProgram() {
  return QString::fromLocal8Bit(qgetenv("PAIRLAB_BUILD_DIR")) + QStringLiteral("/app/cli/pairlab");
}

constexpr float kShift = 0.25f;  // the second version's persons stand 25 cm to the side

Id pendingCell(const std::filesystem::path& study) {
  for (const PlanCell& c : Study::open(study, StudyAccess::ReadOnly).plan_cells()) {
    if (c.status == CellStatus::Pending) return c.id;
  }
  return 0;
}

// `pairlab record` of `cell` with PairLab's tracker, its depth kept beside the study.
void startRecord(QProcess& record, const std::filesystem::path& study, Id cell,
                 const QString& duration, const QString& virtual_keys) {
  record.setProcessChannelMode(QProcess::MergedChannels);
  record.start(
      pairlabProgram(),
      {QStringLiteral("record"), QString::fromStdString(study.string()), QStringLiteral("--cell"),
       QString::number(cell), QStringLiteral("--tracker"), QStringLiteral("pairlab"),
       QStringLiteral("--duration"), duration, QStringLiteral("--virtual"), virtual_keys});
}

}  // namespace

void TakeVersionsTest::init() {
  fixture_ = std::make_unique<FixtureStudy>();
  build_fixture(*fixture_);
  {
    Study study = Study::open(fixture_->path);
    auto frames = study.frames(fixture_->first_take);
    for (Frame& f : frames) {
      f.a.position.row(0).array() += kShift;
      f.b.position.row(0).array() += kShift;
    }
    FrameVersion about;
    about.tracker = "pairlab";
    about.tracker_detail = "PairLab tracker 1 (sha256 00c0ffee)";
    about.made_at = "2026-12-24T08:00:00.000Z";
    study.add_frame_version(fixture_->first_take, about, frames);
  }
  window_ = std::make_unique<MainWindow>();
  window_->resize(1280, 800);
  window_->show();
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(fixture_->path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  QVERIFY(window_->showPage(QStringLiteral("takes")));
}

void TakeVersionsTest::cleanup() {
  window_.reset();
  fixture_.reset();
}

void TakeVersionsTest::bothVersionsAreListedAndSwitchingShowsTheOtherFrames() {
  auto* page = window_->page<TakesPage>(QStringLiteral("takes"));
  QVERIFY(page->selectTake(fixture_->first_take));
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == fixture_->first_take && !page->loading(),
                           kWaitMs);
  QComboBox* versions = page->frameVersions();
  QCOMPARE(versions->count(), 2);
  QVERIFY(versions->isEnabled());
  QCOMPARE(versions->currentData().toInt(), 1);
  QVERIFY(versions->itemText(0).startsWith(QStringLiteral("v1 recorded with")));
  QCOMPARE(versions->itemText(1),
           QStringLiteral("v2 retracked by pairlab, 2026-12-24T08:00:00.000Z"));
  QCOMPARE(versions->itemData(1, Qt::ToolTipRole).toString(),
           QStringLiteral("PairLab tracker 1 (sha256 00c0ffee)"));
  const float recorded_x = page->frames().at(0).a.position(0, 0);

  // What the user does: picks v2 in the box.
  QSignalSpy shown(page, &TakesPage::takeShown);
  versions->setCurrentIndex(1);
  emit versions->activated(1);
  QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1 && !page->loading(), kWaitMs);
  QCOMPARE(page->frameVersions()->currentData().toInt(), 2);
  QVERIFY(std::abs(page->frames().at(0).a.position(0, 0) - (recorded_x + kShift)) < 1e-5f);
  {
    const Study study = Study::open(fixture_->path, StudyAccess::ReadOnly);
    QCOMPARE(study.take(fixture_->first_take).frames_in_use, 2);
  }

  // And back: the recorded frames are there as they were.
  shown.clear();
  page->frameVersions()->setCurrentIndex(0);
  emit page->frameVersions()->activated(0);
  QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1 && !page->loading(), kWaitMs);
  QCOMPARE(page->frames().at(0).a.position(0, 0), recorded_x);
  const Study study = Study::open(fixture_->path, StudyAccess::ReadOnly);
  QCOMPARE(study.take(fixture_->first_take).frames_in_use, 1);
}

void TakeVersionsTest::aTakeWithoutDepthOffersNoRetrack() {
  auto* page = window_->page<TakesPage>(QStringLiteral("takes"));
  QVERIFY(page->selectTake(fixture_->import_take));
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == fixture_->import_take && !page->loading(),
                           kWaitMs);
  QCOMPARE(page->frameVersions()->count(), 1);
  QVERIFY(!page->frameVersions()->isEnabled());  // nothing to switch to
  QVERIFY(!page->retrackButton()->isEnabled());
  QVERIFY(page->retrackButton()->toolTip().contains(QStringLiteral("without its depth")));
}

void TakeVersionsTest::retrackOnThePageAddsAVersionAndCancelAddsNone() {
  // A take recorded by the real command with PairLab's tracker, its depth kept beside the study.
  const Id cell = pendingCell(fixture_->path);
  QVERIFY(cell != 0);
  QProcess record;
  startRecord(record, fixture_->path, cell, QStringLiteral("1"),
              QStringLiteral("speed=0&depth=on"));
  QVERIFY(record.waitForFinished(kWaitMs));
  QVERIFY2(record.exitCode() == 0, record.readAll().constData());
  Id take_id = 0;
  for (const Take& t : Study::open(fixture_->path, StudyAccess::ReadOnly).takes_of_cell(cell))
    take_id = t.id;
  QVERIFY(take_id != 0);

  auto* page = window_->page<TakesPage>(QStringLiteral("takes"));
  QTRY_VERIFY_WITH_TIMEOUT(page->selectTake(take_id), kWaitMs);  // the window sees the new take
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == take_id && !page->loading(), kWaitMs);
  QVERIFY(page->retrackButton()->isEnabled());

  // Cancelled at once: nothing written.
  QSignalSpy ended(page, &TakesPage::retrackEnded);
  page->retrackShownTake();
  QVERIFY(page->retracking());
  QVERIFY(page->cancelRetrackButton()->isVisible());
  page->cancelRetrackButton()->click();
  QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(!page->retracking(), kWaitMs);
  if (!ended.at(0).at(0).toBool()) {  // had it ended before the click, it stored a version
    QCOMPARE(Study::open(fixture_->path, StudyAccess::ReadOnly).frame_versions(take_id).size(),
             std::size_t{1});
  }
  const std::size_t before =
      Study::open(fixture_->path, StudyAccess::ReadOnly).frame_versions(take_id).size();

  // Run to the end: one more version, listed on the page, not in use.
  ended.clear();
  page->retrackShownTake();
  QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, kWaitMs);
  QVERIFY(ended.at(0).at(0).toBool());
  QTRY_VERIFY_WITH_TIMEOUT(
      page->frameVersions()->count() == static_cast<int>(before) + 1 && !page->loading(), kWaitMs);
  QCOMPARE(page->frameVersions()->currentData().toInt(), 1);
  QVERIFY(page->frameVersions()
              ->itemText(static_cast<int>(before))
              .contains(QStringLiteral("retracked by pairlab")));
}

// A take killed mid-recording (SIGKILL, as a crash or a power cut stops it): Retrack… marks it
// interrupted, finishes its depth and stores a new version, and the page says each of these in
// the library's own words (capture::retrack_report, what `pairlab retrack` prints) until the
// user moves on.
void TakeVersionsTest::aRetrackOfAKilledTakeSaysOnThePageWhatItFinishedAndStored() {
  const Id cell = pendingCell(fixture_->path);
  QVERIFY(cell != 0);
  QProcess record;
  startRecord(record, fixture_->path, cell, QStringLiteral("0"),
              QStringLiteral("speed=1&depth=on"));
  QVERIFY(record.waitForStarted(kWaitMs));
  Take take;
  QTRY_VERIFY_WITH_TIMEOUT(
      [&] {
        const auto takes = Study::open(fixture_->path, StudyAccess::ReadOnly).takes_of_cell(cell);
        if (takes.empty() || takes[0].frame_count < 20) return false;
        take = takes[0];
        return true;
      }(),
      kWaitMs);
  record.kill();  // SIGKILL
  QVERIFY(record.waitForFinished(kWaitMs));
  const auto depth = capture::take_depth_file(fixture_->path, take);
  const capture::OniFileRecords unclosed = capture::read_oni_records(depth.string());
  QVERIFY(!unclosed.complete);
  QVERIFY(unclosed.frames > 0);
  const int kept = Study::open(fixture_->path, StudyAccess::ReadOnly).take(take.id).frame_count;

  auto* page = window_->page<TakesPage>(QStringLiteral("takes"));
  QTRY_VERIFY_WITH_TIMEOUT(page->selectTake(take.id), kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == take.id && !page->loading(), kWaitMs);
  // Offered once the page has seen that the program recording it is gone (under load, a
  // refresh after the take was first shown).
  QTRY_VERIFY_WITH_TIMEOUT(page->retrackButton()->isEnabled(), kWaitMs);
  QVERIFY(page->retrackResultText().isEmpty());
  QSignalSpy ended(page, &TakesPage::retrackEnded);
  page->retrackButton()->click();
  QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, kWaitMs);
  QVERIFY(ended.at(0).at(0).toBool());

  const QString key = QString::fromStdString(take.key);
  const QStringList said = page->retrackResultText().split(QLatin1Char('\n'));
  QVERIFY(page->retrackResult()->isVisible());
  QVERIFY2(said.contains(
               QStringLiteral("take %1: interrupted (the program recording it is gone)").arg(key)),
           qPrintable(said.join(QLatin1Char('|'))));
  QVERIFY2(said.contains(QStringLiteral("its depth was never closed (the recording was stopped "
                                        "before it could end the file): finished with its %1 "
                                        "frames")
                             .arg(unclosed.frames)),
           qPrintable(said.join(QLatin1Char('|'))));
  // The frames the study kept after the last depth written: as many as the new version has
  // without a body at its end, said only when there are some.
  const Study study = Study::open(fixture_->path, StudyAccess::ReadOnly);
  const auto retracked = study.frames(take.id, 2);
  QCOMPARE(static_cast<int>(retracked.size()), kept);
  int untracked = 0;
  const QString no_depth = QStringLiteral("its last %1 frames have no depth");
  for (const QString& line : said) {
    if (line.startsWith(QStringLiteral("its last "))) untracked = line.section(' ', 2, 2).toInt();
  }
  for (int i = 0; i < untracked; ++i) {
    const Frame& f = retracked.at(retracked.size() - 1 - static_cast<std::size_t>(i));
    QVERIFY(f.a.absent() && f.b.absent());
  }
  if (untracked > 0) {
    QVERIFY(said.filter(no_depth.arg(untracked)).size() == 1);
  } else {
    QVERIFY(said.filter(QStringLiteral("have no depth")).isEmpty());
  }
  QVERIFY2(said.last().startsWith(QStringLiteral("take %1: version 2 of its frames, %2 frames by "
                                                 "PairLab tracker")
                                      .arg(key)
                                      .arg(kept)),
           qPrintable(said.last()));
  QVERIFY(said.last().endsWith(QStringLiteral("; the take still reads version 1")));
  QCOMPARE(study.take(take.id).status, TakeStatus::Interrupted);
  QVERIFY(capture::read_oni_records(depth.string()).complete);

  // Kept while the page reloads the take, gone once the user chooses a version.
  QTRY_VERIFY_WITH_TIMEOUT(page->frameVersions()->count() == 2 && !page->loading(), kWaitMs);
  QVERIFY(!page->retrackResultText().isEmpty());
  page->frameVersions()->setCurrentIndex(1);
  emit page->frameVersions()->activated(1);
  QVERIFY(page->retrackResultText().isEmpty());
  QVERIFY(!page->retrackResult()->isVisible());
}

// The take's depth deleted or moved away (a study copied without its -depth folder): the
// page says where the take looks for it, in the line and the error box, and writes nothing.
void TakeVersionsTest::aRetrackOfATakeWhoseDepthIsGoneSaysWhereItIsLookedForAndWritesNothing() {
  const Id cell = pendingCell(fixture_->path);
  QVERIFY(cell != 0);
  QProcess record;
  startRecord(record, fixture_->path, cell, QStringLiteral("0.5"),
              QStringLiteral("speed=0&depth=on"));
  QVERIFY(record.waitForFinished(kWaitMs));
  QVERIFY2(record.exitCode() == 0, record.readAll().constData());
  const Take take = Study::open(fixture_->path, StudyAccess::ReadOnly).takes_of_cell(cell).at(0);
  const auto depth = capture::take_depth_file(fixture_->path, take);
  QVERIFY(std::filesystem::remove(depth));

  auto* page = window_->page<TakesPage>(QStringLiteral("takes"));
  QTRY_VERIFY_WITH_TIMEOUT(page->selectTake(take.id), kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == take.id && !page->loading(), kWaitMs);
  QSignalSpy ended(page, &TakesPage::retrackEnded);
  page->retrackButton()->click();
  QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, kWaitMs);
  QVERIFY(!ended.at(0).at(0).toBool());
  const QString said =
      QStringLiteral(
          "take %1: its depth %2 is missing (moved or deleted?); the take looks "
          "for it beside the study file, as %3: put it back there to retrack "
          "the take")
          .arg(QString::fromStdString(take.key), QString::fromStdString(depth.string()),
               QString::fromStdString(take.oni_path));
  QCOMPARE(page->retrackResultText(), said);
  QMessageBox* box = nullptr;
  QTRY_VERIFY_WITH_TIMEOUT(
      (box = window_->findChild<QMessageBox*>(QStringLiteral("errorBox"))) != nullptr, kWaitMs);
  QCOMPARE(box->text(), said);
  box->close();
  QCOMPARE(Study::open(fixture_->path, StudyAccess::ReadOnly).frame_versions(take.id).size(),
           std::size_t{1});
  QVERIFY(page->retrackButton()->isVisible());
}

// The study closed (or another opened) while a retrack runs: it stops, and what it says is
// about a study no longer open, so the page shows none of it.
void TakeVersionsTest::closingTheStudyDuringARetrackStopsItAndTheNextStudySaysNothingOfIt() {
  const Id cell = pendingCell(fixture_->path);
  QVERIFY(cell != 0);
  QProcess record;
  startRecord(record, fixture_->path, cell, QStringLiteral("2"),
              QStringLiteral("speed=0&depth=on"));
  QVERIFY(record.waitForFinished(kWaitMs));
  QVERIFY2(record.exitCode() == 0, record.readAll().constData());
  const Take take = Study::open(fixture_->path, StudyAccess::ReadOnly).takes_of_cell(cell).at(0);

  auto* page = window_->page<TakesPage>(QStringLiteral("takes"));
  QTRY_VERIFY_WITH_TIMEOUT(page->selectTake(take.id), kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == take.id && !page->loading(), kWaitMs);
  QSignalSpy ended(page, &TakesPage::retrackEnded);
  page->retrackShownTake();
  QVERIFY(page->retracking());
  QVERIFY(window_->closeStudy());
  QTRY_COMPARE_WITH_TIMEOUT(ended.count(), 1, kWaitMs);
  QVERIFY(page->retrackResultText().isEmpty());
  const std::size_t versions =
      Study::open(fixture_->path, StudyAccess::ReadOnly).frame_versions(take.id).size();
  QCOMPARE(versions, ended.at(0).at(0).toBool() ? std::size_t{2} : std::size_t{1});

  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(fixture_->path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  QVERIFY(page->retrackResultText().isEmpty());
  QVERIFY(!page->retracking());
}

// Another window (or `pairlab retrack`) retracks the take this one shows: the study watcher
// sees it and the versions box lists the new version, without a reselect and without moving
// the frame the user is at; frames chosen elsewhere load here too.
void TakeVersionsTest::aVersionAddedElsewhereIsListedForTheShownTakeWithoutLeavingItsFrame() {
  auto* page = window_->page<TakesPage>(QStringLiteral("takes"));
  QVERIFY(page->selectTake(fixture_->first_take));
  QTRY_VERIFY_WITH_TIMEOUT(page->shownTakeId() == fixture_->first_take && !page->loading(),
                           kWaitMs);
  QCOMPARE(page->frameVersions()->count(), 2);
  page->timeline()->setFrame(5);
  {
    Study other = Study::open(fixture_->path);  // another station's connection
    FrameVersion about;
    about.tracker = "pairlab";
    about.tracker_detail = "PairLab tracker 1 (sha256 0badf00d)";
    about.made_at = "2026-12-24T09:00:00.000Z";
    other.add_frame_version(fixture_->first_take, about, other.frames(fixture_->first_take));
  }
  QTRY_COMPARE_WITH_TIMEOUT(page->frameVersions()->count(), 3, kWaitMs);
  QCOMPARE(page->frameVersions()->itemText(2),
           QStringLiteral("v3 retracked by pairlab, 2026-12-24T09:00:00.000Z"));
  QCOMPARE(page->frameVersions()->currentData().toInt(), 1);
  QCOMPARE(page->timeline()->frame(), 5);

  const float recorded_x = page->frames().at(0).a.position(0, 0);
  Study::open(fixture_->path).use_frame_version(fixture_->first_take, 2);
  QTRY_VERIFY_WITH_TIMEOUT(page->frameVersions()->currentData().toInt() == 2 && !page->loading(),
                           kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(
      std::abs(page->frames().at(0).a.position(0, 0) - (recorded_x + kShift)) < 1e-5f, kWaitMs);
}

}  // namespace pairlab::studio::testing
