#include "keyword/reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <span>

#include "keyword/card_parser.hpp"
#include "keyword/fortran_number.hpp"
#include "include_transform.hpp"
#include "line_source.hpp"
#include "mesh_rows.hpp"

namespace keyword {
namespace fs = std::filesystem;

namespace {


std::string_view trim_left(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  return s.substr(i);
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// What the reader does with a keyword's lines.
enum class BlockMode {
  generic,    // known keyword: cards parsed with the schema when the block ends
  unknown,    // kept verbatim, parameter references checked
  mesh,       // *NODE / *ELEMENT_SHELL / *ELEMENT_SOLID rows parsed as they stream in
  include,    // *INCLUDE, *INCLUDE_PATH, *INCLUDE_PATH_RELATIVE
  include_transform,  // *INCLUDE_TRANSFORM: cards parsed, the file read, the transform applied later
  parameter,  // *PARAMETER(_LOCAL), *PARAMETER_EXPRESSION(_LOCAL)
  opaque,     // *COMMENT, *KEYWORD, encrypted blocks, loose lines: never interpreted
};

struct Header {
  std::string name;
  CardFormat format = CardFormat::standard;
  bool has_suffix = false;
  std::string hint;  // text after the name that is not a format suffix
};

Header parse_header(std::string_view line, CardFormat file_format) {
  Header h;
  std::string_view s = trim_left(line);
  if (!s.empty() && s[0] == '*') s.remove_prefix(1);
  std::size_t end = 0;
  while (end < s.size() && s[end] != ' ' && s[end] != '\t') ++end;
  std::string_view token = s.substr(0, end);
  std::string_view rest = trim(s.substr(end));
  char suffix = 0;
  if (!token.empty() && (token.back() == '+' || token.back() == '%')) {
    suffix = token.back();
    token.remove_suffix(1);
  }
  // A format suffix is the last token of the line, after any hint: "*ELEMENT_SOLID (ten nodes format) %".
  if (rest.size() >= 1 && (rest.back() == '+' || rest.back() == '-' || rest.back() == '%') &&
      (rest.size() == 1 || rest[rest.size() - 2] == ' ' || rest[rest.size() - 2] == '\t')) {
    suffix = rest.back();
    rest = trim(rest.substr(0, rest.size() - 1));
  }
  h.name = upper(token);
  h.hint = std::string(rest);
  h.format = file_format;
  if (suffix) {
    h.has_suffix = true;
    h.format = suffix == '+' ? CardFormat::long_format : suffix == '%' ? CardFormat::i10 : CardFormat::standard;
  }
  return h;
}

class DeckReader {
 public:
  DeckReader(Deck& deck, Diagnostics& diagnostics, const ReadOptions& options)
      : deck_(deck), diagnostics_(diagnostics), options_(options) {}

  void read_main(detail::LineSource& source, const std::string& name) {
    main_dir_ = fs::path(name).parent_path();
    read_file(source, name, -1, CardFormat::standard, true, -1);
  }

 private:
  struct FileState {
    int index = 0;
    int instance = 0;
    bool is_main = false;
    const std::string* path = nullptr;
    detail::LineSource* source = nullptr;
  };

  // --- one file -------------------------------------------------------------------------------

  void read_file(detail::LineSource& source, const std::string& path, int parent, CardFormat format,
                 bool is_main, int include_transform) {
    SourceFile file;
    file.path = path;
    file.format = format;
    file.parent = parent;
    file.include_transform = include_transform;
    file.instance = deck_.parameters().add_file_instance(parent < 0 ? -1 : deck_.files()[static_cast<std::size_t>(parent)].instance);
    const int index = deck_.add_file(file);
    FileState state{index, file.instance, is_main, &deck_.files()[static_cast<std::size_t>(index)].path, &source};
    const std::string path_copy = path;  // files_ may reallocate while includes are read
    state.path = &path_copy;

    std::vector<Line> pending_comments;
    bool have_block = false, in_encrypted = false, any_keyword = false, any_content = false;
    const std::size_t errors_before = diagnostics_.n_errors();
    std::string_view text;
    while (!diagnostics_.limit_reached() && source.next(text)) {
      const int number = source.line_number();
      if (in_encrypted) {
        block_.lines.push_back({deck_.store(text), number, LineKind::card});
        if (trim_left(text).starts_with("-----END PGP MESSAGE-----")) {
          finish_block(state);
          have_block = in_encrypted = false;
        }
        continue;
      }
      if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {  // text has no NUL (an encrypted block may)
        diagnostics_.error({path_copy, number, static_cast<int>(nul) + 1}, "", "",
                           "binary data (a NUL byte): not a keyword deck, nothing of it from here on is read");
        break;
      }
      const std::string_view stripped = trim_left(text);
      if (!stripped.empty() && stripped[0] != '$') any_content = true;
      if (stripped.starts_with("-----BEGIN PGP MESSAGE-----")) {
        if (have_block) finish_block(state);
        start_opaque_block(state, "", text, number, pending_comments);
        have_block = in_encrypted = any_keyword = true;  // an encrypted block is keywords too
        continue;
      }
      if (!stripped.empty() && stripped[0] == '$') {
        pending_comments.push_back({deck_.store(text), number, LineKind::comment});
        continue;
      }
      if (!stripped.empty() && stripped[0] == '*') {
        any_keyword = true;
        if (have_block) finish_block(state);
        const Header header = parse_header(text, deck_.files()[static_cast<std::size_t>(index)].format);
        if (header.name == "END") {
          // Keep *END and its preamble as a block so the file is written back whole; what follows
          // *END in this file is ignored, as LS-DYNA does.
          start_opaque_block(state, "END", text, number, pending_comments);
          finish_block(state);
          have_block = false;
          break;
        }
        start_keyword_block(state, header, text, number, pending_comments);
        have_block = true;
        continue;
      }
      // A data line (a blank line too: it is a card of defaults).
      if (!have_block) {
        start_opaque_block(state, "", {}, number, pending_comments);
        have_block = true;
      }
      for (auto& c : pending_comments) add_line(c, state);
      pending_comments.clear();
      add_line({text, number, LineKind::card}, state);
    }
    if (have_block) finish_block(state);
    if (!pending_comments.empty()) {  // trailing comments: a loose block so they are written back
      start_opaque_block(state, "", {}, source.line_number(), pending_comments);
      finish_block(state);
    }
    deck_.file(index).has_final_newline = source.final_newline();
    // Text without a keyword is not a deck; an empty file (blank lines and comments at most) is
    // one that says nothing, which is worth a word.
    if (!any_keyword && diagnostics_.n_errors() == errors_before) {  // not after the file's own errors
      if (any_content)
        diagnostics_.error({path_copy, 1, 1}, "", "", "no keyword in the file: a deck is keyword lines (*KEYWORD, *NODE, ...) and their cards");
      else
        diagnostics_.warning({path_copy, 1, 1}, is_main ? "" : "*INCLUDE", "", is_main ? "the file is empty: no keyword" : "the included file is empty: it adds nothing");
    }
  }

  // --- blocks ---------------------------------------------------------------------------------

  void start_opaque_block(const FileState& state, std::string name, std::string_view header, int line,
                          std::vector<Line>& pending_comments) {
    block_ = KeywordBlock{};
    block_.name = std::move(name);
    block_.header = std::string(header);
    block_.file = state.index;
    block_.line = line;
    block_.verbatim = true;
    block_.preamble = std::move(pending_comments);
    pending_comments.clear();
    mode_ = BlockMode::opaque;
  }

  void start_keyword_block(const FileState& state, const Header& header, std::string_view text, int line,
                           std::vector<Line>& pending_comments) {
    block_ = KeywordBlock{};
    block_.name = header.name;
    block_.header = std::string(text);
    block_.format = header.format;
    block_.format_suffix = header.has_suffix;
    block_.file = state.index;
    block_.line = line;
    block_.preamble = std::move(pending_comments);
    pending_comments.clear();
    keyword_label_ = "*" + header.name;
    const std::string& n = block_.name;
    if (n == "KEYWORD") {
      mode_ = BlockMode::opaque;
      block_.verbatim = true;
      apply_keyword_options(state, header.hint, line);
    } else if (n == "COMMENT") {
      mode_ = BlockMode::opaque;
      block_.verbatim = true;
    } else if (n == "INCLUDE" || n == "INCLUDE_PATH" || n == "INCLUDE_PATH_RELATIVE") {
      mode_ = BlockMode::include;
    } else if (n == "INCLUDE_TRANSFORM") {
      // Written back as read: its file name may be longer than the card's 80 columns.
      mode_ = BlockMode::include_transform;
      block_.resolved = SchemaRegistry::builtin().resolve(n);
      block_.verbatim = true;
    } else if (n == "PARAMETER" || n == "PARAMETER_LOCAL" || n == "PARAMETER_EXPRESSION" ||
               n == "PARAMETER_EXPRESSION_LOCAL") {
      mode_ = BlockMode::parameter;
    } else if (const MeshTable table = detail::mesh_table_of(n); table != MeshTable::none) {
      mode_ = BlockMode::mesh;
      block_.resolved = SchemaRegistry::builtin().resolve(n);
      block_.table = table;
      block_.has_text = options_.keep_mesh_text;
      mesh_rows_.begin(deck_.mesh(), table, block_.format, header.hint, state.source->bytes_remaining());
      block_.table_first = mesh_rows_.first_row();
    } else {
      if (n != last_name_) {  // decks repeat a keyword many times in a row: resolve it once
        last_name_ = n;
        last_resolved_ = SchemaRegistry::builtin().resolve(n);
      }
      block_.resolved = last_resolved_;
      mode_ = block_.known() ? BlockMode::generic : BlockMode::unknown;
      block_.verbatim = !block_.known();
    }
  }

  void add_line(const Line& line, const FileState& state) {
    if (mode_ == BlockMode::mesh) {
      if (line.kind == LineKind::card) {
        const CardContext context = card_context(state);
        block_.uses_parameters |= mesh_rows_.add(line, context);
      }
      if (!options_.keep_mesh_text) return;
    }
    // Comment lines were stored when seen; card lines are stored now.
    Line kept = line;
    if (line.kind == LineKind::card) kept.text = deck_.store(line.text);
    block_.lines.push_back(kept);
  }

  CardContext card_context(const FileState& state) const {
    CardContext context;
    context.file = state.path;
    context.keyword = keyword_label_;
    context.parameters = &deck_.parameters();
    context.scope = deck_.parameters().scope(state.instance);
    context.diagnostics = &diagnostics_;
    return context;
  }

  void finish_block(const FileState& state) {
    if (keyword_label_.size() != block_.name.size() + 1 || keyword_label_.compare(1, std::string::npos, block_.name) != 0)
      keyword_label_ = "*" + block_.name;
    const CardContext context = card_context(state);
    block_.parameter_scope = context.scope;
    switch (mode_) {
      case BlockMode::generic:
        parse_known(context);
        if (block_.name == "ELEMENT_SHELL_THICKNESS") {
          block_.table = MeshTable::shells;
          block_.table_first = deck_.mesh().shells.size();
          block_.table_count = detail::append_thickness_shells(block_, deck_.mesh().shells, context);
        }
        break;
      case BlockMode::unknown:
        for (const Line& line : block_.lines)
          if (line.kind == LineKind::card) block_.uses_parameters |= check_references(line, context);
        break;
      case BlockMode::mesh:
        block_.table_count = mesh_rows_.finish(context) - block_.table_first;
        // The arrays keep N1..N8 of ten-node solids: such a table is only ever written as read.
        if (mesh_rows_.ten_node_format() || mesh_rows_.eight_node_shells()) block_.verbatim = true;
        break;
      case BlockMode::parameter: define_parameters(state); break;
      case BlockMode::opaque: break;
      case BlockMode::include: break;  // handled after the block is stored, see below
      case BlockMode::include_transform: parse_known(context); break;
    }
    const BlockMode mode = mode_;
    KeywordBlock& stored = deck_.add_block(std::move(block_));
    block_ = KeywordBlock{};
    if (mode == BlockMode::include) process_include(stored, state);
    if (mode == BlockMode::include_transform)
      process_include_transform(stored, static_cast<int>(deck_.blocks().size()) - 1, state);
    mode_ = BlockMode::opaque;
  }

  // Cards of a known keyword: option cards, the fixed cards, then the repeating group. A card's
  // condition sees the cards of its own group read so far (a span of block_.cards).
  void parse_known(const CardContext& context) {
    const KeywordSchema& schema = *block_.resolved.schema;
    std::vector<const Line*> cards;
    cards.reserve(block_.lines.size());
    for (const Line& line : block_.lines)
      if (line.kind == LineKind::card) cards.push_back(&line);
    block_.cards.reserve(cards.size());
    std::size_t next = 0, group_start = 0;
    auto group = [&] { return std::span<const CardRecord>(block_.cards).subspan(group_start); };
    auto read = [&](const CardSchema& card_schema) {
      CardRecord& record = block_.cards.emplace_back(&card_schema, std::vector<Value>(card_schema.fields.size()),
                                                     cards[next]->number);
      read_card(*cards[next], card_schema, block_.format, context, record);  // problems are reported
      if (!record.references().empty()) block_.uses_parameters = true;
      ++next;
    };
    for (const OptionSchema* option : block_.resolved.options)
      for (const CardSchema& c : option->cards)
        if (next < cards.size()) read(c);
    group_start = block_.cards.size();
    const std::size_t n_fixed = schema.repeats() ? static_cast<std::size_t>(schema.repeat_from) : schema.cards.size();
    for (std::size_t i = 0; i < n_fixed && next < cards.size(); ++i) {
      const CardSchema& c = schema.cards[i];
      if (c.condition && !c.condition(group())) continue;
      read(c);
    }
    missing_cards(schema, 0, n_fixed, group_start, context, false);
    if (schema.repeats()) {
      // A blank row in a table of single-card rows carries nothing; in a group of several cards
      // (a *PART's heading and data) a blank line is a card, a blank heading for instance.
      const bool single_card_rows = schema.cards.size() - n_fixed == 1;
      while (next < cards.size() && !diagnostics_.limit_reached()) {
        if (single_card_rows && is_blank(cards[next]->text)) {
          ++next;
          continue;
        }
        group_start = block_.cards.size();
        for (std::size_t i = n_fixed; i < schema.cards.size() && next < cards.size(); ++i) {
          const CardSchema& c = schema.cards[i];
          if (c.condition && !c.condition(group())) continue;
          read(c);
        }
        if (next >= cards.size()) missing_cards(schema, n_fixed, schema.cards.size(), group_start, context, true);
      }
    }
    bool extra = false;
    for (; next < cards.size(); ++next)
      if (!is_blank(cards[next]->text)) {
        extra = true;
        diagnostics_.warning({*context.file, cards[next]->number, 1}, keyword_label_, "",
                             "card beyond the keyword's layout: kept as written, not interpreted",
                             std::string(trim(cards[next]->text)));
      }
    if (extra) block_.verbatim = true;  // the writer keeps the block as read, extra cards included
  }

  // Cards [from, to) of the schema that the block ended before: a warning (their fields take
  // their defaults), or, in a repeating group that has begun with real text, an error, since
  // the entity is incomplete. A trailing group of blank lines only is dropped without a word.
  void missing_cards(const KeywordSchema& schema, std::size_t from, std::size_t to, std::size_t group_start,
                     const CardContext& context, bool repeating) {
    const std::size_t have = block_.cards.size() - group_start;
    std::size_t expected = 0;
    for (std::size_t i = from; i < to; ++i) {
      const CardSchema& c = schema.cards[i];
      if (c.optional || (c.condition && !c.condition(std::span<const CardRecord>(block_.cards).subspan(group_start))))
        continue;
      if (expected++ < have) continue;
      if (repeating) {
        bool all_blank = true;
        for (std::size_t k = group_start; k < block_.cards.size(); ++k)
          for (const Value& v : block_.cards[k].values()) all_blank &= std::holds_alternative<std::monostate>(v);
        if (all_blank) {
          block_.cards.erase(block_.cards.begin() + static_cast<std::ptrdiff_t>(group_start), block_.cards.end());
          return;
        }
      }
      const int line = block_.cards.empty() ? block_.line : block_.cards.back().line();
      std::string fields;
      for (const auto& f : c.fields) fields += (fields.empty() ? "" : " ") + f.name;
      if (repeating)
        diagnostics_.error({*context.file, line, 1}, keyword_label_, c.fields.front().name,
                           "the keyword ends before this card (" + fields + ")");
      else
        diagnostics_.warning({*context.file, line, 1}, keyword_label_, c.fields.front().name,
                             "the keyword ends before this card (" + fields + "): its fields take their defaults");
      return;
    }
  }

  // --- *KEYWORD -------------------------------------------------------------------------------

  void apply_keyword_options(const FileState& state, std::string_view options, int line) {
    // LONG=Y / LONG=S / I10=Y on the *KEYWORD line set the main file's format. LS-DYNA ignores
    // them in include files (their format comes from the *INCLUDE suffix), and so do we.
    const std::string text = upper(options);
    CardFormat format = deck_.files()[static_cast<std::size_t>(state.index)].format;
    bool set = false;
    if (text.find("LONG=Y") != std::string::npos || text.find("LONG=S") != std::string::npos) {
      format = CardFormat::long_format;
      set = true;
    } else if (text.find("I10=Y") != std::string::npos) {
      format = CardFormat::i10;
      set = true;
    }
    if (!set) return;
    if (!state.is_main) {
      diagnostics_.warning({*state.path, line, 1}, "*KEYWORD", "",
                           "format option ignored in an include file: put the suffix on its *INCLUDE", std::string(options));
      return;
    }
    deck_.file(state.index).format = format;
  }

  // --- parameters -----------------------------------------------------------------------------

  void define_parameters(const FileState& state) {
    const bool local = block_.name.ends_with("_LOCAL");
    const bool expression = block_.name.starts_with("PARAMETER_EXPRESSION");
    for (const Line& line : block_.lines) {
      if (line.kind != LineKind::card || is_blank(line.text)) continue;
      std::vector<std::pair<FieldSlice, FieldSlice>> pairs;
      split_parameter_line(line.text, expression, pairs);
      for (const auto& [name_slice, value_slice] : pairs) {
        if (is_blank(name_slice.text)) continue;
        define_one(state, line.number, name_slice, value_slice, expression, local);
      }
    }
  }

  void split_parameter_line(std::string_view text, bool expression,
                            std::vector<std::pair<FieldSlice, FieldSlice>>& pairs) const {
    const int w = field_width(10, block_.format);
    if (expression) {  // PRMR (A10) + EXPRESSION (rest of the card)
      if (is_free_format(text)) {
        int depth = 0;
        for (std::size_t i = 0; i < text.size(); ++i) {
          if (text[i] == '(') ++depth;
          if (text[i] == ')') --depth;
          if (text[i] == ',' && depth == 0) {
            pairs.push_back({{text.substr(0, i), 1}, {text.substr(i + 1), static_cast<int>(i) + 2}});
            return;
          }
        }
      }
      const std::size_t cut = std::min<std::size_t>(text.size(), static_cast<std::size_t>(w));
      pairs.push_back({{text.substr(0, cut), 1}, {text.substr(cut), static_cast<int>(cut) + 1}});
      return;
    }
    std::vector<FieldSlice> slices;
    if (is_free_format(text)) {
      std::size_t start = 0;
      for (std::size_t i = 0; i <= text.size(); ++i)
        if (i == text.size() || text[i] == ',') {
          slices.push_back({text.substr(start, i - start), static_cast<int>(start) + 1});
          start = i + 1;
        }
    } else {
      for (std::size_t c = 0; c < text.size() && slices.size() < 8; c += static_cast<std::size_t>(w))
        slices.push_back({text.substr(c, static_cast<std::size_t>(w)), static_cast<int>(c) + 1});
    }
    for (std::size_t i = 0; i + 1 < slices.size() || i < slices.size(); i += 2)
      pairs.push_back({slices[i], i + 1 < slices.size() ? slices[i + 1] : FieldSlice{{}, 0}});
  }

  void define_one(const FileState& state, int line, const FieldSlice& name_slice,
                  const FieldSlice& value_slice, bool expression, bool local) {
    const std::string_view name_field = trim(name_slice.text);
    const SourceLocation where{*state.path, line, name_slice.column};
    Parameter p;
    const char type = static_cast<char>(std::toupper(static_cast<unsigned char>(name_field[0])));
    std::string_view name = trim(name_field.substr(1));
    if (type != 'R' && type != 'I' && type != 'C') {
      diagnostics_.error(where, keyword_label_, "prmr", "parameter type must be R, I or C, followed by the name",
                         std::string(name_field));
      return;
    }
    if (name.empty()) {
      diagnostics_.error(where, keyword_label_, "prmr", "parameter name missing after the type letter",
                         std::string(name_field));
      return;
    }
    p.name = std::string(name);
    p.type = type == 'R' ? ParameterType::real : type == 'I' ? ParameterType::integer : ParameterType::text;
    p.file_instance = state.instance;
    p.line = line;
    p.local = local;
    const std::string_view value_text = trim(value_slice.text);
    const SourceLocation value_where{*state.path, line, value_slice.column};
    if (expression) {
      std::string error;
      // The scope now, not the block's: earlier lines of the same block are visible.
      const auto value = evaluate_expression(value_text, deck_.parameters(), deck_.parameters().scope(state.instance), error);
      if (!value) {
        diagnostics_.error(value_where, keyword_label_, "expression", error, std::string(value_text));
        return;
      }
      if (p.type == ParameterType::text) p.value = format_real(*value, 20);
      else if (p.type == ParameterType::integer) {
        if (std::fabs(*value) > 9.0e18) {
          diagnostics_.error(value_where, keyword_label_, "expression", "value out of range for an integer parameter",
                             std::string(value_text));
          return;
        }
        p.value = static_cast<std::int64_t>(std::trunc(*value));
      }
      else p.value = *value;
    } else if (p.type == ParameterType::text) {
      p.value = std::string(value_text);
    } else {
      double real = 0.0;
      std::int64_t integer = 0;
      const bool ok = p.type == ParameterType::real ? parse_real(value_text, real) : parse_integer(value_text, integer);
      if (value_text.empty() || !ok) {
        diagnostics_.error(value_where, keyword_label_, "val",
                           value_text.empty() ? "parameter '" + p.name + "' has no value"
                                              : std::string(p.type == ParameterType::real ? "not a number" : "not an integer"),
                           std::string(value_text));
        return;
      }
      if (p.type == ParameterType::real) p.value = real;
      else p.value = integer;
    }
    if (const std::optional<Parameter> previous = deck_.parameters().define(std::move(p))) {
      diagnostics_.warning(where, keyword_label_, "prmr",
                           "parameter '" + std::string(name) + "' redefined (first defined at " +
                               deck_.files()[static_cast<std::size_t>(file_of_instance(previous->file_instance))].path +
                               ":" + std::to_string(previous->line) + "); the new value applies from here on",
                           std::string(name_field));
    }
  }

  int file_of_instance(int instance) const {
    for (std::size_t i = 0; i < deck_.files().size(); ++i)
      if (deck_.files()[i].instance == instance) return static_cast<int>(i);
    return 0;
  }

  // --- includes -------------------------------------------------------------------------------

  void process_include(const KeywordBlock& block, const FileState& state) {
    const fs::path here = fs::path(*state.path).parent_path();
    // File names may continue over up to three lines, each non-final one ending in " +".
    std::vector<std::pair<std::string, int>> names;
    std::string current;
    int first_line = 0;
    for (const Line& line : block.lines) {
      if (line.kind != LineKind::card) continue;
      std::string_view t = trim(line.text);
      if (t.empty() && current.empty()) continue;
      if (current.empty()) first_line = line.number;
      const bool continues = t.size() >= 2 && t.ends_with(" +");
      if (continues) t = trim(t.substr(0, t.size() - 1));
      current += std::string(t);
      if (!continues) {
        names.emplace_back(current, first_line);
        current.clear();
      }
    }
    if (!current.empty()) names.emplace_back(current, first_line);

    if (block.name == "INCLUDE_PATH" || block.name == "INCLUDE_PATH_RELATIVE") {
      const fs::path base = block.name == "INCLUDE_PATH" ? here : main_dir_;
      for (const auto& [dir, line] : names) include_dirs_.push_back(fs::path(dir).is_absolute() ? fs::path(dir) : base / dir);
      return;
    }
    if (!options_.follow_includes) return;
    for (const auto& [name, line] : names) read_included(block, name, line, state, -1);
  }

  // Card 1 is the file name (one line; LS-DYNA's " +" continuation is not read here), the other
  // cards were parsed with the schema; the transform is applied once the whole deck is read.
  void process_include_transform(const KeywordBlock& block, int block_index, const FileState& state) {
    const Line* name_line = nullptr;
    for (const Line& line : block.lines)
      if (line.kind == LineKind::card) {
        name_line = &line;
        break;
      }
    const std::string name = name_line ? std::string(trim(name_line->text)) : std::string();
    const SourceLocation where{*state.path, name_line ? name_line->number : block.line, 1};
    if (name.empty()) {
      diagnostics_.error(where, "*INCLUDE_TRANSFORM", "filename", "no file name (card 1)");
      return;
    }
    if (name.size() >= 2 && name.ends_with(" +")) {
      diagnostics_.error(where, "*INCLUDE_TRANSFORM", "filename",
                         "a file name continued on the next line (' +') is not supported here: give it on one line", name);
      return;
    }
    if (!options_.follow_includes) return;
    read_included(block, name, where.line, state, block_index);
  }

  // Reads the file `name` that `block` (an include keyword at `line` of the current file) names.
  void read_included(const KeywordBlock& block, const std::string& name, int line, const FileState& state,
                     int include_transform) {
    const fs::path here = fs::path(*state.path).parent_path();
    const CardFormat format = block.format_suffix ? block.format : deck_.files().front().format;
    const std::string keyword = "*" + block.name;
    const SourceLocation where{*state.path, line, 1};
    const fs::path found = find_include(name, here);
    std::error_code ec;
    if (found.empty()) {
      diagnostics_.error(where, keyword, "filename", "file not found (searched the including file's folder, "
                         "*INCLUDE_PATH folders, -I folders and the working directory)", name);
      return;
    }
    if (fs::is_directory(found, ec)) {
      diagnostics_.error(where, keyword, "filename", found.string() + " is a folder, not a file", name);
      return;
    }
    std::string key = fs::weakly_canonical(found, ec).string();
    if (ec) key = found.lexically_normal().string();
    if (std::find(open_files_.begin(), open_files_.end(), key) != open_files_.end()) {
      std::string cycle;
      for (const auto& f : open_files_) cycle += f + " -> ";
      diagnostics_.error(where, keyword, "filename", "include cycle: " + cycle + key, name);
      return;
    }
    detail::LineSource source(found.string());
    if (!source.ok()) {
      diagnostics_.error(where, keyword, "filename", "cannot open file", name);
      return;
    }
    open_files_.push_back(key);
    const std::string saved_label = keyword_label_;
    read_file(source, found.lexically_normal().string(), state.index, format, false, include_transform);
    keyword_label_ = saved_label;
    open_files_.pop_back();
  }

  // The first candidate that exists, a file or not (the caller says what is wrong with one that
  // is not).
  fs::path find_include(const std::string& name, const fs::path& here) const {
    const fs::path p(name);
    std::error_code ec;
    if (p.is_absolute()) return fs::exists(p, ec) ? p : fs::path();
    std::vector<fs::path> candidates{here / p};
    for (const auto& d : include_dirs_) candidates.push_back(d / p);
    for (const auto& d : options_.include_paths) candidates.push_back(fs::path(d) / p);
    candidates.push_back(p);
    for (const auto& c : candidates)
      if (fs::exists(c, ec)) return c;
    return {};
  }

 public:
  void note_main_file(const std::string& name) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(name, ec);
    open_files_.push_back(ec ? fs::path(name).lexically_normal().string() : canonical.string());
  }

 private:
  Deck& deck_;
  Diagnostics& diagnostics_;
  const ReadOptions& options_;
  KeywordBlock block_;
  BlockMode mode_ = BlockMode::opaque;
  std::string keyword_label_;
  std::string last_name_;
  ResolvedName last_resolved_;
  detail::MeshRowReader mesh_rows_;
  fs::path main_dir_;
  std::vector<fs::path> include_dirs_;
  std::vector<std::string> open_files_;
};

}  // namespace

std::string keyword_name(std::string_view header) { return parse_header(header, CardFormat::standard).name; }

Deck read_deck(const std::string& path, Diagnostics& diagnostics, const ReadOptions& options) {
  Deck deck;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {  // a pipe or a device is read as it comes
    diagnostics.error({path, 0, 0}, "", "", "is a folder, not a file");
    return deck;
  }
  detail::LineSource source(path);
  if (!source.ok()) {
    diagnostics.error({path, 0, 0}, "", "", "cannot open file");
    return deck;
  }
  DeckReader reader(deck, diagnostics, options);
  reader.note_main_file(path);
  reader.read_main(source, path);
  detail::apply_include_transforms(deck, diagnostics, options.follow_includes);
  return deck;
}

Deck read_deck_text(std::string_view text, const std::string& name, Diagnostics& diagnostics,
                    const ReadOptions& options) {
  Deck deck;
  detail::LineSource source(text);
  DeckReader reader(deck, diagnostics, options);
  reader.read_main(source, name);
  detail::apply_include_transforms(deck, diagnostics, options.follow_includes);
  return deck;
}

}  // namespace keyword
