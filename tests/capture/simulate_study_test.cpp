// The simulate pipeline as a library (capture/simulate_study.h), called as the studio would call
// it: no command line, a study file, options and a progress callback.
#include "capture/simulate_study.h"

#include <gtest/gtest.h>

#include "dataset/cell_take.h"
#include "session_fixture.h"

namespace pairlab::capture {
namespace {

// Both paths key a cell's take as every recording path does and store the simulator's truth.
TEST(SimulateStudy, FillsPendingCellsWithTakesKeyedAsARecordingDayKeysThem) {
  testing::StudyFixture fx(3);
  std::vector<std::size_t> seen;
  SimulateOptions options;
  options.study = fx.path.string();
  options.takes = 2;
  options.direct = true;
  const SimulateReport direct =
      simulate_study(options, [&](std::size_t done, std::size_t) { seen.push_back(done); });
  EXPECT_EQ(direct.takes, 2u);
  EXPECT_EQ(seen, (std::vector<std::size_t>{1, 2}));

  options.direct = false;
  options.takes = 0;  // the one cell left, through the virtual Kinect
  const SimulateReport recorded = simulate_study(options);
  EXPECT_EQ(recorded.takes, 1u);
  EXPECT_GT(recorded.frames, 0);

  const Study study = Study::open(fx.path);
  for (Id id : fx.cells) {
    const CellPeople cell = cell_people(study, id);
    const auto takes = study.takes_of_cell(id);
    ASSERT_EQ(takes.size(), 1u) << id;
    EXPECT_EQ(takes[0].key, cell_take_key(cell, 1));
    EXPECT_EQ(takes[0].status, TakeStatus::Complete);
    EXPECT_EQ(cell.cell.status, CellStatus::Recorded);
    EXPECT_TRUE(study.current_annotation(takes[0].id, kSimulatorAnnotator)) << takes[0].key;
  }
  try {
    simulate_study(options);
    ADD_FAILURE() << "a study without pending cells was filled";
  } catch (const SimulateRefused& e) {
    EXPECT_NE(std::string(e.what()).find("has no pending plan cells"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pairlab::capture
