#include "tests/studio/widgets_test.h"

#include <QSignalSpy>
#include <QtTest>
#include <atomic>
#include <cmath>
#include <thread>

#include "app/studio/background_task.h"
#include "app/studio/distance_plot.h"
#include "app/studio/orbit_camera.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/timeline.h"
#include "dataset/grid_summary.h"
#include "dataset/names.h"
#include "tests/studio/pixels.h"
#include "tests/studio/study_fixture.h"

namespace pairlab::studio::testing {
namespace {
constexpr int kMinPixels = 40;  // a person is hundreds of pixels at 640x480; stray AA is a few

QColor colorOf(SkeletonView::Set set, SkeletonView::Person person) {
  return SkeletonView::color(set, person);
}
}  // namespace

void WidgetsTest::cameraShowsTheSensorsLeftOnTheImagesLeft() {
  OrbitCamera camera;  // yaw 0: from the sensor's side
  camera.target = {0.0, 0.0, 3.0};
  const auto left = camera.project({0.5, 0.0, 3.0}, 640, 480);
  const auto right = camera.project({-0.5, 0.0, 3.0}, 640, 480);
  const auto up = camera.project({0.0, 0.5, 3.0}, 640, 480);
  const auto centre = camera.project({0.0, 0.0, 3.0}, 640, 480);
  QVERIFY(left && right && up && centre);
  QCOMPARE(centre->x, 320.0);
  QCOMPARE(centre->y, 240.0);
  QVERIFY(left->x < 320.0);  // +x is the sensor's left
  QVERIFY(right->x > 320.0);
  QVERIFY(up->y < 240.0);  // +y up, screen y down
  QCOMPARE(centre->depth, 3.0);
  // A nearer point of the same size spreads further from the centre.
  const auto near_left = camera.project({0.5, 0.0, 1.5}, 640, 480);
  QVERIFY(near_left && near_left->x < left->x);
}

void WidgetsTest::cameraHidesPointsBehindIt() {
  OrbitCamera camera;
  camera.target = {0.0, 0.0, 3.0};
  camera.distance_m = 3.0;  // the eye sits at the sensor
  QVERIFY(!camera.project({0.0, 0.0, -0.5}, 640, 480));
  QVERIFY(camera.project({0.0, 0.0, 0.5}, 640, 480));
}

void WidgetsTest::cameraZoomAndPitchStayInRange() {
  OrbitCamera camera;
  camera.zoom(200);
  QCOMPARE(camera.distance_m, OrbitCamera::kMinDistanceM);
  camera.zoom(-400);
  QCOMPARE(camera.distance_m, OrbitCamera::kMaxDistanceM);
  camera.orbit(0, 100000);
  QCOMPARE(camera.pitch_rad, OrbitCamera::kMaxPitchRad);
  const double yaw = camera.yaw_rad;
  camera.orbit(50, 0);
  QVERIFY(camera.yaw_rad != yaw);
}

void WidgetsTest::viewerDrawsBothPersonsInTheirColours() {
  SkeletonView view;
  const Frame frame = fixture_frame(0);
  view.setPersons(frame.a, frame.b);
  view.resetView();
  const QImage image = view.render({640, 480});
  QVERIFY(pixels_of(image, colorOf(SkeletonView::Set::Primary, SkeletonView::Person::A)) >
          kMinPixels);
  QVERIFY(pixels_of(image, colorOf(SkeletonView::Set::Primary, SkeletonView::Person::B)) >
          kMinPixels);
  QCOMPARE(pixels_of(image, colorOf(SkeletonView::Set::Secondary, SkeletonView::Person::A)), 0);
}

void WidgetsTest::viewerLeavesOutNotTrackedJoints() {
  SkeletonView view;
  Frame frame = fixture_frame(0);
  for (auto& s : frame.b.state) s = JointState::NotTracked;
  view.setPersons(frame.a, frame.b);
  view.resetView();
  const QImage image = view.render({640, 480});
  QVERIFY(pixels_of(image, colorOf(SkeletonView::Set::Primary, SkeletonView::Person::A)) >
          kMinPixels);
  QCOMPARE(pixels_of(image, colorOf(SkeletonView::Set::Primary, SkeletonView::Person::B)), 0);

  // Inferred joints are drawn, but lighter than tracked ones: all-inferred B has none of the
  // full colour and some of the light one.
  frame = fixture_frame(0);
  for (auto& s : frame.b.state) s = JointState::Inferred;
  view.setPersons(frame.a, frame.b);
  const QImage inferred = view.render({640, 480});
  QCOMPARE(pixels_of(inferred, colorOf(SkeletonView::Set::Primary, SkeletonView::Person::B)), 0);
  QVERIFY(inferred != image);
}

void WidgetsTest::viewerDrawsASecondPairInOtherColours() {
  SkeletonView view;
  const Frame frame = fixture_frame(10);
  view.setPersons(frame.a, frame.b);
  Frame shifted = frame;
  shifted.a.position.row(2).array() += 0.8f;
  shifted.b.position.row(2).array() += 0.8f;
  view.setSecondaryPersons(shifted.a, shifted.b);
  view.resetView();
  QVERIFY(view.hasSecondaryPersons());
  const QImage image = view.render({640, 480});
  for (auto set : {SkeletonView::Set::Primary, SkeletonView::Set::Secondary})
    for (auto person : {SkeletonView::Person::A, SkeletonView::Person::B})
      QVERIFY2(pixels_of(image, colorOf(set, person)) > kMinPixels, "a person is missing");
  view.clearSecondaryPersons();
  const QImage single = view.render({640, 480});
  QCOMPARE(pixels_of(single, colorOf(SkeletonView::Set::Secondary, SkeletonView::Person::B)), 0);
}

void WidgetsTest::viewerRotatesOnDragAndResetsOnDoubleClick() {
  SkeletonView view;
  view.resize(400, 300);
  const Frame frame = fixture_frame(0);
  view.setPersons(frame.a, frame.b);
  view.resetView();
  const OrbitCamera start = view.camera();
  QSignalSpy changed(&view, &SkeletonView::cameraChanged);
  QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(100, 100));
  QMouseEvent move(QEvent::MouseMove, QPointF(160, 120), view.mapToGlobal(QPointF(160, 120)),
                   Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&view, &move);
  QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(160, 120));
  QVERIFY(view.camera().yaw_rad != start.yaw_rad);
  QVERIFY(view.camera().pitch_rad != start.pitch_rad);
  QVERIFY(changed.count() >= 1);
  const QImage turned = view.render({400, 300});

  QWheelEvent wheel(QPointF(200, 150), view.mapToGlobal(QPointF(200, 150)), {}, {0, 240},
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view, &wheel);
  QVERIFY(view.camera().distance_m < start.distance_m);

  QTest::mouseDClick(&view, Qt::LeftButton, {}, QPoint(10, 10));
  QCOMPARE(view.camera().yaw_rad, start.yaw_rad);
  QCOMPARE(view.camera().distance_m, start.distance_m);
  QVERIFY(view.render({400, 300}) != turned);
}

