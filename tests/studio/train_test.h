// The Train page on a real study file of simulated takes with a 3:1 split: count the takes the
// chosen labels leave out before Start, train a tiny model
// with live progress and loss curves, find it in the results table, cancel a long run (marked
// cancelled in the file, the page idle again), and play a test take with both partners.
#pragma once

#include <QObject>
#include <QTemporaryDir>
#include <filesystem>
#include <memory>

#include "app/studio/main_window.h"

namespace pairlab::studio::testing {

class TrainTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void trainCancelAndPlayBackATestTake();
  void runsOfTwoConfigurationsAreTwoRowsReadableAt1280WithTheirCurves();
  void learningCurveShowsTheStudysStoredCrossValidation();
  void formFollowsTheMethod();
  void ticksAndEtaReadAsAPersonWouldWrite();
  void startAndTheStatusAreInViewWithoutScrolling();

 private:
  QTemporaryDir dir_;
  std::filesystem::path path_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
