#include "installation/locate.hpp"

#include <cstdlib>
#include <system_error>
#include <utility>
#include <vector>

#ifndef TWOSCALE_DATA_FROM_BIN
#error "TWOSCALE_DATA_FROM_BIN (the installed data folder, relative to the installed executables) must be defined by the build"
#endif
#ifndef TWOSCALE_BUILD_TREE_BIN
#error "TWOSCALE_BUILD_TREE_BIN (the build tree's executables' folder) must be defined by the build"
#endif

namespace installation {
namespace fs = std::filesystem;

namespace {

struct Place {
  fs::path path;
  std::string origin;  ///< why it was looked in, for the message
};

// Only an executable of the build tree may fall back to the source tree: an installed one that
// found its own data missing must say so, not read a checkout that happens to exist.
bool runs_from_build_tree(const fs::path& executable_folder) {
  std::error_code ec;
  return !executable_folder.empty() && fs::equivalent(executable_folder, TWOSCALE_BUILD_TREE_BIN, ec);
}

std::vector<Place> places(const InstalledItem& item) {
  if (const char* value = std::getenv(item.variable.c_str()); value && *value) return {{value, item.variable}};
  std::vector<Place> found;
  const fs::path bin = executable_folder();
  if (!bin.empty()) found.push_back({(bin / TWOSCALE_DATA_FROM_BIN / item.installed).lexically_normal(), "installed, beside " + bin.string()});
  if (runs_from_build_tree(bin)) found.push_back({item.build_tree, "the build tree's"});
  return found;
}

}  // namespace

fs::path locate(const InstalledItem& item) {
  const std::vector<Place> candidates = places(item);
  for (const Place& p : candidates)
    if (item.usable(p.path)) return p.path;
  std::string message = item.what + " (" + item.holds + ") not found; looked in:";
  for (const Place& p : candidates) message += "\n  " + p.path.string() + " (" + p.origin + ")";
  if (candidates.empty()) message += "\n  nowhere: the running executable's folder cannot be read (/proc/self/exe)";
  message += "\nset " + item.variable + " to " + item.holds;
  throw NotFound(message);
}

fs::path executable_folder() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self.parent_path();
}

bool folder_has_files_ending(const fs::path& folder, const std::string& extension) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == extension && it->is_regular_file(ec)) return true;
  return false;
}

}  // namespace installation
