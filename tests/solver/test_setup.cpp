// Model to solver setup: the contact surfaces made from parts. Reference: LS-DYNA's ISYM = 1
// (optional card B of *CONTACT_...), which leaves out of a part's surface the faces with normal
// boundary constraints, that is the faces on a quarter model's symmetry planes.
#include "io/keyword/reader.hpp"
#include "model/structured_block.hpp"
#include "solver/setup.hpp"

#include <gtest/gtest.h>

using namespace crumple;

namespace {

/// A quarter model's block of 2 x 2 x 2 unit hexes, held in x on x = 0 and in y on y = 0
/// (*NODE TC 1 and 2; the corner line on both in both), with a single surface contact on it.
model::Model quarter_block(int isym) {
  model::Model m;
  m.deck_file = "quarter.k";
  const auto b = model::add_structured_block(m, 1, 2, 2, 2, [](int i, int j, int k) {
    return std::array<double, 3>{1.0 * i, 1.0 * j, 1.0 * k};
  });
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 2; ++j)
      for (int i = 0; i <= 2; ++i) {
        const auto n = static_cast<std::size_t>(b.node(i, j, k) - b.first_node);
        m.nodes.tc[n] = i == 0 && j == 0 ? 4 : i == 0 ? 1 : j == 0 ? 2 : 0;
      }
  m.parts[1] = {1, "block", 1, 1, 0, 0, {}};
  m.sections[1] = {1, 1, {}};
  m.materials[1] = model::elastic_material(1, 7.85e-9, 2.0e5, 0.3);
  m.termination.endtim = 1.0;
  m.termination.given = true;
  model::ContactInterface ci;
  ci.id = 1;
  ci.kind = model::ContactInterface::Kind::SingleSurface;
  ci.ssid = 1;
  ci.sstyp = 3;
  ci.isym = isym;
  m.contacts.push_back(ci);
  return m;
}

} // namespace

TEST(Setup, IsymLeavesTheSymmetryPlaneFacesOutOfAPartSurface) {
  // 6 sides of 4 faces; ISYM 1 drops the 4 on x = 0 and the 4 on y = 0.
  const solver::Setup all = solver::build_setup(quarter_block(0));
  ASSERT_EQ(all.contacts.size(), 1u);
  EXPECT_EQ(all.contacts[0].sides.at(0).segments.size(), 24u);
  EXPECT_EQ(all.contacts[0].sides.at(0).slaves.size(), 26u); // 27 nodes but the centre
  const solver::Setup sym = solver::build_setup(quarter_block(1));
  const auto& side = sym.contacts[0].sides.at(0);
  EXPECT_EQ(side.segments.size(), 16u);
  for (const auto& seg : side.segments) {
    bool on_x0 = true, on_y0 = true;
    for (const auto n : seg.n) {
      on_x0 = on_x0 && sym.mesh.x0[n] == 0.0;
      on_y0 = on_y0 && sym.mesh.y0[n] == 0.0;
    }
    EXPECT_FALSE(on_x0 || on_y0) << "a face on a symmetry plane is still in the surface";
  }
  // The slaves are the nodes of the faces left: all but the centre (1, 1, 1), the middles of
  // the symmetry planes (0, 1, 1) and (1, 0, 1), and the middle of their common line (0, 0, 1).
  EXPECT_EQ(side.slaves.size(), 23u);
}

TEST(Setup, IsymKeepsAFaceWhoseNodesAreHeldAlongTheFace) {
  // Nodes held in y (TC 2) on x = 0 are not held normal to that face: the face stays.
  model::Model m = quarter_block(1);
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    if (m.nodes.tc[n] == 1) m.nodes.tc[n] = 2;
  const solver::Setup s = solver::build_setup(m);
  std::size_t on_x0 = 0;
  for (const auto& seg : s.contacts[0].sides.at(0).segments) {
    bool all = true;
    for (const auto n : seg.n) all = all && s.mesh.x0[n] == 0.0;
    on_x0 += all ? 1 : 0;
  }
  // Every face on x = 0 has nodes held only in y (those off the line x = y = 0): all 4 stay.
  EXPECT_EQ(on_x0, 4u);
}

