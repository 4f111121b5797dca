// Exports of every format appear whole or not at all (dataset/export_folder.h, used by the CSV
// export and by formats/).
#include "dataset/export_folder.h"

#include <gtest/gtest.h>

#include <fstream>

#include "dataset/study.h"
#include "tests/dataset/fixtures.h"

namespace pairlab {
namespace {

using pairlab::testing::TempDir;

int entries(const std::filesystem::path& folder) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(folder)) ++n;
  return n;
}

ExportFolderRules txt_export() {
  ExportFolderRules rules;
  rules.earlier_export_file = [](const std::string& name) { return name == "a.txt"; };
  return rules;
}

TEST(ExportFolder, AnExportThatFailsHalfwayLeavesNoFolderBehind) {
  TempDir dir;
  try {
    write_export_folder(dir / "out", {}, [](const std::filesystem::path& work) {
      std::ofstream(work / "first.txt") << "written";
      throw StudyError("disk full");
    });
    FAIL() << "the failure did not reach the caller";
  } catch (const StudyError& e) {
    EXPECT_EQ(std::string(e.what()), "export to " + (dir / "out").string() +
                                         " failed and changed nothing there: disk full");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  EXPECT_EQ(entries(dir.path()), 0);
}

TEST(ExportFolder, TheFilesAppearUnderTheNameOnlyWhenComplete) {
  TempDir dir;
  std::filesystem::create_directories(dir / "out");  // an empty folder the user made is fine
  write_export_folder(dir / "out", {}, [&](const std::filesystem::path& work) {
    EXPECT_NE(work, dir / "out");
    EXPECT_EQ(work.parent_path(), dir.path());  // beside it: the rename cannot cross devices
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "a.txt"));
    std::ofstream(work / "a.txt") << "a";
  });
  EXPECT_EQ(pairlab::testing::file_bytes(dir / "out" / "a.txt"), "a");
  EXPECT_EQ(entries(dir.path()), 1);
}

TEST(ExportFolder, AFolderWithFilesIsRefusedWhenTheFormatReplacesNothing) {
  TempDir dir;
  std::filesystem::create_directories(dir / "out");
  std::ofstream(dir / "out" / "a.txt") << "earlier";
  bool wrote = false;
  EXPECT_THROW(
      write_export_folder(dir / "out", {}, [&](const std::filesystem::path&) { wrote = true; }),
      StudyError);
  EXPECT_FALSE(wrote);
  EXPECT_EQ(pairlab::testing::file_bytes(dir / "out" / "a.txt"), "earlier");
  EXPECT_EQ(entries(dir.path()), 1);
}

TEST(ExportFolder, AnEarlierExportIsReplacedWholeAndAStrayFileIsNot) {
  TempDir dir;
  const auto write_a = [](const char* text) {
    return [text](const std::filesystem::path& work) { std::ofstream(work / "a.txt") << text; };
  };
  write_export_folder(dir / "out", txt_export(), write_a("first"));
  write_export_folder(dir / "out", txt_export(), write_a("second"));
  EXPECT_EQ(pairlab::testing::file_bytes(dir / "out" / "a.txt"), "second");
  EXPECT_EQ(entries(dir.path()), 1);  // the earlier export is gone, no work folder left

  std::ofstream(dir / "out" / "thesis.tex") << "mine";
  EXPECT_THROW(write_export_folder(dir / "out", txt_export(), write_a("third")), StudyError);
  EXPECT_EQ(pairlab::testing::file_bytes(dir / "out" / "thesis.tex"), "mine");
  EXPECT_EQ(pairlab::testing::file_bytes(dir / "out" / "a.txt"), "second");
}

TEST(ExportFolder, ACancelledExportComesBackAsItWasAndLeavesNothing) {
  TempDir dir;
  struct Stop {};
  EXPECT_THROW(write_export_folder(dir / "out", {},
                                   [](const std::filesystem::path& work) {
                                     std::ofstream(work / "a.txt") << "a";
                                     throw Stop{};
                                   }),
               Stop);
  EXPECT_EQ(entries(dir.path()), 0);
}

}  // namespace
}  // namespace pairlab
