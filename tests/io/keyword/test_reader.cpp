/// Reading decks into the model: formats, layouts, includes, options and defaults.
#include "cube_deck.hpp"
#include "io/keyword/reader.hpp"
#include "model_dump.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace crumple::io {
namespace {

const std::string data_dir = CRUMPLE_KEYWORD_TEST_DATA;

using test::cube_deck;

TEST(ReadDeck, FixedAndFreeFormatGiveTheSameModel) {
  const model::Model fixed = read_deck(data_dir + "/bar_fixed.k");
  const model::Model free = read_deck(data_dir + "/bar_free.k");
  EXPECT_EQ(test::dump(fixed), test::dump(free));
  EXPECT_EQ(fixed.deck_file, data_dir + "/bar_fixed.k");
}

TEST(ReadDeck, BarDeckContents) {
  const model::Model m = read_deck(data_dir + "/bar_fixed.k");
  EXPECT_EQ(m.title, "two-element bar");
  ASSERT_EQ(m.nodes.size(), 12u);
  EXPECT_EQ(m.nodes.tc[11], 7);
  EXPECT_EQ(m.nodes.rc[11], 7);
  EXPECT_DOUBLE_EQ(m.nodes.x[2], 2.0);
  ASSERT_EQ(m.solids.size(), 2u);
  EXPECT_EQ(m.solids.nodes[1], (std::array<model::Id, 8>{2, 3, 6, 5, 8, 9, 12, 11}));
  EXPECT_EQ(m.solids.part[1], 2);

  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts.at(1).title, "soft");
  EXPECT_EQ(m.parts.at(2).title, "hard");
  EXPECT_EQ(m.parts.at(2).hgid, 7);
  EXPECT_EQ(m.sections.at(1).elform, 1);