void WidgetsTest::timelineStepsByOneAndTenAndStaysInTheTake() {
  Timeline timeline;
  QSignalSpy frames(&timeline, &Timeline::frameChanged);
  timeline.setFrameCount(40, 30.0);
  QCOMPARE(timeline.frame(), 0);
  timeline.step(1);
  QCOMPARE(timeline.frame(), 1);
  timeline.step(Timeline::kBigStep);
  QCOMPARE(timeline.frame(), 11);
  QCOMPARE(timeline.timeSeconds(), 11 / 30.0);
  QVERIFY(timeline.frameText().startsWith("frame 11 / 39"));
  QVERIFY(timeline.frameText().contains("0.37 s"));
  timeline.step(-100);
  QCOMPARE(timeline.frame(), 0);
  timeline.setFrame(1000);
  QCOMPARE(timeline.frame(), 39);
  QCOMPARE(frames.last().first().toInt(), 39);
  timeline.setFrameCount(0, 30.0);
  timeline.step(1);
  QCOMPARE(timeline.frame(), 0);
  QCOMPARE(timeline.frameText(), QStringLiteral("no frames"));
}

void WidgetsTest::timelineKeysStepAndPlay() {
  Timeline timeline;
  timeline.setFrameCount(100, 30.0);
  QTest::keyClick(&timeline, Qt::Key_Right);
  QCOMPARE(timeline.frame(), 1);
  QTest::keyClick(&timeline, Qt::Key_Right, Qt::ShiftModifier);
  QCOMPARE(timeline.frame(), 11);
  QTest::keyClick(&timeline, Qt::Key_Left, Qt::ShiftModifier);
  QCOMPARE(timeline.frame(), 1);
  QTest::keyClick(&timeline, Qt::Key_Left);
  QCOMPARE(timeline.frame(), 0);
  QTest::keyClick(&timeline, Qt::Key_End);
  QCOMPARE(timeline.frame(), 99);
  QTest::keyClick(&timeline, Qt::Key_Space);
  QVERIFY(timeline.playing());
  QCOMPARE(timeline.frame(), 0);  // play at the end starts over
  QTest::keyClick(&timeline, Qt::Key_Space);
  QVERIFY(!timeline.playing());
}

