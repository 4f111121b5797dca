// Where the window opens: where it was last closed (its saved geometry), else at its
// preferred size; either way inside the screen's available area (the work area a window
// manager leaves beside its panels), frame included. A fixed 1280x800 put the status bar, with
// every job's progress and Cancel, below the edge of a 1280x800 screen (issue 26).
#pragma once

#include <QMargins>
#include <QRect>
#include <QSize>

class QWidget;

namespace pairlab::studio {

inline constexpr QSize kPreferredWindowSize{1280, 800};

// The client rectangle for a window whose frame adds `frame` around it: `wanted` shrunk to fit
// `available` and moved inside it (centred when it was outside).
QRect fittedGeometry(const QRect& wanted, const QRect& available, const QMargins& frame);

// Before the first show: the saved geometry (QSettings "window/geometry") or the preferred
// size, centred, fitted to the screen the window opens on. After the window manager has framed
// the window it is fitted once more with the real frame (fitAfterShow).
void placeWindow(QWidget* window);
// The frame is known only once the window is shown: fits it again then, if it sticks out.
void fitAfterShow(QWidget* window);
// Closing: the geometry the next start restores.
void rememberWindow(const QWidget* window);

}  // namespace pairlab::studio
