#include "keyword/card_parser.hpp"

#include <cmath>

#include "keyword/fortran_number.hpp"

namespace keyword {
namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

SourceLocation at(const CardContext& context, int line, int column) {
  return {context.file ? *context.file : std::string(), line, column};
}

// Column of the first non-blank character of a field (its own column when blank).
int first_text_column(const FieldSlice& slice) {
  std::size_t i = 0;
  while (i < slice.text.size() && (slice.text[i] == ' ' || slice.text[i] == '\t')) ++i;
  return slice.column + static_cast<int>(i);
}

// Converts a parameter's value to the type a field needs.
bool parameter_to_field(const Parameter& parameter, bool negate, const FieldSchema& field, Value& value,
                        std::string& problem) {
  if (auto* text = std::get_if<std::string>(&parameter.value)) {
    if (field.type != FieldType::text) {
      problem = "character parameter '" + parameter.name + "' used in a numeric field";
      return false;
    }
    value = *text;
    return true;
  }
  double number = 0.0;
  if (auto* d = std::get_if<double>(&parameter.value)) number = *d;
  if (auto* i = std::get_if<std::int64_t>(&parameter.value)) number = static_cast<double>(*i);
  if (negate) number = -number;
  switch (field.type) {
    case FieldType::real: value = number; return true;
    case FieldType::integer:
      if (number != std::floor(number)) {
        problem = "parameter '" + parameter.name + "' is not an integer in an integer field";
        return false;
      }
      if (std::fabs(number) > 9.0e18) {
        problem = "parameter '" + parameter.name + "' is out of range for an integer field";
        return false;
      }
      value = static_cast<std::int64_t>(number);
      return true;
    case FieldType::text: value = format_real(number, 20); return true;
  }
  return false;
}

}  // namespace

bool is_free_format(std::string_view line) {
  int depth = 0;
  for (char c : line) {
    if (c == '(') ++depth;
    else if (c == ')') depth = depth > 0 ? depth - 1 : 0;
    else if (c == ',' && depth == 0) return true;
  }
  return false;
}

int field_width(int width, CardFormat format) {
  switch (format) {
    case CardFormat::standard: return width;
    case CardFormat::i10: return width < 10 ? 10 : width;
    case CardFormat::long_format: return width < 20 ? 20 : (width >= 70 ? 2 * width : width);
  }
  return width;
}

std::size_t card_length(const CardSchema& card, CardFormat format) {
  std::size_t length = 0;
  for (const auto& f : card.fields) length += static_cast<std::size_t>(field_width(f.width, format));
  return length < 80 ? 80 : length;
}

int split_card(std::string_view line, const CardSchema& card, CardFormat format, bool free_format,
               std::vector<FieldSlice>& out) {
  const std::size_t n = card.fields.size();
  out.assign(n, FieldSlice{});
  if (!free_format) {
    std::size_t column = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t width = static_cast<std::size_t>(field_width(card.fields[i].width, format));
      out[i].column = static_cast<int>(column) + 1;
      if (column < line.size()) out[i].text = line.substr(column, width);
      column += width;
    }
    return 0;
  }
  // Free format still ignores text past the card's fixed-format length.
  const std::size_t limit = card_length(card, format);
  if (line.size() > limit) line = line.substr(0, limit);
  std::size_t start = 0, field = 0;
  int depth = 0;
  for (std::size_t i = 0; i <= line.size() && field < n; ++i) {
    const char c = i < line.size() ? line[i] : ',';
    if (c == '(') ++depth;
    if (c == ')' && depth > 0) --depth;
    if (c == ',' && depth == 0) {
      out[field].text = line.substr(start, i - start);
      out[field].column = static_cast<int>(start) + 1;
      ++field;
      start = i + 1;
    }
  }
  // Entries after the last field: text that is not blanks and commas was meant to be read.
  if (field < n || start >= line.size()) return 0;
  const std::string_view rest = line.substr(start);
  return rest.find_first_not_of(" \t,") == std::string_view::npos ? 0 : static_cast<int>(start) + 1;
}

void split_card_checked(const Line& line, const CardSchema& card, CardFormat format, bool free_format, const CardContext& context,
                        std::vector<FieldSlice>& out) {
  if (const int extra = split_card(line.text, card, format, free_format, out); extra > 0)
    context.diagnostics->warning(at(context, line.number, extra), std::string(context.keyword), card.fields.back().name,
                                 "entries after the card's " + std::to_string(card.fields.size()) +
                                     " fields are not read (a field too many, or one card's values on the line of another?)",
                                 std::string(trim(line.text.substr(static_cast<std::size_t>(extra - 1)))));
}

