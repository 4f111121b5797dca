#include "tests/studio/session_test.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QtTest>
#include <algorithm>

#include "app/studio/grid_model.h"
#include "app/studio/grid_page.h"
#include "app/studio/live_view.h"
#include "app/studio/prompt_view.h"
#include "app/studio/session_page.h"
#include "app/studio/takes_page.h"
#include "capture/retrack.h"
#include "dataset/study.h"
#include "tests/studio/view_cell.h"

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

// The prompt fits (whole, word-wrapped) at both window sizes the lab uses, in a readable size.
void checkPromptFits(MainWindow* window, SessionPage* page, const char* state) {
  for (const QSize size : {QSize(1280, 800), QSize(1024, 700)}) {
    window->resize(size);
    QTRY_COMPARE_WITH_TIMEOUT(window->size(), size, kWaitMs);
    QCoreApplication::processEvents();
    PromptView* prompt = page->promptView();
    QVERIFY2(!prompt->plainText().isEmpty(), state);
    QVERIFY2(prompt->isVisible(), state);
    QVERIFY2(prompt->textFits(), qPrintable(QStringLiteral("%1 at %2x%3: %4")
                                                .arg(state)
                                                .arg(size.width())
                                                .arg(size.height())
                                                .arg(prompt->plainText())));
    QVERIFY2(prompt->fittedPointSize() >= 14.0,
             qPrintable(QStringLiteral("%1: %2 pt").arg(state).arg(prompt->fittedPointSize())));
    // Inside the window, not under its edge.
    const QRect shown(prompt->mapTo(window, QPoint(0, 0)), prompt->size());
    QVERIFY2(window->rect().contains(shown), state);
    // The buttons' words are whole too.
    for (auto* button : page->findChildren<QPushButton*>()) {
      if (!button->isVisible()) continue;
      QVERIFY2(button->width() >= button->fontMetrics().horizontalAdvance(button->text()),
               qPrintable(QStringLiteral("%1: '%2' in %3 px at %4x%5")
                              .arg(state, button->text())
                              .arg(button->width())
                              .arg(size.width())
                              .arg(size.height())));
    }
  }
}

}  // namespace

void SessionTest::addCells(int count) {
  Study study = Study::open(path_);
  const auto conditions = study.conditions();
  for (int i = 0; i < count; ++i) {
    PlanCell cell;
    cell.pairing_id = pairing_;
    const std::size_t n = cells_.size();
    cell.condition_id = conditions.at(n % conditions.size()).id;
    cell.repetition = static_cast<int>(n / conditions.size()) + 1;
    cell.position = static_cast<int>(n);
    cells_.push_back(study.add_plan_cell(cell));
  }
}

SessionPage* SessionTest::beginOn(const QString& uri, double duration_s,
                                  capture::SessionOptions options) {
  SessionPage* page = openSessionPage(uri, duration_s, options);
  if (!page) return nullptr;
  auto* begin = page->findChild<QPushButton*>(QStringLiteral("beginButton"));
  if (!QTest::qWaitFor([&] { return begin->isEnabled(); }, kWaitMs)) return nullptr;
  QTest::mouseClick(begin, Qt::LeftButton);
  if (!QTest::qWaitFor([&] { return page->sessionOpen(); }, kWaitMs)) return nullptr;
  return page;
}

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

SessionPage* SessionTest::openSessionPage(const QString& uri, double duration_s,
                                          capture::SessionOptions options) {
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(path_.string()));
  if (!QTest::qWaitFor([&] { return opened.count() == 1; }, kWaitMs)) return nullptr;
  if (!window_->showPage(QStringLiteral("session"))) return nullptr;
  auto* page = window_->page<SessionPage>(QStringLiteral("session"));
  if (!page) return nullptr;
  if (options.countdown_s == capture::SessionOptions{}.countdown_s) options.countdown_s = 0.3;
  options.duration_s = duration_s;
  page->setSessionOptions(options);
  page->setDeviceUri(uri);
  if (!page->selectPairing(pairing_)) return nullptr;
  return page;
}

