#pragma once
// The simple types of xMCF 3.1.1 (XML Schema's float, integer, boolean, date and time, and the
// schema's own restrictions of them: positive and non-negative numbers, percentages, the 0..1
// interval, a point of three floats, enumerations), as lexical checks and parsers. Numbers and
// dates have their surrounding white space collapsed as XML Schema does; strings do not.
// Private to jointgen/src.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace jointgen::xmcf {

enum class Value {
  string,            ///< anything
  non_empty,         ///< at least one character
  integer,           ///< xs:integer
  int32,             ///< xs:int
  positive_integer,  ///< xs:integer > 0 (the schema's integerPositive, partIndex, connection_identifier)
  real,              ///< xs:float
  positive,          ///< xs:float > 0
  non_negative,      ///< xs:float >= 0
  percentage,        ///< xs:float in [0, 100]
  unit_interval,     ///< xs:float in [0, 1]
  boolean,           ///< true, false, 1, 0
  date,              ///< xs:date
  time,              ///< xs:time
  point,             ///< three xs:float separated by white space
  empty_or_real,     ///< white space only, or xs:float
  empty_or_integer,  ///< white space only, or xs:integer
  choice,            ///< one of an enumeration, exactly
};

/// "" when `text` is a valid `type` (for `choice`: one of `choices`); else what it must be
/// ("must be a number > 0").
std::string check_value(Value type, std::string_view text, const std::vector<std::string_view>& choices = {});

/// `text` without XML white space at either end.
std::string_view collapse(std::string_view text);

/// The value of an xs:float (surrounding white space allowed), or nullopt.
std::optional<double> parse_float(std::string_view text);
/// The value of an xs:boolean, or nullopt.
std::optional<bool> parse_boolean(std::string_view text);
/// Three xs:float separated by white space, or nullopt.
std::optional<std::array<double, 3>> parse_point(std::string_view text);
/// An xs:integer in canonical form (no '+', no leading zeros) so that equal values compare
/// equal as strings, or nullopt.
std::optional<std::string> canonical_integer(std::string_view text);
/// An xs:integer that fits 64 bits, or nullopt.
std::optional<long long> parse_integer(std::string_view text);

}  // namespace jointgen::xmcf
