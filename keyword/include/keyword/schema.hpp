#pragma once
// The declarative description of a keyword: its cards, their fields (name, type, width, default)
// and the option suffixes (_TITLE, _ID, ...) it accepts. Parser, writer and typed access are all
// derived from it, so that teaching the library a keyword means adding data to schema_table.cpp.

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace keyword {

enum class FieldType { integer, real, text };

/// A field value: blank (no value and no default), integer, real or text.
using Value = std::variant<std::monostate, std::int64_t, double, std::string>;

/// What an integer field identifies, in the classes *INCLUDE_TRANSFORM offsets separately
/// (IDNOFF nodes, IDEOFF elements, IDPOFF parts and nodal rigid bodies, IDMOFF materials and
/// equations of state, IDSOFF sets, IDFOFF curves, tables and functions, IDDOFF other *DEFINE
/// entities, IDROFF everything else: sections, hourglass sets, contacts, the project's ids).
/// `by_type` ids change class with another field of the card (a contact's SSID with SSTYP).
enum class IdKind : std::uint8_t { none, node, element, part, material, set, curve, define, other, by_type };

/// Physical dimension of a real field as powers of mass, length and time (stress: 1, -1, -2).
/// `known` false: the schema does not say, and a unit conversion cannot scale the field.
struct Dimension {
  std::int8_t mass = 0, length = 0, time = 0;
  bool known = false;
};

struct FieldSchema {
  std::string name;  ///< lower-case, as in the LS-DYNA manual ("secid", "elform")
  FieldType type = FieldType::integer;
  int width = 10;    ///< width in the standard (small) format, in characters
  Value default_value;
  IdKind id_kind = IdKind::none;  ///< integer fields that identify an entity
  Dimension dimension;            ///< real fields: what unit conversion does to them
  /// A component of a point or a direction in space (a coordinate, a velocity): a geometric
  /// transformation of the deck would have to move it.
  bool geometric = false;
};

class CardRecord;

/// One card (one line in fixed format). `condition`, when set, decides from the cards read so far
/// in the same group whether this card is present (e.g. MAT_ELASTIC card 2 only when E < 0).
struct CardSchema {
  std::vector<FieldSchema> fields;
  bool optional = false;  ///< may be absent at the end of the keyword (trailing optional cards)
  bool (*condition)(std::span<const CardRecord> group) = nullptr;

  [[nodiscard]] int field_index(std::string_view name) const;  ///< -1 when absent
};

/// An option suffix that adds cards before card 1 (_TITLE: a title card; _ID: id + heading).
struct OptionSchema {
  std::string token;  ///< "TITLE", "ID"
  std::vector<CardSchema> cards;
};

/// A keyword: option suffixes, then cards. Cards from `repeat_from` on form a group that repeats
/// until the keyword ends (table rows such as *NODE, or *PART's heading + data pair).
struct KeywordSchema {
  std::string name;  ///< base name without '*' and without options ("SECTION_SHELL")
  std::vector<std::string> aliases;  ///< other names of the same keyword ("MAT_001")
  std::vector<OptionSchema> options;
  std::vector<CardSchema> cards;
  int repeat_from = -1;  ///< -1: no repetition

  [[nodiscard]] const OptionSchema* option(std::string_view token) const;
  [[nodiscard]] bool repeats() const { return repeat_from >= 0; }
};

/// The values of one card as read (after parameter substitution), aligned with its CardSchema.
class CardRecord {
 public:
  CardRecord(const CardSchema* schema, std::vector<Value> values, int line)
      : schema_(schema), values_(std::move(values)), line_(line) {}

  [[nodiscard]] const CardSchema& schema() const { return *schema_; }
  [[nodiscard]] const std::vector<Value>& values() const { return values_; }
  [[nodiscard]] int line() const { return line_; }  ///< source line, 0 when synthesised

  /// The field's value, or its default when blank. Precondition: the card has that field.
  [[nodiscard]] const Value& value(std::string_view field) const;
  [[nodiscard]] bool has(std::string_view field) const;  ///< field exists and is not blank
  /// Typed getters: the value, the default when blank, or `fallback` when neither exists.
  [[nodiscard]] std::int64_t integer(std::string_view field, std::int64_t fallback = 0) const;
  [[nodiscard]] double real(std::string_view field, double fallback = 0.0) const;
  [[nodiscard]] std::string text(std::string_view field) const;

  /// Fields given as parameter references ("&thick", "-&thick"): field index and the reference text,
  /// kept so that a rewrite that does not flatten writes the reference, not its value.
  [[nodiscard]] const std::vector<std::pair<int, std::string>>& references() const { return references_; }
  void add_reference(int field, std::string text) { references_.emplace_back(field, std::move(text)); }
  void set(int field, Value value) { values_.at(static_cast<std::size_t>(field)) = std::move(value); }

 private:
  const CardSchema* schema_;
  std::vector<Value> values_;
  int line_;
  std::vector<std::pair<int, std::string>> references_;
};

/// A keyword name split into its schema and the option tokens found on it.
struct ResolvedName {
  const KeywordSchema* schema = nullptr;
  std::vector<const OptionSchema*> options;  ///< in the order their cards come
};

/// The keywords this library knows. Lookup is by upper-case name without '*'.
class SchemaRegistry {
 public:
  /// The built-in registry (schema_table.cpp), built once on first use; thread-safe.
  static const SchemaRegistry& builtin();

  explicit SchemaRegistry(std::vector<KeywordSchema> schemas);

  /// Resolves "SECTION_SHELL_TITLE" to SECTION_SHELL + TITLE. Tries the full name first, then
  /// strips trailing _TOKENs that are options of the shorter name. Returns an empty result for
  /// unknown keywords (which the library keeps verbatim).
  [[nodiscard]] ResolvedName resolve(std::string_view name) const;
  [[nodiscard]] const KeywordSchema* find(std::string_view base_name) const;
  [[nodiscard]] const std::vector<KeywordSchema>& all() const { return schemas_; }

 private:
  std::vector<KeywordSchema> schemas_;
  std::vector<std::pair<std::string, std::size_t>> index_;  // name or alias -> schema, sorted
};

/// Builds a card from a compact spec: space-separated `name:TW[=default][@kind][~dimension][^]`,
/// T one of i (integer), r (real), a (text), W the small-format width (10 when omitted);
/// `@kind` the id class of an integer field (node, element, part, material, set, curve, define,
/// other, by_type); `~dimension` a real field's dimension (1, length, time, mass, density,
/// stress, velocity, rate, force, energy, mass_per_area); `^` a geometric component. Example:
/// `card("nid:i8@node x:r16~length^ y:r16~length^ z:r16~length^ tc:i8=0 rc:i8=0")`.
/// Throws std::invalid_argument on a bad spec.
CardSchema card(std::string_view spec);

}  // namespace keyword