  const model::Material& pk = m.materials.at(1);
  EXPECT_EQ(pk.kind, model::MaterialKind::PlasticKinematic);
  EXPECT_EQ(pk.keyword, "*MAT_PLASTIC_KINEMATIC");
  EXPECT_DOUBLE_EQ(pk.ro, 7.85e-9);
  EXPECT_DOUBLE_EQ(pk.sigy, 250.0);
  EXPECT_DOUBLE_EQ(pk.etan, 1000.0);
  EXPECT_DOUBLE_EQ(pk.beta, 0.5);
  EXPECT_DOUBLE_EQ(pk.src, 40.0);
  EXPECT_DOUBLE_EQ(pk.srp, 5.0);
  const model::Material& pw = m.materials.at(2);
  EXPECT_EQ(pw.kind, model::MaterialKind::PiecewiseLinearPlasticity);
  EXPECT_EQ(pw.title, "steel");
  EXPECT_DOUBLE_EQ(pw.fail, 0.8);
  EXPECT_EQ(pw.eps, (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_EQ(pw.es, (std::vector<double>{300.0, 350.0, 380.0}));
  EXPECT_EQ(m.materials.at(3).kind, model::MaterialKind::Elastic);

  const model::Hourglass& hg = m.hourglass.at(7);
  EXPECT_EQ(hg.ihq, 5);
  EXPECT_DOUBLE_EQ(hg.qh, 0.03);
  EXPECT_DOUBLE_EQ(hg.q1, 1.5);
  EXPECT_DOUBLE_EQ(hg.q2, 0.06);
  EXPECT_EQ(m.control_hourglass.ihq, 4);
  EXPECT_DOUBLE_EQ(m.control_hourglass.qh, 0.05);
  EXPECT_DOUBLE_EQ(m.bulk_viscosity.q1, 1.2);
  EXPECT_DOUBLE_EQ(m.bulk_viscosity.q2, 0.05);
  EXPECT_EQ(m.bulk_viscosity.type, 1);

  EXPECT_EQ(m.node_sets.at(1).nodes, (std::vector<model::Id>{1, 4, 7, 10}));
  EXPECT_EQ(m.node_sets.at(2).nodes, (std::vector<model::Id>{3, 6, 9, 12}));
  EXPECT_EQ(m.part_sets.at(1).parts, (std::vector<model::Id>{1, 2}));
  ASSERT_EQ(m.segment_sets.at(1).segments.size(), 2u);
  EXPECT_EQ(m.segment_sets.at(1).segments[1], (std::array<model::Id, 4>{3, 6, 12, 12}));

  ASSERT_EQ(m.spcs.size(), 2u);
  EXPECT_TRUE(m.spcs[0].is_set);
  EXPECT_EQ(m.spcs[0].dof, (std::array<bool, 6>{true, true, true, false, false, false}));
  EXPECT_FALSE(m.spcs[1].is_set);
  EXPECT_EQ(m.spcs[1].dof, (std::array<bool, 6>{false, false, true, false, false, false}));

  ASSERT_EQ(m.prescribed.size(), 2u);
  EXPECT_TRUE(m.prescribed[0].is_set);
  EXPECT_EQ(m.prescribed[0].vad, 2);
  EXPECT_DOUBLE_EQ(m.prescribed[0].sf, 0.5);
  EXPECT_DOUBLE_EQ(m.prescribed[0].death, 0.0015);
  EXPECT_EQ(m.prescribed[1].target, 5);
  EXPECT_EQ(m.prescribed[1].dof, 3);
  EXPECT_DOUBLE_EQ(m.prescribed[1].sf, 1.0);
  EXPECT_DOUBLE_EQ(m.prescribed[1].death, 1e28);

  using Target = model::InitialVelocity::Target;
  ASSERT_EQ(m.initial_velocities.size(), 3u);
  const model::InitialVelocity& iv = m.initial_velocities[0];
  EXPECT_EQ(iv.target, Target::NodeSet);
  EXPECT_EQ(iv.exempt_nodeset, 2);
  EXPECT_EQ(iv.v, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(iv.v_exempt, (std::array<double, 3>{4, 5, 6}));
  EXPECT_EQ(m.initial_velocities[1].target, Target::Node);
  EXPECT_EQ(m.initial_velocities[1].v, (std::array<double, 3>{0, 0, -10}));
  const model::InitialVelocity& gen = m.initial_velocities[2];
  EXPECT_EQ(gen.target, Target::PartSet);
  EXPECT_DOUBLE_EQ(gen.omega, 100.0);
  EXPECT_EQ(gen.axis, (std::array<double, 3>{1, 0, 0})); // (2, 0, 0) normalised
  EXPECT_EQ(gen.xc, (std::array<double, 3>{0, 0.5, 0.5}));

  ASSERT_EQ(m.body_loads.size(), 1u);
  EXPECT_EQ(m.body_loads[0].axis, 2);
  EXPECT_DOUBLE_EQ(m.body_loads[0].sf, 1.5);
  ASSERT_EQ(m.pressures.size(), 1u);
  EXPECT_DOUBLE_EQ(m.pressures[0].sf, -1.0);
  EXPECT_DOUBLE_EQ(m.pressures[0].at, 1e-4);

  ASSERT_EQ(m.rigid_walls.size(), 2u);
  const model::RigidWallPlanar& floor = m.rigid_walls[0];
  EXPECT_EQ(floor.id, 3);
  EXPECT_EQ(floor.title, "floor");
  EXPECT_EQ(floor.nsidex, 1);
  EXPECT_DOUBLE_EQ(floor.offset, 0.1);
  EXPECT_DOUBLE_EQ(floor.death, 1e20);
  EXPECT_DOUBLE_EQ(floor.rwksf, 1.0);
  EXPECT_DOUBLE_EQ(floor.fric, 0.2);
  EXPECT_TRUE(floor.finite);
  EXPECT_DOUBLE_EQ(floor.lenl, 10.0);
  EXPECT_EQ(m.rigid_walls[1].id, 2); // second wall in the deck, no _ID card
  EXPECT_EQ(m.rigid_walls[1].nsid, 2);
  EXPECT_FALSE(m.rigid_walls[1].finite);

  EXPECT_DOUBLE_EQ(m.termination.endtim, 0.002);
  EXPECT_TRUE(m.termination.given);
  EXPECT_DOUBLE_EQ(m.termination.endmas, 1e8);
  EXPECT_DOUBLE_EQ(m.timestep.tssfac, 0.67);
  EXPECT_DOUBLE_EQ(m.database.glstat_dt, 1e-5);
  EXPECT_DOUBLE_EQ(m.database.nodout_dt, 2e-5);
  EXPECT_DOUBLE_EQ(m.database.rwforc_dt, 3e-5);
  EXPECT_DOUBLE_EQ(m.database.d3plot_dt, 0.002 / 20); // NPLTC = 20
  EXPECT_EQ(m.database.history_nodes, (std::vector<model::Id>{1, 5, 12}));
  EXPECT_TRUE(m.unsupported.empty()); // *UNKNOWN_KEYWORD is after *END
}

TEST(ReadDeck, SourcePositionsPointAtCards) {
  const std::string file = data_dir + "/bar_fixed.k";
  const model::Model m = read_deck(file);
  EXPECT_EQ(m.materials.at(1).pos.file.name(), file);
  EXPECT_EQ(m.materials.at(1).pos.line, 27);
  EXPECT_EQ(m.materials.at(1).pos.card.substr(0, 10), "         1");
  EXPECT_EQ(m.parts.at(2).pos.line, 22);
  EXPECT_EQ(m.solids.pos[1].line, 122);
}

TEST(ReadDeck, ElementSolidTwoCardLayout) {
  const std::string mesh = R"(*NODE
1,0,0,0
2,1,0,0
3,1,1,0
4,0,1,0
5,0,0,1
6,1,0,1
7,1,1,1
8,0,1,1
*ELEMENT_SOLID (ten nodes format)
       1       1
       1       2       3       4       5       6       7       8
       2       1
       1       2       3       4       5       6       7       8       0       0
)";
  // The second element reuses the nodes of the first: the reader checks ids, not overlap.
  const model::Model m = read_deck_string(cube_deck(mesh), "two_card.k");
  ASSERT_EQ(m.solids.size(), 2u);
  EXPECT_EQ(m.solids.id[1], 2);
  EXPECT_EQ(m.solids.part[1], 1);
  EXPECT_EQ(m.solids.nodes[0], (std::array<model::Id, 8>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(m.solids.pos[1].line, 16); // the EID PID card
}

TEST(ReadDeck, ElementSolidLayoutsReadAlike) {
  const std::string legacy = "*ELEMENT_SOLID\n"
                             "       1       1       1       2       3       4       5       6"
                             "       7       8\n";
  const std::string two_card = "*ELEMENT_SOLID\n       1       1\n"
                               "       1       2       3       4       5       6       7       8\n";
  const std::string& nodes = test::cube_nodes;
  EXPECT_EQ(test::dump(read_deck_string(cube_deck(nodes + legacy), "a.k")),
            test::dump(read_deck_string(cube_deck(nodes + two_card), "b.k")));
}

TEST(ReadDeck, IncludeFilesRelativeToIncludingFile) {
  const std::string main = data_dir + "/include_main.k";
  const model::Model m = read_deck(main);
  ASSERT_EQ(m.nodes.size(), 8u);
  EXPECT_EQ(m.solids.size(), 1u);
  EXPECT_EQ(m.materials.at(1).title, "from props.k");
  // Positions name the included file and its own line numbers.
  EXPECT_EQ(std::filesystem::path(m.nodes.pos[0].file.name()).filename(), "mesh.k");
  EXPECT_EQ(m.nodes.pos[0].line, 4);
  EXPECT_EQ(std::filesystem::path(m.materials.at(1).pos.file.name()).filename(), "props.k");
  // *END in an include ends that file only: the main deck's *CONTROL_TERMINATION after the
  // *INCLUDE is still read.
  EXPECT_DOUBLE_EQ(m.termination.endtim, 0.5);
}

TEST(ReadDeck, IncludeFromStringUsesBaseDir) {
  const std::string deck = "*KEYWORD\n*INCLUDE\ninc/mesh.k\n*CONTROL_TERMINATION\n1.0\n*END\n";
  const model::Model m = read_deck_string(deck, "string.k", {}, data_dir);
  EXPECT_EQ(m.nodes.size(), 8u);
}

TEST(ReadDeck, IncludeNameContinuedOnNextLine) {
  const std::string deck = "*KEYWORD\n*INCLUDE\ninc/me +\nsh.k\n*CONTROL_TERMINATION\n1.0\n*END\n";
  EXPECT_EQ(read_deck_string(deck, "string.k", {}, data_dir).nodes.size(), 8u);
}

TEST(ReadDeck, IncludePathDirectories) {
  // *INCLUDE_PATH_RELATIVE (relative to the deck's directory) and *INCLUDE_PATH (absolute
  // here) add directories where later includes are looked for.
  const std::string relative =
      "*KEYWORD\n*INCLUDE_PATH_RELATIVE\ninc\n*INCLUDE\nmesh.k\n*CONTROL_TERMINATION\n1.0\n*END\n";
  EXPECT_EQ(read_deck_string(relative, "string.k", {}, data_dir).nodes.size(), 8u);
  const std::string absolute = "*KEYWORD\n*INCLUDE_PATH\n" + data_dir +
                               "/inc\n*INCLUDE\nmesh.k\n*CONTROL_TERMINATION\n1.0\n*END\n";
  EXPECT_EQ(read_deck_string(absolute, "string.k", {}, "/nonexistent-dir").nodes.size(), 8u);
  const std::string none = "*KEYWORD\n*INCLUDE\nmesh.k\n*CONTROL_TERMINATION\n1.0\n*END\n";
  EXPECT_THROW(read_deck_string(none, "string.k", {}, data_dir), InputError);
}

TEST(ReadDeck, IncludeFallsBackToWorkingDirectory) {
  const std::filesystem::path old = std::filesystem::current_path();
  std::filesystem::current_path(data_dir);
  const std::string deck = "*KEYWORD\n*INCLUDE\ninc/mesh.k\n*CONTROL_TERMINATION\n1.0\n*END\n";
  model::Model m;
  EXPECT_NO_THROW(m = read_deck_string(deck, "string.k", {}, "/nonexistent-dir"));
  std::filesystem::current_path(old);
  EXPECT_EQ(m.nodes.size(), 8u);
}

TEST(ReadDeck, TitleAndIdVariants) {
  const std::string extra = R"(*MAT_ELASTIC_TITLE
aluminium
         2    2.7e-9   70000.0      0.33
*SECTION_SOLID_TITLE
bricks
         2         0
*HOURGLASS_TITLE
hg one
         3
*SET_NODE_LIST_TITLE
bottom
        11
         1         2         3         4
*SET_PART_TITLE
all parts
         4
         1
*SET_SEGMENT_TITLE
top
         5
         5         6         7         8
*DEFINE_CURVE_TITLE
constant
         9
                 0.0                 1.0
*BOUNDARY_SPC_NODE_ID
        21spc heading
         1         0         1         1         1
         2         0         0         1         1
*BOUNDARY_PRESCRIBED_MOTION_SET_ID
        22
        11         3         0         9      -2.0
*LOAD_SEGMENT_SET_ID
        23pressure
         5         9
*RIGIDWALL_PLANAR_ID
         7wall seven
        11
       0.0       0.0      -1.0       0.0       0.0       1.0
*RIGIDWALL_PLANAR
         0
       0.0       0.0       2.0       0.0       0.0       1.0
)";
  const model::Model m = read_deck_string(cube_deck("", extra), "variants.k");
  EXPECT_EQ(m.materials.at(2).title, "aluminium");
  EXPECT_EQ(m.materials.at(2).keyword, "*MAT_ELASTIC_TITLE");
  EXPECT_EQ(m.sections.at(2).elform, 1); // ELFORM 0 -> 1
  EXPECT_EQ(m.hourglass.at(3).ihq, 0);
  EXPECT_DOUBLE_EQ(m.hourglass.at(3).qh, 0.1);
  EXPECT_EQ(m.node_sets.at(11).nodes.size(), 4u);
  EXPECT_EQ(m.part_sets.at(4).parts, (std::vector<model::Id>{1}));
  EXPECT_EQ(m.segment_sets.at(5).segments.size(), 1u);
  EXPECT_EQ(m.curves.at(9).title, "constant");
  ASSERT_EQ(m.spcs.size(), 2u);
  EXPECT_EQ(m.spcs[1].target, 2);
  ASSERT_EQ(m.prescribed.size(), 1u);
  EXPECT_DOUBLE_EQ(m.prescribed[0].sf, -2.0);
  ASSERT_EQ(m.pressures.size(), 1u);
  EXPECT_DOUBLE_EQ(m.pressures[0].sf, 1.0);
  ASSERT_EQ(m.rigid_walls.size(), 2u);
  EXPECT_EQ(m.rigid_walls[0].id, 7);
  EXPECT_EQ(m.rigid_walls[0].title, "wall seven");
  EXPECT_EQ(m.rigid_walls[1].id, 2);
}

TEST(ReadDeck, CurveTransformOffsetThenScale) {
  const std::string extra = R"(*DEFINE_CURVE
         4         0       2.0       0.5      0.25      -1.0
                 0.0                 2.0
                 1.0                 4.0
                 3.0                 6.0
*DEFINE_CURVE
         5
                 0.0                 2.0
                 1.0                 4.0
)";
  const model::Model m = read_deck_string(cube_deck("", extra), "curve.k");
  const model::Curve& c = m.curves.at(4);
  // x = SFA (a + OFFA), y = SFO (o + OFFO)
  EXPECT_EQ(c.x, (std::vector<double>{0.5, 2.5, 6.5}));
  EXPECT_EQ(c.y, (std::vector<double>{0.5, 1.5, 2.5}));
  // SFA = SFO = 0 mean 1.
  EXPECT_EQ(m.curves.at(5).x, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(m.curves.at(5).y, (std::vector<double>{2.0, 4.0}));
}

TEST(ReadDeck, FortranNumbersInCards) {
  const std::string mesh = R"(*NODE
       1              0.              0.              0.
       2            1.+0              0.              0.
       3           1.0D0            1.E0              0.
       4              0.          1.0d+0              0.
       5              0.              0.          1.0e+0
       6              1.              0.            10-1
       7              1.              1.           .01+2
       8              0.              1.              1.
*ELEMENT_SOLID
     1.0       1       1       2       3       4       5       6       7       8
)";
  const std::string extra = R"(*MAT_PLASTIC_KINEMATIC
         2    7.85-9     2.1+5     3.0-1     2.5D2      1.E3
)";
  const model::Model m = read_deck_string(cube_deck(mesh, extra), "fortran.k");
  EXPECT_DOUBLE_EQ(m.nodes.x[1], 1.0);
  EXPECT_DOUBLE_EQ(m.nodes.y[2], 1.0);
  EXPECT_DOUBLE_EQ(m.nodes.z[5], 1.0);
  EXPECT_DOUBLE_EQ(m.nodes.z[6], 1.0);
  EXPECT_EQ(m.solids.id[0], 1);
  const model::Material& mat = m.materials.at(2);
  EXPECT_DOUBLE_EQ(mat.ro, 7.85e-9);
  EXPECT_DOUBLE_EQ(mat.e, 2.1e5);
  EXPECT_DOUBLE_EQ(mat.pr, 0.3);
  EXPECT_DOUBLE_EQ(mat.sigy, 250.0);
  EXPECT_DOUBLE_EQ(mat.etan, 1000.0);
}

TEST(ReadDeck, LongAndI10Formats) {
  const std::string mesh = R"(*NODE %
         1             0.0             0.0             0.0         0         0
         2             1.0             0.0             0.0
         3             1.0             1.0             0.0
         4             0.0             1.0             0.0
*NODE +
                   5                 0.0                 0.0                 1.0
                   6                 1.0                 0.0                 1.0
                   7                 1.0                 1.0                 1.0
                   8                 0.0                 1.0                 1.0                   7
*ELEMENT_SOLID%
         1         1         1         2         3         4         5         6         7         8
)";
  const model::Model m = read_deck_string(cube_deck(mesh), "long.k");
  ASSERT_EQ(m.nodes.size(), 8u);
  EXPECT_DOUBLE_EQ(m.nodes.z[7], 1.0);
  EXPECT_EQ(m.nodes.tc[7], 7);
  EXPECT_EQ(m.solids.nodes[0][7], 8);
}

