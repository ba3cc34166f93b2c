#include "keyword/schema.hpp"

#include <algorithm>
#include <stdexcept>

#include "keyword/fortran_number.hpp"

namespace keyword {

int CardSchema::field_index(std::string_view name) const {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i].name == name) return static_cast<int>(i);
  return -1;
}

const OptionSchema* KeywordSchema::option(std::string_view token) const {
  for (const auto& o : options)
    if (o.token == token) return &o;
  return nullptr;
}

const Value& CardRecord::value(std::string_view field) const {
  const int i = schema_->field_index(field);
  if (i < 0) throw std::out_of_range("card has no field '" + std::string(field) + "'");
  const Value& v = values_[static_cast<std::size_t>(i)];
  return std::holds_alternative<std::monostate>(v) ? schema_->fields[static_cast<std::size_t>(i)].default_value : v;
}

bool CardRecord::has(std::string_view field) const {
  const int i = schema_->field_index(field);
  return i >= 0 && !std::holds_alternative<std::monostate>(values_[static_cast<std::size_t>(i)]);
}

std::int64_t CardRecord::integer(std::string_view field, std::int64_t fallback) const {
  if (schema_->field_index(field) < 0) return fallback;
  const Value& v = value(field);
  if (auto* i = std::get_if<std::int64_t>(&v)) return *i;
  if (auto* d = std::get_if<double>(&v)) return static_cast<std::int64_t>(*d);
  return fallback;
}

double CardRecord::real(std::string_view field, double fallback) const {
  if (schema_->field_index(field) < 0) return fallback;
  const Value& v = value(field);
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return fallback;
}

std::string CardRecord::text(std::string_view field) const {
  if (schema_->field_index(field) < 0) return {};
  const Value& v = value(field);
  if (auto* s = std::get_if<std::string>(&v)) return *s;
  return {};
}

namespace {

IdKind id_kind_named(std::string_view name, std::string_view item) {
  static constexpr std::pair<std::string_view, IdKind> kinds[] = {
      {"node", IdKind::node},   {"element", IdKind::element}, {"part", IdKind::part},
      {"material", IdKind::material}, {"set", IdKind::set}, {"curve", IdKind::curve},
      {"define", IdKind::define}, {"other", IdKind::other}, {"by_type", IdKind::by_type}};
  for (const auto& [n, k] : kinds)
    if (n == name) return k;
  throw std::invalid_argument("unknown id kind in: " + std::string(item));
}

Dimension dimension_named(std::string_view name, std::string_view item) {
  struct Named {
    std::string_view name;
    std::int8_t mass, length, time;
  };
  static constexpr Named dimensions[] = {
      {"1", 0, 0, 0},        {"length", 0, 1, 0},  {"time", 0, 0, 1},     {"mass", 1, 0, 0},
      {"density", 1, -3, 0}, {"stress", 1, -1, -2}, {"velocity", 0, 1, -1}, {"rate", 0, 0, -1},
      {"force", 1, 1, -2},   {"energy", 1, 2, -2},  {"mass_per_area", 1, -2, 0}};
  for (const Named& d : dimensions)
    if (d.name == name) return {d.mass, d.length, d.time, true};
  throw std::invalid_argument("unknown dimension in: " + std::string(item));
}

}  // namespace

