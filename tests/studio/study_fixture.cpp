#include "tests/studio/study_fixture.h"

#include <algorithm>
#include <stdexcept>

namespace pairlab::studio::testing {
namespace {

Pose standing(const Layout& layout, float x, float facing, int frame, bool is_a) {
  Pose pose(layout.joint_count());
  auto set = [&](const char* joint, float px, float py, float pz,
                 JointState state = JointState::Tracked) {
    const int j = layout.index_of(joint);
    if (j < 0) throw std::logic_error(std::string("fixture: no joint ") + joint);
    pose.position.col(j) = Eigen::Vector3f(px, py, pz);
    pose.state[j] = state;
  };
  const float z = 3.0f;
  const float f = facing;  // +1: faces -x (towards B), -1: faces +x
  set("SpineBase", x, -0.05f, z);
  set("SpineMid", x, 0.25f, z);
  set("SpineShoulder", x, 0.50f, z);
  set("Neck", x, 0.57f, z);
  set("Head", x, 0.72f, z);
  set("ShoulderLeft", x, 0.48f, z - 0.18f * f);
  set("ElbowLeft", x, 0.22f, z - 0.2f * f, is_a ? JointState::Tracked : JointState::Inferred);
  set("WristLeft", x, 0.0f, z - 0.2f * f);
  set("HandLeft", x, -0.06f, z - 0.2f * f);
  set("HandTipLeft", x, -0.12f, z - 0.2f * f, is_a ? JointState::NotTracked : JointState::Tracked);
  set("ThumbLeft", x, -0.08f, z - 0.17f * f);
  set("ShoulderRight", x, 0.48f, z + 0.18f * f);
  // The bumping arm: the hand moves to the meeting point and back.
  const float reach = frame <= kContactFrame
                          ? frame / float(kContactFrame)
                          : std::max(0.0f, 1.0f - (frame - kContactFrame) / 15.0f);
  const float hx = x + (0.0f - x) * reach;
  const float hy = 0.0f + 0.3f * reach;
  const float hz = z + 0.2f * f * (1.0f - reach);  // both right hands meet between the two
  set("ElbowRight", x + 0.5f * (hx - x), 0.22f + 0.1f * reach, z + 0.2f * f);
  set("WristRight", hx + 0.04f * (x > 0 ? 1 : -1), hy, hz);
  set("HandRight", hx + 0.02f * (x > 0 ? 1 : -1), hy, hz);
  set("HandTipRight", hx, hy, hz);
  set("ThumbRight", hx + 0.02f * (x > 0 ? 1 : -1), hy + 0.03f, hz - 0.02f * f);
  set("HipLeft", x, -0.1f, z - 0.1f * f);
  set("KneeLeft", x, -0.5f, z - 0.1f * f);
  set("AnkleLeft", x, -0.92f, z - 0.1f * f);
  set("FootLeft", x - 0.08f * f, -0.98f, z - 0.1f * f);
  set("HipRight", x, -0.1f, z + 0.1f * f);
  set("KneeRight", x, -0.5f, z + 0.1f * f);
  set("AnkleRight", x, -0.92f, z + 0.1f * f);
  set("FootRight", x - 0.08f * f, -0.98f, z + 0.1f * f);
  return pose;
}

}  // namespace

Frame fixture_frame(int index) {
  const Layout& layout = kinect_v2_layout();
  Frame frame;
  frame.index = index;
  frame.time_s = index / 30.0;
  frame.a = standing(layout, 0.45f, 1.0f, index, true);
  frame.b = standing(layout, -0.45f, -1.0f, index, false);
  return frame;
}

void build_fixture(FixtureStudy& fixture) {
  if (!fixture.dir.isValid()) throw std::runtime_error("no temporary folder");
  fixture.path = std::filesystem::path(fixture.dir.path().toStdString()) / "fixture.pairlab";
  StudyInfo info;
  info.name = "fixture";
  Study study = Study::create(fixture.path, info);

  std::vector<Id> ids;
  const double heights[] = {1.62, 1.75, 1.80, 1.68};
  const Handedness hands[] = {Handedness::Right, Handedness::Left, Handedness::Right,
                              Handedness::Mixed};
  for (int i = 0; i < 4; ++i) {
    Participant p;
    p.code = "P0" + std::to_string(i + 1);
    p.height_m = heights[i];
    p.handedness = hands[i];
    p.consent_date = i == 3 ? "" : "2026-11-0" + std::to_string(i + 2);
    p.note = i == 0 ? "first session" : "";
    ids.push_back(study.add_participant(p));
  }
  fixture.p01 = ids[0];
  fixture.p03 = ids[2];
  const Id pairings[2] = {study.add_pairing(ids[0], ids[1]), study.add_pairing(ids[2], ids[3])};

  std::vector<Frame> frames;
  for (int f = 0; f < kFramesPerTake; ++f) frames.push_back(fixture_frame(f));

  int position = 0;
  int key = 0;
  for (int pi = 0; pi < 2; ++pi) {
    for (const Condition& c : study.conditions()) {
      PlanCell cell;
      cell.pairing_id = pairings[pi];
      cell.condition_id = c.id;
      cell.position = position++;
      const Id cell_id = study.add_plan_cell(cell);
      const std::string code = c.code();
      int takes = 0;
      CellStatus status = CellStatus::Pending;
      TakeSource source = TakeSource::Virtual;
      if (pi == 0 && code == "RR-high") takes = 1, status = CellStatus::Accepted;
      if (pi == 0 && code == "RR-middle") takes = 2, status = CellStatus::Recorded;
      if (pi == 0 && code == "RL-low") takes = 1, status = CellStatus::Rejected;
      if (pi == 1 && code == "BB-middle")
        takes = 1, status = CellStatus::Recorded, source = TakeSource::Import;
      for (int t = 0; t < takes; ++t) {
        Take take;
        take.key = "T" + std::to_string(++key);
        take.plan_cell_id = cell_id;
        take.participant_a = ids[2 * pi];
        take.participant_b = ids[2 * pi + 1];
        take.hands = c.hands;
        take.height = c.height;
        take.source = source;
        take.started_at = "2026-12-13T10:00:0" + std::to_string(key) + "Z";
        const Id id = study.add_take(take, frames);
        if (pi == 0 && code == "RR-high") fixture.first_take = id;
        if (source == TakeSource::Import) fixture.import_take = id;
      }
      if (status != CellStatus::Pending) study.set_cell_status(cell_id, status);
    }
  }
  Annotation truth;
  truth.take_id = fixture.first_take;
  truth.annotator = kSimulatorAnnotator;
  truth.contact_frame = kContactFrame;
  truth.hand_a = Hand::Right;
  truth.hand_b = Hand::Right;
  study.add_annotation(truth, true);
}

}  // namespace pairlab::studio::testing
