#include "solver/results_folder.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <system_error>

namespace solver {

namespace fs = std::filesystem;

bool is_run_output(const std::string& name) {
  static constexpr std::array<const char*, 7> fixed{run_file::messages, run_file::glstat,  run_file::nodout, run_file::bndout,
                                                    run_file::domains,  run_file::jntforc, kManifestName};
  if (std::find(fixed.begin(), fixed.end(), name) != fixed.end()) return true;
  static const std::regex fields(R"(\.?fields(_meso_[0-9]+)?\.(h5|xdmf)(\.tmp)?)");
  return std::regex_match(name, fields);
}

namespace {

// The names a manifest lists; a line that is not a plain file name (a comment, a path, "..") is
// skipped: a manifest edited by hand cannot send the removal out of the folder.
std::vector<std::string> read_manifest(const fs::path& manifest) {
  std::vector<std::string> names;
  std::ifstream in(manifest);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#' || line == "." || line == ".." || line.find('/') != std::string::npos) continue;
    names.push_back(line);
  }
  return names;
}

}  // namespace

FolderPreparation prepare_results_folder(const fs::path& folder, bool overwrite) {
  FolderPreparation result;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) {
    result.ok = false;
    result.error = "cannot create the results folder " + folder.string() + (ec ? ": " + ec.message() : ": it is not a folder");
    return result;
  }
  const fs::path manifest = folder / kManifestName;
  std::vector<std::string> doomed;
  if (fs::is_regular_file(manifest)) {
    doomed = read_manifest(manifest);
    doomed.emplace_back(kManifestName);
  } else {
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec))
      if (entry.is_regular_file() && is_run_output(entry.path().filename().string())) doomed.push_back(entry.path().filename().string());
    std::sort(doomed.begin(), doomed.end());
    if (!doomed.empty() && !overwrite) {
      result.ok = false;
      result.error = folder.string() + " holds results without a manifest (" + kManifestName + ") of the run that wrote them: " + doomed.front() +
                     (doomed.size() > 1 ? " and " + std::to_string(doomed.size() - 1) + " more" : std::string()) +
                     "; give --overwrite to replace them, or another folder";
      return result;
    }
  }
  for (const std::string& name : doomed) {
    const fs::path file = folder / name;
    if (!fs::is_regular_file(fs::symlink_status(file, ec))) continue;  // gone, a folder or a link: not the run's file
    if (!fs::remove(file, ec) || ec) {
      result.ok = false;
      result.error = "cannot remove " + file.string() + " of the earlier run: " + ec.message();
      return result;
    }
    if (name != kManifestName) result.removed.push_back(name);
  }
  return result;
}

void write_manifest(const fs::path& folder, const std::vector<std::string>& names) {
  std::ofstream out(folder / kManifestName);
  out << "# the files twoscale run wrote into this folder: the next run into it removes them\n";
  for (const std::string& name : names) out << name << '\n';
  if (!out.flush()) throw std::runtime_error("cannot write " + (folder / kManifestName).string());
}

}  // namespace solver
