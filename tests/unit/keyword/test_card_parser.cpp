// Cutting card lines into fields (fixed columns, I10, long, free format) and reading them into
// values with diagnostics that name the exact column and field.

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "keyword/card_parser.hpp"
#include "keyword/fortran_number.hpp"
#include "keyword/schema.hpp"

namespace {

using namespace keyword;

// `text` right-aligned in `width` columns.
std::string padl(const std::string& text, int width) {
  return std::string(static_cast<std::size_t>(width > static_cast<int>(text.size()) ? width - static_cast<int>(text.size()) : 0), ' ') + text;
}

std::vector<FieldSlice> split(std::string_view line, const CardSchema& card, CardFormat format = CardFormat::standard) {
  std::vector<FieldSlice> out;
  split_card(line, card, format, is_free_format(line), out);
  return out;
}

const CardSchema& eight_by_ten() {
  static const CardSchema c = card("a:i b:i c:i d:i e:i f:i g:i h:i");
  return c;
}

TEST(FieldWidth, StandardI10AndLong) {
  EXPECT_EQ(field_width(8, CardFormat::standard), 8);
  EXPECT_EQ(field_width(16, CardFormat::standard), 16);
  EXPECT_EQ(field_width(8, CardFormat::i10), 10);
  EXPECT_EQ(field_width(10, CardFormat::i10), 10);
  EXPECT_EQ(field_width(16, CardFormat::i10), 16);  // I10 widens only fields narrower than 10
  EXPECT_EQ(field_width(8, CardFormat::long_format), 20);
  EXPECT_EQ(field_width(10, CardFormat::long_format), 20);
  EXPECT_EQ(field_width(16, CardFormat::long_format), 20);
  EXPECT_EQ(field_width(20, CardFormat::long_format), 20);
  EXPECT_EQ(field_width(80, CardFormat::long_format), 160);  // A80 strings double in long format
}

TEST(SplitCard, FixedColumnsEightByTen) {
  const std::string line = padl("1", 10) + padl("22", 10) + padl("333", 10) + "4444      " + padl("5", 10);
  const auto f = split(line, eight_by_ten());
  ASSERT_EQ(f.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f[static_cast<std::size_t>(i)].column, 1 + 10 * i);
  EXPECT_EQ(f[0].text, "         1");
  EXPECT_EQ(f[1].text, "        22");
  EXPECT_EQ(f[2].text, "       333");
  EXPECT_EQ(f[3].text, "4444      ");  // left-aligned numbers are fine in fixed columns
  EXPECT_EQ(f[4].text, "         5");
  EXPECT_TRUE(f[5].text.empty());
  EXPECT_TRUE(f[7].text.empty());
}

TEST(SplitCard, MixedWidthsOfNodeCard) {
  const CardSchema node = card("nid:i8 x:r16 y:r16 z:r16 tc:i8 rc:i8");
  const std::string line = padl("7", 8) + padl("1.5", 16) + padl("2.5", 16) + padl("3.5", 16) + padl("1", 8) + padl("2", 8);
  const auto f = split(line, node);
  ASSERT_EQ(f.size(), 6u);
  const int columns[] = {1, 9, 25, 41, 57, 65};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(f[i].column, columns[i]);
  EXPECT_EQ(trim(f[3].text), "3.5");
  EXPECT_EQ(trim(f[5].text), "2");
}

TEST(SplitCard, I10WidensNarrowFields) {
  const CardSchema node = card("nid:i8 x:r16 y:r16 z:r16 tc:i8 rc:i8");
  const std::string line = padl("1234567890", 10) + padl("1.", 16) + padl("2.", 16) + padl("3.", 16) + padl("4", 10) + padl("5", 10);
  const auto f = split(line, node, CardFormat::i10);
  EXPECT_EQ(f[0].text, "1234567890");
  EXPECT_EQ(f[1].column, 11);
  EXPECT_EQ(f[4].column, 59);
  EXPECT_EQ(trim(f[4].text), "4");
  EXPECT_EQ(trim(f[5].text), "5");
}

TEST(SplitCard, LongFormatMakesEveryFieldTwenty) {
  const CardSchema node = card("nid:i8 x:r16 y:r16 z:r16 tc:i8 rc:i8");
  const std::string line = padl("123456789012345", 20) + padl("1.2345678901234567", 20) + padl("-2.", 20) +
                           padl("3.", 20) + padl("1", 20) + padl("7", 20);
  const auto f = split(line, node, CardFormat::long_format);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(f[i].column, 1 + 20 * static_cast<int>(i));
  EXPECT_EQ(trim(f[0].text), "123456789012345");
  EXPECT_EQ(trim(f[1].text), "1.2345678901234567");
  EXPECT_EQ(trim(f[5].text), "7");
}

TEST(SplitCard, FreeFormatWithEmptyEntries) {
  const auto f = split("1,,3, 4 ,", eight_by_ten());
  ASSERT_EQ(f.size(), 8u);
  EXPECT_EQ(f[0].text, "1");
  EXPECT_EQ(f[0].column, 1);
  EXPECT_TRUE(f[1].text.empty());  // ",," is a blank field: the default
  EXPECT_EQ(f[1].column, 3);
  EXPECT_EQ(f[2].text, "3");
  EXPECT_EQ(f[2].column, 4);
  EXPECT_EQ(f[3].text, " 4 ");
  EXPECT_TRUE(f[4].text.empty());
  EXPECT_TRUE(f[7].text.empty());
}

TEST(SplitCard, CommasInsideParenthesesAreNotSeparators) {
  EXPECT_FALSE(is_free_format("R x       min(1,2)"));
  EXPECT_FALSE(is_free_format("      f(a,(b,c))"));
  EXPECT_TRUE(is_free_format("min(1,2),3"));
  EXPECT_TRUE(is_free_format("1,2"));
  EXPECT_FALSE(is_free_format("         1         2"));
  const CardSchema two = card("name:a10 expr:a70");
  const auto f = split("x         max(1,2,3)", two);
  EXPECT_EQ(f[0].text, "x         ");
  EXPECT_EQ(f[1].text, "max(1,2,3)");
}

TEST(SplitCard, TextPastTheCardIsIgnored) {
  const CardSchema two = card("a:i b:i");
  const std::string fixed = padl("1", 10) + padl("2", 10) + "   garbage beyond the card";
  const auto f = split(fixed, two);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(trim(f[1].text), "2");

  // Free format is cut at column 80 too (the card's fixed length when that is shorter).
  std::string line = "1,2";
  line.resize(80, ' ');
  line += ",99";
  const auto g = split(line, eight_by_ten());
  EXPECT_EQ(trim(g[1].text), "2");
  EXPECT_TRUE(trim(g[2].text).empty());
}

TEST(SplitCard, ShortLinesGiveBlankFields) {
  const auto f = split("         1", eight_by_ten());
  ASSERT_EQ(f.size(), 8u);
  EXPECT_EQ(trim(f[0].text), "1");
  for (std::size_t i = 1; i < 8; ++i) {
    EXPECT_TRUE(f[i].text.empty());
    EXPECT_EQ(f[i].column, 1 + 10 * static_cast<int>(i));
  }
  const auto g = split("     12", eight_by_ten());  // shorter than its own first field
  EXPECT_EQ(g[0].text, "     12");
}

// --- read_card ------------------------------------------------------------------------------

struct Reading {
  std::string file = "/tmp/deck.k";
  ParameterTable parameters;
  Diagnostics diagnostics;
  CardContext context;
  Reading() {
    parameters.add_file_instance(-1);
    context.file = &file;
    context.keyword = "*TEST_CARD";
    context.parameters = &parameters;
    context.diagnostics = &diagnostics;
  }
  void define(const std::string& name, std::variant<double, std::int64_t, std::string> value) {
    Parameter p;
    p.name = name;
    p.type = std::holds_alternative<double>(value)         ? ParameterType::real
             : std::holds_alternative<std::int64_t>(value) ? ParameterType::integer
                                                           : ParameterType::text;
    p.value = std::move(value);
    parameters.define(p);
    context.scope = parameters.scope(0);
  }
  CardRecord read(const CardSchema& schema, std::string_view text, int number = 12, bool* ok = nullptr) {
    CardRecord record(&schema, std::vector<Value>(schema.fields.size()), number);
    const bool result = read_card(Line{text, number, LineKind::card}, schema, CardFormat::standard, context, record);
    if (ok) *ok = result;
    return record;
  }
};

const CardSchema& mixed_card() {
  static const CardSchema c = card("id:i scale:r=1.5 count:i=3 name:a");
  return c;
}

TEST(ReadCard, ValuesDefaultsAndBlanks) {
  Reading r;
  bool ok = false;
  const CardRecord c = r.read(mixed_card(), padl("5", 10) + padl("7.85-9", 10), 12, &ok);
  EXPECT_TRUE(ok);
  EXPECT_FALSE(r.diagnostics.has_errors());
  EXPECT_EQ(c.integer("id"), 5);
  EXPECT_EQ(c.real("scale"), 7.85e-9);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(c.values()[2]));  // blank stays blank...
  EXPECT_FALSE(c.has("count"));
  EXPECT_EQ(c.integer("count"), 3);  // ...and reads as its default
  EXPECT_EQ(c.text("name"), "");
  EXPECT_EQ(c.line(), 12);
}

