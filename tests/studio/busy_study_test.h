// The pages write through a worker (StudyWriter): while another process (write_lock.h) holds
// the study's write lock, a save waits off the GUI thread, the window keeps answering, and the save
// lands once the lock is released, nothing lost. The Train page's run is written by its own worker
// (trainer::train_run) and is held the same way; so is the Session page's session, which runs on
// a thread of its own (session_worker.h).
#pragma once

#include <QObject>
#include <memory>

#include "app/studio/main_window.h"
#include "tests/studio/fixture_window.h"

namespace pairlab::studio::testing {

class BusyStudyTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void aClipSavedWhileAnotherWriterHoldsTheStudyWaitsWithTheWindowAnsweringThenLands();
  void aParticipantAddedWhileAnotherWriterHoldsTheStudyWaitsWithTheWindowAnsweringThenLands();
  void aRunStartedWhileAnotherWriterHoldsTheStudyWaitsWithTheWindowAnsweringThenTrains();
  void aTakeStoppedWhileAnotherWriterHoldsTheStudyWaitsWithTheWindowAnsweringThenLands();

 private:
  void openFixture();
  std::unique_ptr<FixtureStudy> fixture_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
