// The annotator's work on the Clips page is safe: drafts start from the annotator's saved
// version, the name is remembered and switchable, unsaved takes are marked, Close / Open / Quit
// ask, drafts survive a killed studio process, and a version the CLI saved meanwhile is shown,
// not overwritten. Real windows, real study files, real `pairlab` and studio processes.
#pragma once

#include <QObject>
#include <memory>

#include "app/studio/main_window.h"
#include "tests/studio/study_fixture.h"

namespace pairlab::studio::testing {

class DraftsTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void reopenedStudioStartsFromTheAnnotatorsSavedVersionNotTheSuggestion();
  void nameEnteredAgainLoadsTheSavedVersionAndSaveWithoutChangesStoresNothing();
  void annotatorNameIsRememberedAndSwitchingReloadsEveryDraft();
  void takesWithUnsavedEditsAreMarkedInTheList();
  void closeOpenAndQuitAskToSaveDiscardOrCancel();
  void draftsOfAKilledStudioProcessAreOfferedBackAndRestored();
  void draftsOfAWindowClosedWithoutAskingCanBeDiscardedOnTheNextStart();
  void aVersionSavedElsewhereMeanwhileIsShownNotSilentlySuperseded();

 private:
  void newWindow();
  void openFixture();
  std::unique_ptr<FixtureStudy> fixture_;
  std::unique_ptr<MainWindow> window_;
};

// The studio half of the crash test: opens `study` in a window, edits `take` as "ana", waits
// until the draft is in the file, prints "kept" and runs until it is killed.
int runCrashChild(const QString& study, Id take);

}  // namespace pairlab::studio::testing
