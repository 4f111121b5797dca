// The Session page against the real OpenNI2 runtime and the virtual Kinect: a whole take driven
// through the page's buttons and shortcuts, and the study file it leaves behind.
#pragma once

#include <QObject>
#include <QTemporaryDir>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/studio/main_window.h"
#include "capture/session.h"
#include "dataset/types.h"

namespace pairlab::studio {
class SessionPage;
}

namespace pairlab::studio::testing {

class SessionTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void fullTakeThroughShortcutsIsStoredAndAccepted();
  void lostDeviceShowsStatusAndTheSessionGoesOn();
  void promptIsNeverCutAndTheStateFollowsTheChecks();
  void badDeviceAddressIsRefusedWithAClearMessage();
  void sensorThatStopsShowsNoSignalNotAFrozenSkeleton();
  void shortTakeReplaySkipUndoAndSummary();
  void buttonsStayPutWhileTheTextsAroundThemChange();
  void anAcceptCanBeUndoneAndTheTakeIsReviewedAgain();
  void aSkippedCellReadsSkippedOnTheSessionGridAndTakesPages();
  void thePairingIsRememberedPerStudy();
  void takesByPairLabsTrackerKeepTheirDepthUnlessTheBoxIsCleared();

 private:
  SessionPage* openSessionPage(const QString& uri, double duration_s,
                               capture::SessionOptions options = {});
  SessionPage* beginOn(const QString& uri, double duration_s, capture::SessionOptions options);
  void addCells(int count);
  QTemporaryDir dir_;
  std::filesystem::path path_;
  Id pairing_ = 0;
  std::vector<Id> cells_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
