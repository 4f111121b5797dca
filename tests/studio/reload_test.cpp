#include "tests/studio/reload_test.h"

#include <QAction>
#include <QDir>
#include <QProcess>
#include <QSignalSpy>
#include <QTableView>
#include <QtTest>

#include "app/studio/participant_model.h"
#include "app/studio/participants_page.h"
#include "app/studio/recent_files.h"
#include "app/studio/study_document.h"
#include "app/studio/take_model.h"
#include "app/studio/takes_page.h"
#include "dataset/study.h"

namespace pairlab::studio::testing {
namespace {

constexpr int kWaitMs = 30000;

QString pairlabProgram() {
  return QString::fromLocal8Bit(qgetenv("PAIRLAB_BUILD_DIR")) + QStringLiteral("/app/cli/pairlab");
}

QAction* action(const QWidget* window, const char* name) {
  return window->findChild<QAction*>(QString::fromLatin1(name));
}

}  // namespace

void ReloadTest::init() {
  fixture_ = std::make_unique<FixtureStudy>();
  build_fixture(*fixture_);
  window_ = std::make_unique<MainWindow>();
  window_->resize(1280, 800);
  window_->show();
}

void ReloadTest::cleanup() {
  window_.reset();
  fixture_.reset();
}

void ReloadTest::openFixture() {
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(fixture_->path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
}

void ReloadTest::takesSimulatedByTheCommandLineAppearOnTheTakesPage() {
  openFixture();
  QVERIFY(window_->showPage(QStringLiteral("takes")));
  auto* page = window_->page<TakesPage>(QStringLiteral("takes"));
  QCOMPARE(page->takeModel()->rowCount(), 5);
  // A second process, the real command, records three pending cells into the open study.
  QProcess simulate;
  simulate.start(pairlabProgram(),
                 {QStringLiteral("simulate"), QString::fromStdString(fixture_->path.string()),
                  QStringLiteral("--takes"), QStringLiteral("3"), QStringLiteral("--direct")});
  QVERIFY2(simulate.waitForFinished(120000), qPrintable(pairlabProgram()));
  QVERIFY2(simulate.exitCode() == 0, simulate.readAllStandardError().constData());
  QCOMPARE(static_cast<int>(Study::open(fixture_->path, StudyAccess::ReadOnly).takes().size()), 8);
  // No click, no F5: the list shows the file.
  QTRY_COMPARE_WITH_TIMEOUT(page->takeModel()->rowCount(), 8, kWaitMs);
  QTRY_COMPARE_WITH_TIMEOUT(page->tableView()->model()->rowCount(), 8, kWaitMs);
}

void ReloadTest::participantAndAnnotationFromAnotherConnectionAppear() {
  openFixture();
  auto* people = window_->page<ParticipantsPage>(QStringLiteral("participants"));
  QCOMPARE(people->model()->rowCount(), 4);
  {
    Study other = Study::open(fixture_->path);  // another station's connection
    Participant p;
    p.code = "P05";
    p.height_m = 1.77;
    other.add_participant(p);
  }
  QTRY_COMPARE_WITH_TIMEOUT(people->model()->rowCount(), 5, kWaitMs);
  QCOMPARE(window_->document()->participantCode(
               Study::open(fixture_->path, StudyAccess::ReadOnly).find_participant("P05")->id),
           QStringLiteral("P05"));
  // Another annotator's version: the take's review follows.
  const Id take = fixture_->import_take;
  auto bens = [&] {
    const annotate::TakeReview* review = window_->document()->review(take);
    return review && review->speaking && review->speaking->annotator == "ben";
  };
  QVERIFY(!bens());
  {
    Study other = Study::open(fixture_->path);
    Annotation a;
    a.take_id = take;
    a.annotator = "ben";
    a.contact_frame = 12;
    other.add_annotation(a);
  }
  QTRY_VERIFY_WITH_TIMEOUT(bens(), kWaitMs);
}

void ReloadTest::f5ReloadsAndCtrlDigitsGoToThePages() {
  openFixture();
  QAction* reload = action(window_.get(), "reloadAction");
  QVERIFY(reload);
  QCOMPARE(reload->shortcut(), QKeySequence(Qt::Key_F5));
  auto* people = window_->page<ParticipantsPage>(QStringLiteral("participants"));
  {
    Study other = Study::open(fixture_->path);
    Participant p;
    p.code = "P09";
    p.height_m = 1.65;
    other.add_participant(p);
  }
  // F5 reads it at once, before the watch would.
  window_->activateWindow();
  QTest::keyClick(window_.get(), Qt::Key_F5);
  QCOMPARE(people->model()->rowCount(), 5);
  // Ctrl+2 is the second page, Ctrl+1 the first, wherever the focus is.
  window_->showPage(QStringLiteral("participants"));
  QTest::keyClick(window_.get(), Qt::Key_2, Qt::ControlModifier);
  QCOMPARE(window_->currentPageId(), QStringLiteral("grid"));
  QTest::keyClick(window_.get(), Qt::Key_3, Qt::ControlModifier);
  QCOMPARE(window_->currentPageId(), QStringLiteral("takes"));
  QTest::keyClick(window_.get(), Qt::Key_1, Qt::ControlModifier);
  QCOMPARE(window_->currentPageId(), QStringLiteral("participants"));
}

void ReloadTest::studyMenuEntriesWaitForAStudy() {
  for (const char* name : {"importAction", "exportAction", "planAction", "splitAction",
                           "suggestAction", "reloadAction"}) {
    QAction* a = action(window_.get(), name);
    QVERIFY2(a, name);
    QVERIFY2(!a->isEnabled(), name);
  }
  openFixture();
  for (const char* name : {"importAction", "exportAction", "planAction", "reloadAction"})
    QVERIFY2(action(window_.get(), name)->isEnabled(), name);
  QVERIFY(window_->closeStudy());
  QVERIFY(!action(window_.get(), "exportAction")->isEnabled());
}

void ReloadTest::relativePathIsRememberedAsTheFileItNamed() {
  RecentFiles::clear();
  const QString before = QDir::currentPath();
  QVERIFY(QDir::setCurrent(QString::fromStdString(fixture_->path.parent_path().string())));
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(fixture_->path.filename().string()));
  // The working directory changes while the study opens (OpenNI2 does so on the Session page).
  QVERIFY(QDir::setCurrent(before));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  QCOMPARE(RecentFiles::list().value(0), QString::fromStdString(fixture_->path.string()));
}

}  // namespace pairlab::studio::testing
