#include "tests/studio/session_test.h"

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>
#include <algorithm>

#include "app/studio/live_view.h"
#include "app/studio/session_page.h"
#include "dataset/study.h"

namespace pairlab::studio::testing {
namespace {

using capture::SessionEvent;
using capture::SessionState;

constexpr int kWaitMs = 15000;

bool inState(SessionPage* page, SessionState state) {
  return page->lastView() && page->lastView()->state == state;
}

// Pixels that are neither black nor grey: the colour map's, not the background's.
int colouredPixels(const QImage& image) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int y = 0; y < rgb.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
    for (int x = 0; x < rgb.width(); ++x) {
      const QRgb p = line[x];
      const int spread =
          std::max({qRed(p), qGreen(p), qBlue(p)}) - std::min({qRed(p), qGreen(p), qBlue(p)});
      if (spread > 40) ++n;
    }
  }
  return n;
}

}  // namespace

void SessionTest::init() {
  QVERIFY(dir_.isValid());
  path_ = std::filesystem::path(dir_.path().toStdString()) / "session.pairlab";
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
  Study study = Study::create(path_, StudyInfo{});
  const Id a = study.add_participant({0, "P01", 1.75, Handedness::Right, "", ""});
  const Id b = study.add_participant({0, "P02", 1.68, Handedness::Left, "", ""});
  pairing_ = study.add_pairing(a, b);
  const auto conditions = study.conditions();
  cells_.clear();
  for (int i = 0; i < 2; ++i) {
    PlanCell cell;
    cell.pairing_id = pairing_;
    cell.condition_id = conditions.at(static_cast<std::size_t>(i)).id;
    cell.position = i;
    cells_.push_back(study.add_plan_cell(cell));
  }
  window_ = std::make_unique<MainWindow>();
  window_->resize(1300, 820);
  window_->show();
  window_->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window_.get()));
}

void SessionTest::cleanup() {
  window_.reset();
}

SessionPage* SessionTest::openSessionPage(const QString& uri, double duration_s) {
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(path_.string()));
  if (!QTest::qWaitFor([&] { return opened.count() == 1; }, kWaitMs)) return nullptr;
  if (!window_->showPage(QStringLiteral("session"))) return nullptr;
  auto* page = window_->page<SessionPage>(QStringLiteral("session"));
  if (!page) return nullptr;
  capture::SessionOptions options;
  options.countdown_s = 0.3;
  options.duration_s = duration_s;
  page->setSessionOptions(options);
  page->setDeviceUri(uri);
  if (!page->selectPairing(pairing_)) return nullptr;
  return page;
}