void WidgetsTest::timelinePlaysToTheLastFrameAndStops() {
  Timeline timeline;
  timeline.setFrameCount(12, 120.0);
  QSignalSpy playing(&timeline, &Timeline::playingChanged);
  timeline.play();
  QVERIFY(timeline.playing());
  QTRY_VERIFY_WITH_TIMEOUT(!timeline.playing(), 10000);
  QCOMPARE(timeline.frame(), 11);
  QCOMPARE(playing.count(), 2);
}

void WidgetsTest::distancePlotAxesTickAtRoundFramesAndMetres() {
  // Frames: whole numbers at 1, 2 or 5 x 10^n, never a fractional frame.
  QCOMPARE(DistancePlot::ticks(129.0, 8, 1.0), (std::vector<double>{0, 20, 40, 60, 80, 100, 120}));
  QCOMPARE(DistancePlot::ticks(3.0, 8, 1.0), (std::vector<double>{0, 1, 2, 3}));
  // Metres: round values from 0.
  QCOMPARE(DistancePlot::ticks(0.9, 4), (std::vector<double>{0.0, 0.5}));
  // Painted: the plot has more than its curve, the numbers of its axes in the margin.
  DistancePlot plot;
  plot.resize(640, 140);
  std::vector<double> distances;
  for (int f = 0; f < 130; ++f)
    distances.push_back(0.9 - 0.8 * std::exp(-(f - 63) * (f - 63) / 90.0));
  plot.setDistances(distances);
  const QImage image = plot.grab().toImage();
  int dark_in_margin = 0;  // the metre labels, left of the plot area
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < 36; ++x)
      if (qGray(image.pixel(x, y)) < 100) ++dark_in_margin;
  QVERIFY2(dark_in_margin > 20, qPrintable(QString::number(dark_in_margin)));
}

void WidgetsTest::timelineShowsMarkersAtTheirFrames() {
  Timeline timeline;
  timeline.resize(600, 40);
  timeline.setFrameCount(100, 30.0);
  timeline.setMarkers({{20, Qt::red, "contact"}, {80, Qt::gray, "contact (simulator)"}});
  QCOMPARE(timeline.markers().size(), std::size_t{2});
  auto* slider = timeline.findChild<MarkerSlider*>();
  QVERIFY(slider);
  QVERIFY(slider->markerX(20) < slider->markerX(80));
  QVERIFY(slider->markerX(0) < slider->markerX(20));
}

