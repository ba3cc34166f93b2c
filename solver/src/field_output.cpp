#include "solver/field_output.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <vector>

#include <hdf5.h>

namespace solver {
namespace {

void check(herr_t status, const char* what) {
  if (status < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
}

// Writes a dense 1D or 2D dataset of doubles or 64-bit integers.
template <class T>
void write_dataset(hid_t parent, const std::string& name, const T* data, hsize_t rows, hsize_t columns) {
  const hsize_t dims[2] = {rows, columns};
  const hid_t space = H5Screate_simple(columns > 1 ? 2 : 1, dims, nullptr);
  const hid_t type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
  const hid_t file_type = std::is_same_v<T, double> ? H5T_IEEE_F64LE : H5T_STD_I64LE;
  const hid_t set = H5Dcreate2(parent, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("HDF5: cannot create dataset " + name);
  check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write");
  H5Dclose(set);
  H5Sclose(space);
}

double von_mises(const std::array<double, 3>& s) {
  return std::sqrt(s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3.0 * s[2] * s[2]);
}

// Plastic strain, von Mises stress and the stress in XDMF's Tensor6 order (xx, xy, xz, yy, yz,
// zz) of solid points, written as `prefix`plastic_strain, `prefix`von_mises and `prefix`stress.
template <class PointOf>
void write_solid_points(hid_t group, const std::string& prefix, std::size_t count, PointOf&& point_of) {
  std::vector<double> eps(count), vm(count), stress(6 * count);
  for (std::size_t i = 0; i < count; ++i) {
    const SolidPointState& p = point_of(i);
    eps[i] = p.plastic_strain;
    const auto& sg = p.stress;
    const double mean = (sg[0] + sg[1] + sg[2]) / 3.0;
    vm[i] = std::sqrt(1.5 * ((sg[0] - mean) * (sg[0] - mean) + (sg[1] - mean) * (sg[1] - mean) + (sg[2] - mean) * (sg[2] - mean) +
                             2.0 * (sg[3] * sg[3] + sg[4] * sg[4] + sg[5] * sg[5])));
    const double tensor6[6] = {sg[0], sg[3], sg[5], sg[1], sg[4], sg[2]};
    for (std::size_t k = 0; k < 6; ++k) stress[6 * i + k] = tensor6[k];
  }
  write_dataset(group, prefix + "plastic_strain", eps.data(), count, 1);
  write_dataset(group, prefix + "von_mises", vm.data(), count, 1);
  write_dataset(group, prefix + "stress", stress.data(), count, 6);
}

}  // namespace

struct FieldOutput::Impl {
  std::filesystem::path folder;
  std::string name;  // of the two files: name.h5, name.xdmf
  const Model* model = nullptr;
  std::size_t n_particles = 0;
  hid_t file = -1;
  std::vector<double> times;

  void write_xdmf() const {
    const std::size_t n = model->n_nodes();
    std::string x = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
    auto item = [&](const std::string& path, std::size_t rows, std::size_t columns, const char* type = "Float") {
      std::string dims = std::to_string(rows);
      if (columns > 1) dims.append(" ").append(std::to_string(columns));
      std::string out = "<DataItem Format=\"HDF\" NumberType=\"";
      out.append(type).append("\" Precision=\"8\" Dimensions=\"").append(dims).append("\">").append(name).append(".h5:").append(path);
      return out.append("</DataItem>");
    };
    // One temporal collection per element family (ParaView shows each as a block), sharing the
    // nodal datasets of each frame.
    auto collection = [&](const char* family, const char* topology, const std::string& connectivity, std::size_t e,
                          std::size_t corners, auto&& cell_attributes) {
      if (e == 0) return;
      x += std::string("  <Grid Name=\"") + family + "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (std::size_t k = 0; k < times.size(); ++k) {
        const std::string frame = "/frames/" + std::to_string(k);
        char time[32];
        std::snprintf(time, sizeof time, "%.9g", times[k]);
        x += "   <Grid Name=\"frame " + std::to_string(k) + "\" GridType=\"Uniform\">\n";
        x += "    <Time Value=\"" + std::string(time) + "\"/>\n";
        const std::string per_element = corners == 1 ? " NodesPerElement=\"1\"" : "";
        x += std::string("    <Topology TopologyType=\"") + topology + "\" NumberOfElements=\"" + std::to_string(e) + "\"" +
             per_element + ">" + item(connectivity, e, corners, "Int") + "</Topology>\n";
        x += "    <Geometry GeometryType=\"XYZ\">" + item(frame + "/position", n, 3) + "</Geometry>\n";
        // Stress components are no vector: "Matrix" (or "Tensor6") keeps ParaView from offering a magnitude.
        auto attribute = [&](const std::string& name, const char* center, const std::string& path, std::size_t rows,
                             std::size_t columns, const char* type = "Float") {
          const bool is_stress = name.starts_with("stress");
          const char* kind = columns == 1 ? "Scalar" : columns == 6 ? "Tensor6" : columns == 3 && !is_stress ? "Vector" : "Matrix";
          x += "    <Attribute Name=\"" + name + "\" Center=\"" + center + "\" AttributeType=\"" + kind + "\">" +
               item(path, rows, columns, type) + "</Attribute>\n";
        };
        attribute("displacement", "Node", frame + "/displacement", n, 3);
        attribute("velocity", "Node", frame + "/velocity", n, 3);
        attribute("node id", "Node", "/mesh/node_id", n, 1, "Int");
        cell_attributes(attribute, frame, e);
        x += "   </Grid>\n";
      }
      x += "  </Grid>\n";
    };
    collection("shells", "Quadrilateral", "/mesh/connectivity", model->n_shells(), 4,
               [](auto& attribute, const std::string& frame, std::size_t e) {
                 attribute("shell id", "Cell", "/mesh/shell_id", e, 1, "Int");
                 attribute("part id", "Cell", "/mesh/part_id", e, 1, "Int");
                 attribute("thickness", "Cell", frame + "/thickness", e, 1);
                 for (const char* surface : {"mid", "top", "bottom"}) {
                   const std::string at(surface);
                   attribute("plastic strain " + at, "Cell", frame + "/plastic_strain_" + at, e, 1);
                   attribute("von Mises " + at, "Cell", frame + "/von_mises_" + at, e, 1);
                   attribute("stress " + at, "Cell", frame + "/stress_" + at, e, 3);
                 }
               });
    collection("solids", "Hexahedron", "/mesh/solid_connectivity", model->n_solids(), 8,
               [](auto& attribute, const std::string& frame, std::size_t e) {
                 attribute("solid id", "Cell", "/mesh/solid_id", e, 1, "Int");
                 attribute("part id", "Cell", "/mesh/solid_part_id", e, 1, "Int");
                 attribute("plastic strain", "Cell", frame + "/solid_plastic_strain", e, 1);
                 attribute("von Mises", "Cell", frame + "/solid_von_mises", e, 1);
                 attribute("stress", "Cell", frame + "/solid_stress", e, 6);
               });
    collection("particles", "Polyvertex", "/mesh/particle_node", n_particles, 1,
               [](auto& attribute, const std::string& frame, std::size_t e) {
                 attribute("part id", "Cell", "/mesh/particle_part_id", e, 1, "Int");
                 attribute("plastic strain", "Cell", frame + "/particle_plastic_strain", e, 1);
                 attribute("von Mises", "Cell", frame + "/particle_von_mises", e, 1);
                 attribute("stress", "Cell", frame + "/particle_stress", e, 6);
                 attribute("intact bonds", "Cell", frame + "/particle_intact_bonds", e, 1, "Int");
                 attribute("failed", "Cell", frame + "/particle_failed", e, 1, "Int");
               });
    x += " </Domain>\n</Xdmf>\n";
    const auto target = folder / (name + ".xdmf"), temporary = folder / ("." + name + ".xdmf.tmp");
    {
      std::ofstream out(temporary);
      out << x;
      if (!out) throw std::runtime_error("cannot write " + temporary.string());
    }
    std::filesystem::rename(temporary, target);
  }
};

FieldOutput::FieldOutput(const std::string& folder, const Model& model, const SpgParticles& particles, const std::string& name)
    : impl_(std::make_unique<Impl>()) {
  impl_->folder = folder;
  impl_->name = name;
  impl_->model = &model;
  impl_->n_particles = particles.size();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // failures are reported by exceptions, not printed
  const auto path = (std::filesystem::path(folder) / (name + ".h5")).string();
  impl_->file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (impl_->file < 0) throw std::runtime_error("cannot create " + path);
  const hid_t mesh = H5Gcreate2(impl_->file, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t frames = H5Gcreate2(impl_->file, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::size_t n = model.n_nodes();
  std::vector<double> xyz(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) xyz[3 * i + static_cast<std::size_t>(k)] = model.position[i][k];
  write_dataset(mesh, "coordinates", xyz.data(), n, 3);
  write_dataset(mesh, "node_id", model.node_id.data(), n, 1);
  // One element family's connectivity (zero-based node rows), ids and part ids.
  auto write_family = [&](const std::string& prefix, const auto& corners, const std::vector<std::int64_t>& ids,
                          const std::vector<int>& parts, const char* id_name) {
    constexpr std::size_t per = std::tuple_size_v<typename std::decay_t<decltype(corners)>::value_type>;
    const std::size_t count = ids.size();
    if (count == 0 && prefix == "solid_") return;  // a shell-less deck still gets its (empty) shell datasets
    std::vector<std::int64_t> connectivity(per * count), part(count);
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t k = 0; k < per; ++k) connectivity[per * i + k] = corners[i][k];
      part[i] = model.parts[static_cast<std::size_t>(parts[i])].id;
    }
    write_dataset(mesh, prefix + "connectivity", connectivity.data(), count, per);
    write_dataset(mesh, id_name, ids.data(), count, 1);
    write_dataset(mesh, prefix + "part_id", part.data(), count, 1);
  };
  write_family("", model.shell_nodes, model.shell_id, model.shell_part, "shell_id");
  write_family("solid_", model.solid_nodes, model.solid_id, model.solid_part, "solid_id");
  if (!particles.empty()) {  // each particle a vertex at its node
    std::vector<std::int64_t> node(particles.size()), part(particles.size());
    for (std::size_t p = 0; p < particles.size(); ++p)
      node[p] = particles.nodes()[p], part[p] = model.parts[static_cast<std::size_t>(particles.part(p))].id;
    write_dataset(mesh, "particle_node", node.data(), particles.size(), 1);
    write_dataset(mesh, "particle_part_id", part.data(), particles.size(), 1);
  }
  H5Gclose(mesh);
  H5Gclose(frames);
  check(H5Fflush(impl_->file, H5F_SCOPE_GLOBAL), "flush");
}

FieldOutput::~FieldOutput() {
  if (impl_ && impl_->file >= 0) H5Fclose(impl_->file);
}

int FieldOutput::n_frames() const { return static_cast<int>(impl_->times.size()); }

void FieldOutput::write_frame(double time, const Domain& domain) {
  const Model& model = *impl_->model;
  const std::size_t n = model.n_nodes(), e = model.n_shells();
  const std::string name = "frames/" + std::to_string(impl_->times.size());
  const hid_t group = H5Gcreate2(impl_->file, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (group < 0) throw std::runtime_error("HDF5: cannot create " + name);
  const double t = time;
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(group, "time", H5T_IEEE_F64LE, scalar, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_DOUBLE, &t);
  H5Aclose(attribute);
  H5Sclose(scalar);
  std::vector<double> position(3 * n), displacement(3 * n), velocity(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const auto j = 3 * i + static_cast<std::size_t>(k);
      position[j] = domain.positions()[i][k];
      displacement[j] = position[j] - model.position[i][k];
      velocity[j] = domain.velocities()[i][k];
    }
  write_dataset(group, "position", position.data(), n, 3);
  write_dataset(group, "displacement", displacement.data(), n, 3);
  write_dataset(group, "velocity", velocity.data(), n, 3);
  std::vector<double> thickness(e);
  for (std::size_t i = 0; i < e; ++i) thickness[i] = domain.element_states()[i].thickness;
  write_dataset(group, "thickness", thickness.data(), e, 1);
  // Per surface: the middle point (for an even count, the mean of the two around the mid-surface),
  // the outermost point on the top (zeta > 0) and on the bottom, as d3plot reports them.
  std::vector<double> eps(e), vm(e), stress(3 * e);
  for (const char* surface : {"mid", "top", "bottom"}) {
    const std::string at(surface);
    for (std::size_t i = 0; i < e; ++i) {
      const auto& points = domain.element_states()[i].points;
      const std::size_t np = points.size();
      const std::size_t lo = at == "mid" ? (np - 1) / 2 : at == "top" ? np - 1 : 0;
      const std::size_t hi = at == "mid" ? np / 2 : lo;
      std::array<double, 3> sigma{};
      for (std::size_t k = 0; k < 3; ++k) sigma[k] = 0.5 * (points[lo].stress[k] + points[hi].stress[k]);
      eps[i] = 0.5 * (points[lo].plastic_strain + points[hi].plastic_strain);
      vm[i] = von_mises(sigma);
      for (std::size_t k = 0; k < 3; ++k) stress[3 * i + k] = sigma[k];
    }
    write_dataset(group, "plastic_strain_" + at, eps.data(), e, 1);
    write_dataset(group, "von_mises_" + at, vm.data(), e, 1);
    write_dataset(group, "stress_" + at, stress.data(), e, 3);
  }
  if (model.n_solids() > 0)
    write_solid_points(group, "solid_", model.n_solids(), [&](std::size_t i) -> const SolidPointState& { return domain.solid_states()[i].point; });
  const SpgParticles& particles = domain.particles();
  if (!particles.empty()) {
    write_solid_points(group, "particle_", particles.size(), [&](std::size_t p) -> const SolidPointState& { return particles.point(p); });
    std::vector<std::int64_t> bonds(particles.size()), failed(particles.size());
    for (std::size_t p = 0; p < particles.size(); ++p) bonds[p] = particles.intact_bonds(p), failed[p] = particles.failed(p) ? 1 : 0;
    write_dataset(group, "particle_intact_bonds", bonds.data(), particles.size(), 1);
    write_dataset(group, "particle_failed", failed.data(), particles.size(), 1);
  }
  H5Gclose(group);
  check(H5Fflush(impl_->file, H5F_SCOPE_GLOBAL), "flush");
  impl_->times.push_back(time);
  impl_->write_xdmf();
}

}  // namespace solver
