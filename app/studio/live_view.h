// The Session page's live picture: the colour-mapped depth image with both tracked skeletons
// projected onto it through the Kinect v2 depth camera model (capture/sim/depth_render.h) and
// labelled A and B. It only paints what it is given; the page feeds it from its 30 Hz timer.
#pragma once

#include <QImage>
#include <QPointF>
#include <QWidget>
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

class LiveView : public QWidget {
  Q_OBJECT
 public:
  explicit LiveView(QWidget* parent = nullptr);

  // `depth` may be null (no depth stream): skeletons are drawn on black at the image size.
  void setDepth(const capture::DepthImage* depth);
  void setSkeletons(ProjectedSkeleton a, ProjectedSkeleton b);
  void clear();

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
};

}  // namespace pairlab::studio
