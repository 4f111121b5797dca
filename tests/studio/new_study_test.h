// A whole new study in the window, as a new user would make it (issue 11): File > New study,
// two participants, the plan, takes recorded on the Session page through the real OpenNI2
// runtime and the virtual Kinect, suggestions, keyboard annotation of every take in Clips, a
// split and a tiny run from the Train page, found in table 1 with its model stored. Nothing goes
// through the command line or into the file behind the window's back; what the user sees is
// checked at each step.
#pragma once

#include <QObject>
#include <QTemporaryDir>
#include <memory>

#include "app/studio/main_window.h"

namespace pairlab::studio::testing {

class NewStudyTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void newStudyToATrainedModelWithoutTheCommandLine();

 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
