#pragma once
// Field output for ParaView: HDF5 heavy data (fields.h5) described by an XDMF file (fields.xdmf),
// one temporal collection with a grid per output time. XDMF rather than VTKHDF because ParaView
// 5.x opens it directly, the heavy data stays plain HDF5 that h5dump, h5py or any HDF5 reader
// reads, and a grid per time with its own geometry shows the deformed shape without warping.
//
// Written at the *DATABASE_BINARY_D3PLOT interval. After every frame the HDF5 file is flushed and
// the XDMF file rewritten through a temporary file, so a run stopped at any moment leaves a
// readable set up to its last frame.

#include <memory>
#include <string>

#include "solver/model.hpp"
#include "solver/domain.hpp"

namespace solver {

class FieldOutput {
 public:
  /// Creates `folder`/`name`.h5 (described by `name`.xdmf) and writes the mesh (initial
  /// coordinates, connectivity, ids, parts; the particles' nodes). Throws std::runtime_error when
  /// the file cannot be created.
  FieldOutput(const std::string& folder, const Model& model, const SpgParticles& particles, const std::string& name = "fields");
  ~FieldOutput();
  FieldOutput(const FieldOutput&) = delete;
  FieldOutput& operator=(const FieldOutput&) = delete;

  /// Appends a frame: positions, displacement and velocity per node; thickness, effective plastic
  /// strain and in-plane stress (co-rotational xx, yy, xy) at the mid-surface and the outer
  /// (top) integration point, and von Mises stress, per shell; plastic strain, von Mises and
  /// stress per solid and per particle, and per particle its intact bonds and a failed flag.
  void write_frame(double time, const Domain& domain);

  [[nodiscard]] int n_frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace solver