TEST(ReadDeck, DeckWideLongFormat) {
  const std::string deck = R"(*KEYWORD LONG=Y
*CONTROL_TERMINATION
               0.001
*NODE
                   1                 0.0                 0.0                 0.0
                   2                 1.0                 0.0                 0.0
                   3                 1.0                 1.0                 0.0
                   4                 0.0                 1.0                 0.0
                   5                 0.0                 0.0                 1.0
                   6                 1.0                 0.0                 1.0
                   7                 1.0                 1.0                 1.0
                   8                 0.0                 1.0                 1.0
*ELEMENT_SOLID
                   1                   1                   1                   2                   3                   4                   5                   6                   7                   8
*PART
cube
                   1                   1                   1
*SECTION_SOLID
                   1
*MAT_ELASTIC -
         1    7.8e-9  210000.0       0.3
*END
)";
  const model::Model m = read_deck_string(deck, "longdeck.k");
  EXPECT_DOUBLE_EQ(m.termination.endtim, 0.001);
  EXPECT_DOUBLE_EQ(m.materials.at(1).e, 210000.0);
}

TEST(ReadDeck, KeywordNamesAreCaseInsensitive) {
  const std::string extra = "*mat_elastic\n         2    7.8e-9  210000.0       0.3\n";
  const model::Model m = read_deck_string(cube_deck("", extra), "case.k");
  EXPECT_EQ(m.materials.count(2), 1u);
}