TEST(ReadCard, FreeFormatCard) {
  Reading r;
  const CardRecord c = r.read(mixed_card(), "5,,4,steel");
  EXPECT_FALSE(r.diagnostics.has_errors());
  EXPECT_EQ(c.integer("id"), 5);
  EXPECT_FALSE(c.has("scale"));
  EXPECT_EQ(c.real("scale"), 1.5);
  EXPECT_EQ(c.integer("count"), 4);
  EXPECT_EQ(c.text("name"), "steel");
}

// A free-format card with more entries than the card has fields: the extra ones were dropped
// without a word; now a warning at the column they start, the card's fields read as before.
// Trailing commas (empty entries) are not values and say nothing.
TEST(ReadCard, FreeFormatEntriesBeyondTheFieldsWarn) {
  Reading r;
  const CardRecord c = r.read(mixed_card(), "5,1.0,4,steel,7,8", 9);
  EXPECT_FALSE(r.diagnostics.has_errors());
  ASSERT_EQ(r.diagnostics.n_warnings(), 1u);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.where.line, 9);
  EXPECT_EQ(d.where.column, 15);  // the '7'
  EXPECT_EQ(d.text, "7,8");
  EXPECT_NE(d.message.find("entries after the card's 4 fields are not read"), std::string::npos) << d.message;
  EXPECT_EQ(c.text("name"), "steel");
  Reading trailing;
  trailing.read(mixed_card(), "5,1.0,4,steel,, ,");
  EXPECT_EQ(trailing.diagnostics.all().size(), 0u);
}

