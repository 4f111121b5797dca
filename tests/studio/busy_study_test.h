// The pages write through a worker (StudyWriter): while another connection holds the study's
// write lock, a save waits off the GUI thread, the window keeps answering, and the save lands
// once the lock is released, nothing lost.
#pragma once

#include <QObject>
#include <memory>

#include "app/studio/main_window.h"
#include "tests/studio/study_fixture.h"

namespace pairlab::studio::testing {

class BusyStudyTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void aClipSavedWhileAnotherWriterHoldsTheStudyWaitsWithTheWindowAnsweringThenLands();
  void aParticipantAddedWhileAnotherWriterHoldsTheStudyWaitsWithTheWindowAnsweringThenLands();

 private:
  void openFixture();
  std::unique_ptr<FixtureStudy> fixture_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