void SessionTest::fullTakeThroughShortcutsIsStoredAndAccepted() {
  SessionPage* page = openSessionPage(QStringLiteral("pairlab-virtual://kinect/0?seed=11"), 1.0);
  QVERIFY(page);
  QCOMPARE(page->progressTable()->model()->rowCount(), 2);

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
  auto* preflight = page->findChild<QTableView*>(QStringLiteral("preflightTable"));
  QCOMPARE(preflight->model()->rowCount(), 6);
  for (int row = 0; row < 6; ++row) QCOMPARE(cell(preflight, row, 1), QString("ok"));
  auto* prompt = page->promptView();
  QVERIFY2(prompt->plainText().contains("P01"), qPrintable(prompt->plainText()));
  QVERIFY(prompt->plainText().contains("cell 1 of 2"));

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
  QCOMPARE(cell(page->progressTable(), 0, 3), QString("recorded"));

  QTest::keyClick(page, Qt::Key_A);  // accept
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Preparing), kWaitMs);
  QCOMPARE(page->lastView()->prompt->cell_id, cells_[1]);
  QCOMPARE(cell(page->progressTable(), 0, 3), QString("accepted"));
  QCOMPARE(cell(page->progressTable(), 0, 4), QString("1"));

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

void SessionTest::promptIsNeverCutAndTheStateFollowsTheChecks() {
  addCells(27);  // 29 cells, as a pairing of the paper's plan has
  capture::SessionOptions options;
  options.countdown_s = 3600.0;  // the countdown holds still while it is looked at
  options.min_take_s = 3600.0;   // any Stop ends the take interrupted
  SessionPage* page = beginOn(QStringLiteral("pairlab-virtual://kinect/0?seed=11"), 0.0, options);
  QVERIFY(page);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView() && page->lastView()->preflight.ok(), kWaitMs);
  // All checks ok: the state says ready, not "Preparing".
  QTRY_VERIFY_WITH_TIMEOUT(page->stateLabel()->text().startsWith("Ready"), kWaitMs);
  checkPromptFits(window_.get(), page, "preparing");

  // The cell list shows many of the 29 cells at the smaller size.
  window_->resize(1024, 700);
  QTRY_COMPARE_WITH_TIMEOUT(window_->size(), QSize(1024, 700), kWaitMs);
  QCOMPARE(page->progressTable()->model()->rowCount(), 29);
  int visible = 0;
  QTableView* table = page->progressTable();
  for (int row = 0; row < table->model()->rowCount(); ++row)
    if (table->viewport()->rect().contains(table->visualRect(table->model()->index(row, 0))))
      ++visible;
  QVERIFY2(visible >= 6, qPrintable(QString::number(visible)));

  QTest::keyClick(page, Qt::Key_Space);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Countdown), kWaitMs);
  checkPromptFits(window_.get(), page, "countdown");
  QTest::keyClick(page, Qt::Key_Space);  // cancels the countdown
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Preparing), kWaitMs);

  // Recording and review: the next session has a short countdown.
  page->endSession();
  QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), kWaitMs);
  options.countdown_s = 0.3;
  page->setSessionOptions(options);
  QTest::mouseClick(page->findChild<QPushButton*>(QStringLiteral("beginButton")), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(page->sessionOpen(), kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView() && page->lastView()->preflight.ok(), kWaitMs);
  QTest::keyClick(page, Qt::Key_Space);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Recording), kWaitMs);
  checkPromptFits(window_.get(), page, "recording");
  QTest::keyClick(page, Qt::Key_Space);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Review), kWaitMs);
  checkPromptFits(window_.get(), page, "review of an interrupted take");
  QTest::keyClick(page, Qt::Key_R);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Preparing), kWaitMs);
  QVERIFY2(page->promptView()->plainText().contains("the last take was interrupted"),
           qPrintable(page->promptView()->plainText()));
  checkPromptFits(window_.get(), page, "after an interrupted take");

  // A complete take under review, then the end of the pairing (every other cell skipped).
  page->endSession();
  QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), kWaitMs);
  options.min_take_s = 0.0;
  options.duration_s = 1.0;
  page->setSessionOptions(options);
  QTest::mouseClick(page->findChild<QPushButton*>(QStringLiteral("beginButton")), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(page->sessionOpen(), kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(
      inState(page, SessionState::Preparing) && page->lastView()->preflight.ok(), kWaitMs);
  QTest::keyClick(page, Qt::Key_Space);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Review), kWaitMs);
  QCOMPARE(page->lastView()->last_take->status, TakeStatus::Complete);
  checkPromptFits(window_.get(), page, "review of a complete take");
  QTest::keyClick(page, Qt::Key_A);
  while (!inState(page, SessionState::Finished)) {
    QTRY_VERIFY_WITH_TIMEOUT(page->button(SessionEvent::Skip)->isEnabled(), kWaitMs);
    QTest::keyClick(page, Qt::Key_S);
  }
  QVERIFY2(page->promptView()->plainText().contains("Every cell of this pairing is done"),
           qPrintable(page->promptView()->plainText()));
  checkPromptFits(window_.get(), page, "finished");
}

