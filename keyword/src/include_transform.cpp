#include "include_transform.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "define_transformation.hpp"

namespace keyword::detail {
namespace {

constexpr std::size_t kIdKinds = static_cast<std::size_t>(IdKind::by_type) + 1;

// What one *INCLUDE_TRANSFORM does to the blocks of its file (LS-DYNA Keyword User's Manual,
// *INCLUDE_TRANSFORM: offsets by id class, factors from the file's units to the deck's).
struct IncludeTransform {
  std::array<std::int64_t, kIdKinds> offset{};  // by IdKind; none and by_type stay 0
  double fctmas = 1, fcttim = 1, fctlen = 1;
  std::string prefix, suffix;
  AffineMap map;
  std::string where;  // "main.k:12", the *INCLUDE_TRANSFORM, for messages

  [[nodiscard]] bool offsets_ids() const {
    return std::any_of(offset.begin(), offset.end(), [](std::int64_t o) { return o != 0; });
  }
  [[nodiscard]] bool scales_units() const { return fctmas != 1 || fcttim != 1 || fctlen != 1; }
  [[nodiscard]] bool changes_anything() const {
    return offsets_ids() || scales_units() || !map.is_identity() || !prefix.empty() || !suffix.empty();
  }
  [[nodiscard]] std::int64_t offset_of(IdKind kind) const { return offset[static_cast<std::size_t>(kind)]; }
  // The factor a quantity of dimension `d` is multiplied by.
  [[nodiscard]] double factor(const Dimension& d) const {
    return std::pow(fctmas, d.mass) * std::pow(fctlen, d.length) * std::pow(fcttim, d.time);
  }
};

std::string location(const Deck& deck, const KeywordBlock& block, int line = 0) {
  return deck.files()[static_cast<std::size_t>(block.file)].path + ":" + std::to_string(line ? line : block.line);
}

// The card of `block` that has `field` (cards of *INCLUDE_TRANSFORM are optional), or null.
const CardRecord* card_with(const KeywordBlock& block, std::string_view field) {
  for (const CardRecord& c : block.cards)
    if (c.schema().field_index(field) >= 0) return &c;
  return nullptr;
}

// A contact's SSID/MSID and INITIAL_VELOCITY_GENERATION's ID name a set, a part or nothing
// depending on a type field; by_type when the type is not one this library knows.
IdKind resolve_kind(const CardRecord& card, const FieldSchema& field) {
  if (field.id_kind != IdKind::by_type) return field.id_kind;
  if (field.name == "ssid" || field.name == "msid") {
    // SSTYP/MSTYP: 0 segment set, 1 shell set, 2 part set, 3 part, 4 node set, 5 everything,
    // 6 part set excluded, 7 branch.
    const std::int64_t type = card.integer(field.name == "ssid" ? "sstyp" : "mstyp");
    if (type == 3) return IdKind::part;
    if (type == 5) return IdKind::none;
    if (type == 7) return IdKind::other;
    if (type >= 0 && type <= 6) return IdKind::set;
  }
  if (field.name == "id" && card.schema().field_index("styp") >= 0) {
    const std::int64_t type = card.integer("styp");  // 1 part set, 2 part, 3 node set
    if (type == 1 || type == 3) return IdKind::set;
    if (type == 2) return IdKind::part;
  }
  return IdKind::by_type;
}

class TransformPass {
 public:
  TransformPass(Deck& deck, Diagnostics& diagnostics) : deck_(deck), diagnostics_(diagnostics) {}

  void run(bool includes_followed) {
    const auto& files = deck_.files();
    // Each file's chain of transforms, innermost first; a file's parent was read before it.
    std::vector<std::vector<const IncludeTransform*>> chains(files.size());
    std::map<int, std::optional<IncludeTransform>> transforms;  // by *INCLUDE_TRANSFORM block
    bool any = false;
    for (std::size_t f = 0; f < files.size(); ++f) {
      if (const int b = files[f].include_transform; b >= 0) {
        auto [it, added] = transforms.try_emplace(b);
        if (added) it->second = read_transform(deck_.blocks()[static_cast<std::size_t>(b)]);
        if (it->second) chains[f].push_back(&*it->second);
      }
      if (const int parent = files[f].parent; parent >= 0)
        chains[f].insert(chains[f].end(), chains[static_cast<std::size_t>(parent)].begin(),
                         chains[static_cast<std::size_t>(parent)].end());
      any |= !chains[f].empty();
    }
    if (includes_followed)
      for (std::size_t b = 0; b < deck_.blocks().size(); ++b)
        if (deck_.blocks()[b].name == "INCLUDE_TRANSFORM" && !transforms.contains(static_cast<int>(b)))
          read_transform(deck_.blocks()[b]);  // its file was not read: checked for its errors only
    if (!any) return;
    for (KeywordBlock& block : deck_.blocks())
      for (const IncludeTransform* t : chains[static_cast<std::size_t>(block.file)])
        if (t->changes_anything()) transform_block(block, *t);
    check_collisions();
  }

