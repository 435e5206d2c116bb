#include "contact/surface.hpp"
#include "core/tensor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace crumple::contact {
namespace {

/// An n x n x n block of unit hexes, LS-DYNA node order.
struct Block {
  int n = 0;
  std::vector<Vec3> x;
  std::vector<std::int32_t> conn;
};

Block make_block(int n) {
  Block b;
  b.n = n;
  const auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) b.x.push_back({double(i), double(j), double(k)});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int kk = 0; kk < 2; ++kk) {
          b.conn.push_back(id(i, j, k + kk));
          b.conn.push_back(id(i + 1, j, k + kk));
          b.conn.push_back(id(i + 1, j + 1, k + kk));
          b.conn.push_back(id(i, j + 1, k + kk));
        }
  return b;
}

/// Area-weighted normal of a quad or triangle (for a triangle, n[3] == n[2]).
Vec3 normal(const std::vector<Vec3>& x, const Segment& s) {
  return cross(x[s.n[2]] - x[s.n[0]], x[s.n[3]] - x[s.n[1]]);
}

Vec3 centre(const std::vector<Vec3>& x, const Segment& s) {
  Vec3 c{};
  const int m = s.num_nodes();
  for (int i = 0; i < m; ++i) c = c + x[s.n[i]];
  return (1.0 / m) * c;
}

TEST(ExteriorFaces, UnitCubeNormalsPointOutward) {
  const Block b = make_block(1);
  const auto segs = exterior_faces(b.conn);
  ASSERT_EQ(segs.size(), 6u);
  for (const Segment& s : segs) {
    EXPECT_FALSE(s.is_triangle());
    const Vec3 nrm = normal(b.x, s);
    const Vec3 r = centre(b.x, s) - Vec3{0.5, 0.5, 0.5};
    EXPECT_NEAR(norm(nrm), 2.0, 1e-14); // |d1 x d2| = 2 * area
    EXPECT_NEAR(dot(nrm, r) / (norm(nrm) * norm(r)), 1.0, 1e-14);
  }
}

TEST(ExteriorFaces, Block3x3x3) {
  const Block b = make_block(3);
  const auto segs = exterior_faces(b.conn);
  ASSERT_EQ(segs.size(), 54u);
  // Reference in element, face order: the faces whose centre lies on the block's boundary.
  std::vector<Segment> expected;
  for (std::size_t e = 0; e < b.conn.size() / 8; ++e)
    for (const auto& f : hex8_faces) {
      Segment s{};
      for (int i = 0; i < 4; ++i) s.n[i] = b.conn[8 * e + f[i]];
      const Vec3 c = centre(b.x, s);
      bool boundary = false;
      for (double v : c) boundary = boundary || v == 0.0 || v == 3.0;
      if (boundary) expected.push_back(s);
    }
  EXPECT_EQ(segs, expected);
  const Vec3 mid{1.5, 1.5, 1.5};
  for (const Segment& s : segs) EXPECT_GT(dot(normal(b.x, s), centre(b.x, s) - mid), 0.0);
  EXPECT_EQ(surface_nodes(segs).size(), 64u - 8u);
}

TEST(ExteriorFaces, SharedFaceFoundWhateverTheNodeOrder) {
  // Two hexes side by side; the second's connectivity is rotated a quarter turn about z, so the
  // shared face appears with a different starting node and sense.
  Block b = make_block(1);
  const std::int32_t base = static_cast<std::int32_t>(b.x.size());
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j) b.x.push_back({2.0, double(j), double(k)});
  // Nodes at x = 1, shared: 1 (1,0,0), 3 (1,1,0), 5 (1,0,1), 7 (1,1,1).
  const std::int32_t p = base, q = base + 1, r = base + 2, t = base + 3; // (2,0,0) (2,1,0) ...
  const std::vector<std::int32_t> second = {q, 3, 1, p, t, 7, 5, r};     // bottom ccw from (2,1,0)
  b.conn.insert(b.conn.end(), second.begin(), second.end());
  const auto segs = exterior_faces(b.conn);
  ASSERT_EQ(segs.size(), 10u);
  for (const Segment& s : segs) {
    const Vec3 c = centre(b.x, s);
    EXPECT_NE(c[0], 1.0);
    const Vec3 mid = c[0] < 1.0 ? Vec3{0.5, 0.5, 0.5} : Vec3{1.5, 0.5, 0.5};
    EXPECT_GT(dot(normal(b.x, s), c - mid), 0.0);
  }
}