void WidgetsTest::workerDeliversItsResultOnTheGuiThread() {
  BackgroundTask task;
  QSignalSpy succeeded(&task, &BackgroundTask::succeeded);
  QSignalSpy finished(&task, &BackgroundTask::finished);
  std::thread::id worker_thread;
  std::thread::id done_thread;
  int result = 0;
  QVERIFY(task.run<int>(
      [&](TaskContext&) {
        worker_thread = std::this_thread::get_id();
        return 42;
      },
      [&](int value) {
        done_thread = std::this_thread::get_id();
        result = value;
      }));
  QVERIFY(task.running());
  QVERIFY(!task.start([](TaskContext&) {}));  // one job at a time
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 10000);
  QCOMPARE(result, 42);
  QCOMPARE(succeeded.count(), 1);
  QVERIFY(worker_thread != std::this_thread::get_id());
  QCOMPARE(done_thread, std::this_thread::get_id());
  QVERIFY(!task.running());
}

void WidgetsTest::workerReportsProgressAndCanBeCancelled() {
  BackgroundTask task;
  QSignalSpy progress(&task, &BackgroundTask::progress);
  QSignalSpy cancelled(&task, &BackgroundTask::cancelled);
  QSignalSpy succeeded(&task, &BackgroundTask::succeeded);
  std::atomic<long> reports{0};
  bool done_called = false;
  task.run<int>(
      [&](TaskContext& ctx) {
        // Reports far faster than any screen: the GUI must see a coalesced trickle.
        while (!ctx.cancelled()) {
          ctx.report(0.5, "working");
          ++reports;
        }
        return 1;
      },
      [&](int) { done_called = true; });
  QTRY_VERIFY_WITH_TIMEOUT(progress.count() >= 2, 10000);
  task.cancel();
  QTRY_COMPARE_WITH_TIMEOUT(cancelled.count(), 1, 10000);
  QCOMPARE(succeeded.count(), 0);
  QVERIFY(!done_called);
  QVERIFY(progress.count() < reports.load());
  QCOMPARE(progress.last().at(0).toDouble(), 0.5);
  QCOMPARE(progress.last().at(1).toString(), QStringLiteral("working"));
}

void WidgetsTest::workerTurnsExceptionsIntoFailures() {
  BackgroundTask task;
  QSignalSpy failed(&task, &BackgroundTask::failed);
  task.start([](TaskContext&) { throw std::runtime_error("take 7 does not exist"); });
  QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 10000);
  QCOMPARE(failed.first().first().toString(), QStringLiteral("take 7 does not exist"));
  // And it can run again afterwards.
  QSignalSpy succeeded(&task, &BackgroundTask::succeeded);
  QVERIFY(task.start([](TaskContext&) {}));
  QTRY_COMPARE_WITH_TIMEOUT(succeeded.count(), 1, 10000);
}

void WidgetsTest::participantRulesRefuseDuplicatesHeightsAndDates() {
  std::vector<Participant> existing(2);
  existing[0].id = 1;
  existing[0].code = "P01";
  existing[1].id = 2;
  existing[1].code = "P02";
  Participant p;
  p.code = "P03";
  p.height_m = 1.7;
  p.consent_date = "2026-12-01";
  QVERIFY(participant_problems(p, existing).empty());
  p.code = "p01";
  auto problems = participant_problems(p, existing);
  QCOMPARE(problems.size(), std::size_t{1});
  QVERIFY(QString::fromStdString(problems[0]).contains("already used"));
  p.id = 1;  // editing P01 itself keeps its code
  QVERIFY(participant_problems(p, existing).empty());
  p.id = 0;
  p.code = "P03";
  p.height_m = 2.31;
  QCOMPARE(participant_problems(p, existing).size(), std::size_t{1});
  p.height_m = 0.99;
  QCOMPARE(participant_problems(p, existing).size(), std::size_t{1});
  p.height_m = 1.0;
  QVERIFY(participant_problems(p, existing).empty());
  p.consent_date = "2026-02-30";
  QCOMPARE(participant_problems(p, existing).size(), std::size_t{1});
  p.consent_date = "13.12.2026";
  QCOMPARE(participant_problems(p, existing).size(), std::size_t{1});
  p.consent_date = "";
  QVERIFY(participant_problems(p, existing).empty());
  p.code = "";
  QCOMPARE(participant_problems(p, existing).size(), std::size_t{1});
  QVERIFY(is_calendar_date("2024-02-29"));
  QVERIFY(!is_calendar_date("2023-02-29"));
  // The store's own alphabet: what the store would refuse, the dialog refuses first.
  for (const char* unsafe : {"P\n07", "../P07", "=HYPERLINK(1)", "-P07", "P 07"}) {
    p.code = unsafe;
    QCOMPARE(participant_problems(p, existing).size(), std::size_t{1});
    QVERIFY(
        QString::fromStdString(participant_problems(p, existing)[0]).contains("participant code"));
  }
}

