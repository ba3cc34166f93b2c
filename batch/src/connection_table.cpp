#include "batch/connection_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <utility>

#include <fmt/format.h>

namespace batch {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// The row part of a line: what comes before a '#' comment.
std::string_view row_part(std::string_view line) { return line.substr(0, line.find('#')); }

std::vector<std::string_view> split(std::string_view row) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = row.find(',', start);
    fields.push_back(row.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

bool is_csv_file(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".csv";
}

ConnectionTable ConnectionTable::read(const std::filesystem::path& file, std::vector<InputProblem>& problems) {
  ConnectionTable table;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    problems.push_back({file.string(), 0, "", "cannot read the file"});
    return table;
  }
  bool first_row = true;
  for (std::string line; std::getline(in, line);) {
    table.lines_.push_back(line);
    std::string_view row = row_part(line);
    if (table.lines_.size() == 1 && row.starts_with("\xEF\xBB\xBF")) row.remove_prefix(3);  // a UTF-8 byte order mark
    if (trim(row).empty()) continue;
    const std::string_view id_text = trim(split(row).front());
    if (std::exchange(first_row, false) && id_text.size() >= 2 && std::tolower(static_cast<unsigned char>(id_text[0])) == 'i' &&
        std::tolower(static_cast<unsigned char>(id_text[1])) == 'd')
      continue;  // the header row
    std::int64_t id = 0;
    const auto [end, ec] = std::from_chars(id_text.data(), id_text.data() + id_text.size(), id);
    if (id_text.empty()) continue;  // an id jointgen assigns: no case can name it
    if (ec != std::errc() || end != id_text.data() + id_text.size())
      problems.push_back({file.string(), static_cast<int>(table.lines_.size()), "id", fmt::format("'{}' is not a joint id", id_text)});
    else
      table.row_of_id_[id] = table.lines_.size() - 1;
  }
  return table;
}

std::string ConnectionTable::with_entries(const std::map<std::int64_t, JointEntryName>& entries) const {
  std::vector<std::string> lines = lines_;
  for (const auto& [id, entry] : entries) {
    std::string& line = lines.at(row_of_id_.at(id));
    const std::size_t hash = line.find('#');
    const std::string comment = hash == std::string::npos ? "" : line.substr(hash);
    std::vector<std::string_view> fields = split(row_part(line));
    std::string row;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (k > 0) row += ',';
      row += k == 1 ? entry.family : k == 2 ? entry.size : std::string(fields[k]);
    }
    // A row short of a size column (jointgen refuses it anyway) gets one.
    if (fields.size() == 2) row += "," + entry.size;
    line = row + comment;
  }
  std::string text;
  for (const std::string& line : lines) text += line + '\n';
  return text;
}

}  // namespace batch