 private:
  // --- the *INCLUDE_TRANSFORM card values ---------------------------------------------------

  std::optional<IncludeTransform> read_transform(const KeywordBlock& block) {
    IncludeTransform t;
    t.where = location(deck_, block);
    bool ok = true;
    const std::string keyword = "*" + block.name;
    static constexpr std::pair<const char*, IdKind> offsets[] = {
        {"idnoff", IdKind::node}, {"ideoff", IdKind::element}, {"idpoff", IdKind::part},
        {"idmoff", IdKind::material}, {"idsoff", IdKind::set}, {"idfoff", IdKind::curve},
        {"iddoff", IdKind::define}, {"idroff", IdKind::other}};
    for (const auto& [name, kind] : offsets) {
      const CardRecord* card = card_with(block, name);
      if (!card) continue;
      const std::int64_t value = card->integer(name);
      if (value < 0) {
        diagnostics_.error({file_of(block), card->line(), 0}, keyword, name,
                           "a negative id offset is not supported (ids would fall below 1)", std::to_string(value));
        ok = false;
      }
      t.offset[static_cast<std::size_t>(kind)] = value;
    }
    for (auto [name, factor] : {std::pair{"fctmas", &t.fctmas}, {"fcttim", &t.fcttim}, {"fctlen", &t.fctlen}}) {
      const CardRecord* card = card_with(block, name);
      if (!card) continue;
      const double value = card->real(name, 1.0);
      if (value < 0) {
        diagnostics_.error({file_of(block), card->line(), 0}, keyword, name, "a unit factor must be positive",
                           std::to_string(value));
        ok = false;
      }
      *factor = value > 0 ? value : 1.0;  // 0, as blank, is LS-DYNA's default 1
    }
    if (const CardRecord* card = card_with(block, "prefix")) t.prefix = card->text("prefix"), t.suffix = card->text("suffix");
    if (const CardRecord* card = card_with(block, "fcttem"); card && !card->text("fcttem").empty())
      diagnostics_.warning({file_of(block), card->line(), 0}, keyword, "fcttem",
                           "temperature conversion is not applied (the schema knows no temperature fields)",
                           card->text("fcttem"));
    if (const CardRecord* card = card_with(block, "fctchg"); card && card->real("fctchg", 1.0) != 1.0 && card->real("fctchg", 1.0) != 0.0)
      diagnostics_.warning({file_of(block), card->line(), 0}, keyword, "fctchg",
                           "charge conversion is not applied (the schema knows no charge fields)");
    if (const CardRecord* card = card_with(block, "incout1"); card && card->integer("incout1") == 1)
      diagnostics_.warning({file_of(block), card->line(), 0}, keyword, "incout1",
                           "no DYNA.INC is written; `deck flatten` writes the transformed deck");
    if (const CardRecord* card = card_with(block, "tranid"); card && card->integer("tranid") != 0) {
      const std::optional<AffineMap> map = find_map(card->integer("tranid"), block, *card);
      if (map) t.map = *map;
      else ok = false;
    }
    if (!ok) return std::nullopt;
    return t;
  }

  std::optional<AffineMap> find_map(std::int64_t tranid, const KeywordBlock& user, const CardRecord& card) {
    const KeywordBlock* found = nullptr;
    for (const KeywordBlock* b : deck_.find_schema("DEFINE_TRANSFORMATION")) {
      const CardRecord* id = card_with(*b, "tranid");
      if (!id || id->integer("tranid") != tranid) continue;
      if (found) {
        diagnostics_.error({file_of(*b), b->line, 0}, "*" + b->name, "tranid",
                           "TRANID " + std::to_string(tranid) + " is defined twice (first at " + location(deck_, *found) +
                               "), so *INCLUDE_TRANSFORM at " + location(deck_, user) + " is ambiguous");
        return std::nullopt;
      }
      found = b;
    }
    if (!found) {
      diagnostics_.error({file_of(user), card.line(), 0}, "*" + user.name, "tranid",
                         "no *DEFINE_TRANSFORMATION with TRANID " + std::to_string(tranid) + " in the deck",
                         std::to_string(tranid));
      return std::nullopt;
    }
    return transformation_map(*found, file_of(*found), "*INCLUDE_TRANSFORM at " + location(deck_, user), diagnostics_);
  }

