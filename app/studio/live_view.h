// The Session page's live picture: the colour-mapped depth image with both tracked skeletons
// projected onto it through the Kinect v2 depth camera model (sim/depth_render.h) and
// labelled A and B. It only paints what it is given; the page feeds it from its 30 Hz timer.
// The Live page uses it for A tracked and B generated (another colour and label) with the
// predicted contact as a marker; both pages put a "no signal" overlay on it when the sensor stops,
// so a frozen picture is never taken for a live one.
#pragma once

#include <QImage>
#include <QPointF>
#include <QWidget>
#include <optional>
#include <utility>
#include <vector>

#include "capture/body_tracker.h"
#include "dataset/pose.h"

namespace pairlab::studio {

// One skeleton in depth-image pixels.
struct ProjectedSkeleton {
  std::vector<QPointF> joints;
  std::vector<bool> known;  // in front of the sensor and tracked or inferred
  std::vector<std::pair<int, int>> bones;
  bool empty() const;
};

// Projects `pose` (camera space, metres) into a depth image of width x height pixels.
ProjectedSkeleton projectSkeleton(const Layout& layout, const Pose& pose, int width, int height);
// One camera-space point (metres) in depth-image pixels; nothing at or behind the sensor plane.
std::optional<QPointF> projectPoint(const Eigen::Vector3f& point, int width, int height);

class LiveView : public QWidget {
  Q_OBJECT
 public:
  explicit LiveView(QWidget* parent = nullptr);

  // `depth` may be null (no depth stream): skeletons are drawn on black at the image size.
  void setDepth(const capture::DepthImage* depth);
  void setSkeletons(ProjectedSkeleton a, ProjectedSkeleton b);
  // B's colour and label ("B", orange by default; the Live page's generated partner: purple).
  void setPersonB(const QColor& colour, const QString& label);
  // The predicted contact: a ring at `pixel` (depth-image pixels) with `label`; nullopt hides it.
  void setMarker(std::optional<QPointF> pixel, const QString& label = {});
  // Non-empty: the picture is greyed, skeletons are not drawn, and `text` is written across it.
  void setNoSignal(const QString& text);
  // A caption in the top-left corner ("Replay of take ...").
  void setCaption(const QString& text);
  void clear();

  const QString& noSignal() const { return no_signal_; }
  const QString& caption() const { return caption_; }
  const std::optional<QPointF>& marker() const { return marker_; }

  const QImage& depthImage() const { return depth_; }
  const ProjectedSkeleton& skeletonA() const { return a_; }
  const ProjectedSkeleton& skeletonB() const { return b_; }
  QSize sizeHint() const override { return {512, 424}; }
  QSize minimumSizeHint() const override { return {256, 212}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage depth_;
  QSize image_size_{512, 424};
  ProjectedSkeleton a_;
  ProjectedSkeleton b_;
  QColor colour_b_;
  QString label_b_;
  std::optional<QPointF> marker_;
  QString marker_label_;
  QString no_signal_;
  QString caption_;
};

}  // namespace pairlab::studio
