#include "mesh_library.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string_view>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "joint_writer.hpp"

namespace jointgen {
namespace {

// A mesh's connectivity: meshes that may be the same have equal ones (their nodes may differ by
// the round-off of where their sheets were found).
std::size_t connectivity_hash(const LocalMesh& mesh) {
  const auto& h = mesh.hexahedra;
  return std::hash<std::string_view>{}(std::string_view(reinterpret_cast<const char*>(h.data()), h.size() * sizeof(h.front()))) ^
         mesh.nodes.size();
}

// Whether `a` and `b` are one mesh: the same connectivity, every node within `tolerance`.
bool same_mesh(const LocalMesh& a, const LocalMesh& b, double tolerance) {
  if (a.nodes.size() != b.nodes.size() || a.hexahedra != b.hexahedra) return false;
  for (std::size_t n = 0; n < a.nodes.size(); ++n)
    for (std::size_t k = 0; k < 3; ++k)
      if (std::fabs(a.nodes[n][k] - b.nodes[n][k]) > tolerance) return false;
  return true;
}

// `value` in a long-format column (20 wide): as many significant digits as fit, up to 17.
std::string long_column(double value) {
  for (int digits = 17; digits > 6; --digits) {
    const std::string text = fmt::format("{:.{}g}", value + 0.0, digits);
    if (text.size() < 20) return fmt::format("{:>20}", text);
  }
  return fmt::format("{:20.6g}", value);
}

}  // namespace

const std::string& MeshLibrary::file_for(const LocalMesh& mesh) {
  const std::size_t hash = connectivity_hash(mesh);
  const auto [from, to] = by_hash_.equal_range(hash);
  for (auto it = from; it != to; ++it)
    if (same_mesh(meshes_[it->second], mesh, kSameNode)) return names_[it->second];
  const std::string name = "mesh_" + std::to_string(meshes_.size() + 1) + ".k";
  std::string text =
      "*KEYWORD\n$ a joint's mesh in its own frame (z along its axis), ids from 1: each joint_N.k that includes it\n"
      "$ moves it into place and offsets its ids (*INCLUDE_TRANSFORM)\n";
  append_mesh(mesh, JointFrame::identity(), FreeIds{}, text);
  text += "*END\n";
  std::ofstream file(folder_ / name);
  file << text;
  file.close();
  if (!file) throw std::runtime_error("cannot write " + (folder_ / name).string());
  by_hash_.emplace(hash, meshes_.size());
  meshes_.push_back(mesh);
  names_.push_back(name);
  return names_.back();
}

std::string mesh_instance(const std::string& file, const JointFrame& frame, const FreeIds& first, std::int64_t tranid) {
  Eigen::Matrix3d rotation;
  for (int k = 0; k < 3; ++k) {
    rotation(k, 0) = frame.u[static_cast<std::size_t>(k)];
    rotation(k, 1) = frame.v[static_cast<std::size_t>(k)];
    rotation(k, 2) = frame.axis[static_cast<std::size_t>(k)];
  }
  const Eigen::AngleAxisd turn(rotation);
  // Long format (20 columns), up to 17 digits: the turn and the shift as exact as the frame.
  std::string text = fmt::format("*DEFINE_TRANSFORMATION +\n$             TRANID\n{:20d}\n$ the mesh's axes turned to the joint's, then moved to its origin\n", tranid);
  if (turn.angle() != 0.0) {
    text += fmt::format("{:<20}", "ROTATE");
    for (double a : {turn.axis()[0], turn.axis()[1], turn.axis()[2], 0.0, 0.0, 0.0, turn.angle() * (180.0 / 3.14159265358979323846)}) text += long_column(a);
    text += '\n';
  }
  text += fmt::format("{:<20}", "TRANSL");
  for (double a : frame.origin) text += long_column(a);
  text += '\n';
  text += fmt::format("*INCLUDE_TRANSFORM\n{}\n$   IDNOFF    IDEOFF    IDPOFF    IDMOFF    IDSOFF    IDFOFF    IDDOFF\n"
                      "{:10d}{:10d}{:10d}         0         0         0         0\n$   IDROFF\n         0\n"
                      "$   FCTMAS    FCTTIM    FCTLEN\n       1.0       1.0       1.0\n$   TRANID\n{:10d}\n",
                      file, first.node - 1, first.element - 1, first.part - 1, tranid);
  return text;
}

}  // namespace jointgen
