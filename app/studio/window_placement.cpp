#include "app/studio/window_placement.h"

#include <QGuiApplication>
#include <QScreen>
#include <QSettings>
#include <QWidget>
#include <QWindow>
#include <algorithm>

namespace pairlab::studio {
namespace {

const QString kGeometryKey = QStringLiteral("window/geometry");

// Before the window manager has framed the window its frame is unknown: a title bar, borders
// and a bottom handle are assumed, so the first placement already leaves room for them.
constexpr QMargins kAssumedFrame{4, 32, 4, 8};

QScreen* screenOf(const QWidget* window) {
  if (QScreen* s = window->screen()) return s;
  return QGuiApplication::primaryScreen();
}

}  // namespace

QRect fittedGeometry(const QRect& wanted, const QRect& available, const QMargins& frame) {
  if (available.isEmpty()) return wanted;
  // Where the client may be so that its frame is inside the available area.
  const QRect inner = available.marginsRemoved(frame);
  QRect fitted(wanted.topLeft(), wanted.size().boundedTo(inner.size().expandedTo(QSize(1, 1))));
  if (!inner.intersects(fitted)) fitted.moveCenter(inner.center());
  // Never past the right or bottom edge, never before the left or top.
  fitted.moveLeft(std::clamp(fitted.left(), inner.left(), inner.right() - fitted.width() + 1));
  fitted.moveTop(std::clamp(fitted.top(), inner.top(), inner.bottom() - fitted.height() + 1));
  return fitted;
}

void placeWindow(QWidget* window) {
  const QRect available = screenOf(window)->availableGeometry();
  const QByteArray saved = QSettings().value(kGeometryKey).toByteArray();
  if (!saved.isEmpty() && window->restoreGeometry(saved)) {
    if (window->isMaximized() || window->isFullScreen()) return;  // the screen's own size
    window->setGeometry(fittedGeometry(window->geometry(), available, kAssumedFrame));
    return;
  }
  QRect centred(QPoint(), kPreferredWindowSize);
  centred.moveCenter(available.center());
  window->setGeometry(fittedGeometry(centred, available, kAssumedFrame));
}

void fitAfterShow(QWidget* window) {
  // Offscreen windows have no screen to fit (tests and --screenshot size them as they need).
  if (QGuiApplication::platformName() == QStringLiteral("offscreen")) return;
  if (window->isMaximized() || window->isFullScreen()) return;
  const QRect frame = window->frameGeometry();
  const QRect client = window->geometry();
  const QMargins margins(client.left() - frame.left(), client.top() - frame.top(),
                         frame.right() - client.right(), frame.bottom() - client.bottom());
  // Not framed (yet): no window manager has told its frame, or there is none (offscreen).
  if (margins.isNull()) return;
  const QRect available = screenOf(window)->availableGeometry();
  if (available.contains(frame)) return;
  window->setGeometry(fittedGeometry(client, available, margins));
}

void rememberWindow(const QWidget* window) {
  QSettings().setValue(kGeometryKey, window->saveGeometry());
}

}  // namespace pairlab::studio
