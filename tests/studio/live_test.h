// The Live page against the real OpenNI2 runtime and the virtual Kinect: a tiny model trained
// in the fixture plays B live, the page draws A and B, its counters move, and Record stores
// the live take.
#pragma once

#include <QObject>
#include <QTemporaryDir>
#include <filesystem>
#include <memory>

#include "app/studio/main_window.h"
#include "dataset/types.h"

namespace pairlab::studio::testing {

class LiveTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void init();
  void cleanup();
  void generatedFramesArriveCountersMoveAndRecordStoresALiveTake();
  void recordNeedsACellAndStartWatchesWithout();
  void stopAndCloseLeaveNeitherTheLastPictureNorRecording();

 private:
  QTemporaryDir dir_;
  std::filesystem::path path_;
  Id model_id_ = 0;
  Id cell_id_ = 0;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