TEST(ReadDeck, IgnoreUnsupportedRecordsKeywords) {
  const std::string extra = R"(*CONTACT_AUTOMATIC_GENERAL
         0         0         5
*DAMPING_FREQUENCY_RANGE
      0.01       1.0     100.0
)";
  ReadOptions opt;
  opt.ignore_unsupported = true;
  const model::Model m = read_deck_string(cube_deck("", extra), "ignore.k", opt);
  ASSERT_EQ(m.unsupported.size(), 2u);
  EXPECT_EQ(m.unsupported[0].file.name(), "ignore.k");
  EXPECT_EQ(m.unsupported[0].line, 22);
  EXPECT_EQ(m.unsupported[0].card, "*CONTACT_AUTOMATIC_GENERAL");
  EXPECT_EQ(m.unsupported[1].line, 24);
  EXPECT_EQ(m.unsupported[1].card, "*DAMPING_FREQUENCY_RANGE");
}

TEST(ReadDeck, InitialVelocityGenerationTargets) {
  const std::string extra = R"(*SET_NODE_LIST
         3
         1         2
*INITIAL_VELOCITY_GENERATION
         0         3       1.0       5.0
       0.0       0.0       0.0       0.0       0.0       3.0
         1         2       0.0       1.0
       0.0       0.0       0.0
         3         3
       0.0       0.0       0.0
*INITIAL_VELOCITY
         0
      -1.0
)";
  using Target = model::InitialVelocity::Target;
  const model::Model m = read_deck_string(cube_deck("", extra), "ivg.k");
  ASSERT_EQ(m.initial_velocities.size(), 4u);
  EXPECT_EQ(m.initial_velocities[0].target, Target::All); // ID 0: STYP ignored
  EXPECT_EQ(m.initial_velocities[0].axis, (std::array<double, 3>{0, 0, 1}));
  EXPECT_EQ(m.initial_velocities[1].target, Target::Part);
  EXPECT_EQ(m.initial_velocities[2].target, Target::NodeSet);
  EXPECT_EQ(m.initial_velocities[3].target, Target::All);
  EXPECT_DOUBLE_EQ(m.initial_velocities[3].v[0], -1.0);
}

