#include "batch/deck_template.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

#include <fmt/format.h>

#include "keyword/card_parser.hpp"
#include "keyword/reader.hpp"

namespace batch {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

struct Slice {
  std::size_t begin = 0, size = 0;  // in the line; may lie past its end (a blank field)
};

// The (name, value) slices of one *PARAMETER card, as the keyword reader cuts them: fixed fields of
// `width` (8 of them: four pairs) or comma-separated entries; for an expression, the name field
// and the rest of the card.
std::vector<std::pair<Slice, Slice>> parameter_pairs(std::string_view text, std::size_t width, bool expression) {
  std::vector<std::pair<Slice, Slice>> pairs;
  const bool free = keyword::is_free_format(text);
  if (expression) {
    std::size_t cut = std::min(text.size(), width), skip = 0;
    if (free) {
      int depth = 0;
      for (std::size_t i = 0; i < text.size(); ++i) {
        depth += text[i] == '(' ? 1 : text[i] == ')' ? -1 : 0;
        if (text[i] == ',' && depth == 0) {
          cut = i, skip = 1;
          break;
        }
      }
    }
    pairs.push_back({{0, cut}, {cut + skip, std::string_view::npos}});
    return pairs;
  }
  std::vector<Slice> slices;
  if (free) {
    for (std::size_t start = 0, i = 0; i <= text.size(); ++i)
      if (i == text.size() || text[i] == ',') slices.push_back({start, i - start}), start = i + 1;
  } else {
    for (std::size_t c = 0; slices.size() < 8 && (c < text.size() || slices.size() % 2 == 1); c += width) slices.push_back({c, width});
  }
  for (std::size_t i = 0; i < slices.size(); i += 2)
    pairs.push_back({slices[i], i + 1 < slices.size() ? slices[i + 1] : Slice{text.size(), 0}});
  return pairs;
}

std::string_view slice_text(std::string_view line, Slice s) {
  if (s.begin >= line.size()) return {};
  return line.substr(s.begin, s.size);
}

}  // namespace

DeckTemplate DeckTemplate::read(const fs::path& main_file, std::vector<InputProblem>& problems) {
  DeckTemplate deck;
  deck.main_file_ = fs::absolute(main_file);
  if (!std::ifstream(main_file, std::ios::binary)) {
    problems.push_back({main_file.string(), 0, "", "cannot read the deck"});
    return deck;
  }
  // Errors in the deck are jointgen's and the solver's to report, with the includes it reads.
  keyword::Diagnostics ignored;
  keyword::ReadOptions options;
  options.keep_mesh_text = false, options.follow_includes = false;
  const keyword::Deck read = keyword::read_deck(main_file.string(), ignored, options);
  const fs::path folder = deck.main_file_.parent_path();
  for (const keyword::KeywordBlock& block : read.blocks()) {
    if (block.file != 0) continue;
    const std::string& name = block.name;
    if (name == "PARAMETER" || name == "PARAMETER_LOCAL" || name == "PARAMETER_EXPRESSION" || name == "PARAMETER_EXPRESSION_LOCAL") {
      const bool expression = name.starts_with("PARAMETER_EXPRESSION");
      const auto width = static_cast<std::size_t>(keyword::field_width(10, block.format));
      for (const keyword::Line& line : block.lines) {
        if (line.kind != keyword::LineKind::card) continue;
        const bool free = keyword::is_free_format(line.text);
        for (const auto& [name_slice, value_slice] : parameter_pairs(line.text, width, expression)) {
          const std::string_view field = trim(slice_text(line.text, name_slice));
          if (field.size() < 2) continue;  // blank (or broken: the reader says so)
          const char type = static_cast<char>(std::toupper(static_cast<unsigned char>(field[0])));
          if (type != 'R' && type != 'I' && type != 'C') continue;
          deck.sites_.push_back({std::string(trim(field.substr(1))), type, line.number, value_slice.begin,
                                 free || expression ? 0 : value_slice.size, expression});
        }
      }
    } else if (name == "INCLUDE" || name == "INCLUDE_PATH" || name == "INCLUDE_PATH_RELATIVE") {
      // A name may go on over lines ending in " +"; the copy gets it whole on its first line.
      std::string current;
      std::vector<int> numbers;
      for (const keyword::Line& line : block.lines) {
        if (line.kind != keyword::LineKind::card) continue;
        std::string_view t = trim(line.text);
        if (t.empty() && current.empty()) continue;
        const bool continues = t.size() >= 2 && t.ends_with(" +");
        if (continues) t = trim(t.substr(0, t.size() - 1));
        current += std::string(t), numbers.push_back(line.number);
        if (continues) continue;
        const fs::path p(current), absolute = (folder / p).lexically_normal();
        std::error_code ec;
        // An *INCLUDE not in the deck's folder was found through an include path: it stays
        // relative and is looked for there (the paths themselves are made absolute).
        if (!p.is_absolute() && (name != "INCLUDE" || fs::is_regular_file(absolute, ec))) {
          deck.include_lines_[numbers.front()] = absolute.string();
          for (std::size_t k = 1; k < numbers.size(); ++k) deck.include_lines_[numbers[k]] = std::nullopt;
        }
        current.clear(), numbers.clear();
      }
    }
  }
  return deck;
}