void SessionTest::badDeviceAddressIsRefusedWithAClearMessage() {
  SessionPage* page = openSessionPage(QStringLiteral("freenect2://9"), 1.0);
  QVERIFY(page);
  auto* begin = page->findChild<QPushButton*>(QStringLiteral("beginButton"));
  QTRY_VERIFY_WITH_TIMEOUT(begin->isEnabled(), kWaitMs);
  QTest::mouseClick(begin, Qt::LeftButton);
  QMessageBox* box = nullptr;
  QTRY_VERIFY_WITH_TIMEOUT(
      (box = window_->findChild<QMessageBox*>(QStringLiteral("errorBox"))) != nullptr, kWaitMs);
  QVERIFY2(box->text().contains("freenect2://9"), qPrintable(box->text()));
  box->close();
  delete box;  // WA_DeleteOnClose defers it; the next look must not find this one
  QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), kWaitMs);
  QVERIFY(!page->sessionOpen());
  QVERIFY(!page->button(SessionEvent::Start)->isEnabled());
  auto* status = page->findChild<QLabel*>(QStringLiteral("sessionStatus"));
  QVERIFY2(status->text().contains("freenect2://9"), qPrintable(status->text()));
  // A virtual Kinect address with a malformed value: the device's own reason is shown.
  page->setDeviceUri(QStringLiteral("pairlab-virtual://kinect/0?speed=fast"));
  QTest::mouseClick(begin, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(
      (box = window_->findChild<QMessageBox*>(QStringLiteral("errorBox"))) != nullptr, kWaitMs);
  QVERIFY2(box->text().contains("speed=fast: not a number"), qPrintable(box->text()));
  box->close();
  QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), kWaitMs);
  QVERIFY(!page->sessionOpen());
  // A good address afterwards begins normally.
  page->setDeviceUri(QStringLiteral("pairlab-virtual://kinect/0?seed=11&depth=off"));
  QTest::mouseClick(begin, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(page->sessionOpen(), kWaitMs);
}

