// What other programs write appears in the window by itself (a CLI `simulate` beside the
// studio, another station's participant or annotation, a run trained elsewhere), and F5 reads
// the study again; the window's keys and menus around it: Ctrl+1..7 go to the pages, the
// study's menu entries wait for a study, a relative path is remembered as the file it named.
#pragma once

#include <QObject>
#include <memory>

#include "app/studio/main_window.h"
#include "tests/studio/study_fixture.h"

namespace pairlab::studio::testing {

class ReloadTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void takesSimulatedByTheCommandLineAppearOnTheTakesPage();
  void participantAndAnnotationFromAnotherConnectionAppear();
  void f5ReloadsAndCtrlDigitsGoToThePages();
  void studyMenuEntriesWaitForAStudy();
  void relativePathIsRememberedAsTheFileItNamed();

 private:
  void openFixture();
  std::unique_ptr<FixtureStudy> fixture_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
