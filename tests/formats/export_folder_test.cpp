// Exports appear whole or not at all.
#include "formats/export_folder.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/dataset/fixtures.h"

namespace pairlab::formats {
namespace {

using pairlab::testing::TempDir;

int entries(const std::filesystem::path& folder) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(folder)) ++n;
  return n;
}

TEST(ExportFolder, AnExportThatFailsHalfwayLeavesNoFolderBehind) {
  TempDir dir;
  EXPECT_THROW(write_folder_atomically(dir / "out",
                                       [](const std::filesystem::path& partial) {
                                         std::ofstream(partial / "first.txt") << "written";
                                         throw std::runtime_error("disk full");
                                       }),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  EXPECT_EQ(entries(dir.path()), 0);
}

TEST(ExportFolder, TheFilesAppearUnderTheNameOnlyWhenComplete) {
  TempDir dir;
  std::filesystem::create_directories(dir / "out");  // an empty folder the user made is fine
  write_folder_atomically(dir / "out", [&](const std::filesystem::path& partial) {
    EXPECT_NE(partial, dir / "out");
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "a.txt"));
    std::ofstream(partial / "a.txt") << "a";
  });
  EXPECT_EQ(pairlab::testing::file_bytes(dir / "out" / "a.txt"), "a");
  EXPECT_EQ(entries(dir.path()), 1);
}

}  // namespace
}  // namespace pairlab::formats