void SessionTest::sensorThatStopsShowsNoSignalNotAFrozenSkeleton() {
  // The device goes away after 40 frames and stays away for the rest of the test.
  SessionPage* page =
      beginOn(QStringLiteral(
                  "pairlab-virtual://kinect/0?seed=12&disconnect_after=40&return_after_ms=600000"),
              0.0, {});
  QVERIFY(page);
  QTRY_VERIFY_WITH_TIMEOUT(!page->liveView()->skeletonA().empty(), kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView()->live.disconnects >= 1, kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(page->liveView()->noSignal().contains("NO SIGNAL"), kWaitMs);
  QVERIFY(page->liveView()->skeletonA().empty());
  QVERIFY(page->liveView()->skeletonB().empty());
  QTRY_VERIFY_WITH_TIMEOUT(page->stateLabel()->text().contains("No signal"), kWaitMs);
  QVERIFY(!page->button(SessionEvent::Start)->isEnabled() || !page->lastView()->preflight.ok());
  // The overlay is drawn: a grab is mostly the grey of the overlay, not the depth colours.
  const QImage shown = page->liveView()->grab().toImage();
  QVERIFY(colouredPixels(shown) < shown.width() * shown.height() / 10);
}

void SessionTest::shortTakeReplaySkipUndoAndSummary() {
  capture::SessionOptions options;
  options.min_take_s = 3600.0;  // a Stop always comes before the minimum
  SessionPage* page =
      beginOn(QStringLiteral("pairlab-virtual://kinect/0?seed=11&depth=off"), 0.0, options);
  QVERIFY(page);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView() && page->lastView()->preflight.ok(), kWaitMs);
  QTest::keyClick(page, Qt::Key_Space);
  QTRY_VERIFY_WITH_TIMEOUT(
      inState(page, SessionState::Recording) && page->lastView()->recorder.committed >= 5, kWaitMs);
  QTest::keyClick(page, Qt::Key_Space);  // the stray Space
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Review), kWaitMs);
  const auto take = *page->lastView()->last_take;
  QCOMPARE(take.status, TakeStatus::Interrupted);
  QVERIFY(!page->button(SessionEvent::Accept)->isEnabled());
  auto* review = page->findChild<QLabel*>(QStringLiteral("reviewLabel"));
  // Named by its name, not its row id.
  QVERIFY2(review->text().contains(QString::fromStdString(take.key)), qPrintable(review->text()));
  QVERIFY2(review->text().contains("minimum take length"), qPrintable(review->text()));
  QVERIFY(!review->text().contains(QStringLiteral("Take %1").arg(take.take_id)));

  // Replay before deciding: the take's frames play in the live picture.
  QVERIFY(page->replayButton()->isEnabled());
  QSignalSpy replayed(page, &SessionPage::replayFinished);
  QTest::keyClick(page, Qt::Key_P);
  QTRY_VERIFY_WITH_TIMEOUT(page->replayedFrames() > 0, kWaitMs);
  QVERIFY2(page->liveView()->caption().contains(QString::fromStdString(take.key)),
           qPrintable(page->liveView()->caption()));
  QVERIFY(!page->liveView()->skeletonA().empty());
  QTRY_COMPARE_WITH_TIMEOUT(replayed.count(), 1, kWaitMs);
  QCOMPARE(page->replayedFrames(), Study::open(path_).frame_count(take.take_id));

  // Skip is undoable.
  QTest::keyClick(page, Qt::Key_S);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView()->prompt->cell_id == cells_[1], kWaitMs);
  QVERIFY(page->button(SessionEvent::UndoSkip)->isEnabled());
  QTest::keyClick(page, Qt::Key_U);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView()->prompt->cell_id == cells_[0], kWaitMs);
  QCOMPARE(page->lastView()->cells_skipped, 0);

  // Skipping both ends the session with its summary.
  QTest::keyClick(page, Qt::Key_S);
  QTRY_VERIFY_WITH_TIMEOUT(
      page->lastView()->prompt && page->lastView()->prompt->cell_id == cells_[1], kWaitMs);
  QTest::keyClick(page, Qt::Key_S);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Finished), kWaitMs);
  checkPromptFits(window_.get(), page, "finished");
  QVERIFY(page->summaryLabel()->isVisible());
  const QString summary = page->summaryLabel()->text();
  QVERIFY2(summary.contains("0 of 2 cells accepted, 2 skipped"), qPrintable(summary));
  QVERIFY2(summary.contains("1 takes recorded (0 complete, 1 interrupted)"), qPrintable(summary));
  page->endSession();
  QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), kWaitMs);
  QVERIFY(page->summaryLabel()->isVisible());  // still there after End session
}

namespace {

// Where each of the page's buttons is in the window: what the operator's mouse aims at.
QMap<QString, QRect> buttonPlaces(MainWindow* window, SessionPage* page) {
  QMap<QString, QRect> places;
  for (auto* button : page->findChildren<QPushButton*>()) {
    if (button->objectName().isEmpty()) continue;
    places[button->objectName()] = QRect(button->mapTo(window, QPoint(0, 0)), button->size());
  }
  return places;
}

QString moved(const QMap<QString, QRect>& before, const QMap<QString, QRect>& now) {
  QStringList out;
  for (auto it = before.begin(); it != before.end(); ++it) {
    if (now.value(it.key()) != it.value())
      out << QStringLiteral("%1 (%2,%3 -> %4,%5)")
                 .arg(it.key())
                 .arg(it.value().x())
                 .arg(it.value().y())
                 .arg(now.value(it.key()).x())
                 .arg(now.value(it.key()).y());
  }
  return out.join(QStringLiteral(", "));
}

}  // namespace

