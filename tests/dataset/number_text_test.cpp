// The one number rule (dataset/number_text.h) against the values a hostile tester typed.
#include "dataset/number_text.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace pairlab {
namespace {

// The bad-value table of issue 27: each is refused as a whole number and as a real number.
const std::vector<std::string> kRefusedEverywhere = {"010",   "0x10", "nan", "inf",  "",
                                                     "5abc",  "+5",   " 5",  "5 ",   "-",
                                                     "1e30x", "0X1A", "NaN", "-inf", "infinity"};

TEST(NumberText, TheBadValueTableIsRefusedWithAReason) {
  for (const auto& text : kRefusedEverywhere) {
    std::string why;
    EXPECT_FALSE(read_whole_number(text, &why)) << text;
    EXPECT_FALSE(why.empty()) << text;
    why.clear();
    EXPECT_FALSE(read_real_number(text, &why)) << text;
    EXPECT_FALSE(why.empty()) << text;
  }
}

TEST(NumberText, ALeadingZeroIsRefusedNotReadAsOctal) {
  std::string why;
  EXPECT_FALSE(read_whole_number("010", &why));
  EXPECT_NE(why.find("leading zero"), std::string::npos) << why;
  EXPECT_FALSE(read_real_number("007.5", &why));
  EXPECT_EQ(read_whole_number("0"), 0);
  EXPECT_EQ(read_real_number("0.5"), 0.5);
  EXPECT_EQ(read_real_number("-0.25"), -0.25);
}

TEST(NumberText, HexadecimalIsNamedAsSuch) {
  std::string why;
  EXPECT_FALSE(read_whole_number("0x10", &why));
  EXPECT_NE(why.find("hexadecimal"), std::string::npos) << why;
  EXPECT_FALSE(read_real_number("0x1p4", &why));
  EXPECT_NE(why.find("hexadecimal"), std::string::npos) << why;
}

TEST(NumberText, ScientificNotationIsARealButNotAWholeNumber) {
  EXPECT_FALSE(read_whole_number("1e30"));
  EXPECT_FALSE(read_whole_number("5.0"));
  EXPECT_EQ(read_real_number("1e30"), 1e30);
  EXPECT_EQ(read_real_number("2.5E-3"), 2.5e-3);
  EXPECT_EQ(read_real_number(".5"), 0.5);
  EXPECT_EQ(read_real_number("5."), 5.0);
  std::string why;
  EXPECT_FALSE(read_real_number("1e400", &why));
  EXPECT_NE(why.find("too large"), std::string::npos) << why;
  EXPECT_FALSE(read_real_number("1e", &why));
  EXPECT_FALSE(read_real_number(".", &why));
}

TEST(NumberText, WholeNumbersOutsideTheirTypeSayWhichWay) {
  std::string why;
  EXPECT_EQ(read_whole_number("-9223372036854775808"), INT64_MIN);
  EXPECT_FALSE(read_whole_number("9223372036854775808", &why));
  EXPECT_EQ(why, "is too large");
  EXPECT_FALSE(read_whole_number("-9223372036854775809", &why));
  EXPECT_EQ(why, "is too small");
  EXPECT_EQ(read_unsigned_number("18446744073709551615"), UINT64_MAX);
  EXPECT_FALSE(read_unsigned_number("18446744073709551616", &why));
  EXPECT_FALSE(read_unsigned_number("-1", &why));
  EXPECT_EQ(why, "is negative");
}

TEST(NumberText, ARefusedValueIsShownWithoutControlCharacters) {
  EXPECT_EQ(shown_number_text("5\x1b[2J"), "'5\\x1b[2J'");
  EXPECT_EQ(shown_number_text(std::string("a\0b", 3)), "'a\\x00b'");
  EXPECT_EQ(shown_number_text(std::string(50, '9')), "'" + std::string(40, '9') + "...'");
}

}  // namespace
}  // namespace pairlab
