#include "app/studio/live_view.h"

#include <QPainter>
#include <algorithm>

#include "app/studio/depth_colors.h"
#include "capture/sim/depth_render.h"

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

LiveView::LiveView(QWidget* parent) : QWidget(parent) {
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

void LiveView::clear() {
  depth_ = QImage();
  a_ = {};
  b_ = {};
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
    painter.drawText(rect(), Qt::AlignCenter,
                     a_.empty() && b_.empty() ? tr("No picture from the sensor")
                                              : tr("No depth stream: skeletons only"));
  }
  painter.setRenderHint(QPainter::Antialiasing);
  painter.translate(target.topLeft());
  painter.scale(scaled.width() / image_size_.width(), scaled.height() / image_size_.height());
  drawSkeleton(painter, a_, kColourA, QStringLiteral("A"));
  drawSkeleton(painter, b_, kColourB, QStringLiteral("B"));
}

}  // namespace pairlab::studio
