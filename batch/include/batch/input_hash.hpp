#pragma once
// What decides whether a case must run again: a 64-bit FNV-1a hash of its inputs (the case's
// definition as resolved, the base deck's main file, the connection file, the joint database's
// files when a folder is given). Not cryptographic: it only tells a changed input from an
// unchanged one.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace batch {

/// FNV-1a 64 of `bytes`, continuing from `hash` (start with the offset basis, the default).
[[nodiscard]] std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ULL);

/// FNV-1a 64 of a file's bytes, read in blocks; nullopt when it cannot be read.
[[nodiscard]] std::optional<std::uint64_t> hash_file(const std::filesystem::path& file);

/// FNV-1a 64 over the regular files of `folder` (not its subfolders), in name order, each
/// file's name and bytes; nullopt when one cannot be read.
[[nodiscard]] std::optional<std::uint64_t> hash_folder(const std::filesystem::path& folder);

/// 16 lower-case hex digits.
[[nodiscard]] std::string to_hex(std::uint64_t hash);

}  // namespace batch
