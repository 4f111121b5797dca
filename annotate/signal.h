// One-dimensional signal tools shared by the suggestions and the smoothing cleaning step.
// Samples carry a weight: 0 means missing (an untracked joint), inferred joints get a lower
// weight than tracked ones. Outputs are NaN where the window holds too little support.
#pragma once

#include <vector>

namespace pairlab::annotate {

// Weighted median of the samples within +-half_window (weight 0 ignored).
std::vector<double> weighted_median(const std::vector<double>& values,
                                    const std::vector<double>& weights, int half_window);

// Local polynomial regression (Savitzky-Golay generalised to weights and gaps): at each sample
// a polynomial of `order` is fitted by weighted least squares to the samples within
// +-half_window and evaluated at the centre. With unit weights and no gaps this is exactly the
// Savitzky-Golay filter; at the ends and around gaps it uses the samples that exist.
// Needs at least order+1 weighted samples in the window, otherwise NaN. A missing sample with
// samples on one side only is kept within the range of the window's samples.
std::vector<double> local_polynomial(const std::vector<double>& values,
                                     const std::vector<double>& weights, int half_window,
                                     int order);

// The one-euro filter (Casiez, Roussel and Vogel, CHI 2012): a low-pass whose cut-off rises
// with speed, so slow jitter is removed and fast motion keeps little lag. Rates in Hz.
class OneEuroFilter {
 public:
  OneEuroFilter(double min_cutoff_hz, double beta, double derivative_cutoff_hz);
  // dt_s: seconds since the previous sample; the first call returns x unchanged.
  double operator()(double x, double dt_s);
  void reset() { started_ = false; }

 private:
  double min_cutoff_;
  double beta_;
  double d_cutoff_;
  bool started_ = false;
  double x_prev_ = 0.0;
  double dx_prev_ = 0.0;
};

}  // namespace pairlab::annotate