void WidgetsTest::gridSummaryCountsCellsByStatusHandsAndHeight() {
  std::vector<Participant> people(2);
  people[0].id = 1;
  people[0].code = "P01";
  people[1].id = 2;
  people[1].code = "P02";
  std::vector<Pairing> pairings{{10, 1, 2}};
  std::vector<Condition> conditions;
  Id next = 100;
  // Deliberately shuffled: the summary puts them in grid order.
  for (Height h : {Height::Low, Height::High, Height::Middle})
    for (const auto& hands : HandCombination::all()) conditions.push_back({next++, hands, h});
  std::vector<PlanCell> cells;
  for (std::size_t i = 0; i < conditions.size(); ++i)
    for (int rep = 1; rep <= 2; ++rep)
      cells.push_back({static_cast<Id>(1000 + cells.size()), 10, conditions[i].id, rep,
                       static_cast<int>(cells.size()), CellStatus::Pending});
  // RR-low: one accepted, one rejected repetition, three takes (one generated, not counted).
  const Id rr_low = conditions[0].id;
  cells[0].status = CellStatus::Accepted;
  cells[1].status = CellStatus::Rejected;
  std::vector<Take> takes(3);
  takes[0].plan_cell_id = cells[0].id;
  takes[1].plan_cell_id = cells[1].id;
  takes[2].plan_cell_id = cells[1].id;
  takes[2].source = TakeSource::Generated;
  const GridSummary g = summarize_grid(people, pairings, conditions, cells, takes);
  QCOMPARE(g.columns.size(), std::size_t{15});
  QCOMPARE(QString::fromStdString(g.columns[0].code()), QStringLiteral("RR-high"));
  QCOMPARE(QString::fromStdString(g.columns[2].code()), QStringLiteral("RR-low"));
  QCOMPARE(QString::fromStdString(g.columns[14].code()), QStringLiteral("BB-low"));
  QCOMPARE(QString::fromStdString(g.rows[0].label), QStringLiteral("P01–P02"));
  const GridCell& cell = g.cells[0][2];
  QCOMPARE(g.columns[2].id, rr_low);
  QCOMPARE(cell.plan_cell_ids.size(), std::size_t{2});
  QCOMPARE(cell.counts.takes, 2);
  QCOMPARE(cell.shown_status(), CellStatus::Rejected);
  QCOMPARE(g.cells[0][0].shown_status(), CellStatus::Pending);
  QCOMPARE(g.total.counts.cells(), 30);
  QCOMPARE(g.total.counts.of(CellStatus::Pending), 28);
  QCOMPARE(g.by_hands[0].counts.of(CellStatus::Accepted), 1);
  QCOMPARE(g.by_hands[0].counts.cells(), 6);
  QCOMPARE(g.by_height[2].counts.of(CellStatus::Rejected), 1);
  QCOMPARE(g.by_height[2].counts.takes, 2);
  QCOMPARE(g.by_height[0].counts.takes, 0);
}

}  // namespace pairlab::studio::testing
