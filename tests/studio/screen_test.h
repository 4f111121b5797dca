// The window on real X screens with a window manager (tests/studio/on_screen.sh runs this
// class under Xvfb and openbox at 1024x700 and 1280x800): framed, it fits the screen's work
// area on every page, the status bar and every button in view; a saved geometry comes back,
// one from a larger screen fitted to this one. Skipped on the offscreen platform, which has
// neither a window manager nor frames.
#pragma once

#include <QObject>
#include <QTemporaryDir>
#include <filesystem>

namespace pairlab::studio::testing {

class ScreenTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void windowFitsTheScreenOnEveryPage();
  void savedGeometryComesBackInsideTheScreen();

 private:
  QTemporaryDir dir_;
  std::filesystem::path path_;
};

}  // namespace pairlab::studio::testing
