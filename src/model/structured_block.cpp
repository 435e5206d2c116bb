#include "model/structured_block.hpp"

#include <algorithm>
#include <random>
#include <unordered_map>

namespace crumple::model {

StructuredBlock
add_structured_block(Model& m, Id pid, int nx, int ny, int nz,
                     const std::function<std::array<double, 3>(int, int, int)>& place) {
  StructuredBlock b;
  b.first_node = static_cast<Id>(m.nodes.size()) + 1;
  b.first_element = static_cast<Id>(m.solids.size()) + 1;
  b.nx = nx;
  b.ny = ny;
  b.nz = nz;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const auto p = place(i, j, k);
        m.nodes.id.push_back(b.node(i, j, k));
        m.nodes.x.push_back(p[0]);
        m.nodes.y.push_back(p[1]);
        m.nodes.z.push_back(p[2]);
        m.nodes.tc.push_back(0);
        m.nodes.rc.push_back(0);
        m.nodes.pos.push_back({});
      }
  Id e = b.first_element;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        m.solids.id.push_back(e++);
        m.solids.part.push_back(pid);
        m.solids.nodes.push_back({b.node(i, j, k), b.node(i + 1, j, k), b.node(i + 1, j + 1, k),
                                  b.node(i, j + 1, k), b.node(i, j, k + 1), b.node(i + 1, j, k + 1),
                                  b.node(i + 1, j + 1, k + 1), b.node(i, j + 1, k + 1)});
        m.solids.pos.push_back({});
      }
  return b;
}

void shuffle_ids(Model& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Id> node_ids(m.nodes.id), elem_ids(m.solids.id);
  std::shuffle(node_ids.begin(), node_ids.end(), rng);
  std::shuffle(elem_ids.begin(), elem_ids.end(), rng);
  std::unordered_map<Id, Id> node_map;
  for (std::size_t i = 0; i < node_ids.size(); ++i) node_map[m.nodes.id[i]] = node_ids[i];
  m.nodes.id = std::move(node_ids);
  m.solids.id = std::move(elem_ids);
  for (auto& conn : m.solids.nodes)
    for (auto& v : conn) v = node_map.at(v);
}

Model shuffled_spinning_block(int n) {
  Model m;
  m.deck_file = "shuffled";
  add_structured_block(m, 1, n, n, n, [](int i, int j, int k) {
    return std::array<double, 3>{1.0 * i, 1.0 * j, 1.0 * k};
  });
  shuffle_ids(m, 11);
  m.parts[1] = {1, "block", 1, 1, 0, 0, {}};
  m.sections[1] = {1, 1, {}};
  m.materials[1] = elastic_material(1, 7.85e-9, 2.1e5, 0.3);
  m.termination.endtim = 1.0;
  m.termination.given = true;
  InitialVelocity iv;
  iv.v = {0, 0, -1000.0};
  iv.omega = 100.0;
  iv.axis = {1, 0, 0};
  m.initial_velocities.push_back(iv);
  return m;
}

} // namespace crumple::model
