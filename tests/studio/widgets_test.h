// The reusable pieces on their own: viewer camera and drawing, timeline, worker, rules, grid.
#pragma once

#include <QObject>

namespace pairlab::studio::testing {

class WidgetsTest : public QObject {
  Q_OBJECT
 private slots:
  void cameraShowsTheSensorsLeftOnTheImagesLeft();
  void cameraHidesPointsBehindIt();
  void cameraZoomAndPitchStayInRange();
  void viewerDrawsBothPersonsInTheirColours();
  void viewerLeavesOutNotTrackedJoints();
  void viewerDrawsASecondPairInOtherColours();
  void viewerRotatesOnDragAndResetsOnDoubleClick();
  void timelineStepsByOneAndTenAndStaysInTheTake();
  void timelineKeysStepAndPlay();
  void timelinePlaysToTheLastFrameAndStops();
  void timelineShowsMarkersAtTheirFrames();
  void distancePlotAxesTickAtRoundFramesAndMetres();
  void workerDeliversItsResultOnTheGuiThread();
  void workerReportsProgressAndCanBeCancelled();
  void workerTurnsExceptionsIntoFailures();
  void participantRulesRefuseDuplicatesHeightsAndDates();
  void gridSummaryCountsCellsByStatusHandsAndHeight();
};

}  // namespace pairlab::studio::testing
