#include "joint_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

namespace jointgen {
namespace {

// Fixed columns, right-aligned: the bulk of a joint's text is nodes and hexahedra, written
// through to_chars (a third of the time fmt's format strings take).
void column(std::string& out, std::int64_t value, int width) {
  char buffer[24];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  const auto length = static_cast<int>(end - buffer);
  if (length < width) out.append(static_cast<std::size_t>(width - length), ' ');
  out.append(buffer, end);
}
void column(std::string& out, double value, int width) {  // %16.9g
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value + 0.0, std::chars_format::general, 9).ptr;
  const auto length = static_cast<int>(end - buffer);
  if (length < width) out.append(static_cast<std::size_t>(width - length), ' ');
  out.append(buffer, end);
}

}  // namespace

JointFrame JointFrame::about(const Vec& origin, const Vec& axis) {
  auto cross = [](const Vec& a, const Vec& b) { return Vec{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; };
  auto unit = [](const Vec& a) {
    const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return Vec{a[0] / l, a[1] / l, a[2] / l};
  };
  JointFrame f;
  f.origin = origin, f.axis = unit(axis);
  f.u = unit(std::fabs(f.axis[0]) < 0.9 ? cross(f.axis, Vec{1.0, 0.0, 0.0}) : cross(f.axis, Vec{0.0, 1.0, 0.0}));
  f.v = cross(f.axis, f.u);
  return f;
}

JointFrame JointFrame::of_layers(const std::vector<FlangeLayer>& layers) {
  Vec axis{0.0, 0.0, 0.0};
  for (const FlangeLayer& l : layers)
    for (std::size_t k = 0; k < 3; ++k) axis[k] += l.normal[k];
  return about(layers.front().point, axis);
}

void JointWriter::finish(std::int64_t id, const std::vector<std::int64_t>& meso_parts, const std::vector<Band>& bands, const JointFrame& frame,
                         JointKeywords& joint) {
  meso_domain(id, meso_parts);
  for (std::size_t k = 0; k < bands.size(); ++k) {
    coupling(100 * id + static_cast<std::int64_t>(k) + 1, id, bands[k].first, bands[k].second);
    joint.coupling_points += bands[k].second.size();
  }
  joint.keywords = std::move(text_);
  joint.nodes = mesh_.nodes.size(), joint.hexahedra = mesh_.hexahedra.size();
  joint.mesh = std::move(mesh_);
  joint.frame = frame;
}

void append_mesh(const LocalMesh& mesh, const JointFrame& frame, const FreeIds& first, std::string& out) {
  out.reserve(out.size() + 16 + 57 * mesh.nodes.size() + 81 * mesh.hexahedra.size());
  out += "*NODE\n";
  for (std::size_t k = 0; k < mesh.nodes.size(); ++k) {
    column(out, first.node + static_cast<std::int64_t>(k), 8);
    for (double c : frame.place(mesh.nodes[k])) column(out, c, 16);
    out += '\n';
  }
  out += "*ELEMENT_SOLID\n";
  for (std::size_t e = 0; e < mesh.hexahedra.size(); ++e) {
    const LocalMesh::Hexahedron& h = mesh.hexahedra[e];
    column(out, first.element + static_cast<std::int64_t>(e), 8);
    column(out, first.part + h.part - 1, 8);
    for (std::int64_t n : h.nodes) column(out, first.node + n - 1, 8);
    out += '\n';
  }
}

void JointWriter::id_list(const std::vector<std::int64_t>& list) {
  for (std::size_t k = 0; k < list.size(); ++k) {
    column(text_, list[k], 10);
    if (k % 8 == 7 || k + 1 == list.size()) text_ += '\n';
  }
}

void JointWriter::part(std::int64_t pid, std::string_view title, std::int64_t section, std::int64_t material) {
  keyword("PART");
  card("{}", title);
  card("{:10d}{:10d}{:10d}", pid, section, material);
}

std::int64_t JointWriter::set(std::string_view kind, const std::vector<std::int64_t>& members) {
  const std::int64_t id = ids_.set++;
  fmt::format_to(std::back_inserter(text_), "*SET_{}_LIST\n{:10d}\n", kind, id);
  id_list(members);
  return id;
}

void JointWriter::sheet_contacts(const std::vector<std::vector<std::int64_t>>& sheet_parts, double friction) {
  for (std::size_t k = 0; k + 1 < sheet_parts.size(); ++k) {
    const std::int64_t first = set("PART", sheet_parts[k]), second = set("PART", sheet_parts[k + 1]);
    keyword("CONTACT_AUTOMATIC_SURFACE_TO_SURFACE");
    card("$     SSID      MSID     SSTYP     MSTYP");
    card("{:10d}{:10d}{:10d}{:10d}", first, second, 2, 2);
    card("$       FS        FD");
    card("{:10.4g}{:10.4g}", friction, friction);
    card("$      SFS       SFM");
    card("{:10.4g}{:10.4g}", 1.0, 1.0);
  }
}

std::int64_t JointWriter::spg_section(const database::SpgSettings& spg, double fs) {
  const std::int64_t id = ids_.section++;
  keyword("SECTION_SOLID_SPG");
  card("{:10d}{:10d}", id, 47);
  card("$       DX        DY        DZ   ISPLINE    KERNEL         -    SMSTEP");
  card("{:10.4g}{:10.4g}{:10.4g}{:10d}{:10d}{:10.4g}{:10d}", spg.dx, spg.dx, spg.dx, 0, spg.kernel, 0.0, 15);
  card("$     IDAM        FS   STRETCH       ITB");
  card("{:10d}{:10.4g}{:10.4g}{:10d}", 1, fs, 0.0, 3);
  return id;
}

std::int64_t JointWriter::material(const database::Material& m) {
  const std::int64_t id = ids_.material++;
  keyword("MAT_PLASTIC_KINEMATIC");
  card("$      MID        RO         E        PR      SIGY      ETAN      BETA");
  card("{:10d}{:10.4g}{:10.6g}{:10.4g}{:10.6g}{:10.6g}{:10.4g}", id, m.density, m.youngs_modulus, m.poisson_ratio, m.yield_stress, m.tangent_modulus, 0.0);
  return id;
}

std::int64_t JointWriter::solid_section() {
  const std::int64_t id = ids_.section++;
  keyword("SECTION_SOLID");
  card("{:10d}{:10d}", id, 1);
  return id;
}

void JointWriter::meso_domain(std::int64_t did, const std::vector<std::int64_t>& parts) {
  const std::int64_t set_id = set("PART", parts);
  keyword("TWOSCALE_MESO_DOMAIN");
  card("$      DID      PSID");
  card("{:10d}{:10d}", did, set_id);
}

void JointWriter::coupling(std::int64_t cid, std::int64_t did, std::int64_t host_part, const std::vector<std::int64_t>& band) {
  const std::int64_t band_set = set("NODE", band), host_set = set("PART", {host_part});
  keyword("TWOSCALE_COUPLING_SHELL");
  card("$      CID       DID      SSID      NSID       TOL      IROT      ITHK");
  card("{:10d}{:10d}{:10d}{:10d}{:10.4g}{:10d}{:10d}", cid, did, host_set, band_set, 0.0, 1, 1);
}

std::int64_t JointWriter::node(const Vec& local) {
  mesh_.nodes.push_back(local);
  return ids_.node++;
}

void JointWriter::hexahedron(std::int64_t part, const std::array<std::int64_t, 8>& n) {
  LocalMesh::Hexahedron& h = mesh_.hexahedra.emplace_back();
  h.part = part - first_.part + 1;
  for (std::size_t k = 0; k < 8; ++k) h.nodes[k] = n[k] - first_.node + 1;
  ++ids_.element;
}

std::vector<std::int64_t> JointWriter::place(const RingMesh& mesh, double z, const std::vector<std::int64_t>& part_of_ring) {
  std::vector<std::int64_t> id(mesh.nodes.size());
  for (std::size_t k = 0; k < mesh.nodes.size(); ++k) {
    const auto& p = mesh.nodes[k];
    id[k] = node({p[0], p[1], p[2] + z});
  }
  for (std::size_t e = 0; e < mesh.hexahedra.size(); ++e) {
    std::array<std::int64_t, 8> n;
    for (std::size_t k = 0; k < 8; ++k) n[k] = id[static_cast<std::size_t>(mesh.hexahedra[e][k])];
    hexahedron(part_of_ring.at(static_cast<std::size_t>(mesh.ring[e])), n);
  }
  return id;
}

}  // namespace jointgen