TEST(ReadDeck, SetNodeListGenerateSkipsGaps) {
  const std::string extra = "*SET_NODE_LIST_GENERATE\n         1\n         2       100\n";
  const model::Model m = read_deck_string(cube_deck("", extra), "gen.k");
  EXPECT_EQ(m.node_sets.at(1).nodes, (std::vector<model::Id>{2, 3, 4, 5, 6, 7, 8}));
}

TEST(ReadDeck, D3plotDtAndDefaults) {
  const std::string extra = "*DATABASE_BINARY_D3PLOT\n    1.0e-4\n*CONTROL_TIMESTEP\n\n";
  const model::Model m = read_deck_string(cube_deck("", extra), "d3.k");
  EXPECT_DOUBLE_EQ(m.database.d3plot_dt, 1e-4);
  EXPECT_DOUBLE_EQ(m.timestep.tssfac, 0.9);
}

} // namespace
} // namespace crumple::io

namespace crumple::io {

TEST(ReadDeck, SetNodeGeneralAndControlUnits) {
  // *SET_NODE_GENERAL: ALL, NODE and PART entries, expanded once the deck is read (PART: the
  // nodes of the part's elements, each once); *CONTROL_UNITS is recorded, the deck not scaled.
  using test::cube_deck;
  const std::string extra = R"(*SET_NODE_GENERAL_TITLE
by part
         7
PART               1
*SET_NODE_GENERAL
         8
NODE               2         5
ALL
*CONTROL_UNITS
mm        sec       mtrc_ton
)";
  const model::Model m = read_deck_string(cube_deck("", extra), "general.k");
  EXPECT_EQ(m.node_sets.at(7).nodes, (std::vector<model::Id>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(m.node_sets.at(8).nodes.size(), 10u);
  EXPECT_EQ(m.node_sets.at(8).nodes[0], 2);
  EXPECT_EQ(m.node_sets.at(8).nodes[1], 5);
  EXPECT_TRUE(m.units.given);
  EXPECT_EQ(m.units.length, "mm");
  EXPECT_EQ(m.units.mass, "mtrc_ton");
  EXPECT_DOUBLE_EQ(m.nodes.x[1], 1.0);
  // Other options are errors naming the field.
  try {
    read_deck_string(cube_deck("", "*SET_NODE_GENERAL\n         9\nBOX                1\n"),
                     "box.k");
    ADD_FAILURE() << "no error for BOX";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("OPTION of *SET_NODE_GENERAL"), std::string::npos)
        << e.what();
  }
}

TEST(ReadDeck, SetsOfSetsPartRangesAndSpellings) {
  // *SET_PART_LIST_GENERATE takes the parts that exist in its ranges; *SET_*_ADD the union of
  // its members, which may be _ADD sets themselves or come later in the deck.
  const std::string parts = "*PART\nb\n5,1,1\n*PART\nc\n7,1,1\n";
  const model::Model m = read_deck_string(
      cube_deck("", parts +
                        "*SET_PART_LIST_GENERATE\n1\n1,6\n*SET_PART_ADD\n3\n1,2\n"
                        "*SET_PART_LIST\n2\n7\n*SET_NODE_ADD\n10\n11,12\n*SET_NODE_ADD\n11\n12,13\n"
                        "*SET_NODE_LIST\n12\n1,2\n*SET_NODE_LIST\n13\n2,3\n"
                        "*DEFINE_CURVE\n1\n0,1\n1,1\n*BOUNDARY_PRESCRIBED_MOTION_NODES\n4,3,0,1\n"),
      "sets.k");
  EXPECT_EQ(m.part_sets.at(1).parts, (std::vector<model::Id>{1, 5}));
  EXPECT_EQ(m.part_sets.at(3).parts, (std::vector<model::Id>{1, 5, 7}));
  EXPECT_EQ(m.node_sets.at(10).nodes, (std::vector<model::Id>{1, 2, 3}));
  ASSERT_EQ(m.prescribed.size(), 1u);
  EXPECT_EQ(m.prescribed[0].target, 4);
  EXPECT_FALSE(m.prescribed[0].is_set);
  // A set that contains itself, and an undefined member, are errors.
  EXPECT_THROW(
      read_deck_string(cube_deck("", "*SET_NODE_ADD\n10\n11\n*SET_NODE_ADD\n11\n10\n"), "loop.k"),
      InputError);
  EXPECT_THROW(read_deck_string(cube_deck("", "*SET_PART_ADD\n3\n9\n"), "missing.k"), InputError);
}

TEST(ReadDeck, PartContactAndKeywordLineWords) {
  // *PART_CONTACT reads its contact card; a thickness or stiffness of its own is refused.
  const std::string part = "*PART_CONTACT\nb\n5,1,1\n0.2,0.1,0,0\n";
  EXPECT_NO_THROW(read_deck_string(cube_deck("", part), "pc.k"));
  EXPECT_THROW(
      read_deck_string(cube_deck("", "*PART_CONTACT\nb\n5,1,1\n0.2,0.1,0,0,0,0,2.0\n"), "ssf.k"),
      InputError);
  // Words after a keyword: a memory size on *KEYWORD is fine, a case id is refused.
  std::string deck = cube_deck();
  deck.replace(0, 8, "*KEYWORD 100m");
  EXPECT_NO_THROW(read_deck_string(deck, "memory.k"));
  deck.replace(0, 13, "*KEYWORD what");
  EXPECT_THROW(read_deck_string(deck, "what.k"), InputError);
  EXPECT_THROW(read_deck_string(cube_deck("", "*TITLE CID=1\ncase one\n"), "case.k"), InputError);
  // A part with an equation of state, adaptivity or a thermal material is refused.
  EXPECT_THROW(read_deck_string(cube_deck("", "*PART\nb\n5,1,1,3\n"), "eos.k"), InputError);
}

TEST(ReadDeck, ShellSetsAndShellPressures) {
  // *SET_SHELL_LIST and _GENERATE name shells; *LOAD_SHELL_SET / _ELEMENT load them as segments
  // N1-N4 (the same pressures as *LOAD_SEGMENT on those nodes); *SET_SOLID names solids.
  const std::string shells = "*PART\nsheet\n5,5,1\n*SECTION_SHELL\n5,2\n1.0,1.0,1.0,1.0\n"
                             "*NODE\n21,0,0,5\n22,1,0,5\n23,1,1,5\n24,0,1,5\n25,2,0,5\n26,2,1,5\n"
                             "*ELEMENT_SHELL\n11,5,21,22,23,24\n12,5,22,25,26,23\n"
                             "*DEFINE_CURVE\n1\n0,1\n1,1\n";
  const model::Model m = read_deck_string(
      cube_deck("", shells + "*SET_SHELL_LIST_GENERATE\n7\n11,12\n*SET_SHELL_LIST\n8\n12\n"
                             "*SET_SOLID\n9\n1\n*LOAD_SHELL_SET\n7,1,2.0\n*LOAD_SHELL_ELEMENT\n"
                             "12,1,3.0,0.5\n"),
      "shells.k");
  EXPECT_EQ(m.shell_sets.at(7).elements, (std::vector<model::Id>{11, 12}));
  EXPECT_EQ(m.solid_sets.at(9).elements, (std::vector<model::Id>{1}));
  ASSERT_EQ(m.pressures.size(), 3u);
  EXPECT_EQ(m.pressures[0].segment, (std::array<model::Id, 4>{21, 22, 23, 24}));
  EXPECT_EQ(m.pressures[1].segment, (std::array<model::Id, 4>{22, 25, 26, 23}));
  EXPECT_EQ(m.pressures[0].sf, 2.0);
  EXPECT_EQ(m.pressures[2].sf, 3.0);
  EXPECT_EQ(m.pressures[2].at, 0.5);
  EXPECT_THROW(read_deck_string(cube_deck("", shells + "*LOAD_SHELL_SET\n70,1\n"), "x.k"),
               InputError);
  EXPECT_THROW(read_deck_string(cube_deck("", shells + "*SET_SHELL_LIST\n8\n99\n"), "y.k"),
               InputError);
}

} // namespace crumple::io

