// A password never gets in through a study location, however it is spelt, and no message
// repeats it: the rule is libpq's own reading of the location (PQconninfoParse), so the
// userinfo, a percent-encoded keyword, `sslpassword` and the keyword form are all refused
// before any connection is tried. No server needed: nothing reaches one.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/study.h"
#include "dataset/study_location.h"
#include "tests/cli/run_pairlab.h"

namespace pairlab {
namespace {

using testing::run_pairlab;

constexpr const char* kSecret = "SeCrEt1x";

const std::vector<std::string>& spellings() {
  static const std::vector<std::string> all = {
      std::string("postgresql://ann1:") + kSecret + "@127.0.0.1/lab",
      std::string("postgresql://ann1@127.0.0.1/lab?password=") + kSecret,
      std::string("postgresql://ann1@127.0.0.1/lab?pass%77ord=") + kSecret,
      std::string("postgresql://ann1@127.0.0.1/lab?%70assword=") + kSecret,
      std::string("postgresql://ann1@127.0.0.1/lab?%70%61%73%73%77%6f%72%64=") + kSecret,
      std::string("postgres://ann1@127.0.0.1/lab?connect_timeout=3&password=") + kSecret,
      std::string("postgresql://127.0.0.1/lab?sslpassword=") + kSecret,
      std::string("POSTGRESQL://ann1@127.0.0.1/lab?pass%77ord=") + kSecret,
      std::string("host=127.0.0.1 dbname=lab password=") + kSecret,
      std::string("host=127.0.0.1 dbname=lab password = ") + kSecret,
  };
  return all;
}

TEST(StudyLocationRule, APasswordIsRefusedHoweverItIsSpeltAndNeverRepeated) {
  testing::ScratchDir dir("pairlab-location");
  const std::filesystem::path here = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  for (const auto& location : spellings()) {
    for (const std::string command : {"info", "init", "participants list", "check"}) {
      const auto run = run_pairlab(command + " '" + location + "'");
      EXPECT_EQ(run.exit_code, 1) << command << " " << location << ": " << run.output;
      EXPECT_EQ(run.output.find(kSecret), std::string::npos)
          << command << " repeated the password: " << run.output;
      EXPECT_NE(run.output.find("carries a password"), std::string::npos)
          << command << " " << location << ": " << run.output;
      EXPECT_EQ(testing::lines(run.output), 1) << run.output;
    }
    const auto annotate =
        run_pairlab("annotate set '" + location + "' 1 --annotator ana --contact 3");
    EXPECT_EQ(annotate.exit_code, 1) << annotate.output;
    EXPECT_EQ(annotate.output.find(kSecret), std::string::npos) << annotate.output;
  }
  // Nothing was made under any of those names.
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  std::filesystem::current_path(here);
}

TEST(StudyLocationRule, APrintedLocationNeverCarriesTheSecret) {
  for (const auto& location : spellings()) {
    EXPECT_THROW(StudyLocation::parse(location), StudyError) << location;
    const std::string shown = printable_location(location);
    EXPECT_EQ(shown.find(kSecret), std::string::npos) << shown;
    EXPECT_NE(shown.find("127.0.0.1"), std::string::npos) << shown;
  }
  // What holds no secret is shown as given.
  const std::string plain = "postgresql://ann1@lab-server/pairlab?options=-csearch_path%3Ds2";
  EXPECT_EQ(printable_location(plain), plain);
  EXPECT_EQ(printable_location("lab/a=b.pairlab"), "lab/a=b.pairlab");
  // libpq cannot read it, so nothing of it is shown (it may hold anything).
  EXPECT_EQ(
      printable_location(std::string("postgresql://h/x?pass%zzword=") + kSecret).find(kSecret),
      std::string::npos);
}

}  // namespace
}  // namespace pairlab
