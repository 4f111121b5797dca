#include "app/studio/distance_plot.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace pairlab::studio {
namespace {

constexpr int kMargin = 8;
constexpr int kGrab = 6;  // pixels either side of a marker that pick it up

}  // namespace

DistancePlot::DistancePlot(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setToolTip(tr("Hand-to-hand distance. Drag the red contact marker or the green trim handles."));
}

void DistancePlot::setDistances(std::vector<double> distance_m) {
  distance_ = std::move(distance_m);
  update();
}

void DistancePlot::setContact(std::optional<int> frame) {
  contact_ = frame;
  update();
}

void DistancePlot::setSuggestedContact(std::optional<int> frame) {
  suggested_ = frame;
  update();
}

void DistancePlot::setTrim(std::optional<int> start, std::optional<int> end) {
  trim_start_ = start;
  trim_end_ = end;
  update();
}

void DistancePlot::setCurrentFrame(int frame) {
  current_ = frame;
  update();
}

int DistancePlot::frameX(int frame) const {
  const int n = std::max(1, frameCount() - 1);
  return kMargin +
         static_cast<int>(std::lround(static_cast<double>(frame) * (width() - 2 * kMargin) / n));
}

int DistancePlot::frameAt(int x) const {
  const int n = std::max(1, frameCount() - 1);
  const double f = static_cast<double>(x - kMargin) * n / std::max(1, width() - 2 * kMargin);
  return std::clamp(static_cast<int>(std::lround(f)), 0, std::max(0, frameCount() - 1));
}

DistancePlot::Handle DistancePlot::handleAt(int x) const {
  auto near = [&](const std::optional<int>& f) { return f && std::abs(frameX(*f) - x) <= kGrab; };
  if (near(contact_)) return Handle::Contact;
  if (near(trim_start_)) return Handle::TrimStart;
  if (near(trim_end_)) return Handle::TrimEnd;
  return Handle::None;
}

void DistancePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  if (distance_.empty()) return;
  double top = 0.0;
  for (double d : distance_) {
    if (std::isfinite(d)) top = std::max(top, d);
  }
  top = std::max(top, 0.1);
  auto y = [&](double d) { return height() - kMargin - d / top * (height() - 2 * kMargin); };
  if (trim_start_ || trim_end_) {
    const int a = frameX(trim_start_.value_or(0));
    const int b = frameX(trim_end_.value_or(frameCount() - 1));
    p.fillRect(QRect(QPoint(a, 0), QPoint(b, height())), QColor(44, 160, 44, 30));
  }
  QPainterPath path;
  bool pen_down = false;
  for (int f = 0; f < frameCount(); ++f) {
    if (!std::isfinite(distance_[f])) {
      pen_down = false;
      continue;
    }
    const QPointF point(frameX(f), y(distance_[f]));
    if (pen_down) {
      path.lineTo(point);
    } else {
      path.moveTo(point);
      pen_down = true;
    }
  }
  p.setPen(QPen(palette().text().color(), 1.5));
  p.drawPath(path);
  p.setPen(QPen(QColor(120, 120, 120), 1));
  p.drawLine(frameX(current_), 0, frameX(current_), height());
  if (suggested_) {
    p.setPen(QPen(QColor(120, 120, 120), 2, Qt::DashLine));
    p.drawLine(frameX(*suggested_), 0, frameX(*suggested_), height());
  }
  p.setPen(QPen(QColor(44, 160, 44), 3));
  if (trim_start_) p.drawLine(frameX(*trim_start_), 0, frameX(*trim_start_), height());
  if (trim_end_) p.drawLine(frameX(*trim_end_), 0, frameX(*trim_end_), height());
  if (contact_) {
    p.setPen(QPen(QColor(214, 39, 40), 3));
    p.drawLine(frameX(*contact_), 0, frameX(*contact_), height());
  }
}

void DistancePlot::mousePressEvent(QMouseEvent* event) {
  dragging_ = handleAt(event->position().toPoint().x());
  drag_frame_ = frameAt(event->position().toPoint().x());
}

void DistancePlot::mouseMoveEvent(QMouseEvent* event) {
  const int x = event->position().toPoint().x();
  if (dragging_ == Handle::None) {
    setCursor(handleAt(x) == Handle::None ? Qt::ArrowCursor : Qt::SizeHorCursor);
    return;
  }
  drag_frame_ = frameAt(x);
  // Shown while dragging; stored (through the page's draft) only on release.
  if (dragging_ == Handle::Contact) contact_ = drag_frame_;
  if (dragging_ == Handle::TrimStart) trim_start_ = drag_frame_;
  if (dragging_ == Handle::TrimEnd) trim_end_ = drag_frame_;
  update();
}

void DistancePlot::mouseReleaseEvent(QMouseEvent* event) {
  if (dragging_ == Handle::None) return;
  drag_frame_ = frameAt(event->position().toPoint().x());
  const Handle done = dragging_;
  dragging_ = Handle::None;
  if (done == Handle::Contact) emit contactDragged(drag_frame_);
  if (done == Handle::TrimStart) emit trimStartDragged(drag_frame_);
  if (done == Handle::TrimEnd) emit trimEndDragged(drag_frame_);
}

}  // namespace pairlab::studio