TEST(ExteriorFaces, DegenerateHexesGiveTrianglesOrNothing) {
  Block b = make_block(1);
  // Wedge: node 4 = 3 and node 8 = 7 (LS-DYNA convention).
  std::vector<std::int32_t> wedge = b.conn;
  wedge[3] = wedge[2];
  wedge[7] = wedge[6];
  auto segs = exterior_faces(wedge);
  ASSERT_EQ(segs.size(), 5u);
  int triangles = 0;
  Vec3 mid{};
  for (int a : {0, 1, 2, 4, 5, 6}) mid = mid + (1.0 / 6.0) * b.x[wedge[a]];
  for (const Segment& s : segs) {
    triangles += s.is_triangle();
    EXPECT_GT(dot(normal(b.x, s), centre(b.x, s) - mid), 0.0);
  }
  EXPECT_EQ(triangles, 2);
  // Tetrahedron: node 4 = 3, nodes 5-8 collapsed into one.
  std::vector<std::int32_t> tet = b.conn;
  tet[3] = tet[2];
  tet[5] = tet[6] = tet[7] = tet[4];
  segs = exterior_faces(tet);
  ASSERT_EQ(segs.size(), 4u);
  mid = {};
  for (int a : {0, 1, 2, 4}) mid = mid + 0.25 * b.x[tet[a]];
  for (const Segment& s : segs) {
    EXPECT_TRUE(s.is_triangle());
    EXPECT_GT(dot(normal(b.x, s), centre(b.x, s) - mid), 0.0);
  }
  EXPECT_EQ(surface_nodes(segs), (std::vector<std::int32_t>{tet[0], tet[1], tet[2], tet[4]}));
}

TEST(SegmentNeighbours, ClosedBoxSurface) {
  const Block b = make_block(3);
  const auto segs = exterior_faces(b.conn);
  const SegmentNeighbours nb = segment_neighbours(segs);
  ASSERT_EQ(nb.offset.size(), segs.size() + 1);
  for (std::size_t s = 0; s < segs.size(); ++s) {
    const auto list = nb.of(s);
    ASSERT_EQ(list.size(), 4u) << "segment " << s;
    EXPECT_TRUE(std::is_sorted(list.begin(), list.end()));
    for (const std::int32_t t : list) {
      EXPECT_NE(t, static_cast<std::int32_t>(s));
      int shared = 0;
      for (auto u : segs[s].n) shared += std::count(segs[t].n.begin(), segs[t].n.end(), u) > 0;
      EXPECT_EQ(shared, 2);
      const auto back = nb.of(t);
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), static_cast<std::int32_t>(s)));
    }
  }
}

TEST(SegmentNeighbours, TrianglesAndNonManifoldEdge) {
  // Three triangles around the edge 0-1 and one quad sharing edge 1-2 of the first. Only
  // segments that run along the shared edge in opposite directions (consistently oriented) are
  // neighbours: 0 and 2 both run 0 -> 1.
  const std::vector<Segment> segs = {
      {{0, 1, 2, 2}}, {{1, 0, 3, 3}}, {{0, 1, 4, 4}}, {{2, 1, 5, 6}}, {{7, 8, 9, 9}}};
  const SegmentNeighbours nb = segment_neighbours(segs);
  const auto as_vec = [&](std::size_t s) {
    const auto l = nb.of(s);
    return std::vector<std::int32_t>(l.begin(), l.end());
  };
  EXPECT_EQ(as_vec(0), (std::vector<std::int32_t>{1, 3}));
  EXPECT_EQ(as_vec(1), (std::vector<std::int32_t>{0, 2}));
  EXPECT_EQ(as_vec(2), (std::vector<std::int32_t>{1}));
  EXPECT_EQ(as_vec(3), (std::vector<std::int32_t>{0}));
  EXPECT_TRUE(as_vec(4).empty());
}

TEST(SegmentNeighbours, ShellFacesAndTheirReverses) {
  // Two shells sharing the edge 1-4, each as its face and the reversed face: a face neighbours
  // the consistently oriented face of the other shell, never its own reverse.
  const std::vector<Segment> segs = {
      {{0, 1, 4, 3}}, {{0, 3, 4, 1}}, {{1, 2, 5, 4}}, {{1, 4, 5, 2}}};
  const SegmentNeighbours nb = segment_neighbours(segs);
  const auto as_vec = [&](std::size_t s) {
    const auto l = nb.of(s);
    return std::vector<std::int32_t>(l.begin(), l.end());
  };
  EXPECT_EQ(as_vec(0), (std::vector<std::int32_t>{2}));
  EXPECT_EQ(as_vec(1), (std::vector<std::int32_t>{3}));
  EXPECT_EQ(as_vec(2), (std::vector<std::int32_t>{0}));
  EXPECT_EQ(as_vec(3), (std::vector<std::int32_t>{1}));
}

} // namespace
} // namespace crumple::contact