void SessionTest::buttonsStayPutWhileTheTextsAroundThemChange() {
  SessionPage* page =
      beginOn(QStringLiteral("pairlab-virtual://kinect/0?seed=11&depth=off"), 1.0, {});
  QVERIFY(page);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView() && page->lastView()->preflight.ok(), kWaitMs);
  QCoreApplication::processEvents();
  const auto preparing = buttonPlaces(window_.get(), page);
  QVERIFY(preparing.contains(QStringLiteral("acceptButton")));
  // A key refused now: its reason comes in the status line.
  QTest::keyClick(page, Qt::Key_A);
  QCoreApplication::processEvents();
  QVERIFY2(moved(preparing, buttonPlaces(window_.get(), page)).isEmpty(),
           qPrintable(QStringLiteral("after a refused key: ") +
                      moved(preparing, buttonPlaces(window_.get(), page))));
  QTest::keyClick(page, Qt::Key_Space);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Recording), kWaitMs);
  QCoreApplication::processEvents();
  QVERIFY2(moved(preparing, buttonPlaces(window_.get(), page)).isEmpty(),
           qPrintable(QStringLiteral("recording: ") +
                      moved(preparing, buttonPlaces(window_.get(), page))));
  // The review brings its lines (take, frames, warnings) and the status its own.
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Review), kWaitMs);
  QTRY_VERIFY_WITH_TIMEOUT(page->findChild<QLabel*>(QStringLiteral("reviewLabel"))->isVisible(),
                           kWaitMs);
  QCoreApplication::processEvents();
  QVERIFY2(
      moved(preparing, buttonPlaces(window_.get(), page)).isEmpty(),
      qPrintable(QStringLiteral("review: ") + moved(preparing, buttonPlaces(window_.get(), page))));
  QTest::keyClick(page, Qt::Key_A);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Preparing), kWaitMs);
  QCoreApplication::processEvents();
  // Undo accept is there now, where it was kept free for it; nothing else moved.
  QVERIFY(page->button(SessionEvent::UndoAccept)->isVisible());
  QVERIFY2(moved(preparing, buttonPlaces(window_.get(), page)).isEmpty(),
           qPrintable(QStringLiteral("after accept: ") +
                      moved(preparing, buttonPlaces(window_.get(), page))));
}

void SessionTest::anAcceptCanBeUndoneAndTheTakeIsReviewedAgain() {
  SessionPage* page =
      beginOn(QStringLiteral("pairlab-virtual://kinect/0?seed=11&depth=off"), 1.0, {});
  QVERIFY(page);
  QTRY_VERIFY_WITH_TIMEOUT(page->lastView() && page->lastView()->preflight.ok(), kWaitMs);
  QVERIFY(!page->button(SessionEvent::UndoAccept)->isVisible());  // nothing to undo yet
  QTest::keyClick(page, Qt::Key_Space);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Review), kWaitMs);
  const auto take = *page->lastView()->last_take;
  QCOMPARE(take.status, TakeStatus::Complete);
  QTest::keyClick(page, Qt::Key_A);  // accepted by mistake
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Preparing), kWaitMs);
  QCOMPARE(cell(page->progressTable(), 0, 3), QString("accepted"));
  QCOMPARE(Study::open(path_).plan_cell(cells_[0]).status, CellStatus::Accepted);
  QVERIFY(page->button(SessionEvent::UndoAccept)->isVisible());
  QVERIFY(page->button(SessionEvent::UndoAccept)->isEnabled());

  QTest::keyClick(page, Qt::Key_Z);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Review), kWaitMs);
  QCOMPARE(page->lastView()->prompt->cell_id, cells_[0]);
  QCOMPARE(page->lastView()->last_take->take_id, take.take_id);
  auto* review = page->findChild<QLabel*>(QStringLiteral("reviewLabel"));
  QVERIFY2(review->text().contains(QString::fromStdString(take.key)), qPrintable(review->text()));
  QCOMPARE(cell(page->progressTable(), 0, 3), QString("recorded"));
  QCOMPARE(Study::open(path_).plan_cell(cells_[0]).status, CellStatus::Recorded);
  QVERIFY(!page->button(SessionEvent::UndoAccept)->isVisible());
  // Decided again: a retake, and the first take stays in the study.
  QTest::keyClick(page, Qt::Key_R);
  QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Preparing), kWaitMs);
  QCOMPARE(page->lastView()->prompt->cell_id, cells_[0]);
  QCOMPARE(Study::open(path_).takes_of_cell(cells_[0]).size(), std::size_t{1});
}

