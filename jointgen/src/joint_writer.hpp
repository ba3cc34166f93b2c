#pragma once
// Writing one joint's keywords: cards in fixed columns, id lists eight to a card, and ring meshes
// placed in the joint's frame with ids taken from the deck's free ranges. Private to jointgen.
//
// Units: the deck's. Ownership: the writer owns the text it builds; take it with text().

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "database/joint_database.hpp"
#include "jointgen/flange_search.hpp"
#include "jointgen/joint_keywords.hpp"
#include "jointgen/ring_mesh.hpp"

namespace jointgen {

using Vec = std::array<double, 3>;

/// A joint's local frame: origin on the axis, u and v across it, `axis` along it (orthonormal).
struct JointFrame {
  Vec origin{}, u{}, v{}, axis{};
  [[nodiscard]] Vec place(const std::array<double, 3>& local) const {
    Vec x;
    for (std::size_t k = 0; k < 3; ++k) x[k] = origin[k] + local[0] * u[k] + local[1] * v[k] + local[2] * axis[k];
    return x;
  }
  /// Frame about `axis` (any length > 0) at `origin`, u and v chosen deterministically.
  static JointFrame about(const Vec& origin, const Vec& axis);
  /// A joint's frame: at the first layer's point, about the mean of the layers' normals.
  static JointFrame of_layers(const std::vector<FlangeLayer>& layers);
};

class JointWriter {
 public:
  explicit JointWriter(FreeIds& ids) : ids_(ids) {}

  void keyword(std::string_view name) { fmt::format_to(std::back_inserter(text_), "*{}\n", name); }
  void comment(std::string_view line) { fmt::format_to(std::back_inserter(text_), "$ {}\n", line); }
  template <typename... Args>
  void card(fmt::format_string<Args...> format, Args&&... args) {
    fmt::format_to(std::back_inserter(text_), format, std::forward<Args>(args)...);
    text_ += '\n';
  }
  /// Ids eight per card, ten columns each.
  void id_list(const std::vector<std::int64_t>& list);
  /// *PART with its title, section and material.
  void part(std::int64_t pid, std::string_view title, std::int64_t section, std::int64_t material);
  /// *SET_NODE_LIST or *SET_PART_LIST (`kind` "NODE" or "PART") with a new set id; returns it.
  std::int64_t set(std::string_view kind, const std::vector<std::int64_t>& members);

  /// The sheets' contact with each other in the patch (they would pass through each other near
  /// the joint otherwise): *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE between the meso parts of each
  /// pair of adjacent sheets (`sheet_parts` in stack order), Coulomb friction `friction`.
  void sheet_contacts(const std::vector<std::vector<std::int64_t>>& sheet_parts, double friction);

  /// *SECTION_SOLID_SPG (ELFORM 47, MC-SPG with ITB 3) with the entry's DX and KERNEL and failure
  /// strain `fs`; returns its new id.
  std::int64_t spg_section(const database::SpgSettings& spg, double fs);
  /// *MAT_PLASTIC_KINEMATIC of `m` (no hardening mix, no rate effect); returns its new id.
  std::int64_t material(const database::Material& m);
  /// *SECTION_SOLID ELFORM 1; returns its new id.
  std::int64_t solid_section();
  /// The joint's meso domain `did` of `parts`, and one coupling `cid` of the nodes `band` to the
  /// shells of part `host_part` (through-thickness and rotation constraints on).
  void meso_domain(std::int64_t did, const std::vector<std::int64_t>& parts);
  void coupling(std::int64_t cid, std::int64_t did, std::int64_t host_part, const std::vector<std::int64_t>& band);

  /// The end of every joint: its meso domain `id` of `meso_parts`, one coupling per sheet (ids
  /// 100 id + 1, + 2, ...; `bands` holds each sheet's host part and coupled nodes), and `joint`'s
  /// text (the nodes, the hexahedra, the rest) and counts.
  using Band = std::pair<std::int64_t, std::vector<std::int64_t>>;
  void finish(std::int64_t id, const std::vector<std::int64_t>& meso_parts, const std::vector<Band>& bands, const std::string& nodes,
              const std::string& elements, JointKeywords& joint);

  /// Nodes and hexahedra of `mesh` placed by `frame` (local z along its axis, shifted by `z`): the
  /// elements of ring k go to part_of_ring[k]. Returns the node ids by mesh index. The nodes go to
  /// `nodes`, the elements to `elements` (keyword text without the keyword line).
  std::vector<std::int64_t> place(const RingMesh& mesh, const JointFrame& frame, double z, const std::vector<std::int64_t>& part_of_ring,
                                  std::string& nodes, std::string& elements);
  /// Nodes at given positions (global), written to `nodes`; returns their ids.
  std::int64_t node(const Vec& x, std::string& nodes);
  /// One hexahedron of part `part` on node ids `n`, written to `elements`.
  void hexahedron(std::int64_t part, const std::array<std::int64_t, 8>& n, std::string& elements);

  [[nodiscard]] FreeIds& ids() { return ids_; }
  [[nodiscard]] std::string& text() { return text_; }

 private:
  FreeIds& ids_;
  std::string text_;
};

}  // namespace jointgen