TEST(ReadCard, SingleTextFieldIsNeverFreeFormat) {
  Reading r;
  const CardSchema title = card("title:a80");
  const CardRecord c = r.read(title, "Crash box, rev. 3 (final, really)");
  EXPECT_EQ(c.text("title"), "Crash box, rev. 3 (final, really)");
}

TEST(ReadCard, BadRealReportsColumnAndField) {
  Reading r;
  bool ok = true;
  const CardRecord c = r.read(mixed_card(), padl("1", 10) + "       abc", 12, &ok);
  EXPECT_FALSE(ok);
  ASSERT_EQ(r.diagnostics.n_errors(), 1u);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.severity, Severity::error);
  EXPECT_EQ(d.where.file, "/tmp/deck.k");
  EXPECT_EQ(d.where.line, 12);
  EXPECT_EQ(d.where.column, 18);  // field "scale" starts at column 11; its text after 7 blanks
  EXPECT_EQ(d.keyword, "*TEST_CARD");
  EXPECT_EQ(d.field, "scale");
  EXPECT_EQ(d.message, "not a number");
  EXPECT_EQ(d.text, "abc");
  EXPECT_EQ(c.integer("id"), 1);  // the good field is still read
  EXPECT_TRUE(std::holds_alternative<std::monostate>(c.values()[1]));
}

