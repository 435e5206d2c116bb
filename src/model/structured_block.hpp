#pragma once
/// A structured block of hexahedra appended to a model: for benchmarks, tests and generated
/// examples that build their mesh in code rather than read it from a deck.
#include "model/model.hpp"

#include <array>
#include <functional>

namespace crumple::model {

/// An elastic material card (*MAT_ELASTIC) for models built in code.
inline Material elastic_material(Id id, double ro, double e, double pr) {
  Material m;
  m.id = id;
  m.ro = ro;
  m.e = e;
  m.pr = pr;
  return m;
}

/// A *MAT_PLASTIC_KINEMATIC card for models built in code (beta 1 isotropic, 0 kinematic).
inline Material plastic_kinematic_material(Id id, double ro, double e, double pr, double sigy,
                                           double etan, double beta) {
  Material m = elastic_material(id, ro, e, pr);
  m.kind = MaterialKind::PlasticKinematic;
  m.sigy = sigy;
  m.etan = etan;
  m.beta = beta;
  return m;
}

/// Node and element ids of a block added by add_structured_block.
struct StructuredBlock {
  Id first_node = 1, first_element = 1;
  int nx = 0, ny = 0, nz = 0;
  /// Id of node (i, j, k), 0 <= i <= nx, 0 <= j <= ny, 0 <= k <= nz.
  Id node(int i, int j, int k) const { return first_node + i + (nx + 1) * (j + (ny + 1) * k); }
};

/// Appends nx x ny x nz hexahedra (LS-DYNA node order) of part `pid`, node (i, j, k) placed at
/// place(i, j, k). Ids continue after the model's nodes and elements.
StructuredBlock
add_structured_block(Model& m, Id pid, int nx, int ny, int nz,
                     const std::function<std::array<double, 3>(int, int, int)>& place);

/// Gives the model's nodes and solid elements their ids in a random order (seeded), the lines
/// staying where they are, as a mesher may number them: the model is the same, its numbering
/// scattered.
void shuffle_ids(Model& m, unsigned seed);

/// A cube of n^3 unit hex8 of elastic steel (part 1, mm-t-s units) whose node and element ids
/// are shuffled (seed 11), moving at 1 m/s along -z and spinning at 100 rad/s about x, with no
/// contact and ENDTIM 1: a model numbered as a mesher may number it, for the benchmark and the
/// test of such numberings.
Model shuffled_spinning_block(int n);

} // namespace crumple::model
