// The contact frame of a clip as the metrics define it (trainer/metrics.h): the frame where the
// input person's annotated hands come closest to the partner's, by the one definition the
// simulator's truth and the suggestion use too (dataset/contact_frame.h); f_col with the real
// partner and f̂_col with a generated one. The metrics and the studio's playback markers both
// call this.
#pragma once

#include <vector>

#include "dataset/contact_frame.h"
#include "dataset/layout.h"
#include "trainer/clip.h"

namespace pairlab::trainer {

// The contact frame of clip.input against `partner` (the clip's target or a generated one),
// with the clip's annotated hands; -1 if no frame has every named hand of both.
int clip_contact_frame(const Layout& layout, const Clip& clip, const std::vector<Pose>& partner);

// The partner's joints that meet (its annotated hands): where the hand error is measured.
std::vector<int> partner_hand_joints(const Layout& layout, const Clip& clip);

}  // namespace pairlab::trainer
