// The live view's depth picture: millimetres colour-mapped with OpenCV over the Kinect v2's
// body range, so the operator sees at a glance who stands too near or too far.
#pragma once

#include <QImage>

#include "capture/body_tracker.h"

namespace pairlab::studio {

struct DepthColorRange {
  double near_m = 0.5;  // Kinect v2 body detection range (as the pre-flight)
  double far_m = 4.5;
};

// Near is warm, far is cold (OpenCV's Turbo map); pixels without a reading are black.
// Returns a null image for an empty depth image.
QImage colorizeDepth(const capture::DepthImage& depth, const DepthColorRange& range = {});

}  // namespace pairlab::studio