bool read_field(const FieldSlice& slice, const FieldSchema& field, const CardContext& context, int line,
                Value& value, bool& is_reference) {
  is_reference = false;
  const std::string_view text = trim(slice.text);
  if (text.empty()) {
    value = std::monostate{};
    return true;
  }
  const bool negate = text.size() > 1 && text[0] == '-' && text[1] == '&';
  if (text[0] == '&' || negate) {
    is_reference = true;
    const std::string_view name = text.substr(negate ? 2 : 1);
    bool valid = !name.empty();
    for (char c : name) valid = valid && is_name_char(c);
    if (!valid) {
      context.diagnostics->error(at(context, line, first_text_column(slice)), std::string(context.keyword),
                                 field.name, "malformed parameter reference", std::string(text));
      return false;
    }
    const Parameter* parameter = context.parameters ? context.parameters->find(name, context.scope) : nullptr;
    if (!parameter) {
      context.diagnostics->error(at(context, line, first_text_column(slice)), std::string(context.keyword),
                                 field.name, "undefined parameter '" + std::string(name) + "'", std::string(text));
      return false;
    }
    std::string problem;
    if (!parameter_to_field(*parameter, negate, field, value, problem)) {
      context.diagnostics->error(at(context, line, first_text_column(slice)), std::string(context.keyword),
                                 field.name, problem, std::string(text));
      return false;
    }
    return true;
  }
  switch (field.type) {
    case FieldType::integer: {
      std::int64_t v = 0;
      if (!parse_integer(text, v)) {
        context.diagnostics->error(at(context, line, first_text_column(slice)), std::string(context.keyword),
                                   field.name, "not an integer", std::string(text));
        return false;
      }
      value = v;
      return true;
    }
    case FieldType::real: {
      double v = 0;
      if (!parse_real(text, v)) {
        context.diagnostics->error(at(context, line, first_text_column(slice)), std::string(context.keyword),
                                   field.name, "not a number", std::string(text));
        return false;
      }
      value = v;
      return true;
    }
    case FieldType::text: value = std::string(text); return true;
  }
  return false;
}

bool read_card(const Line& line, const CardSchema& card, CardFormat format, const CardContext& context,
               CardRecord& record) {
  // A card that is one text field (a title, a heading) is never free format: commas are text.
  const bool free_format =
      card.fields.size() > 1 && is_free_format(line.text.substr(0, card_length(card, format)));
  thread_local std::vector<FieldSlice> slices;
  split_card_checked(line, card, format, free_format, context, slices);
  bool ok = true;
  for (std::size_t i = 0; i < card.fields.size(); ++i) {
    Value value;
    bool is_reference = false;
    if (!read_field(slices[i], card.fields[i], context, line.number, value, is_reference)) {
      ok = false;
      continue;
    }
    record.set(static_cast<int>(i), std::move(value));
    if (is_reference) record.add_reference(static_cast<int>(i), std::string(trim(slices[i].text)));
  }
  return ok;
}

bool check_references(const Line& line, const CardContext& context) {
  const std::string_view s = line.text;
  bool uses = false;
  auto separator = [&](std::size_t p) { return s[p] == ' ' || s[p] == ',' || s[p] == '\t'; };
  for (std::size_t p = s.find('&'); p != std::string_view::npos; p = s.find('&', p + 1)) {
    const bool at_start = p == 0 || separator(p - 1) ||
                          (s[p - 1] == '-' && (p == 1 || separator(p - 2)));
    if (!at_start || p + 1 >= s.size() || !is_name_char(s[p + 1])) continue;
    std::size_t end = p + 1;
    while (end < s.size() && is_name_char(s[end])) ++end;
    const std::string_view name = s.substr(p + 1, end - p - 1);
    uses = true;
    if (!context.parameters || !context.parameters->find(name, context.scope))
      context.diagnostics->error(at(context, line.number, static_cast<int>(p) + 1), std::string(context.keyword), "",
                                 "undefined parameter '" + std::string(name) + "'", std::string(s.substr(p, end - p)));
  }
  return uses;
}

}  // namespace keyword