TEST(Setup, ControlContactIsymIsTheDefaultOfEveryContact) {
  model::Model m = quarter_block(0);
  m.control_contact.isym = 1;
  EXPECT_EQ(solver::build_setup(m).contacts[0].sides.at(0).segments.size(), 16u);
}

namespace {

/// A deformable bar of two hexes (part 1, nodes 1-12) with a rigid block on top (part 2, nodes
/// 13-16 and the bar's top face 9-12), plus `extra` cards.
std::string bar_and_rigid_block(const std::string& extra) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n1.0e-5\n*PART\nbar\n1,1,1\n*PART\nblock\n2,1,2\n"
                  "*SECTION_SOLID\n1,1\n*MAT_ELASTIC\n1,7.85e-9,2.0e5,0.3\n"
                  "*MAT_RIGID\n2,7.85e-9,2.0e5,0.3\n*DEFINE_CURVE\n1\n0.0,1.0\n1.0,1.0\n*NODE\n";
  for (int k = 0; k <= 3; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 1; ++i)
        d += std::to_string(1 + i + 2 * j + 4 * k) + "," + std::to_string(i) + "," +
             std::to_string(j) + "," + std::to_string(k) + "\n";
  d += "*ELEMENT_SOLID\n";
  for (int k = 0; k < 3; ++k) {
    const int b = 4 * k;
    d += std::to_string(k + 1) + "," + (k < 2 ? "1" : "2") + "," + std::to_string(b + 1) + "," +
         std::to_string(b + 2) + "," + std::to_string(b + 4) + "," + std::to_string(b + 3) + "," +
         std::to_string(b + 5) + "," + std::to_string(b + 6) + "," + std::to_string(b + 8) + "," +
         std::to_string(b + 7) + "\n";
  }
  return d + extra + "*END\n";
}

