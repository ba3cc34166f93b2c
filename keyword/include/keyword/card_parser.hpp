#pragma once
// Reading one card line into field values: fixed columns or free (comma) format, blank fields,
// format widths, Fortran numbers and parameter references. Shared by the reader's generic path and
// its fast mesh path so that both apply exactly the same rules.

#include <string>
#include <string_view>
#include <vector>

#include "keyword/deck.hpp"
#include "keyword/diagnostics.hpp"
#include "keyword/schema.hpp"

namespace keyword {

/// True when `line` is a free-format card: it holds a comma outside parentheses.
bool is_free_format(std::string_view line);

/// The columns of `card` in `format` that are read: the fields' widths, at least 80. Text past them
/// is ignored (a comma there does not make the card free format).
std::size_t card_length(const CardSchema& card, CardFormat format);

/// The text of one field and the 1-based column where it starts.
struct FieldSlice {
  std::string_view text;
  int column = 1;
};

/// Cuts `line` into the fields of `card`. Fixed format: consecutive columns of the widths `format`
/// gives; text past the last field is ignored. Free format: comma-separated entries in field order.
/// Missing trailing fields come out empty. `out` is resized to the card's field count. Returns the
/// 1-based column where free-format entries beyond the card's fields begin (they are not read),
/// 0 when there are none.
int split_card(std::string_view line, const CardSchema& card, CardFormat format, bool free_format,
               std::vector<FieldSlice>& out);

/// Where a card is being read: names used in diagnostics and the parameters it can see.
struct CardContext {
  const std::string* file = nullptr;
  std::string_view keyword;  ///< with '*'
  const ParameterTable* parameters = nullptr;
  ParameterScope scope;
  Diagnostics* diagnostics = nullptr;
};

/// split_card, with a warning through `context` (at the column they begin) when free-format
/// entries beyond the card's fields are left unread.
void split_card_checked(const Line& line, const CardSchema& card, CardFormat format, bool free_format, const CardContext& context,
                        std::vector<FieldSlice>& out);

/// Converts one field's text to a value of `field`'s type: blank gives std::monostate; a parameter
/// reference gives its value. Reports a diagnostic and returns false on bad input. Sets
/// `is_reference` when the text was a parameter reference.
bool read_field(const FieldSlice& slice, const FieldSchema& field, const CardContext& context,
                int line, Value& value, bool& is_reference);

/// Reads a whole card line. Returns false (after reporting) when any field was bad; the record then
/// holds blanks in the bad fields.
bool read_card(const Line& line, const CardSchema& card, CardFormat format, const CardContext& context,
               CardRecord& record);

/// Scans a line of an unknown keyword for parameter references at field starts and reports those
/// that no definition matches. Returns true when the line uses any parameter.
bool check_references(const Line& line, const CardContext& context);

}  // namespace keyword