std::vector<const DeckTemplate::ParameterSite*> DeckTemplate::sites_of(const std::string& name) const {
  std::vector<const ParameterSite*> found;
  for (const ParameterSite& s : sites_)
    if (lower(s.name) == lower(name)) found.push_back(&s);
  return found;
}

std::optional<std::string> DeckTemplate::value_text(const ParameterSite& site, const ParameterValue& value, std::string& why) {
  std::string text;
  if (site.type == 'C') {
    if (const auto* s = std::get_if<std::string>(&value.value)) text = *s;
    else if (const auto* i = std::get_if<std::int64_t>(&value.value)) text = std::to_string(*i);
    else text = fmt::format("{}", std::get<double>(value.value));
  } else if (const auto* s = std::get_if<std::string>(&value.value)) {
    why = std::string("must be ") + (site.type == 'I' ? "an integer" : "a number") + ", not \"" + *s + "\"";
    return std::nullopt;
  } else if (site.type == 'I') {
    const auto* i = std::get_if<std::int64_t>(&value.value);
    if (!i) {
      why = "must be an integer (the deck's parameter is of type I)";
      return std::nullopt;
    }
    text = std::to_string(*i);
  } else if (const auto* i = std::get_if<std::int64_t>(&value.value)) {
    text = std::to_string(*i) + ".0";
  } else {
    text = fmt::format("{}", std::get<double>(value.value));  // the shortest text that reads back the same
    if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  }
  if (site.width > 0 && text.size() > site.width) {
    why = "'" + text + "' needs " + std::to_string(text.size()) + " columns, the deck's field has " + std::to_string(site.width) +
          " (give fewer digits)";
    return std::nullopt;
  }
  return text;
}

void DeckTemplate::check(const CaseDefinition& c, const std::string& at, const fs::path& cases_file,
                         std::vector<InputProblem>& problems) const {
  for (const auto& [name, value] : c.parameters) {
    const std::string field = at + ".parameters." + name;
    const std::vector<const ParameterSite*> sites = sites_of(name);
    if (sites.empty()) {
      problems.push_back({cases_file.string(), value.line, field,
                          "the deck " + main_file_.string() + " defines no parameter '" + name + "' (in its main file's *PARAMETER cards)"});
      continue;
    }
    for (const ParameterSite* site : sites) {
      std::string why;
      if (!value_text(*site, value, why))
        problems.push_back({cases_file.string(), value.line, field,
                            why + " (" + std::string(1, site->type) + " " + site->name + " at " + main_file_.string() + ":" +
                                std::to_string(site->line) + ")"});
    }
  }
}

std::string DeckTemplate::write(const std::map<std::string, ParameterValue>& parameters, const fs::path& out) const {
  // Each edited line's new text, its value fields replaced right to left (free format shifts).
  std::map<int, std::vector<std::pair<const ParameterSite*, std::string>>> edits;
  for (const auto& [name, value] : parameters)
    for (const ParameterSite* site : sites_of(name)) {
      std::string why;
      edits[site->line].emplace_back(site, value_text(*site, value, why).value_or(""));
    }
  std::ifstream in(main_file_, std::ios::binary);
  const fs::path temporary = out.string() + ".tmp";
  std::ofstream file(temporary, std::ios::binary);
  if (!in || !file) return "cannot copy " + main_file_.string() + " to " + out.string();
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const bool cr = !line.empty() && line.back() == '\r';
    if (cr) line.pop_back();
    if (const auto include = include_lines_.find(number); include != include_lines_.end()) {
      if (!include->second) continue;
      line = *include->second;
    }
    if (auto edit = edits.find(number); edit != edits.end()) {
      auto& fields = edit->second;
      std::sort(fields.begin(), fields.end(), [](const auto& a, const auto& b) { return a.first->column > b.first->column; });
      for (const auto& [site, text] : fields) {
        if (line.size() < site->column) line.resize(site->column, ' ');
        if (site->width > 0) {  // right-aligned in its columns
          const std::string padded = fmt::format("{:>{}}", text, site->width);
          line.replace(site->column, std::min(site->width, line.size() - site->column), padded);
        } else {  // the rest of the card (an expression), or up to the next comma (free format)
          const std::size_t end = site->to_end ? std::string::npos : line.find(',', site->column);
          line.replace(site->column, end == std::string::npos ? std::string::npos : end - site->column, text);
        }
      }
    }
    file << line << (cr ? "\r" : "") << (in.eof() ? "" : "\n");
  }
  file.close();
  if (!file) return "cannot write " + temporary.string();
  std::error_code ec;
  fs::rename(temporary, out, ec);
  return ec ? "cannot rename " + temporary.string() + ": " + ec.message() : "";
}

}  // namespace batch
