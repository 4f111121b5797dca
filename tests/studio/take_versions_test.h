// The Takes page's versions of a take's frames: both versions listed with their tracker and
// time, the version in use switched from the page (written on the page's worker) and shown.
#pragma once

#include <QObject>
#include <memory>

#include "app/studio/main_window.h"
#include "tests/studio/study_fixture.h"

namespace pairlab::studio::testing {

class TakeVersionsTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void bothVersionsAreListedAndSwitchingShowsTheOtherFrames();
  void aTakeWithoutDepthOffersNoRetrack();
  void retrackOnThePageAddsAVersionAndCancelAddsNone();
  void aRetrackOfAKilledTakeSaysOnThePageWhatItFinishedAndStored();
  void aRetrackOfATakeWhoseDepthIsGoneSaysWhereItIsLookedForAndWritesNothing();
  void closingTheStudyDuringARetrackStopsItAndTheNextStudySaysNothingOfIt();
  void aVersionAddedElsewhereIsListedForTheShownTakeWithoutLeavingItsFrame();

 private:
  std::unique_ptr<FixtureStudy> fixture_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