/// The InputError message of reading and setting up the deck, or "" when it sets up.
std::string setup_error(const std::string& deck) {
  try {
    solver::build_setup(io::read_deck_string(deck, "conflict.k"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(Setup, ConstraintsOnRigidBodyNodesAreRefused) {
  // A nodal SPC or prescribed motion on a node of a *MAT_RIGID part would be overridden by the
  // body's motion (LS-DYNA: such nodes cannot be constrained with SPC; the body is constrained
  // by CON1/CON2 and moved by *BOUNDARY_PRESCRIBED_MOTION_RIGID): a clear error, with the card.
  EXPECT_EQ(setup_error(bar_and_rigid_block("")), "");
  // Node 10 is on the bar's top face, which belongs to the rigid block too.
  const std::string spc = setup_error(bar_and_rigid_block("*BOUNDARY_SPC_NODE\n10,0,0,0,1\n"));
  EXPECT_NE(spc.find("conflict.k:"), std::string::npos) << spc;
  EXPECT_NE(spc.find("node 10 belongs to rigid part 2"), std::string::npos) << spc;
  EXPECT_NE(spc.find("CON1"), std::string::npos) << spc;
  const std::string pm =
      setup_error(bar_and_rigid_block("*BOUNDARY_PRESCRIBED_MOTION_NODE\n14,3,0,1\n"));
  EXPECT_NE(pm.find("node 14 belongs to rigid part 2"), std::string::npos) << pm;
  EXPECT_NE(pm.find("*BOUNDARY_PRESCRIBED_MOTION_RIGID"), std::string::npos) << pm;
  // A *NODE TC code on a rigid body's node likewise.
  std::string tc = bar_and_rigid_block("");
  const std::string node14 = "\n14,1,0,3\n";
  tc.replace(tc.find(node14), node14.size(), "\n14,1,0,3,7,0\n");
  const std::string tc_error = setup_error(tc);
  EXPECT_NE(tc_error.find("field TC of *NODE: node 14 belongs to rigid part 2"), std::string::npos)
      << tc_error;
  // The same on a node of the bar alone is fine.
  EXPECT_EQ(setup_error(bar_and_rigid_block("*BOUNDARY_SPC_NODE\n1,0,1,1,1\n"
                                            "*BOUNDARY_PRESCRIBED_MOTION_NODE\n5,3,0,1\n")),
            "");
}

TEST(Setup, TwoMotionsOnOneComponentAreRefused) {
  // Two prescribed motions of one node's component at the same time, or one on a fixed
  // component, would leave one of them silently unused.
  const std::string two =
      setup_error(bar_and_rigid_block("*BOUNDARY_PRESCRIBED_MOTION_NODE\n5,3,0,1\n"
                                      "*BOUNDARY_PRESCRIBED_MOTION_NODE\n5,3,0,1,2.0\n"));
  EXPECT_NE(two.find("component 3 of node 5 already has a prescribed motion"), std::string::npos)
      << two;
  const std::string fixed = setup_error(bar_and_rigid_block(
      "*BOUNDARY_SPC_NODE\n5,0,0,0,1\n*BOUNDARY_PRESCRIBED_MOTION_NODE\n5,3,0,1\n"));
  EXPECT_NE(fixed.find("component 3 of node 5 is also fixed (conflict.k:"), std::string::npos)
      << fixed;
  // One after the other (DEATH of the first before BIRTH of the second) is allowed; so are
  // two components of one node.
  EXPECT_EQ(
      setup_error(bar_and_rigid_block("*BOUNDARY_PRESCRIBED_MOTION_NODE\n5,3,0,1,1.0,0,1.0e-6,0.0\n"
                                      "*BOUNDARY_PRESCRIBED_MOTION_NODE\n5,3,0,1,1.0,0,1.0,2.0e-6\n"
                                      "*BOUNDARY_PRESCRIBED_MOTION_NODE\n5,1,0,1\n")),
      "");
}

namespace {

/// A unit cube (nodes 1-8, free format) as element 1 with the given element card; `flat` puts
/// nodes 5-8 down on z = 0.
std::string cube(const std::string& element, bool flat = false) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n1.0e-5\n*PART\ncube\n1,1,1\n*SECTION_SOLID\n"
                  "1,1\n*MAT_ELASTIC\n1,7.85e-9,2.0e5,0.3\n*NODE\n";
  const int xy[8][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int a = 0; a < 8; ++a)
    d += std::to_string(a + 1) + "," + std::to_string(xy[a][0]) + "," + std::to_string(xy[a][1]) +
         "," + (a >= 4 && !flat ? "1" : "0") + "\n";
  return d + "*ELEMENT_SOLID\n" + element + "\n*END\n";
}

} // namespace

TEST(Setup, ElementGeometryIsChecked) {
  // Elements the hex8 cannot integrate stop the setup with the element card named: an inverted
  // one (top and bottom faces swapped: the mirror image, det J < 0 everywhere), a flat one
  // (det J = 0) and one of three distinct nodes.
  EXPECT_EQ(setup_error(cube("1,1,1,2,3,4,5,6,7,8")), "");
  const std::string inverted = setup_error(cube("1,1,5,6,7,8,1,2,3,4"));
  EXPECT_NE(inverted.find("conflict.k:21: error in field N1-N8 of *ELEMENT_SOLID: inverted or "
                          "degenerate element 1 (min det J = -"),
            std::string::npos)
      << inverted;
  EXPECT_NE(inverted.find("\n    1,1,5,6,7,8,1,2,3,4"), std::string::npos) << inverted;
  const std::string flat = setup_error(cube("1,1,1,2,3,4,5,6,7,8", true));
  EXPECT_NE(flat.find("inverted or degenerate element 1"), std::string::npos) << flat;
  // Repeated nodes make a degenerate hexahedron, as in LS-DYNA (ESORT 0), if it keeps a
  // volume: four distinct nodes at least, det J > 0 at the Gauss points.
  EXPECT_EQ(setup_error(cube("1,1,1,2,3,4,5,6,7,7")), "");
  const std::string repeated = setup_error(cube("1,1,1,2,3,3,3,3,3,3"));
  EXPECT_NE(repeated.find("field N1-N8 of *ELEMENT_SOLID: degenerate element 1: 3 distinct nodes"),
            std::string::npos)
      << repeated;
}
