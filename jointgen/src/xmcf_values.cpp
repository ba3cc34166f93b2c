#include "xmcf_values.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <regex>

namespace jointgen::xmcf {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// Digits from `s[i]` on; advances i.
std::size_t digits(std::string_view s, std::size_t& i) {
  const std::size_t start = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  return i - start;
}

// xs:float's lexical space: (+|-)?(d+(.d*)?|.d+)([Ee](+|-)?d+)? | (+|-)?INF | NaN.
bool float_lexical(std::string_view s) {
  std::size_t i = 0;
  if (s == "NaN") return true;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (s.substr(i) == "INF") return true;
  std::size_t mantissa = digits(s, i);
  if (i < s.size() && s[i] == '.') ++i, mantissa += digits(s, i);
  if (mantissa == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits(s, i) == 0) return false;
  }
  return i == s.size();
}

bool integer_lexical(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  return digits(s, i) > 0 && i == s.size();
}

int days_in_month(long long year, int month) {
  static constexpr int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return month == 2 && leap ? 29 : days[month - 1];
}

// A time zone "Z" or "+hh:mm"/"-hh:mm" with |offset| <= 14:00 (matched groups hh, mm).
bool zone_ok(const std::string& hh, const std::string& mm) {
  if (hh.empty()) return true;
  const int h = std::stoi(hh), m = std::stoi(mm);
  return m <= 59 && (h < 14 || (h == 14 && m == 0));
}

bool date_ok(std::string_view s) {
  static const std::regex form(R"(-?(\d{4,})-(\d\d)-(\d\d)(?:Z|[+-](\d\d):(\d\d))?)");
  std::match_results<std::string_view::const_iterator> m;
  if (!std::regex_match(s.begin(), s.end(), m, form)) return false;
  const std::string year = m[1].str();
  if (year.size() > 4 && year[0] == '0') return false;  // no leading zeros beyond four digits
  const int month = std::stoi(m[2].str()), day = std::stoi(m[3].str());
  const long long y = year.size() > 12 ? 2000 : std::stoll(year);  // only its leap year matters
  return month >= 1 && month <= 12 && day >= 1 && day <= days_in_month(y, month) && zone_ok(m[4].str(), m[5].str());
}

bool time_ok(std::string_view s) {
  static const std::regex form(R"((\d\d):(\d\d):(\d\d)(\.\d+)?(?:Z|[+-](\d\d):(\d\d))?)");
  std::match_results<std::string_view::const_iterator> m;
  if (!std::regex_match(s.begin(), s.end(), m, form)) return false;
  const int h = std::stoi(m[1].str()), min = std::stoi(m[2].str()), sec = std::stoi(m[3].str());
  const std::string fraction = m[4].str();
  const bool midnight = h == 24 && min == 0 && sec == 0 && fraction.find_first_not_of(".0") == std::string::npos;
  return (h <= 23 || midnight) && min <= 59 && sec <= 59 && zone_ok(m[5].str(), m[6].str());
}

std::string join(const std::vector<std::string_view>& choices) {
  std::string out;
  for (std::size_t k = 0; k < choices.size(); ++k)
    out += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + std::string(choices[k]);
  return out;
}

// The float check with its range: `ok` says whether a parsed value is in range.
template <class InRange>
bool number_in(std::string_view text, InRange ok) {
  const std::optional<double> v = parse_float(text);
  return v && !std::isnan(*v) && ok(*v);
}

}  // namespace

std::string_view collapse(std::string_view text) {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

std::optional<double> parse_float(std::string_view text) {
  std::string_view s = collapse(text);
  if (!float_lexical(s)) return std::nullopt;
  if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
  const bool negative = s.front() == '-';
  if (s.front() == '+' || s.front() == '-') s.remove_prefix(1);
  if (s == "INF") return negative ? -HUGE_VAL : HUGE_VAL;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) {  // beyond double: infinite, or zero for a large negative exponent
    const std::size_t e = s.find_first_of("eE");
    v = e != std::string_view::npos && e + 1 < s.size() && s[e + 1] == '-' ? 0.0 : HUGE_VAL;
  } else if (ec != std::errc() || end != s.data() + s.size())
    return std::nullopt;
  return negative ? -v : v;
}

