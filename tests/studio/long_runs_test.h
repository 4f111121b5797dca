// The sizes users have: a run trained from the Train page past epoch 10 with its curve shown,
// and a study holding runs of 60 and 200 epochs opened on every page. The studio died at a
// curve of 10 epochs (issue 26) while every test had runs of 2-3.
#pragma once

#include <QObject>
#include <QTemporaryDir>
#include <filesystem>
#include <memory>

#include "app/studio/main_window.h"

namespace pairlab::studio::testing {

class LongRunsTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void cleanup();
  void trainingPastEpochTenShowsTheWholeCurve();
  void studyWithRunsOf60And200EpochsOpensOnEveryPage();
  void lossChartSettlesAtEveryLengthAndSize();

 private:
  QTemporaryDir dir_;
  std::filesystem::path short_study_, long_study_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
