#include "common/text.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace dampsel {
namespace {

std::string MessageOf(const std::string& path, int line_number, const std::string& line) {
  try {
    RequireTextLine(path, line_number, line);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// "1 settings", "1 import records" and "1 cross-checks" were printed.
TEST(Text, CountedTakesTheNumberOfItsCount) {
  EXPECT_EQ(Counted(1, "setting"), "1 setting");
  EXPECT_EQ(Counted(0, "setting"), "0 settings");
  EXPECT_EQ(Counted(562, "curve point"), "562 curve points");
  EXPECT_EQ(Counted(2, "branch", "branches"), "2 branches");
  EXPECT_EQ(Counted(1, "branch", "branches"), "1 branch");
}

TEST(Text, FirstNonTextBytePassesUtf8TabsAndCarriageReturns) {
  EXPECT_EQ(FirstNonTextByte(""), 0u);
  EXPECT_EQ(FirstNonTextByte("velocity_mps,force_N\t# a note\r"), 0u);
  EXPECT_EQ(FirstNonTextByte("\xEF\xBB\xBFÖhlins µ 0.5 m/s² → 1 kN 😀"), 0u);  // BOM, 2-, 3- and 4-byte forms
}

TEST(Text, FirstNonTextByteFindsControlBytesAndMalformedUtf8) {
  EXPECT_EQ(FirstNonTextByte(std::string("ab\0c", 4)), 3u);
  EXPECT_EQ(FirstNonTextByte("a\x7F"), 2u);
  EXPECT_EQ(FirstNonTextByte("x\x1B[0m"), 2u);
  EXPECT_EQ(FirstNonTextByte("0.2,\xB5m"), 5u);          // Latin-1 µ
  EXPECT_EQ(FirstNonTextByte("ok \xC3"), 4u);            // a sequence cut short
  EXPECT_EQ(FirstNonTextByte("\xC3\x28"), 1u);           // a lead byte without its continuation
  EXPECT_EQ(FirstNonTextByte("\xC0\xAF"), 1u);           // overlong '/'
  EXPECT_EQ(FirstNonTextByte("\xE0\x80\xAF"), 1u);       // overlong, three bytes
  EXPECT_EQ(FirstNonTextByte("\xED\xA0\x80"), 1u);       // a UTF-16 surrogate
  EXPECT_EQ(FirstNonTextByte("\xF4\x90\x80\x80"), 1u);   // beyond U+10FFFF
  EXPECT_EQ(FirstNonTextByte("é\xF5\x80\x80\x80"), 3u);  // no such lead byte
  EXPECT_EQ(FirstNonTextByte("\xE2\x82\xAC\x80"), 4u);   // € then a stray continuation byte
}

TEST(Text, RequireTextLineNamesTheFileLineAndByte) {
  EXPECT_EQ(MessageOf("f.csv", 3, "ok, fine"), "");
  EXPECT_EQ(MessageOf("f.csv", 3,
                      "0.2,\xB5"
                      "200"),
            "f.csv:3: byte 5 (0xB5) is not UTF-8: the file must be UTF-8 text (one saved as Latin-1 or "
            "Windows-1252 can be saved again as UTF-8)");
  EXPECT_EQ(MessageOf("f.csv", 7, std::string("1,2\0", 4)),
            "f.csv:7: byte 4 (0x00) is a control character: the file must be text");
}

TEST(Text, RequireTextLineNamesTheKindOfFileOnTheFirstLine) {
  EXPECT_EQ(MessageOf("book.xlsx", 1, std::string("PK\x03\x04\x14\x00\x06", 7)),
            "book.xlsx:1: not a text file: it is a ZIP archive, as an .xlsx or .ods workbook is; export the sheet as "
            "CSV");
  EXPECT_NE(MessageOf("old.xls", 1, "\xD0\xCF\x11\xE0\xA1\xB1\x1A\xE1").find("an .xls workbook"), std::string::npos);
  EXPECT_NE(MessageOf("c.sqlite", 1, std::string("SQLite format 3\0\x10\x00", 18)).find("an SQLite database"),
            std::string::npos);
  EXPECT_NE(MessageOf("d.csv.gz", 1, "\x1F\x8B\x08").find("a gzip archive; unpack it first"), std::string::npos);
  // The same bytes further down are only a byte that is not text.
  EXPECT_EQ(MessageOf("f.csv", 2, std::string("PK\x03\x04", 4)),
            "f.csv:2: byte 3 (0x03) is a control character: the file must be text");
}

TEST(Text, RequireTextCountsTheLines) {
  EXPECT_NO_THROW(RequireText("f", ""));
  EXPECT_NO_THROW(RequireText("f", "a\r\nb\n"));
  try {
    RequireText("f", "a\nb\n\nc\x01\n");
    ADD_FAILURE() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f:4: byte 2 (0x01)", 0), 0u) << e.what();
  }
}

// Stored notes and JSON have several lines: a line feed is text there, and
// the byte is counted over the whole value.
TEST(Text, TextOfSeveralLinesCountsItsBytesAcrossLines) {
  EXPECT_EQ(FirstNonTextByteOfLines(""), 0u);
  EXPECT_EQ(FirstNonTextByteOfLines("\n"), 0u);
  EXPECT_EQ(FirstNonTextByteOfLines("two\r\nlines\n"), 0u);
  EXPECT_EQ(FirstNonTextByteOfLines("ab\n\x01"), 4u);
  EXPECT_EQ(FirstNonTextByteOfLines("ab\nc\xC3"), 5u);   // a sequence cut at the end
  EXPECT_EQ(FirstNonTextByteOfLines("\xC3\n\xB6"), 1u);  // nor does one span a line feed
  EXPECT_EQ(FirstNonTextByte("ab\n"), 3u);               // where a single line has none
}

TEST(Text, ANameHasNoTabOrCarriageReturnEither) {
  EXPECT_EQ(FirstNonNameByte("Öhlins TTX25 c12/r12"), 0u);
  EXPECT_EQ(FirstNonNameByte("LS\t12"), 3u);
  EXPECT_EQ(FirstNonNameByte("12\r"), 3u);
  EXPECT_EQ(FirstNonNameByte("a\x01\tb"), 2u);  // the first of either
  EXPECT_EQ(FirstNonNameByte("\xFF\t"), 1u);
  EXPECT_NO_THROW(RequireName("damper make", "Öhlins"));
  try {
    RequireName("damper make", "Ac\x1B[31m");
    ADD_FAILURE() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "damper make: byte 3 (0x1B) is a control character; a name must be UTF-8 text without control "
                 "characters");
  }
}

// "   " was imported as a make, and "Acme " would be a second damper beside
// "Acme", told apart only by a space no table shows.
TEST(Text, ANameNeitherBeginsNorEndsWithASpace) {
  EXPECT_NO_THROW(RequireName("damper model", "TTX25 MkII"));
  EXPECT_NO_THROW(RequireName("damper valving", ""));  // an optional name not given
  for (const char* name : {" Acme", "Acme ", "   "}) {
    try {
      RequireName("damper make", name);
      ADD_FAILURE() << "'" << name << "' not refused";
    } catch (const std::invalid_argument& e) {
      const std::string quoted = "damper make: '" + std::string(name) + "' ";
      EXPECT_EQ(std::string(e.what()),
                quoted + (std::string(name) == "   " ? "is blank; give a name"
                                                     : "begins or ends with a space; remove it (a name that differs "
                                                       "only by its spaces looks the same in every table)"));
    }
  }
}

// Decimal digits only, up to 2^63 − 1: a leading zero is not octal.
TEST(Text, ParseDigitsTakesDecimalWholeNumbersThatFit) {
  EXPECT_EQ(ParseDigits("7"), 7);
  EXPECT_EQ(ParseDigits("010"), 10);
  EXPECT_EQ(ParseDigits("0"), 0);
  EXPECT_EQ(ParseDigits("9223372036854775807"), INT64_MAX);
  for (const char* bad : {"", "-1", "+1", " 1", "1 ", "1.5", "1e3", "0x10", "9223372036854775808", "abc"})
    EXPECT_FALSE(ParseDigits(bad)) << bad;
}

TEST(Text, QuoteCellCutsALongCellBetweenCharacters) {
  EXPECT_EQ(QuoteCell("short"), "'short'");
  // 59 ASCII bytes, then two-byte characters, so that byte 60 falls inside
  // one; the last 12 bytes start inside a three-byte one.
  const std::string cell = std::string(59, 'a') + "µµµµµµµµµµ" + std::string(10, 'b') + "€€€€a";
  const std::string q = QuoteCell(cell);
  EXPECT_EQ(FirstNonTextByte(q), 0u) << q;
  EXPECT_EQ(q, "'" + std::string(59, 'a') + "…€€€a' (102 bytes)");
}

TEST(Text, UnitSuffixReadsTheUnitInBracketsOrAfterTheLastUnderscore) {
  EXPECT_EQ(UnitSuffix("az_g"), "g");
  EXPECT_EQ(UnitSuffix("Force (kN)"), "kN");
  EXPECT_EQ(UnitSuffix("az [ g ]"), "g");
  EXPECT_EQ(UnitSuffix("load_cell (N)"), "N");
  EXPECT_EQ(UnitSuffix("t"), "");
  EXPECT_EQ(UnitSuffix("odd)"), "");  // no opening bracket: no unit, and no '_'
}

TEST(Text, DelimiterHintNamesTheSeparatorOfALineThatIsNotCommaSeparated) {
  EXPECT_EQ(DelimiterHint("velocity_mps,force_N"), "");
  EXPECT_EQ(DelimiterHint("velocity (m/s), force (N)"), "");
  EXPECT_EQ(DelimiterHint("velocity"), "");
  EXPECT_NE(DelimiterHint("velocity_mps;force_N").find("semicolons"), std::string::npos);
  // Decimal commas split each number at its comma, so the line has two
  // comma-separated fields; the semicolon inside one still gives it away.
  EXPECT_NE(DelimiterHint("0,05;200").find("semicolons (a spreadsheet export with decimal commas?)"),
            std::string::npos);
  EXPECT_NE(DelimiterHint("0.05\t200").find("tabs"), std::string::npos);
  EXPECT_NE(DelimiterHint("0.05 200").find("spaces"), std::string::npos);
  EXPECT_NE(DelimiterHint("velocity force")
                .find("; the fields look separated by spaces: save the file as "
                      "comma-separated values with '.' as the decimal point"),
            std::string::npos);
}

}  // namespace
}  // namespace dampsel