void SessionTest::aSkippedCellReadsSkippedOnTheSessionGridAndTakesPages() {
  SessionPage* page =
      beginOn(QStringLiteral("pairlab-virtual://kinect/0?seed=11&depth=off"), 1.0, {});
  QVERIFY(page);
  QTRY_VERIFY_WITH_TIMEOUT(page->button(SessionEvent::Skip)->isEnabled(), kWaitMs);
  QCOMPARE(cell(page->progressTable(), 0, 3), QString("pending"));
  QTest::keyClick(page, Qt::Key_S);
  QTRY_VERIFY_WITH_TIMEOUT(
      page->lastView()->prompt && page->lastView()->prompt->cell_id == cells_[1], kWaitMs);
  QTRY_COMPARE_WITH_TIMEOUT(cell(page->progressTable(), 0, 3), QString("skipped"), kWaitMs);
  QCOMPARE(cell(page->progressTable(), 1, 3), QString("pending"));

  // The Grid: the skipped cell says so, in its text, its tooltip and the label its takes get.
  auto* grid = window_->page<GridPage>(QStringLiteral("grid"));
  QModelIndex skipped, waiting;
  for (int r = 0; r < grid->gridModel()->rowCount(); ++r) {
    for (int c = 0; c < grid->gridModel()->columnCount(); ++c) {
      const QModelIndex index = grid->gridModel()->index(r, c);
      const auto ids = index.data(GridModel::PlanCellsRole).value<QList<qint64>>();
      if (ids.contains(cells_[0])) skipped = index;
      if (ids.contains(cells_[1])) waiting = index;
    }
  }
  QVERIFY(skipped.isValid() && waiting.isValid());
  QCOMPARE(skipped.data().toString(), QStringLiteral("skip"));
  const QString tip = skipped.data(Qt::ToolTipRole).toString();
  QVERIFY2(tip.contains("1 skipped") && !tip.contains("pending"), qPrintable(tip));
  QCOMPARE(waiting.data().toString(), QStringLiteral("·"));
  QVERIFY(waiting.data(Qt::ToolTipRole).toString().contains("1 pending"));
  QVERIFY(grid->activate(skipped.row(), skipped.column()));
  auto* takes = window_->page<TakesPage>(QStringLiteral("takes"));
  QVERIFY2(takes->cellLabel().contains("skipped"), qPrintable(takes->cellLabel()));

  // Undone, it waits again.
  window_->showPage(QStringLiteral("session"));
  QTest::keyClick(page, Qt::Key_U);
  QTRY_COMPARE_WITH_TIMEOUT(cell(page->progressTable(), 0, 3), QString("pending"), kWaitMs);
  QTRY_COMPARE_WITH_TIMEOUT(skipped.data().toString(), QStringLiteral("·"), kWaitMs);
}

