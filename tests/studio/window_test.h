// The window on a real study file: pages show its numbers, the viewer and timeline work, and
// bad input is refused without touching the file.
#pragma once

#include <QObject>
#include <memory>

#include "app/studio/main_window.h"
#include "tests/studio/study_fixture.h"

namespace pairlab::studio::testing {

class WindowTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void participantsPageShowsTheStudysParticipants();
  void gridPageShowsCountsPerStatusHandsAndHeight();
  void gridPageShowsAPlanWrittenByTheDatasetPlanner();
  void takesPageListsTakesAndFilters();
  void takesPageViewerDrawsBothPersonsOfTheSelectedTake();
  void steppingTheTimelineChangesFrameAndPicture();
  void contactAnnotationAppearsAsTimelineMarker();
  void duplicateParticipantCodeIsRefusedAndFileUnchanged();
  void codeAddedElsewhereMeanwhileShowsErrorDialog();
  void newParticipantIsWrittenToTheFile();
  void openingATextFileShowsErrorAndLeavesItAlone();
  void openedStudyIsRemembered();
  void newStudyCreatesAnEmptyStudyFile();
  void screenshotWritesThePngOfTheTakesPage();

 private:
  void openFixture();
  std::unique_ptr<FixtureStudy> fixture_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
