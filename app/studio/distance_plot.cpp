#include "app/studio/distance_plot.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace pairlab::studio {
namespace {

// Room for the axes' labels: distance on the left, frame numbers below.
constexpr int kLeft = 40;
constexpr int kRight = 8;
constexpr int kTop = 6;
constexpr int kBottom = 18;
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

std::vector<double> DistancePlot::ticks(double range, int max_ticks, double min_step) {
  std::vector<double> out;
  if (!(range > 0) || max_ticks < 1) return {0.0};
  const double raw = std::max(range / max_ticks, min_step);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * power;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw - 1e-12) {
      step = m * power;
      break;
    }
  }
  step = std::max(step, min_step);
  for (int k = 0; k * step <= range + 1e-9; ++k) out.push_back(k * step);
  return out;
}

int DistancePlot::frameX(int frame) const {
  const int n = std::max(1, frameCount() - 1);
  return kLeft +
         static_cast<int>(std::lround(static_cast<double>(frame) * (width() - kLeft - kRight) / n));
}

int DistancePlot::frameAt(int x) const {
  const int n = std::max(1, frameCount() - 1);
  const double f = static_cast<double>(x - kLeft) * n / std::max(1, width() - kLeft - kRight);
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
  const int bottom = height() - kBottom;
  auto y = [&](double d) { return bottom - d / top * (bottom - kTop); };
  // Axes: distance ticks on the left, frame ticks below, faint grid lines across.
  p.setFont([this] {
    QFont f = font();
    f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.8));
    return f;
  }());
  const QColor grid(200, 200, 200);
  const QColor label = palette().text().color();
  for (double d : ticks(top, std::max(1, (bottom - kTop) / 24))) {
    const int yy = static_cast<int>(std::lround(y(d)));
    p.setPen(QPen(grid, 1, Qt::DotLine));
    p.drawLine(kLeft, yy, width() - kRight, yy);
    p.setPen(label);
    p.drawText(QRect(0, yy - 8, kLeft - 4, 16), Qt::AlignRight | Qt::AlignVCenter,
               QStringLiteral("%1 m").arg(d, 0, 'g', 3));
  }
  for (double f : ticks(frameCount() - 1, std::max(1, (width() - kLeft - kRight) / 50), 1.0)) {
    const int xx = frameX(static_cast<int>(std::lround(f)));
    p.setPen(QPen(grid, 1));
    p.drawLine(xx, bottom, xx, bottom + 3);
    p.setPen(label);
    p.drawText(QRect(xx - 25, bottom + 2, 50, kBottom - 2), Qt::AlignHCenter | Qt::AlignTop,
               QString::number(static_cast<int>(std::lround(f))));
  }
  p.setPen(QPen(label, 1));
  p.drawLine(kLeft, kTop, kLeft, bottom);
  p.drawLine(kLeft, bottom, width() - kRight, bottom);
  if (trim_start_ || trim_end_) {
    const int a = frameX(trim_start_.value_or(0));
    const int b = frameX(trim_end_.value_or(frameCount() - 1));
    p.fillRect(QRect(QPoint(a, kTop), QPoint(b, bottom)), QColor(44, 160, 44, 30));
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
  p.drawLine(frameX(current_), kTop, frameX(current_), bottom);
  if (suggested_) {
    p.setPen(QPen(QColor(120, 120, 120), 2, Qt::DashLine));
    p.drawLine(frameX(*suggested_), kTop, frameX(*suggested_), bottom);
  }
  p.setPen(QPen(QColor(44, 160, 44), 3));
  if (trim_start_) p.drawLine(frameX(*trim_start_), kTop, frameX(*trim_start_), bottom);
  if (trim_end_) p.drawLine(frameX(*trim_end_), kTop, frameX(*trim_end_), bottom);
  if (contact_) {
    p.setPen(QPen(QColor(214, 39, 40), 3));
    p.drawLine(frameX(*contact_), kTop, frameX(*contact_), bottom);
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
