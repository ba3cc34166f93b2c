#pragma once
// Writing one joint's keywords: cards in fixed columns, id lists eight to a card, and its mesh
// (ring meshes and single nodes and hexahedra, in the joint's frame) with ids taken from the
// deck's free ranges. Private to jointgen.
//
// Units: the deck's. Ownership: the writer owns the text and the mesh it builds until finish()
// hands them to the joint.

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

class JointWriter {
 public:
  /// Takes the joint's ids from `ids` (advanced as they are taken).
  explicit JointWriter(FreeIds& ids) : ids_(ids), first_(ids) {}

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
  /// 100 id + 1, + 2, ...; `bands` holds each sheet's host part and coupled nodes); hands the text,
  /// the mesh (placed by `frame`) and the counts to `joint`.
  using Band = std::pair<std::int64_t, std::vector<std::int64_t>>;
  void finish(std::int64_t id, const std::vector<std::int64_t>& meso_parts, const std::vector<Band>& bands, const JointFrame& frame,
              JointKeywords& joint);

  /// The nodes and hexahedra of `mesh` in the joint's frame (local z along its axis, shifted by
  /// `z`): the elements of ring k go to part_of_ring[k]. Returns the node ids by mesh index.
  std::vector<std::int64_t> place(const RingMesh& mesh, double z, const std::vector<std::int64_t>& part_of_ring);
  /// A node at `local` in the joint's frame; returns its id.
  std::int64_t node(const Vec& local);
  /// One hexahedron of part `part` (one of the joint's) on node ids `n` (the joint's).
  void hexahedron(std::int64_t part, const std::array<std::int64_t, 8>& n);


 private:
  FreeIds& ids_;
  const FreeIds first_;  // where the joint's ids start: its mesh numbers from there
  std::string text_;
  LocalMesh mesh_;
};

/// `*NODE` and `*ELEMENT_SOLID` of `mesh` placed by `frame`, its ids from `first` on (fixed
/// columns: I8 + 3E16 nodes, I8 hexahedra), appended to `out`.
void append_mesh(const LocalMesh& mesh, const JointFrame& frame, const FreeIds& first, std::string& out);

}  // namespace jointgen
