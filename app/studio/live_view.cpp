#include "app/studio/live_view.h"

#include <QPainter>
#include <algorithm>

#include "app/studio/depth_colors.h"
#include "sim/depth_render.h"

namespace pairlab::studio {
namespace {

// The same colours as SkeletonView: A blue, B orange.
const QColor kColourA(40, 110, 230);
const QColor kColourB(240, 140, 20);

void drawSkeleton(QPainter& painter, const ProjectedSkeleton& skeleton, const QColor& colour,
                  const QString& label) {
  if (skeleton.empty()) return;
  // A dark outline keeps the bones visible on every colour of the depth map.
  for (const int pass : {0, 1}) {
    painter.setPen(QPen(pass == 0 ? QColor(0, 0, 0, 160) : colour, pass == 0 ? 6.0 : 3.0,
                        Qt::SolidLine, Qt::RoundCap));
    for (const auto& [from, to] : skeleton.bones) {
      if (skeleton.known[from] && skeleton.known[to])
        painter.drawLine(skeleton.joints[from], skeleton.joints[to]);
    }
  }
  // The label sits above the highest joint (the head).
  QPointF top(0, 1e9);
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
    if (skeleton.known[j] && skeleton.joints[j].y() < top.y()) top = skeleton.joints[j];
  QFont font = painter.font();
  font.setPixelSize(22);
  font.setBold(true);
  painter.setFont(font);
  const QRectF box(top.x() - 16, top.y() - 44, 32, 30);
  painter.setPen(Qt::NoPen);
  painter.setBrush(colour);
  painter.drawRoundedRect(box, 6, 6);
  painter.setPen(Qt::white);
  painter.drawText(box, Qt::AlignCenter, label);
}

}  // namespace

bool ProjectedSkeleton::empty() const {
  return std::none_of(known.begin(), known.end(), [](bool k) { return k; });
}

ProjectedSkeleton projectSkeleton(const Layout& layout, const Pose& pose, int width, int height) {
  ProjectedSkeleton out;
  const auto camera = sim::DepthIntrinsics::kinect_v2(width, height);
  const int joints = std::min(layout.joint_count(), pose.joint_count());
  out.joints.resize(static_cast<std::size_t>(joints));
  out.known.assign(static_cast<std::size_t>(joints), false);
  for (int j = 0; j < joints; ++j) {
    const Eigen::Vector3d p = pose.position.col(j).cast<double>();
    // Joints at or behind the sensor plane have no pixel.
    if (!pose.known(j) || p.z() <= 0.05) continue;
    const Eigen::Vector2d uv = camera.project(p);
    out.joints[static_cast<std::size_t>(j)] = QPointF(uv.x(), uv.y());
    out.known[static_cast<std::size_t>(j)] = true;
  }
  for (const auto& [parent, child] : layout.bones())
    if (parent < joints && child < joints) out.bones.emplace_back(parent, child);
  return out;
}

std::optional<QPointF> projectPoint(const Eigen::Vector3f& point, int width, int height) {
  const Eigen::Vector3d p = point.cast<double>();
  if (p.z() <= 0.05) return std::nullopt;
  const Eigen::Vector2d uv = sim::DepthIntrinsics::kinect_v2(width, height).project(p);
  return QPointF(uv.x(), uv.y());
}

LiveView::LiveView(QWidget* parent)
    : QWidget(parent), colour_b_(kColourB), label_b_(QStringLiteral("B")) {
  setObjectName(QStringLiteral("liveView"));
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void LiveView::setDepth(const capture::DepthImage* depth) {
  if (depth) {
    depth_ = colorizeDepth(*depth);
    if (!depth_.isNull()) image_size_ = depth_.size();
  } else {
    depth_ = QImage();
  }
  update();
}

void LiveView::setSkeletons(ProjectedSkeleton a, ProjectedSkeleton b) {
  a_ = std::move(a);
  b_ = std::move(b);
  update();
}

void LiveView::setPersonB(const QColor& colour, const QString& label) {
  colour_b_ = colour;
  label_b_ = label;
  update();
}

void LiveView::setMarker(std::optional<QPointF> pixel, const QString& label) {
  if (marker_ == pixel && marker_label_ == label) return;
  marker_ = pixel;
  marker_label_ = label;
  update();
}

void LiveView::setNoSignal(const QString& text) {
  if (no_signal_ == text) return;
  no_signal_ = text;
  update();
}

void LiveView::setCaption(const QString& text) {
  if (caption_ == text) return;
  caption_ = text;
  update();
}

void LiveView::clear() {
  depth_ = QImage();
  a_ = {};
  b_ = {};
  marker_.reset();
  no_signal_.clear();
  caption_.clear();
  update();
}

void LiveView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  // The image keeps its aspect ratio, centred; skeletons share its pixel coordinates.
  const QSizeF scaled = QSizeF(image_size_).scaled(QSizeF(size()), Qt::KeepAspectRatio);
  const QRectF target(QPointF((width() - scaled.width()) / 2, (height() - scaled.height()) / 2),
                      scaled);
  if (!depth_.isNull()) {
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.drawImage(target, depth_);
  } else {
    painter.setPen(QColor(150, 150, 150));
    if (no_signal_.isEmpty())
      painter.drawText(rect(), Qt::AlignCenter,
                       a_.empty() && b_.empty() ? tr("No picture from the sensor")
                                                : tr("No depth stream: skeletons only"));
  }
  if (!no_signal_.isEmpty()) {
    // The last picture, greyed out, under a banner: what the operator sees is not live.
    painter.fillRect(rect(), QColor(40, 40, 40, 210));
    QFont font = painter.font();
    font.setPixelSize(std::max(16, height() / 9));
    font.setBold(true);
    painter.setFont(font);
    painter.setPen(QColor(255, 90, 90));
    painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                     no_signal_);
    return;
  }
  painter.setRenderHint(QPainter::Antialiasing);
  painter.save();
  painter.translate(target.topLeft());
  painter.scale(scaled.width() / image_size_.width(), scaled.height() / image_size_.height());
  drawSkeleton(painter, a_, kColourA, QStringLiteral("A"));
  drawSkeleton(painter, b_, colour_b_, label_b_);
  if (marker_) {
    painter.setPen(QPen(Qt::white, 3.0));
    painter.setBrush(QColor(255, 220, 0, 160));
    painter.drawEllipse(*marker_, 12.0, 12.0);
    if (!marker_label_.isEmpty()) {
      QFont font = painter.font();
      font.setPixelSize(20);
      font.setBold(true);
      painter.setFont(font);
      painter.setPen(Qt::white);
      painter.drawText(QRectF(marker_->x() + 16, marker_->y() - 14, 200, 28),
                       Qt::AlignLeft | Qt::AlignVCenter, marker_label_);
    }
  }
  painter.restore();
  if (!caption_.isEmpty()) {
    QFont font = painter.font();
    font.setPixelSize(16);
    font.setBold(true);
    painter.setFont(font);
    const QRectF box(8, 8, width() - 16, 26);
    painter.fillRect(
        QRectF(box.topLeft(), QSizeF(painter.fontMetrics().horizontalAdvance(caption_) + 16, 26)),
        QColor(0, 0, 0, 170));
    painter.setPen(Qt::white);
    painter.drawText(box.adjusted(8, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, caption_);
  }
}

}  // namespace pairlab::studio