std::optional<bool> parse_boolean(std::string_view text) {
  const std::string_view s = collapse(text);
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  return std::nullopt;
}

std::optional<std::array<double, 3>> parse_point(std::string_view text) {
  std::array<double, 3> p{};
  std::size_t count = 0, i = 0;
  while (true) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (i == text.size()) break;
    std::size_t j = i;
    while (j < text.size() && !is_space(text[j])) ++j;
    const std::optional<double> v = parse_float(text.substr(i, j - i));
    if (!v || count == 3) return std::nullopt;
    p[count++] = *v;
    i = j;
  }
  if (count != 3) return std::nullopt;
  return p;
}

std::optional<std::string> canonical_integer(std::string_view text) {
  std::string_view s = collapse(text);
  if (!integer_lexical(s)) return std::nullopt;
  const bool negative = s.front() == '-';
  if (s.front() == '+' || s.front() == '-') s.remove_prefix(1);
  while (s.size() > 1 && s.front() == '0') s.remove_prefix(1);
  std::string out(negative && s != "0" ? "-" : "");
  return out.append(s);
}

std::optional<long long> parse_integer(std::string_view text) {
  const std::optional<std::string> s = canonical_integer(text);
  if (!s) return std::nullopt;
  long long v = 0;
  const auto [end, ec] = std::from_chars(s->data(), s->data() + s->size(), v);
  if (ec != std::errc() || end != s->data() + s->size()) return std::nullopt;
  return v;
}

std::string check_value(Value type, std::string_view text, const std::vector<std::string_view>& choices) {
  const std::string_view s = collapse(text);
  switch (type) {
    case Value::string:
      return "";
    case Value::non_empty:
      return text.empty() ? "must not be empty" : "";
    case Value::integer:
      return integer_lexical(s) ? "" : "must be an integer";
    case Value::int32: {
      const std::optional<long long> v = parse_integer(s);
      return v && *v >= std::numeric_limits<int>::min() && *v <= std::numeric_limits<int>::max()
                 ? ""
                 : "must be a 32-bit integer";
    }
    case Value::positive_integer: {
      const std::optional<std::string> v = canonical_integer(s);
      return v && *v != "0" && v->front() != '-' ? "" : "must be an integer > 0";
    }
    case Value::real:
      return parse_float(s) ? "" : "must be a number";
    case Value::positive:
      return number_in(s, [](double v) { return v > 0.0; }) ? "" : "must be a number > 0";
    case Value::non_negative:
      return number_in(s, [](double v) { return v >= 0.0; }) ? "" : "must be a number >= 0";
    case Value::percentage:
      return number_in(s, [](double v) { return v >= 0.0 && v <= 100.0; }) ? "" : "must be a number from 0 to 100";
    case Value::unit_interval:
      return number_in(s, [](double v) { return v >= 0.0 && v <= 1.0; }) ? "" : "must be a number from 0 to 1";
    case Value::boolean:
      return parse_boolean(s) ? "" : "must be true, false, 1 or 0";
    case Value::date:
      return date_ok(s) ? "" : "must be a date YYYY-MM-DD (with an optional time zone)";
    case Value::time:
      return time_ok(s) ? "" : "must be a time hh:mm:ss (00-23, 00-59, 00-59, optional fraction and zone)";
    case Value::point:
      return parse_point(text) ? "" : "must be three numbers x y z";
    case Value::empty_or_real:
      return s.empty() || parse_float(s) ? "" : "must be a number or empty";
    case Value::empty_or_integer:
      return s.empty() || integer_lexical(s) ? "" : "must be an integer or empty";
    case Value::choice:
      for (std::string_view c : choices)
        if (text == c) return "";
      return "must be " + join(choices);
  }
  return "";
}

}  // namespace jointgen::xmcf
