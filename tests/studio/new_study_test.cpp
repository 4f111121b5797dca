#include "tests/studio/new_study_test.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTimer>
#include <QtTest>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>

#include "app/studio/clips_page.h"
#include "app/studio/grid_model.h"
#include "app/studio/grid_page.h"
#include "app/studio/live_page.h"
#include "app/studio/participant_dialog.h"
#include "app/studio/participants_page.h"
#include "app/studio/prompt_view.h"
#include "app/studio/results_model.h"
#include "app/studio/session_page.h"
#include "app/studio/study_document.h"
#include "app/studio/take_model.h"
#include "app/studio/takes_page.h"
#include "app/studio/timeline.h"
#include "app/studio/train_page.h"
#include "dataset/layout.h"
#include "dataset/plan.h"
#include "dataset/study.h"
#include "dataset/timeouts.h"
#include "tests/studio/modal.h"
#include "tests/studio/view_cell.h"

namespace pairlab::studio::testing {
namespace {

using capture::SessionEvent;
using capture::SessionState;

constexpr int kTakes = 8;  // 3:1 gives a test share and a training set

// Every wait is on a condition; the deadline only ends a wait that would never succeed.
int waitMs() {
  return static_cast<int>(scaled(std::chrono::seconds(120)).count());
}

QAction* action(MainWindow& window, const char* name) {
  return window.findChild<QAction*>(QString::fromLatin1(name));
}

QPushButton* buttonNamed(QWidget* parent, const QString& text) {
  for (auto* b : parent->findChildren<QPushButton*>())
    if (b->text() == text) return b;
  return nullptr;
}

bool inState(SessionPage* page, SessionState state) {
  return page->lastView() && page->lastView()->state == state;
}

// The keys of one hand as the Clips page takes them: A's 1 2 3, B's 7 8 9 (left, right, both).
Qt::Key handKey(QChar hand, bool person_a) {
  const int base = person_a ? Qt::Key_1 : Qt::Key_7;
  if (hand == QLatin1Char('L')) return static_cast<Qt::Key>(base);
  if (hand == QLatin1Char('R')) return static_cast<Qt::Key>(base + 1);
  return static_cast<Qt::Key>(base + 2);
}

}  // namespace

void NewStudyTest::init() {
  QVERIFY(dir_.isValid());
  ClipsPage::setRememberedAnnotator(QStringLiteral("ana"));
  window_ = std::make_unique<MainWindow>();
  window_->resize(1280, 800);
  window_->show();
  window_->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(window_.get()));
}

void NewStudyTest::cleanup() {
  window_.reset();
}

