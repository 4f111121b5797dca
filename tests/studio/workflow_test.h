// The studio as the whole workstation (issue 11; the whole new study: NewStudyTest): suggestions
// and their cancel; import and export from the File menu; a grid cell leading to
// its takes and on to Clips at the contact frame; keyboard-only annotation from the clip list;
// the shortcut sheet; per-study settings; --help without a display. Real study files, real
// widgets on the offscreen platform.
#pragma once

#include <QObject>
#include <memory>

#include "app/studio/main_window.h"
#include "tests/studio/study_fixture.h"

namespace pairlab::studio::testing {

class WorkflowTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void cancelledSuggestionsKeepWhatIsDoneAndSayCancelled();
  void exportAndImportRunFromTheFileMenu();
  void cleanEveryTakeAddsTheStepToEveryRecipeAndKeepsTheFrames();
  void exportDialogOffersTheFormatTableWithEachFormatsOptions();
  void gridCellLeadsToItsTakesAndOnToClipsAtTheContactFrame();
  void threeClipsAnnotatedWithTheKeyboardFromTheList();
  void takesPageKeysWorkWhileTheListHasTheFocus();
  void handsThatDifferFromThePlanAreWarned();
  void clipsPageShowsItsColumnsAndGivesTheViewerRoomAt1280x800();
  void clipsPageFitsA1024WideScreenBeforeTheAnnotatorIsKnown();
  void questionMarkOpensTheShortcutSheet();
  void takesColumnsGridTotalsAndTheShortcutSheetAreWholeAt1280x800();
  void theLastPageIsRememberedPerStudy();
  void theTrainFormAndTheDeviceAddressDoNotCarryOverToAnotherStudy();
  void helpNeedsNoDisplayAndListsEveryPage();

 private:
  void openFixture();
  std::unique_ptr<FixtureStudy> fixture_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