  const std::string& file_of(const KeywordBlock& block) const {
    return deck_.files()[static_cast<std::size_t>(block.file)].path;
  }

  // --- one block ----------------------------------------------------------------------------

  void transform_block(KeywordBlock& block, const IncludeTransform& t) {
    const std::string& n = block.name;
    if (n.empty() || n == "KEYWORD" || n == "END" || n == "COMMENT" || is_include_or_parameter(n)) return;
    const std::string keyword = "*" + n;
    if (!block.known() && block.table == MeshTable::none) {
      if (warned_unknown_.insert({block.file, n}).second)
        diagnostics_.warning({file_of(block), block.line, 0}, keyword, "",
                             "not described by this library's schema: kept as read, its ids not offset, its values "
                             "not scaled and its coordinates not moved by *INCLUDE_TRANSFORM at " + t.where);
      return;
    }
    if (block.table != MeshTable::none) transform_rows(block, t);
    transform_cards(block, t);
    block.transformed = true;
    if (block.verbatim)
      diagnostics_.warning({file_of(block), block.line, 0}, keyword, "",
                           "kept as read (a layout the canonical writer does not rewrite): the deck read here has "
                           "the transform of *INCLUDE_TRANSFORM at " + t.where + ", but `deck flatten` writes it as read, without it");
  }

  void transform_rows(KeywordBlock& block, const IncludeTransform& t) {
    MeshArrays& mesh = deck_.mesh();
    const std::size_t first = block.table_first, last = block.table_first + block.table_count;
    auto shift = [](std::int64_t& id, std::int64_t offset) {
      if (id > 0) id += offset;
    };
    if (block.table == MeshTable::nodes) {
      for (std::size_t r = first; r < last; ++r) {
        shift(mesh.nodes.id[r], t.offset_of(IdKind::node));
        double* xyz = &mesh.nodes.xyz[3 * r];
        for (int k = 0; k < 3; ++k) xyz[k] *= t.fctlen;  // units first: TRANID is in the deck's units
        t.map.apply(xyz);
      }
      return;
    }
    ElementArrays& e = block.table == MeshTable::shells ? mesh.shells : mesh.solids;
    const std::size_t n = static_cast<std::size_t>(e.nodes_per_element);
    for (std::size_t r = first; r < last; ++r) {
      shift(e.id[r], t.offset_of(IdKind::element));
      shift(e.part[r], t.offset_of(IdKind::part));
      for (std::size_t k = 0; k < n; ++k) shift(e.nodes[r * n + k], t.offset_of(IdKind::node));
      if (e.thickness.size() >= 4 * (r + 1))
        for (std::size_t k = 0; k < 4; ++k) e.thickness[4 * r + k] *= t.fctlen;
    }
  }

  void transform_cards(KeywordBlock& block, const IncludeTransform& t) {
    std::vector<std::string> unplaced, unscaled, unmoved;
    auto note = [](std::vector<std::string>& list, const std::string& name) {
      if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
    };
    const bool retitle = (!t.prefix.empty() || !t.suffix.empty()) && block.name != "TITLE";
    for (CardRecord& card : block.cards) {
      const auto& fields = card.schema().fields;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const FieldSchema& f = fields[i];
        const Value& v = card.values()[i];
        const int index = static_cast<int>(i);
        if (const auto* id = std::get_if<std::int64_t>(&v)) {
          if (f.type != FieldType::integer || *id <= 0) continue;
          const IdKind kind = resolve_kind(card, f);
          if (kind == IdKind::by_type) {
            if (t.offsets_ids()) note(unplaced, f.name);
          } else if (kind != IdKind::none && t.offset_of(kind) != 0) {
            card.set(index, *id + t.offset_of(kind));
          }
        } else if (const auto* x = std::get_if<double>(&v)) {
          if (*x == 0.0) continue;
          if (f.geometric && !t.map.is_identity()) note(unmoved, f.name);
          if (!t.scales_units()) continue;
          if (f.dimension.known) card.set(index, *x * t.factor(f.dimension));
          else note(unscaled, f.name);
        } else if (const auto* s = std::get_if<std::string>(&v); s && retitle && (f.name == "title" || f.name == "heading")) {
          card.set(index, (t.prefix.empty() ? "" : t.prefix + ".") + *s + (t.suffix.empty() ? "" : "." + t.suffix));
        }
      }
    }
    auto warn = [&](const std::vector<std::string>& list, const std::string& what) {
      if (list.empty()) return;
      std::string names;
      for (const auto& name : list) names += (names.empty() ? "" : " ") + name;
      diagnostics_.warning({file_of(block), block.line, 0}, "*" + block.name, list.front(),
                           what + " (" + names + ") by *INCLUDE_TRANSFORM at " + t.where);
    };
    warn(unplaced, "the schema cannot tell which id class these fields hold for their type field: not offset");
    warn(unscaled, "the schema does not know the dimension of these fields: not converted by FCTMAS/FCTTIM/FCTLEN");
    warn(unmoved, "points and directions outside *NODE are not moved by TRANID's transformation");
  }