void NewStudyTest::newStudyToATrainedModelWithoutTheCommandLine() {
  const int wait = waitMs();
  const std::filesystem::path path = std::filesystem::path(dir_.path().toStdString()) / "lab";

  // File > New study…: the file dialog is answered with a name; the study is created with the
  // ending added.
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  whenModal([](QWidget* w) { return qobject_cast<QFileDialog*>(w) != nullptr; },
            [&](QWidget* w) {
              auto* dialog = qobject_cast<QFileDialog*>(w);
              dialog->selectFile(QString::fromStdString(path.string()));
              static_cast<QDialog*>(dialog)->accept();  // as its Save button does
            });
  action(*window_, "newStudyAction")->trigger();
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, wait);
  const std::filesystem::path file = path.string() + ".pairlab";
  QVERIFY(std::filesystem::exists(file));
  QCOMPARE(window_->document()->path(), file);

  // A new study says what to do next on the Grid, and cannot plan for nobody.
  auto* grid = window_->page<GridPage>(QStringLiteral("grid"));
  QVERIFY(window_->showPage(QStringLiteral("grid")));
  QVERIFY(grid->planButton()->isVisible());
  QVERIFY(!grid->planButton()->isEnabled());

  // Two participants, added with the page's Add… button and its dialog; the plan button
  // appears where they were added once there are two.
  QVERIFY(window_->showPage(QStringLiteral("participants")));
  auto* people = window_->page<ParticipantsPage>(QStringLiteral("participants"));
  QVERIFY(people->planButton()->isHidden());
  for (const auto& [code, height] : {std::pair{"P01", 1.75}, std::pair{"P02", 1.68}}) {
    QTest::mouseClick(buttonNamed(people, QStringLiteral("Add…")), Qt::LeftButton);
    ParticipantDialog* dialog = nullptr;
    QTRY_VERIFY_WITH_TIMEOUT(
        (dialog = people->findChild<ParticipantDialog*>()) != nullptr && dialog->isVisible(), wait);
    QCOMPARE(dialog->codeEdit()->text(), QString::fromLatin1(code));  // the next free code
    dialog->heightEdit()->setValue(height);
    QTest::mouseClick(dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok),
                      Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(people->findChild<ParticipantDialog*>() == nullptr, wait);
    windowManagerReactivates(window_.get());
  }
  QCOMPARE(window_->document()->snapshot().participants.size(), std::size_t{2});
  QVERIFY(!people->planButton()->isHidden());

  // The Session page has nothing to record yet and says where the pairings come from.
  QVERIFY(window_->showPage(QStringLiteral("session")));
  auto* session = window_->page<SessionPage>(QStringLiteral("session"));
  auto* session_status = session->findChild<QLabel*>(QStringLiteral("sessionStatus"));
  QVERIFY2(session_status->text().contains(QStringLiteral("Make plan")),
           qPrintable(session_status->text()));

  // Make plan… on the Grid.
  QVERIFY(window_->showPage(QStringLiteral("grid")));
  QVERIFY(grid->planButton()->isEnabled());
  QVERIFY(grid->findChild<QLabel*>(QStringLiteral("gridHint"))->text().contains("Make plan"));
  // What the library plans for two people with the dialog's defaults: each in both roles, the
  // 15 conditions twice.
  const Plan expected = make_plan(plan_rule_for(2, PairingRule::Ring, 2));
  const int pairings = static_cast<int>(expected.pairings.size());
  const int plan_cells = static_cast<int>(expected.cells.size());
  const int pairing_cells = plan_cells / pairings;  // what one session records
  QString preview;
  whenDialog(QStringLiteral("planDialog"), [&](QDialog* d) {
    preview = d->findChild<QLabel*>(QStringLiteral("preview"))->text();
  });
  QTest::mouseClick(grid->planButton(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), wait);
  QCOMPARE(preview,
           QStringLiteral("%1 pairings, %2 takes to record").arg(pairings).arg(plan_cells));
  QTRY_COMPARE_WITH_TIMEOUT(grid->gridModel()->rowCount(), pairings, wait);
  QCOMPARE(grid->gridModel()->columnCount(), 15);
  // Made once; from now on the same buttons extend it (participants who join later).
  QCOMPARE(grid->planButton()->text(), QStringLiteral("Extend plan…"));
  QCOMPARE(people->planButton()->text(), QStringLiteral("Extend plan…"));
  QVERIFY(grid->findChild<QLabel*>(QStringLiteral("gridHint"))->isHidden());
  auto* caption = grid->findChild<QLabel*>(QStringLiteral("gridCaption"));
  QVERIFY2(caption->text().contains(QStringLiteral("%1 plan cells, 0 takes").arg(plan_cells)),
           qPrintable(caption->text()));

  // The Session page: the pairing is there, the virtual Kinect is the device; eight takes are
  // recorded with Space (the take ends at its length) and accepted with A. The countdown is the
  // lab's setting (not on the page); a short one keeps the test quick.
  QVERIFY(window_->showPage(QStringLiteral("session")));
  QVERIFY2(!session_status->text().contains(QStringLiteral("Make plan")),
           qPrintable(session_status->text()));
  capture::SessionOptions options;
  options.countdown_s = 0.3;
  options.min_take_s = SessionPage::kDefaultMinTakeS;
  session->setSessionOptions(options);
  session->findChild<QDoubleSpinBox*>(QStringLiteral("takeLengthBox"))->setValue(2.0);
  const auto boxes = session->findChildren<QComboBox*>();
  QVERIFY(std::any_of(boxes.begin(), boxes.end(), [](QComboBox* box) {
    return box->currentText() == QString::fromUtf8("P01–P02");
  }));
  auto* begin = session->findChild<QPushButton*>(QStringLiteral("beginButton"));
  QTRY_VERIFY_WITH_TIMEOUT(begin->isEnabled(), wait);  // the devices are listed first
  QVERIFY(session->deviceUri().startsWith(QStringLiteral("pairlab-virtual://")));
  // What the supervisor would see if the session does not open: the status line, an error box,
  // and what is under the button's centre (a click there goes to whatever is on top).
  auto seen = [&] {
    QString text = QStringLiteral("status: ") + session_status->text();
    for (auto* box : window_->findChildren<QMessageBox*>())
      if (box->isVisible()) text += QStringLiteral("; box: ") + box->text();
    const QWidget* under = QApplication::widgetAt(begin->mapToGlobal(begin->rect().center()));
    text += QStringLiteral("; under Begin: ") +
            (under ? under->metaObject()->className() + QStringLiteral(" ") + under->objectName()
                   : QStringLiteral("nothing"));
    text += QStringLiteral("; listing devices: ") +
            (session->listingDevices() ? QStringLiteral("yes") : QStringLiteral("no"));
    return text;
  };
  QTest::mouseClick(begin, Qt::LeftButton);
  // A fifth of the function's 300 s: QTRY waits twice as long again before it reports.
  QTRY_VERIFY2_WITH_TIMEOUT(session->sessionOpen(), qPrintable(seen()), std::min(wait, 60000));
  QTRY_VERIFY_WITH_TIMEOUT(QApplication::activeWindow() == window_.get(),
                           wait);  // Space goes to it
  QCOMPARE(session->progressTable()->model()->rowCount(), pairing_cells);
  for (int take = 0; take < kTakes; ++take) {
    QTRY_VERIFY_WITH_TIMEOUT(inState(session, SessionState::Preparing) &&
                                 session->lastView()->preflight.ok() &&
                                 session->button(SessionEvent::Start)->isEnabled(),
                             wait);
    const QString cell = QStringLiteral("cell %1 of %2").arg(take + 1).arg(pairing_cells);
    QVERIFY2(session->promptView()->plainText().contains(cell),
             qPrintable(session->promptView()->plainText()));
    QTest::keyClick(session, Qt::Key_Space);
    QTRY_VERIFY_WITH_TIMEOUT(inState(session, SessionState::Review), wait);
    QCOMPARE(session->lastView()->last_take->status, TakeStatus::Complete);
    auto* review = session->findChild<QLabel*>(QStringLiteral("reviewLabel"));
    QVERIFY2(review->text().contains(QStringLiteral("complete")), qPrintable(review->text()));
    QTest::keyClick(session, Qt::Key_A);
    QTRY_COMPARE_WITH_TIMEOUT(testing::cell(session->progressTable(), take, 3),
                              QStringLiteral("accepted"), wait);
  }
  QTest::mouseClick(begin, Qt::LeftButton);  // End session
  QTRY_VERIFY_WITH_TIMEOUT(!session->busy() && !session->sessionOpen(), wait);
  QVERIFY(session->summaryLabel()->isVisible());
  const QString summary = session->summaryLabel()->text();
  QVERIFY2(
      summary.contains(QStringLiteral("%1 of %2 cells accepted").arg(kTakes).arg(pairing_cells)),
      qPrintable(summary));
  QVERIFY2(summary.contains(
               QStringLiteral("%1 takes recorded (%1 complete, 0 interrupted)").arg(kTakes)),
           qPrintable(summary));

  // The Grid and the Takes page show the recorded takes.
  QVERIFY(window_->showPage(QStringLiteral("grid")));
  QTRY_VERIFY_WITH_TIMEOUT(
      caption->text().contains(
          QStringLiteral("%1 plan cells, %2 takes").arg(plan_cells).arg(kTakes)),
      wait);
  const GridTotal& all = grid->totalsModel()->totals().back();
  QCOMPARE(all.counts.takes, kTakes);
  QCOMPARE(all.complete_takes, kTakes);  // the coverage, as `pairlab info` counts it
  int shown_takes = 0;                   // the numbers in the cells
  for (int r = 0; r < grid->gridModel()->rowCount(); ++r) {
    for (int c = 0; c < grid->gridModel()->columnCount(); ++c)
      shown_takes += grid->gridModel()->index(r, c).data(GridModel::TakeCountRole).toInt();
  }
  QCOMPARE(shown_takes, kTakes);
  QVERIFY(window_->showPage(QStringLiteral("takes")));
  auto* takes = window_->page<TakesPage>(QStringLiteral("takes"));
  QTRY_COMPARE_WITH_TIMEOUT(takes->filterModel()->rowCount(), kTakes, wait);

  // Study > Suggest contacts for all takes.
  action(*window_, "suggestAction")->trigger();
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), wait);
  auto* status = window_->findChild<QLabel*>(QStringLiteral("statusText"));
  QVERIFY2(status->text().contains(QStringLiteral("%1 takes, %1 new suggestions").arg(kTakes)),
           qPrintable(status->text()));

  // Clips, keyboard only from the list: each clip opens at its suggested contact; J goes back
  // to it, C sets it, the planned hands are typed, A accepts, Enter saves and moves on.
  QVERIFY(window_->showPage(QStringLiteral("clips")));
  auto* clips = window_->page<ClipsPage>(QStringLiteral("clips"));
  QTRY_COMPARE_WITH_TIMEOUT(clips->model()->rowCount(), kTakes, wait);
  QTableView* list = clips->table();
  list->setFocus();
  std::vector<Id> annotated;
  for (int clip = 0; clip < kTakes; ++clip) {
    QTRY_VERIFY_WITH_TIMEOUT(
        clips->shownTakeId() != 0 && !clips->loading() &&
            std::find(annotated.begin(), annotated.end(), clips->shownTakeId()) == annotated.end(),
        wait);
    const Id take = clips->shownTakeId();
    // What the file says of a take without a suggested contact (seen once under a load of two
    // test loops): its frames, how many have both persons' right hands, the stored suggestion.
    auto takeInFile = [&] {
      const Study study = Study::open(window_->document()->path(), StudyAccess::ReadOnly);
      const auto frames = study.frames(take);
      const int hand = layout_by_name("kinect_v2").index_of("HandRight");
      long long both = 0;
      for (const Frame& f : frames) both += f.a.known(hand) && f.b.known(hand);
      const auto stored = study.current_annotation(take, kSuggestionAnnotator);
      return QStringLiteral("take %1: %2 frames, %3 with both right hands; stored suggestion: %4")
          .arg(take)
          .arg(frames.size())
          .arg(both)
          .arg(!stored                 ? QStringLiteral("none")
               : stored->contact_frame ? QString::number(*stored->contact_frame)
                                       : QStringLiteral("no contact"));
    };
    QVERIFY2(clips->suggestedContact(), qPrintable(takeInFile()));
    QCOMPARE(clips->timeline()->frame(), *clips->suggestedContact());
    const QString planned = clips->model()
                                ->index(list->currentIndex().row(), ClipsPage::Hands)
                                .data()
                                .toString()
                                .left(2);
    QCOMPARE(planned.size(), 2);
    QTest::keyClick(list, Qt::Key_End);
    QTest::keyClick(list, Qt::Key_J);
    QCOMPARE(clips->timeline()->frame(), *clips->suggestedContact());
    QTest::keyClick(list, Qt::Key_C);
    QTest::keyClick(list, handKey(planned[0], true));
    QTest::keyClick(list, handKey(planned[1], false));
    QTest::keyClick(list, Qt::Key_A);
    QVERIFY(clips->hasUnsavedDraft(take));
    QVERIFY(clips->handsWarning()->isHidden());  // the hands typed are the planned ones
    QTest::keyClick(list, Qt::Key_Return);
    QVERIFY(!clips->hasUnsavedDraft(take));
    annotated.push_back(take);
    QVERIFY(list->hasFocus());
  }
  // Every take shows its decision where takes are listed.
  for (const Id take : annotated)
    QTRY_COMPARE_WITH_TIMEOUT(takes->takeModel()->reviewText(take), QStringLiteral("accepted"),
                              wait);
  QTRY_VERIFY_WITH_TIMEOUT(!window_->document()->reviewsLoading(), wait);
  int accepted = 0;
  for (int r = 0; r < grid->gridModel()->rowCount(); ++r) {
    for (int c = 0; c < grid->gridModel()->columnCount(); ++c)
      accepted += grid->gridModel()->reviewAt(r, c).accepted;
  }
  QCOMPARE(accepted, kTakes);

  // Study > Make split…: 3:1 of the complete takes.
  whenDialog(QStringLiteral("splitDialog"), [](QDialog* d) {
    d->findChild<QLineEdit*>(QStringLiteral("name"))->setText(QStringLiteral("first"));
    d->findChild<QSpinBox*>(QStringLiteral("seed"))->setValue(3);
  });
  action(*window_, "splitAction")->trigger();
  QTRY_VERIFY_WITH_TIMEOUT(!window_->busy(), wait);
  std::size_t train_takes = 0;
  {
    const auto split = Study::open(file).find_split("first");
    QVERIFY(split);
    QCOMPARE(split->train.size() + split->test.size(), std::size_t{kTakes});
    QVERIFY(!split->test.empty() && split->train.size() > split->test.size());
    train_takes = split->train.size();
  }

  // Train: the split is offered, the annotations just made are the labels, a tiny run trains.
  QVERIFY(window_->showPage(QStringLiteral("train")));
  auto* train = window_->page<TrainPage>(QStringLiteral("train"));
  // The split just made is offered at once (not only after reopening the study).
  QTRY_VERIFY_WITH_TIMEOUT(train->splitBox()->count() == 1, wait);
  QVERIFY2(!train->statusLabel()->text().contains(QStringLiteral("make one first")),
           qPrintable(train->statusLabel()->text()));
  QVERIFY2(train->splitBox()->currentText().startsWith(QStringLiteral("first")),
           qPrintable(train->splitBox()->currentText()));
  QCOMPARE(train->results()->model()->rowCount(), 0);
  QCOMPARE(train->labelsBox()->currentData().toString(), QStringLiteral("adjudicated-or-sole"));
  const QString n = QString::number(train_takes);
  QTRY_VERIFY_WITH_TIMEOUT(train->censusLabel()->text().startsWith(n + QStringLiteral(" of ") + n),
                           wait);
  train->hiddenBox()->setValue(8);
  train->epochsBox()->setValue(2);
  train->batchBox()->setValue(4);
  QSignalSpy finished(train, &TrainPage::runFinished);
  QVERIFY(train->startButton()->isEnabled());
  QTest::mouseClick(train->startButton(), Qt::LeftButton);
  QVERIFY(train->training());
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, wait);
  QVERIFY(!train->training());
  QVERIFY2(!train->statusLabel()->text().contains(QStringLiteral("ailed")),
           qPrintable(train->statusLabel()->text()));

  // Table 1 has the run; the model is stored and offered on the Live page.
  QCOMPARE(train->results()->model()->rowCount(), 1);
  QCOMPARE(cell(train->results(), 0, kResultRuns), QStringLiteral("1"));
  QCOMPARE(cell(train->results(), 0, kResultMethod, Qt::UserRole), QStringLiteral("proposed"));
  QVERIFY2(cell(train->results(), 0, kResultConfiguration).contains("2 epochs"),
           qPrintable(cell(train->results(), 0, kResultConfiguration)));
  bool ok = false;
  const QString rmse = cell(train->results(), 0, kResultRmse);
  QVERIFY2(rmse.section(QStringLiteral(" ± "), 0, 0).toDouble(&ok) > 0.0 && ok, qPrintable(rmse));
  {
    const Study study = Study::open(file);
    const auto runs = study.runs();
    QCOMPARE(runs.size(), std::size_t{1});
    QCOMPARE(runs[0].status, RunStatus::Complete);
    QVERIFY(study.model_of_run(runs[0].id));
  }
  QVERIFY(window_->showPage(QStringLiteral("live")));
  auto* live = window_->page<LivePage>(QStringLiteral("live"));
  QTRY_COMPARE_WITH_TIMEOUT(live->modelBox()->count(), 1, wait);
}

}  // namespace pairlab::studio::testing