CardSchema card(std::string_view spec) {
  CardSchema result;
  std::size_t pos = 0;
  while (pos < spec.size()) {
    while (pos < spec.size() && spec[pos] == ' ') ++pos;
    if (pos >= spec.size()) break;
    std::size_t end = spec.find(' ', pos);
    if (end == std::string_view::npos) end = spec.size();
    const std::string_view item = spec.substr(pos, end - pos);
    pos = end;

    const std::size_t colon = item.find(':');
    if (colon == std::string_view::npos || colon + 1 >= item.size())
      throw std::invalid_argument("field spec without type: " + std::string(item));
    FieldSchema field;
    field.name = std::string(item.substr(0, colon));
    std::string_view rest = item.substr(colon + 1);
    // Markers after type, width and default: `@kind`, `~dimension`, `^` (geometric).
    if (const std::size_t first = rest.find_first_of("@~^"); first != std::string_view::npos) {
      std::string_view markers = rest.substr(first);
      rest = rest.substr(0, first);
      while (!markers.empty()) {
        const char marker = markers[0];
        std::size_t next = markers.find_first_of("@~^", 1);
        if (next == std::string_view::npos) next = markers.size();
        const std::string_view value = markers.substr(1, next - 1);
        if (marker == '@') field.id_kind = id_kind_named(value, item);
        else if (marker == '~') field.dimension = dimension_named(value, item);
        else if (!value.empty()) throw std::invalid_argument("text after ^ in: " + std::string(item));
        else field.geometric = true;
        markers.remove_prefix(next);
      }
    }
    std::string_view default_text;
    if (std::size_t eq = rest.find('='); eq != std::string_view::npos) {
      default_text = rest.substr(eq + 1);
      rest = rest.substr(0, eq);
    }
    switch (rest[0]) {
      case 'i': field.type = FieldType::integer; break;
      case 'r': field.type = FieldType::real; break;
      case 'a': field.type = FieldType::text; break;
      default: throw std::invalid_argument("bad field type in: " + std::string(item));
    }
    if (rest.size() > 1) field.width = std::stoi(std::string(rest.substr(1)));
    if (!default_text.empty()) {
      if (field.type == FieldType::text) {
        field.default_value = std::string(default_text);
      } else if (field.type == FieldType::integer) {
        std::int64_t v = 0;
        if (!parse_integer(default_text, v)) throw std::invalid_argument("bad default: " + std::string(item));
        field.default_value = v;
      } else {
        double v = 0;
        if (!parse_real(default_text, v)) throw std::invalid_argument("bad default: " + std::string(item));
        field.default_value = v;
      }
    }
    result.fields.push_back(std::move(field));
  }
  return result;
}

SchemaRegistry::SchemaRegistry(std::vector<KeywordSchema> schemas) : schemas_(std::move(schemas)) {
  for (std::size_t i = 0; i < schemas_.size(); ++i) {
    index_.emplace_back(schemas_[i].name, i);
    for (const auto& alias : schemas_[i].aliases) index_.emplace_back(alias, i);
  }
  std::sort(index_.begin(), index_.end());
  for (std::size_t i = 1; i < index_.size(); ++i)
    if (index_[i].first == index_[i - 1].first)
      throw std::invalid_argument("keyword defined twice in the schema: " + index_[i].first);
}

const KeywordSchema* SchemaRegistry::find(std::string_view base_name) const {
  auto it = std::lower_bound(index_.begin(), index_.end(), base_name,
                             [](const auto& entry, std::string_view n) { return entry.first < n; });
  return it != index_.end() && it->first == base_name ? &schemas_[it->second] : nullptr;
}

ResolvedName SchemaRegistry::resolve(std::string_view name) const {
  ResolvedName result;
  // Strip _TOKENs from the right until a known base remains whose options cover all of them.
  std::string_view base = name;
  std::vector<std::string_view> tokens;
  while (true) {
    if (const KeywordSchema* schema = find(base)) {
      std::vector<const OptionSchema*> options;
      bool all_known = true;
      for (auto it = tokens.rbegin(); it != tokens.rend(); ++it) {
        const OptionSchema* option = schema->option(*it);
        if (!option) { all_known = false; break; }
        options.push_back(option);
      }
      if (all_known) {
        // Option cards come in the order the schema lists its options (ID before TITLE, ...).
        std::sort(options.begin(), options.end(), [&](const OptionSchema* a, const OptionSchema* b) {
          return a - schema->options.data() < b - schema->options.data();
        });
        result.schema = schema;
        result.options = std::move(options);
        return result;
      }
    }
    const std::size_t underscore = base.rfind('_');
    if (underscore == std::string_view::npos || underscore == 0) return {};
    tokens.push_back(base.substr(underscore + 1));
    base = base.substr(0, underscore);
  }
}

}  // namespace keyword