  // --- ids made to collide ------------------------------------------------------------------

  struct Owner {
    std::int64_t id;
    std::size_t block;
  };

  // Ids defined twice where one of the definitions is a transformed block: one error per pair
  // of blocks, at the later one, with the first id and how many more.
  void report_collisions(std::vector<Owner> owners, const char* what, const char* field, const char* offset_name) {
    std::stable_sort(owners.begin(), owners.end(), [](const Owner& a, const Owner& b) { return a.id < b.id; });
    std::map<std::pair<std::size_t, std::size_t>, std::pair<std::int64_t, std::size_t>> pairs;  // (later, earlier) -> first id, count
    const auto& blocks = deck_.blocks();
    for (std::size_t i = 1; i < owners.size(); ++i) {
      if (owners[i].id != owners[i - 1].id) continue;
      const std::size_t earlier = std::min(owners[i - 1].block, owners[i].block), later = std::max(owners[i - 1].block, owners[i].block);
      if (!blocks[earlier].transformed && !blocks[later].transformed) continue;
      auto [it, added] = pairs.try_emplace({later, earlier}, owners[i].id, 0);
      ++it->second.second;
    }
    for (const auto& [key, first] : pairs) {
      const KeywordBlock& later = blocks[key.first];
      const KeywordBlock& earlier = blocks[key.second];
      std::string message = std::string(what) + " " + std::to_string(first.first);
      if (first.second > 1) message += " and " + std::to_string(first.second - 1) + " more";
      message += key.first == key.second ? " defined twice in this block" : " also defined by *" + earlier.name + " at " + location(deck_, earlier);
      message += std::string(": the include offsets (") + offset_name + ") make ids collide";
      diagnostics_.error({file_of(later), later.line, 0}, "*" + later.name, field, message, std::to_string(first.first));
    }
  }

  void check_collisions() {
    const auto& blocks = deck_.blocks();
    const MeshArrays& mesh = deck_.mesh();
    std::vector<Owner> nodes, elements, parts;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const KeywordBlock& block = blocks[b];
      const std::size_t first = block.table_first, last = block.table_first + block.table_count;
      if (block.table == MeshTable::nodes)
        for (std::size_t r = first; r < last; ++r) nodes.push_back({mesh.nodes.id[r], b});
      else if (block.table == MeshTable::shells || block.table == MeshTable::solids) {
        const ElementArrays& e = block.table == MeshTable::shells ? mesh.shells : mesh.solids;
        for (std::size_t r = first; r < last; ++r) elements.push_back({e.id[r], b});
      } else if (block.known() && block.resolved.schema->name == "PART") {
        for (const CardRecord& c : block.cards)
          if (c.schema().field_index("pid") >= 0 && c.has("pid")) parts.push_back({c.integer("pid"), b});
      }
    }
    report_collisions(std::move(nodes), "node", "nid", "IDNOFF");
    report_collisions(std::move(elements), "element", "eid", "IDEOFF");
    report_collisions(std::move(parts), "part", "pid", "IDPOFF");
  }

  Deck& deck_;
  Diagnostics& diagnostics_;
  std::set<std::pair<int, std::string>> warned_unknown_;  // (file, keyword) warned about once
};

}  // namespace

void apply_include_transforms(Deck& deck, Diagnostics& diagnostics, bool includes_followed) {
  TransformPass(deck, diagnostics).run(includes_followed);
}

}  // namespace keyword::detail
