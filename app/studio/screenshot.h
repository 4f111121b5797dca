// Offscreen screenshots of the window for the README and docs: open a study, show a page, wait
// until it is filled (for Takes: the selected take's frames), grab the window into a PNG.
//   pairlab-studio --screenshot docs/images/takes-page.png --open demo.pairlab --page takes
#pragma once

#include <QSize>
#include <QString>
#include <optional>

namespace pairlab::studio {

class MainWindow;

struct ScreenshotOptions {
  QString output;  // PNG path
  QString study;   // study file to open
  QString page = QStringLiteral("takes");
  QString take;              // take key; empty: the first in the list
  std::optional<int> frame;  // empty: the first contact marker, else the middle frame
  QSize size{1400, 820};
  int timeout_ms = 60000;  // every wait ends
};

// Runs the steps on `window` (not yet shown) with a local event loop. Returns an empty string on
// success, else what went wrong.
QString takeScreenshot(MainWindow& window, const ScreenshotOptions& options);

}  // namespace pairlab::studio
