#include "app/studio/depth_colors.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace pairlab::studio {

QImage colorizeDepth(const capture::DepthImage& depth, const DepthColorRange& range) {
  if (depth.width <= 0 || depth.height <= 0 ||
      depth.mm.size() != static_cast<std::size_t>(depth.width) * depth.height)
    return {};
  // OpenCV only reads the buffer; the Mat header does not own it.
  const cv::Mat mm(depth.height, depth.width, CV_16UC1,
                   const_cast<std::uint16_t*>(depth.mm.data()));
  const double near_mm = range.near_m * 1000.0;
  const double far_mm = range.far_m * 1000.0;
  const double scale = 255.0 / (far_mm - near_mm);
  cv::Mat level;  // 255 at near, 0 at far, saturated outside
  mm.convertTo(level, CV_8UC1, -scale, far_mm * scale);
  cv::Mat bgr;
  cv::applyColorMap(level, bgr, cv::COLORMAP_TURBO);
  bgr.setTo(cv::Scalar(0, 0, 0), mm == 0);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<qsizetype>(rgb.step),
                QImage::Format_RGB888)
      .copy();
}

}  // namespace pairlab::studio