TEST(ReadCard, EveryBadFieldIsReported) {
  Reading r;
  bool ok = true;
  r.read(mixed_card(), "1.5       " + padl("1.0", 10) + "  2x", 40, &ok);
  EXPECT_FALSE(ok);
  ASSERT_EQ(r.diagnostics.n_errors(), 2u);
  EXPECT_EQ(r.diagnostics.all()[0].field, "id");
  EXPECT_EQ(r.diagnostics.all()[0].message, "not an integer");
  EXPECT_EQ(r.diagnostics.all()[0].where.column, 1);
  EXPECT_EQ(r.diagnostics.all()[0].text, "1.5");
  EXPECT_EQ(r.diagnostics.all()[1].field, "count");
  EXPECT_EQ(r.diagnostics.all()[1].where.column, 23);
  EXPECT_EQ(r.diagnostics.all()[1].where.line, 40);
}

TEST(ReadCard, ErrorColumnInFreeFormat) {
  Reading r;
  r.read(mixed_card(), "1, 2.0,  q");
  ASSERT_EQ(r.diagnostics.n_errors(), 1u);
  EXPECT_EQ(r.diagnostics.all()[0].field, "count");
  EXPECT_EQ(r.diagnostics.all()[0].where.column, 10);  // the 'q' after ",  "
}

TEST(ReadCard, ParameterReferences) {
  Reading r;
  r.define("Scale", 2.5);
  r.define("n", std::int64_t{4});
  r.define("mat", std::string("steel"));
  const CardRecord c = r.read(mixed_card(), padl("7", 10) + "   -&SCALE" + padl("&n", 10) + "&mat");
  EXPECT_FALSE(r.diagnostics.has_errors());
  EXPECT_EQ(c.real("scale"), -2.5);  // -&name flips the sign; names match regardless of case
  EXPECT_EQ(c.integer("count"), 4);
  EXPECT_EQ(c.text("name"), "steel");
  ASSERT_EQ(c.references().size(), 3u);
  EXPECT_EQ(c.references()[0], (std::pair<int, std::string>{1, "-&SCALE"}));
  EXPECT_EQ(c.references()[1], (std::pair<int, std::string>{2, "&n"}));
}

TEST(ReadCard, UndefinedParameterIsAnError) {
  Reading r;
  r.read(mixed_card(), padl("1", 10) + "    &thick");
  ASSERT_EQ(r.diagnostics.n_errors(), 1u);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.where.column, 15);
  EXPECT_EQ(d.field, "scale");
  EXPECT_EQ(d.message, "undefined parameter 'thick'");
  EXPECT_EQ(d.text, "&thick");
}

TEST(ReadCard, NonIntegralParameterInIntegerField) {
  Reading r;
  r.define("half", 0.5);
  r.read(mixed_card(), padl("&half", 10));
  ASSERT_EQ(r.diagnostics.n_errors(), 1u);
  EXPECT_EQ(r.diagnostics.all()[0].field, "id");
  EXPECT_EQ(r.diagnostics.all()[0].message, "parameter 'half' is not an integer in an integer field");
}

TEST(ReadCard, CharacterParameterInNumericField) {
  Reading r;
  r.define("mat", std::string("steel"));
  r.read(mixed_card(), padl("&mat", 10));
  ASSERT_EQ(r.diagnostics.n_errors(), 1u);
  EXPECT_EQ(r.diagnostics.all()[0].message, "character parameter 'mat' used in a numeric field");
}

TEST(Diagnostics, RenderingAndLimit) {
  Diagnostics d(2);
  d.error({"a.k", 3, 7}, "*NODE", "x", "not a number", "abc");
  d.warning({"a.k", 4, 1}, "*NODE", "", "just saying");
  EXPECT_FALSE(d.limit_reached());
  d.error({"a.k", 5, 1}, "*NODE", "y", "not a number");
  d.error({"a.k", 6, 1}, "*NODE", "z", "not a number");
  EXPECT_TRUE(d.limit_reached());
  EXPECT_EQ(d.n_errors(), 3u);  // counted beyond the limit...
  EXPECT_EQ(d.n_warnings(), 1u);
  EXPECT_EQ(d.all().size(), 3u);  // ...but only the first 2 errors (and the warning) are stored
  const std::string text = to_string(d.all()[0]);
  EXPECT_NE(text.find("a.k:3:7"), std::string::npos) << text;
  EXPECT_NE(text.find("*NODE"), std::string::npos) << text;
  EXPECT_NE(text.find("not a number"), std::string::npos) << text;
}

}  // namespace
