// Counting the pixels of one colour in a rendered image (antialiased edges are off by a few
// levels, so a small tolerance per channel).
#pragma once

#include <QColor>
#include <QImage>
#include <cstdlib>

namespace pairlab::studio::testing {

inline int pixels_of(const QImage& image, QColor color, int tolerance = 6) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int y = 0; y < rgb.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
    for (int x = 0; x < rgb.width(); ++x) {
      const QRgb p = line[x];
      if (std::abs(qRed(p) - color.red()) <= tolerance &&
          std::abs(qGreen(p) - color.green()) <= tolerance &&
          std::abs(qBlue(p) - color.blue()) <= tolerance)
        ++n;
    }
  }
  return n;
}

}  // namespace pairlab::studio::testing