void SessionTest::thePairingIsRememberedPerStudy() {
  Id second = 0;
  {
    Study study = Study::open(path_);
    const Id c = study.add_participant({0, "P03", 1.80, Handedness::Right, "", ""});
    const Id d = study.add_participant({0, "P04", 1.60, Handedness::Right, "", ""});
    second = study.add_pairing(c, d);
    PlanCell cell;
    cell.pairing_id = second;
    cell.condition_id = study.conditions().at(0).id;
    cell.position = 2;
    study.add_plan_cell(cell);
  }
  SessionPage* page = openSessionPage(QStringLiteral("pairlab-virtual://kinect/0?seed=11"), 1.0);
  QVERIFY(page);
  auto* pairing = page->findChild<QComboBox*>(QStringLiteral("pairingBox"));
  QCOMPARE(pairing->currentData().toLongLong(), pairing_);  // selectPairing() chose the first
  // The operator chooses the second pairing in the box, as with the mouse or the keyboard.
  pairing->setFocus();
  QTest::keyClick(pairing, Qt::Key_Down);
  QCOMPARE(pairing->currentData().toLongLong(), second);

  // Closed and opened again in a new window: the second pairing is the one chosen.
  window_ = std::make_unique<MainWindow>();
  window_->resize(1300, 820);
  window_->show();
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(path_.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  window_->showPage(QStringLiteral("session"));
  page = window_->page<SessionPage>(QStringLiteral("session"));
  pairing = page->findChild<QComboBox*>(QStringLiteral("pairingBox"));
  QCOMPARE(pairing->currentData().toLongLong(), second);
  QCOMPARE(page->progressTable()->model()->rowCount(), 1);  // the second pairing's one cell
}

}  // namespace pairlab::studio::testing

namespace pairlab::studio::testing {

// The Session page records as `pairlab session` does: with PairLab's tracker over depth alone,
// each take keeps its .oni beside the study (what the Takes page's Retrack reads); with "Keep
// depth" cleared, none.
void SessionTest::takesByPairLabsTrackerKeepTheirDepthUnlessTheBoxIsCleared() {
  const QString depth_only =
      QStringLiteral("pairlab-virtual://kinect/0?seed=11&bodies=off&depth=on");
  std::optional<capture::SessionTakeSummary> kept;
  SessionPage* page = openSessionPage(depth_only, 1.0);
  QVERIFY(page);
  for (const bool keep : {true, false}) {
    auto* tracker = page->trackerBox();
    tracker->setCurrentIndex(tracker->findData(QStringLiteral("pairlab")));
    if (keep) QVERIFY(page->keepDepthBox()->isChecked());  // the default, as `pairlab session`
    page->keepDepthBox()->setChecked(keep);
    auto* begin = page->findChild<QPushButton*>(QStringLiteral("beginButton"));
    QTRY_VERIFY_WITH_TIMEOUT(begin->isEnabled(), kWaitMs);
    QTest::mouseClick(begin, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(page->sessionOpen(), kWaitMs);
    QVERIFY(!page->keepDepthBox()->isEnabled());  // fixed while the session is open
    QTRY_VERIFY_WITH_TIMEOUT(page->lastView() && page->lastView()->preflight.ok(), 4 * kWaitMs);
    QCOMPARE(QString::fromStdString(page->lastView()->live.tracker), QStringLiteral("pairlab"));
    QTest::keyClick(page, Qt::Key_Space);
    QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Review), kWaitMs);
    const auto take = *page->lastView()->last_take;
    auto* review = page->findChild<QLabel*>(QStringLiteral("reviewLabel"));
    if (keep) {
      QCOMPARE(QString::fromStdString(take.depth),
               QStringLiteral("session-depth/%1.oni").arg(QString::fromStdString(take.key)));
      QVERIFY2(review->text().contains(QStringLiteral("depth kept in session-depth/")),
               qPrintable(review->text()));
      kept = take;
      QTest::keyClick(page, Qt::Key_A);
      QTRY_VERIFY_WITH_TIMEOUT(inState(page, SessionState::Preparing), kWaitMs);
    } else {
      QVERIFY2(take.depth.empty(), take.depth.c_str());
      QVERIFY2(!review->text().contains(QStringLiteral("depth kept")), qPrintable(review->text()));
    }
    page->endSession();
    QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), kWaitMs);
  }
  QVERIFY(kept);
  const Study study = Study::open(path_);
  const Take first = study.take(kept->take_id);
  QCOMPARE(QString::fromStdString(first.oni_path), QString::fromStdString(kept->depth));
  QVERIFY(std::filesystem::is_regular_file(capture::take_depth_file(path_, first)));
  const auto second = study.takes_of_cell(cells_[1]);
  QCOMPARE(second.size(), std::size_t{1});
  QVERIFY(second[0].oni_path.empty());
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(path_.parent_path() / "session-depth"))
    files += entry.is_regular_file();
  QCOMPARE(files, 1);
}

}  // namespace pairlab::studio::testing
