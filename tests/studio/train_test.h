// The Train page on a real study file of simulated takes with a 3:1 split: count the takes the
// chosen labels leave out before Start, train a tiny model
// with live progress and loss curves, find it in the results table, cancel a long run (marked
// cancelled in the file, the page idle again), and play a test take with both partners; the
// first day's defects: the wheel over the form, table 1's splits and seeds, the split dialog's
// focus and deleting a split, buttons that stay put, cross-validation, models told apart, HDF5.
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
  void aQueuedCrossValidationShowsItsCountsAndFillsInAsAWorkerStoresRuns();
  void formFollowsTheMethod();
  void everySchemaEntryOfEachMethodHasItsWidgetWithTheLibrarysRange();
  void aValueAtTheBoundIsTakenAndOnePastItCannotBeEntered();
  void aRunFromTheFormStoresTheHyperParametersOfPairlabTrainWithTheSameFlags();
  void onAStudyThatIsNotSmallTheFormShowsAndTheRunStoresTheLargeStudyValues();
  void ticksAndEtaReadAsAPersonWouldWrite();
  void startAndTheStatusAreInViewWithoutScrolling();
  void wheelOverTheFormScrollsItAndChangesNoValue();
  void tableOneGroupsBySplitAndCountsSeedsNotRuns();
  void splitDialogOpensWithTheFocusInName();
  void anUnusedSplitIsDeletedAndOneWithRunsIsKept();
  void startAndCancelStayPutThroughARun();
  void crossValidationRunsFromThePageIntoTheLearningCurve();
  void modelsAreToldApartBySplitLabelsEpochsAndRmse();
  void exportDialogWritesHdf5();
  void aRunStartedFromAModelFileRecordsAndShowsItsBase();

 private:
  QTemporaryDir dir_;
  std::filesystem::path path_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
