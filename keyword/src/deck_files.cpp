#include "keyword/deck_files.hpp"

#include <system_error>

namespace keyword {

namespace fs = std::filesystem;

std::string deck_file_at(const Deck& deck, const fs::path& target) {
  std::error_code ec;
  if (!fs::exists(target, ec)) return {};  // a file that is not there cannot have been read
  for (const SourceFile& f : deck.files())
    if (fs::equivalent(f.path, target, ec)) return f.path;  // same device and inode: links too
  return {};
}

std::vector<std::string> deck_files_under(const Deck& deck, const fs::path& folder) {
  std::vector<std::string> inside;
  std::error_code ec;
  const fs::path root = fs::canonical(folder, ec);
  if (ec) return inside;
  for (const SourceFile& f : deck.files()) {
    const fs::path file = fs::canonical(f.path, ec);
    if (ec) continue;
    // `file` lies under `root` when the relative path does not climb out of it.
    const fs::path relative = file.lexically_relative(root);
    if (!relative.empty() && *relative.begin() != "..") inside.push_back(f.path);
  }
  return inside;
}

}  // namespace keyword