void SessionTest::fullTakeThroughShortcutsIsStoredAndAccepted() {
  SessionPage* page = openSessionPage(QStringLiteral("pairlab-virtual://kinect/0?seed=11"), 1.0);
  QVERIFY(page);
  QCOMPARE(page->progressTable()->rowCount(), 2);

  auto* begin = page->findChild<QPushButton*>(QStringLiteral("beginButton"));
  QVERIFY(begin);
  // Showing the page lists the devices first; the virtual Kinect is among them.
  QTRY_VERIFY_WITH_TIMEOUT(begin->isEnabled(), kWaitMs);
  auto* uris = page->findChild<QComboBox*>(QStringLiteral("deviceUriBox"));
  QVERIFY(uris->findText("pairlab-virtual://", Qt::MatchStartsWith) >= 0);
  QTest::mouseClick(begin, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(page->sessionOpen(), kWaitMs);
  // Pre-flight passes once both people are in view: Record is enabled, Accept is not.
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView() && page->lastView()->preflight.ok(), kWaitMs);
  QVERIFY(inState(page, SessionState::Preparing));
  QVERIFY(page->button(SessionEvent::Start)->isEnabled());
  QVERIFY(!page->button(SessionEvent::Accept)->isEnabled());
  auto* preflight = page->findChild<QTableWidget*>(QStringLiteral("preflightTable"));
  QCOMPARE(preflight->rowCount(), 6);
  for (int row = 0; row < 6; ++row) QCOMPARE(preflight->item(row, 1)->text(), QString("ok"));
  auto* prompt = page->findChild<QLabel*>(QStringLiteral("promptLabel"));
  QVERIFY2(prompt->text().contains("P01"), qPrintable(prompt->text()));
  QVERIFY(prompt->text().contains("cell 1 of 2"));

  // A key that is not allowed now changes nothing.
  QTest::keyClick(page, Qt::Key_A);
  QVERIFY(inState(page, SessionState::Preparing));

  // The live view: colour-mapped depth with both skeletons on it.
  QTRY_VERIFY_WITH_TIMEOUT(colouredPixels(page->liveView()->depthImage()) > 2000, kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(
      !page->liveView()->skeletonA().empty() && !page->liveView()->skeletonB().empty(), kWaitMs);
  const QImage shown = page->liveView()->grab().toImage();
  QVERIFY(colouredPixels(shown) > 2000);

  QTest::keyClick(page, Qt::Key_Space);  // record
  QVERIFY2(!inState(page, SessionState::Preparing),
           qPrintable(QString::fromStdString(page->lastView()->message)));
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Review), kWaitMs);
  QVERIFY(page->button(SessionEvent::Accept)->isEnabled());
  QVERIFY(page->button(SessionEvent::Retake)->isEnabled());
  QVERIFY(!page->button(SessionEvent::Start)->isEnabled());
  const auto take = page->lastView()->last_take;
  QVERIFY(take);
  QCOMPARE(take->status, TakeStatus::Complete);
  QCOMPARE(page->lastView()->recorder.dropped, 0LL);
  auto* counters = page->findChild<QLabel*>(QStringLiteral("countersLabel"));
  QVERIFY2(counters->text().contains("dropped 0"), qPrintable(counters->text()));
  auto* review = page->findChild<QLabel*>(QStringLiteral("reviewLabel"));
  QVERIFY2(review->text().contains("complete"), qPrintable(review->text()));
  QCOMPARE(page->progressTable()->item(0, 3)->text(), QString("recorded"));

  QTest::keyClick(page, Qt::Key_A);  // accept
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Preparing), kWaitMs);
  QCOMPARE(page->lastView()->prompt->cell_id, cells_[1]);
  QCOMPARE(page->progressTable()->item(0, 3)->text(), QString("accepted"));
  QCOMPARE(page->progressTable()->item(0, 4)->text(), QString("1"));

  page->endSession();
  QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), kWaitMs);

  const Study study = Study::open(path_);
  const auto takes = study.takes_of_cell(cells_[0]);
  QCOMPARE(takes.size(), std::size_t{1});
  QCOMPARE(takes[0].id, take->take_id);
  QCOMPARE(takes[0].status, TakeStatus::Complete);
  const int frames = study.frame_count(takes[0].id);
  QCOMPARE(frames, take->frames);
  // 1 s at 30 fps on a normal build; how many frames a slow (sanitizer) build renders in that
  // second is the benchmarks' business, that every one of them is stored is this test's.
  QVERIFY2(frames > 0, qPrintable(QString::number(frames)));
  QCOMPARE(study.plan_cell(cells_[0]).status, CellStatus::Accepted);
  QCOMPARE(study.plan_cell(cells_[1]).status, CellStatus::Pending);
}

void SessionTest::lostDeviceShowsStatusAndTheSessionGoesOn() {
  // The device disconnects once, 60 frames after it opened (during or just before the take).
  SessionPage* page = openSessionPage(
      QStringLiteral("pairlab-virtual://kinect/0?seed=12&depth=off&disconnect_after=60"), 0.0);
  QVERIFY(page);
  auto* begin = page->findChild<QPushButton*>(QStringLiteral("beginButton"));
  QTRY_VERIFY_WITH_TIMEOUT(begin->isEnabled(), kWaitMs);
  QTest::mouseClick(begin, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(page->sessionOpen(), kWaitMs);
  auto* status = page->findChild<QLabel*>(QStringLiteral("sessionStatus"));
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView() && page->lastView()->live.disconnects >= 1, kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(
      status->text().contains("not streaming") || page->lastView()->live.sensor_open, kWaitMs);
  // After the device returns the page records again.
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView()->live.sensor_open && page->lastView()->preflight.ok(),
                           kWaitMs);
  QVERIFY(page->button(SessionEvent::Start)->isEnabled());
  QTest::mouseClick(page->button(SessionEvent::Start), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Recording), kWaitMs);
  QTest::keyClick(page, Qt::Key_Space);  // stop
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Review), kWaitMs);
  QVERIFY(page->lastView()->last_take);
  QCOMPARE(page->lastView()->last_take->status, TakeStatus::Complete);
  auto* counters = page->findChild<QLabel*>(QStringLiteral("countersLabel"));
  QVERIFY2(counters->text().contains("disconnects 1"), qPrintable(counters->text()));
}

}  // namespace pairlab::studio::testing
