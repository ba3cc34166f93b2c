#include "batch/input_hash.hpp"

#include <algorithm>
#include <fstream>
#include <vector>

#include <fmt/format.h>

namespace batch {

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::optional<std::uint64_t> hash_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::uint64_t hash = fnv1a({});
  std::vector<char> block(1 << 20);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    hash = fnv1a({block.data(), static_cast<std::size_t>(in.gcount())}, hash);
  }
  if (in.bad()) return std::nullopt;
  return hash;
}

std::optional<std::uint64_t> hash_folder(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (entry.is_regular_file()) files.push_back(entry.path());
  if (ec) return std::nullopt;
  std::sort(files.begin(), files.end());
  std::uint64_t hash = fnv1a({});
  for (const auto& file : files) {
    const std::optional<std::uint64_t> bytes = hash_file(file);
    if (!bytes) return std::nullopt;
    hash = fnv1a(file.filename().string() + '\n' + to_hex(*bytes) + '\n', hash);
  }
  return hash;
}

std::string to_hex(std::uint64_t hash) { return fmt::format("{:016x}", hash); }

}  // namespace batch