namespace crumple::io {
namespace {

using test::cube_deck;

/// `text` written to a fresh file in the test's temporary folder; its path.
std::string write_deck(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "crumple_case_decks";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

} // namespace

TEST(ReadDeck, CaseSectionsSelectTheirKeywords) {
  // *CASE: each case takes the keywords outside any section and those of its own sections
  // (*CASE_BEGIN_n ... *CASE_END_n, or CID=n after a keyword's name); MEMORY= has no effect.
  const std::string cases = "*CASE\n       101 LOW\nMEMORY=20M\n1\n*CASE\n       102\n2,3\n";
  const std::string sections = "*CASE_BEGIN_1\n*INITIAL_VELOCITY\n0\n1.0,0,0\n*CASE_END_1\n"
                               "*CASE_BEGIN_2\n*INITIAL_VELOCITY\n0\n2.0,0,0\n*CASE_END_2\n"
                               "*TITLE CID=3\ncase three\n";
  std::string deck = cube_deck("", sections);
  deck.replace(deck.find("*CONTROL_TERMINATION"), 0, cases);
  const std::string path = write_deck("cases.k", deck);
  const auto found = read_cases(path);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].id, 101);
  EXPECT_EQ(found[0].jobid, "LOW");
  EXPECT_EQ(found[0].sections, std::vector<int>{1});
  EXPECT_EQ(found[1].id, 102);
  EXPECT_EQ(found[1].jobid, "");
  EXPECT_EQ(found[1].sections, (std::vector<int>{2, 3}));
  ReadOptions one, two;
  one.deck_case = &found[0];
  two.deck_case = &found[1];
  const model::Model m1 = read_deck(path, one), m2 = read_deck(path, two);
  ASSERT_EQ(m1.initial_velocities.size(), 1u);
  EXPECT_EQ(m1.initial_velocities[0].v[0], 1.0);
  EXPECT_EQ(m1.title, "");
  ASSERT_EQ(m2.initial_velocities.size(), 1u);
  EXPECT_EQ(m2.initial_velocities[0].v[0], 2.0);
  EXPECT_EQ(m2.title, "case three");
  // Without a case selected the deck is refused, naming *CASE.
  EXPECT_THROW(read_deck(path), InputError);
  // Malformed sections and settings are input errors.
  // (read_cases, then reading the deck: a deck without *CASE in its main file is read once.)
  auto cases_error = [&](const std::string& name, const std::string& text) {
    const std::string path = write_deck(name, text);
    try {
      if (read_cases(path).empty()) read_deck(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(cases_error("open.k", cube_deck("", "*CASE\n1\n1\n*CASE_BEGIN_1\n*TITLE\nx\n"))
                .find("without *CASE_END_1"),
            std::string::npos);
  EXPECT_NE(cases_error("end.k", cube_deck("", "*CASE\n1\n1\n*CASE_END_1\n")).find("without"),
            std::string::npos);
  EXPECT_NE(cases_error("cmd.k", cube_deck("", "*CASE\n1\nJOBID=x\n1\n")).find("COMMANDS"),
            std::string::npos);
  EXPECT_NE(cases_error("none.k", cube_deck("", "*TITLE CID=1\nx\n")).find("has no *CASE"),
            std::string::npos);
}

TEST(ReadDeck, RestartDumpIntervals) {
  // *DATABASE_BINARY_D3DUMP and _RUNRSF: CYCL, cycles between dumps.
  EXPECT_EQ(read_deck(data_dir + "/bar_fixed.k").database.d3dump_cycles, 1000);
  const model::Model m = read_deck_string(
      cube_deck("", "*DATABASE_BINARY_RUNRSF\n500,1\n*DATABASE_BINARY_D3DUMP\n2e4\n"), "d.k");
  EXPECT_EQ(m.database.runrsf_cycles, 500);
  EXPECT_EQ(m.database.d3dump_cycles, 20000);
  for (const char* bad : {"*DATABASE_BINARY_D3DUMP\n-5\n", "*DATABASE_BINARY_D3DUMP\n2.5\n",
                          "*DATABASE_BINARY_RUNRSF\n100,3\n"}) {
    try {
      read_deck_string(cube_deck("", bad), "d.k");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("d.k:23: error in field"), std::string::npos)
          << e.what();
    }
  }
}

TEST(ReadDeck, SourceHashFollowsEveryCard) {
  // A restart dump is taken up only by the deck that wrote it: the same text gives the same
  // fingerprint, any change to a card another.
  const std::string deck = cube_deck();
  const std::uint64_t h = read_deck_string(deck, "a.k").source_hash;
  EXPECT_EQ(read_deck_string(deck, "b.k").source_hash, h);
  const std::string denser = test::replace_line(deck, "         1    7.8e-9  210000.0       0.3",
                                                "         1    7.9e-9  210000.0       0.3");
  EXPECT_NE(read_deck_string(denser, "a.k").source_hash, h);
  EXPECT_NE(read_deck_string(cube_deck("", "*DATABASE_GLSTAT\n1e-5\n"), "a.k").source_hash, h);
}

TEST(ReadDeck, RestartDeckChangesTheEndAndTheIntervalsOnly) {
  model::Model m = read_deck_string(cube_deck("", "*DATABASE_GLSTAT\n1e-5\n"), "a.k");
  read_restart_deck(write_deck("restart.k", "*KEYWORD\n*TITLE\nlonger\n*CONTROL_TERMINATION\n"
                                            "0.003\n*DATABASE_GLSTAT\n2e-5\n"
                                            "*DATABASE_BINARY_D3DUMP\n100\n*END\n"),
                    m);
  EXPECT_EQ(m.termination.endtim, 0.003);
  EXPECT_EQ(m.database.glstat_dt, 2e-5);
  EXPECT_EQ(m.database.d3dump_cycles, 100);
  EXPECT_EQ(m.title, "");
  for (const char* bad : {"*KEYWORD\n*MAT_ELASTIC\n1,1e-9,1,0.3\n", "*KEYWORD\n*NOT_A_KEYWORD\n",
                          "*KEYWORD\n*CONTROL_TERMINATION\n1\n*CONTROL_TERMINATION\n2\n"}) {
    const std::string path = write_deck("bad_restart.k", bad);
    try {
      read_restart_deck(path, m);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ":"), std::string::npos) << e.what();
    }
  }
}

TEST(ReadDeck, IdsUpTo2To53) {
  // Ids are 64-bit; the histories write them as exact integers, which doubles hold to 2^53.
  const model::Model m = read_deck_string(cube_deck("", "*NODE\n3000000000,5,5,5\n"), "i.k");
  EXPECT_EQ(m.nodes.id.back(), 3000000000);
  try {
    read_deck_string(cube_deck("", "*NODE\n9007199254740993,5,5,5\n"), "i.k");
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("i.k:23: error in field NID of *NODE: id must be at most "
                                         "9007199254740992"),
              std::string::npos)
        << e.what();
  }
}

} // namespace crumple::io
