#include "live/contact_forecast.h"

#include <algorithm>
#include <cmath>

namespace pairlab::live {

ContactForecaster::ContactForecaster(const Layout& layout, ContactOptions options)
    : layout_(layout), options_(options) {}

void ContactForecaster::reset() {
  for (auto& person : previous_) {
    for (auto& hand : person) hand.reset();
  }
}

std::optional<ContactForecast> ContactForecaster::update(const Pose& a, const Pose& b) {
  const int joints[2] = {layout_.hand_left, layout_.hand_right};
  const Pose* people[2] = {&a, &b};
  std::optional<Eigen::Vector3f> now[2][2];
  for (int p = 0; p < 2; ++p) {
    for (int h = 0; h < 2; ++h) {
      if (joints[h] >= 0 && people[p]->known(joints[h]))
        now[p][h] = people[p]->position.col(joints[h]);
    }
  }
  std::optional<ContactForecast> best;
  for (int ha = 0; ha < 2; ++ha) {
    for (int hb = 0; hb < 2; ++hb) {
      if (!now[0][ha] || !now[1][hb]) continue;
      const Eigen::Vector3f pa = *now[0][ha], pb = *now[1][hb];
      const float distance = (pa - pb).norm();
      int ahead = -1;
      Eigen::Vector3f va = Eigen::Vector3f::Zero(), vb = Eigen::Vector3f::Zero();
      if (distance <= options_.contact_m) {
        ahead = 0;
      } else if (previous_[0][ha] && previous_[1][hb]) {
        va = pa - *previous_[0][ha];
        vb = pb - *previous_[1][hb];
        // First frame k at which |(pa + k va) - (pb + k vb)| <= contact_m.
        const Eigen::Vector3f d = pa - pb, v = va - vb;
        const float qa = v.squaredNorm(), qb = 2.0f * d.dot(v),
                    qc = d.squaredNorm() - options_.contact_m * options_.contact_m;
        const float disc = qb * qb - 4.0f * qa * qc;
        if (qa > 1e-12f && qb < 0.0f && disc >= 0.0f) {
          const float k = (-qb - std::sqrt(disc)) / (2.0f * qa);
          if (k <= static_cast<float>(options_.horizon_frames))
            ahead = std::max(1, static_cast<int>(std::ceil(k)));
        }
      }
      if (ahead < 0 || (best && best->frames_ahead <= ahead)) continue;
      ContactForecast f;
      f.frames_ahead = ahead;
      f.a_hand = ha == 0 ? Hand::Left : Hand::Right;
      f.b_hand = hb == 0 ? Hand::Left : Hand::Right;
      const float k = static_cast<float>(ahead);
      f.position = 0.5f * ((pa + k * va) + (pb + k * vb));
      f.distance_m = distance;
      best = f;
    }
  }
  for (int p = 0; p < 2; ++p) {
    for (int h = 0; h < 2; ++h) previous_[p][h] = now[p][h];
  }
  return best;
}

}  // namespace pairlab::live
