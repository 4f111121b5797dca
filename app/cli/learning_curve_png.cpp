#include "app/cli/learning_curve_png.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace pairlab::cli {
namespace {

using trainer::CrossvalSummary;
using trainer::Interval;

const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225);

cv::Scalar colour_of(int k) {
  static const cv::Scalar colours[] = {{180, 119, 31}, {14, 127, 255},  {44, 160, 44},
                                       {40, 39, 214},  {189, 103, 148}, {75, 86, 140}};
  return colours[k % 6];
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

// One colour per method; the augmented run of a method is its colour, dashed.
struct Series {
  std::string key;
  int colour = 0;
  bool dashed = false;
};

void series_line(cv::Mat& img, cv::Point a, cv::Point b, const Series& s, int thickness = 2) {
  const cv::Scalar c = colour_of(s.colour);
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  if (!s.dashed || length < 1) {
    cv::line(img, a, b, c, thickness, cv::LINE_AA);
    return;
  }
  constexpr double kOn = 7, kPeriod = 11;
  for (double t = 0; t < length; t += kPeriod) {
    const double u = std::min(t + kOn, length);
    cv::line(img, a + (b - a) * (t / length), a + (b - a) * (u / length), c, thickness,
             cv::LINE_AA);
  }
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v >= 10 ? "%.0f" : "%.1f", v);
  return buf;
}

void panel(cv::Mat& img, cv::Rect area, const std::vector<CrossvalSummary>& summary,
           const std::string& label, const Interval CrossvalSummary::*metric,
           const std::vector<Series>& series, const std::vector<std::string>& keys) {
  double x_lo = 1e9, x_hi = 0, y_hi = 0;
  for (const auto& s : summary) {
    const Interval& v = s.*metric;
    if (!std::isfinite(v.mean)) continue;
    x_lo = std::min(x_lo, s.train_takes);
    x_hi = std::max(x_hi, s.train_takes);
    y_hi = std::max(y_hi, v.high);
  }
  if (y_hi <= 0) y_hi = 1;
  y_hi *= 1.1;
  x_lo = std::max(1.0, x_lo * 0.8);
  x_hi = std::max(x_lo * 1.5, x_hi * 1.2);
  const int left = area.x + 55, right = area.x + area.width - 15, top = area.y + 30,
            bottom = area.y + area.height - 45;
  auto px = [&](double x) {
    return left + static_cast<int>((std::log(x) - std::log(x_lo)) /
                                   (std::log(x_hi) - std::log(x_lo)) * (right - left));
  };
  auto py = [&](double y) { return bottom - static_cast<int>(y / y_hi * (bottom - top)); };
  for (int k = 0; k <= 5; ++k) {
    const double y = y_hi * k / 5;
    cv::line(img, {left, py(y)}, {right, py(y)}, kGrid, 1);
    text(img, number(y), {area.x + 8, py(y) + 4}, 0.4);
  }
  for (double x : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
    if (x < x_lo || x > x_hi) continue;
    cv::line(img, {px(x), top}, {px(x), bottom}, kGrid, 1);
    text(img, number(x), {px(x) - 8, bottom + 16}, 0.4);
  }
  cv::rectangle(img, {left, top}, {right, bottom}, kInk, 1);
  text(img, label, {left, top - 10}, 0.5);
  text(img, "training takes (log scale)", {left + (right - left) / 2 - 90, bottom + 36}, 0.45);
  for (std::size_t k = 0; k < series.size(); ++k) {
    std::vector<const CrossvalSummary*> points;
    for (const auto& s : summary) {
      if (keys[&s - summary.data()] == series[k].key && std::isfinite((s.*metric).mean))
        points.push_back(&s);
    }
    std::sort(points.begin(), points.end(),
              [](const auto* a, const auto* b) { return a->train_takes < b->train_takes; });
    const cv::Scalar c = colour_of(series[k].colour);
    // Series side by side by a few pixels so their bars do not hide each other.
    const int dx = static_cast<int>(k) * 4 - static_cast<int>(series.size()) * 2;
    for (std::size_t p = 0; p < points.size(); ++p) {
      const Interval& v = points[p]->*metric;
      const int x = px(points[p]->train_takes) + dx;
      cv::line(img, {x, py(v.low)}, {x, py(v.high)}, c, 1, cv::LINE_AA);
      cv::circle(img, {x, py(v.mean)}, 3, c, cv::FILLED, cv::LINE_AA);
      if (p > 0) {
        const Interval& u = points[p - 1]->*metric;
        series_line(img, {px(points[p - 1]->train_takes) + dx, py(u.mean)}, {x, py(v.mean)},
                    series[k]);
      }
    }
  }
}

}  // namespace

void write_learning_curve_png(const std::vector<CrossvalSummary>& summary, const std::string& path,
                              const std::string& title) {
  std::vector<std::string> keys, methods;
  std::vector<Series> series;
  for (const auto& s : summary) {
    const std::string method = trainer::method_code(s.method);
    keys.push_back(method + (s.augment ? ", augmented" : ""));
    auto known = std::find(methods.begin(), methods.end(), method);
    if (known == methods.end()) known = methods.insert(methods.end(), method);
    if (std::none_of(series.begin(), series.end(),
                     [&](const Series& x) { return x.key == keys.back(); })) {
      series.push_back({keys.back(), static_cast<int>(known - methods.begin()), s.augment});
    }
  }
  // The legend's width follows its longest entry ("no-residual, augmented" did not fit 1100).
  int legend = 0;
  for (const auto& s : series) {
    int baseline = 0;
    legend = std::max(legend,
                      cv::getTextSize(s.key, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline).width);
  }
  const int width = 932 + legend + 15, height = 480;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, title, {20, 22}, 0.55);
  panel(img, {0, 30, 440, height - 30}, summary, "RMSE [cm], mean and 95% interval over folds",
        &CrossvalSummary::rmse_cm, series, keys);
  panel(img, {440, 30, 440, height - 30}, summary, "hand error at contact [cm]",
        &CrossvalSummary::hand_error_cm, series, keys);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const int y = 80 + static_cast<int>(k) * 24;
    series_line(img, {895, y - 4}, {925, y - 4}, series[k]);
    text(img, series[k].key, {932, y}, 0.45);
  }
  bool written = false;
  try {
    written = cv::imwrite(path, img);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot write the learning curve (" + e.what() + ")");
  }
  if (!written) throw std::runtime_error(path + ": cannot write the learning curve");
}

}  // namespace pairlab::cli
