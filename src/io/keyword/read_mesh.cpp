/// *NODE, *ELEMENT_SOLID, *ELEMENT_SHELL, *PART, *SECTION_SOLID, *SECTION_SHELL.
#include "io/keyword/handlers.hpp"

#include <algorithm>
#include <cmath>

namespace crumple::io::keyword {
namespace {

/// Room for n entries, growing geometrically so that many small blocks stay linear in time.
template <class T>
void reserve_more(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) v.reserve(std::max(n, 2 * v.capacity()));
}

/// *NODE TC/RC constraint code 0-7 (written as integer or real; truncated).
int constraint_code(const Card& card, std::string_view field) {
  const double v = card.real(field);
  // Range first: converting a value beyond int's range would be undefined.
  if (!(v >= 0.0 && v < 8.0))
    throw card.error(field, "constraint code must be 0-7, got '" + card.text(field) + "'");
  return static_cast<int>(std::trunc(v));
}

void add_solid(ReadContext& ctx, const Card& first, const Card& nodes) {
  const Id eid = first.positive_id("EID");
  model::SolidElements& s = ctx.model.solids;
  std::array<Id, 8> n{};
  static constexpr std::string_view names[8] = {"N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8"};
  for (int i = 0; i < 8; ++i) n[i] = nodes.id(names[i]);
  // A tetrahedron written N1-N4 with N5-N8 blank is N1 N2 N3 N4 N4 N4 N4 N4.
  if (n[3] != 0 && n[4] == 0 && n[5] == 0 && n[6] == 0 && n[7] == 0)
    for (int i = 4; i < 8; ++i) n[i] = n[3];
  s.id.push_back(eid);
  s.part.push_back(first.id("PID"));
  s.nodes.push_back(n);
  s.pos.push_back(first.where());
}

/// Error at the first repeated id of `ids` (positions `pos`): named as `field`, `what`.
void check_unique(const model::IdIndex& index, const std::vector<Id>& ids,
                  const std::vector<SourceLine>& pos, const char* field, const char* what) {
  if (const auto r = index.first_repeat()) {
    const SourceLine& first = pos[r->first];
    throw InputError(pos[r->second], field,
                     std::string("duplicate ") + what + " id " + std::to_string(ids[r->second]) +
                         " (first defined at " + first.file.name() + ":" +
                         std::to_string(first.line) + ")");
  }
}

} // namespace

void index_elements(ReadContext& ctx) {
  const model::Model& m = ctx.model;
  check_unique(model::IdIndex(m.nodes.id), m.nodes.id, m.nodes.pos, "NID of *NODE", "node");
  ctx.solid_index = model::IdIndex(m.solids.id);
  check_unique(ctx.solid_index, m.solids.id, m.solids.pos, "EID of *ELEMENT_SOLID", "element");
  ctx.shell_index = model::IdIndex(m.shells.id);
  check_unique(ctx.shell_index, m.shells.id, m.shells.pos, "EID of *ELEMENT_SHELL",
               "shell element");
  check_unique(model::IdIndex(m.discretes.id), m.discretes.id, m.discretes.pos,
               "EID of *ELEMENT_DISCRETE", "discrete element");
  ctx.beam_index = model::IdIndex(m.beams.id);
  check_unique(ctx.beam_index, m.beams.id, m.beams.pos, "EID of *ELEMENT_BEAM", "beam element");
}

void read_node(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef layout[] = {{"NID", 8}, {"X", 16}, {"Y", 16},
                                        {"Z", 16},  {"TC", 8}, {"RC", 8}};
  model::Nodes& nodes = ctx.model.nodes;
  const std::size_t n = nodes.size() + block.cards.size();
  reserve_more(nodes.id, n);
  for (auto* v : {&nodes.x, &nodes.y, &nodes.z}) reserve_more(*v, n);
  reserve_more(nodes.tc, n);
  reserve_more(nodes.rc, n);
  reserve_more(nodes.pos, n);
  for (CardStream cards(block); cards.more();) {
    const Card c = cards.next(layout);
    const Id nid = c.positive_id("NID");
    nodes.id.push_back(nid);
    for (const std::string_view f : {"X", "Y", "Z"}) {
      // Far beyond any unit system: lengths, areas and volumes of such numbers overflow.
      const double v = c.real(f);
      if (!(std::abs(v) <= 1e100))
        throw c.error(f, "coordinate out of range (|x| <= 1e100), got '" + c.text(f) + "'");
      (f == "X" ? nodes.x : f == "Y" ? nodes.y : nodes.z).push_back(v);
    }
    nodes.tc.push_back(constraint_code(c, "TC"));
    nodes.rc.push_back(constraint_code(c, "RC"));
    nodes.pos.push_back(c.where());
  }
}

/// Two layouts: legacy `EID PID N1..N8` on one card, or `EID PID` then `N1..N10`. The third
/// field of the first card decides for the whole block (non-zero: legacy), as OpenRadioss does.
void read_element_solid(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef legacy[] = {{"EID", 8}, {"PID", 8}, {"N1", 8}, {"N2", 8}, {"N3", 8},
                                        {"N4", 8},  {"N5", 8},  {"N6", 8}, {"N7", 8}, {"N8", 8}};
  static constexpr FieldDef head[] = {{"EID", 8}, {"PID", 8}};
  static constexpr FieldDef node_card[] = {{"N1", 8}, {"N2", 8}, {"N3", 8}, {"N4", 8}, {"N5", 8},
                                           {"N6", 8}, {"N7", 8}, {"N8", 8}, {"N9", 8}, {"N10", 8}};
  CardStream cards(block);
  if (!cards.more()) return;
  const bool one_card = Card(cards.peek(), block.name, legacy, block.format).id("N1") != 0;
  model::SolidElements& s = ctx.model.solids;
  const std::size_t n = s.size() + (one_card ? block.cards.size() : block.cards.size() / 2);
  reserve_more(s.id, n);
  reserve_more(s.part, n);
  reserve_more(s.nodes, n);
  reserve_more(s.pos, n);
  while (cards.more()) {
    if (one_card) {
      const Card c = cards.next(legacy);
      add_solid(ctx, c, c);
    } else {
      const Card first = cards.next(head);
      const Card nodes = cards.next(node_card);
      for (std::string_view extra : {"N9", "N10"})
        if (nodes.id(extra) != 0)
          throw nodes.error(extra, "10-node tetrahedra are not supported (only 8-node solids)");
      add_solid(ctx, first, nodes);
    }
  }
}

/// `EID PID N1..N4` (N5-N8 must be blank: 8-node shells are not supported); triangles have
/// N4 = N3 (a blank N4 is read as N3). _THICKNESS adds a card of nodal thicknesses THIC1-4.
void read_element_shell(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef layout[] = {{"EID", 8}, {"PID", 8}, {"N1", 8}, {"N2", 8}, {"N3", 8},
                                        {"N4", 8},  {"N5", 8},  {"N6", 8}, {"N7", 8}, {"N8", 8}};
  static constexpr FieldDef thickness[] = {
      {"THIC1", 16}, {"THIC2", 16}, {"THIC3", 16}, {"THIC4", 16}, {"BETA", 16}};
  const bool with_thickness = block.has_option("THICKNESS");
  model::ShellElements& s = ctx.model.shells;
  const std::size_t n = s.size() + (with_thickness ? block.cards.size() / 2 : block.cards.size());
  reserve_more(s.id, n);
  reserve_more(s.part, n);
  reserve_more(s.nodes, n);
  reserve_more(s.pos, n);
  for (CardStream cards(block); cards.more();) {
    const Card c = cards.next(layout);
    const Id eid = c.positive_id("EID");
    for (std::string_view extra : {"N5", "N6", "N7", "N8"})
      if (c.id(extra) != 0)
        throw c.error(extra, "8-node shells are not supported (only 3- and 4-node shells)");
    std::array<Id, 4> nodes{c.id("N1"), c.id("N2"), c.id("N3"), c.id("N4")};
    if (nodes[3] == 0) nodes[3] = nodes[2];
    s.id.push_back(eid);
    s.part.push_back(c.id("PID"));
    s.nodes.push_back(nodes);
    s.pos.push_back(c.where());
    if (with_thickness) {
      const Card t = cards.next(thickness);
      t.require_zero("BETA", "a material angle (BETA) on a shell");
      if (s.thickness.size() + 1 < s.size()) s.thickness.resize(s.size() - 1);
      s.thickness.push_back({t.real("THIC1"), t.real("THIC2"), t.real("THIC3"), t.real("THIC4")});
    }
  }
  if (!s.thickness.empty()) s.thickness.resize(s.size());
}

/// Card 1 `SECID ELFORM SHRF NIP PROPT QR/IRID ICOMP SETYP`, card 2 `T1-T4 NLOC MAREA IDOF
/// EDGSET`, repeated for each section of the keyword.
void read_section_shell(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef card1[] = {{"SECID"}, {"ELFORM"}, {"SHRF"},  {"NIP"},
                                       {"PROPT"}, {"QR"},     {"ICOMP"}, {"SETYP"}};
  static constexpr FieldDef card2[] = {{"T1"},   {"T2"},    {"T3"},   {"T4"},
                                       {"NLOC"}, {"MAREA"}, {"IDOF"}, {"EDGSET"}};
  CardStream cards(block);
  while (cards.more()) {
    if (block.has_option("TITLE")) cards.next_title();
    const Card c = cards.next(card1);
    model::SectionShell s;
    s.id = c.positive_id("SECID");
    s.elform = c.integer("ELFORM", 2);
    if (s.elform == 0) s.elform = 2;
    if (s.elform != 2 && s.elform != 16)
      throw c.error("ELFORM", "shell formulation " + c.text("ELFORM") +
                                  " is not supported (ELFORM 2, Belytschko-Tsay, and 16, fully "
                                  "integrated; triangles as degenerate quadrilaterals)");
    s.shrf = c.real("SHRF");
    if (s.shrf == 0) s.shrf = 1.0;
    if (!(s.shrf > 0))
      throw c.error("SHRF", "shear correction factor must be positive, got " + c.text("SHRF"));
    s.nip = c.integer("NIP");
    if (s.nip == 0) s.nip = 2;
    if (s.nip < 1 || s.nip > 10)
      throw c.error("NIP", "through-thickness points must be 1-10, got " + c.text("NIP"));
    s.qr = c.real("QR");
    if (s.qr != 0)
      throw c.error("QR", "integration rule " + c.text("QR") +
                              " is not supported (only 0, Gauss; Lobatto with INTGRD 1 of "
                              "*CONTROL_SHELL)");
    c.require_zero("ICOMP", "composite shells (ICOMP 1)");
    const int setyp = c.integer("SETYP", 1);
    if (setyp != 1) throw c.unsupported("SETYP", c.text("SETYP"));
    const Card t = cards.next(card2);
    s.t[0] = t.real("T1");
    for (int k = 1; k < 4; ++k) {
      static constexpr std::string_view names[4] = {"T1", "T2", "T3", "T4"};
      s.t[k] = t.real(names[k]);
      if (s.t[k] == 0) s.t[k] = s.t[0];
    }
    for (int k = 0; k < 4; ++k) {
      static constexpr std::string_view names[4] = {"T1", "T2", "T3", "T4"};
      if (s.t[k] < 0)
        throw t.error(names[k], "shell thickness must not be negative, got " + t.text(names[k]));
    }
    s.nloc = t.integer("NLOC");
    if (s.nloc != 0)
      throw t.error("NLOC", "a reference surface off the mid-surface (NLOC " + t.text("NLOC") +
                                ") is not supported");
    t.require_zero("MAREA", "non-structural mass (MAREA)");
    t.require_zero("EDGSET", "an edge node set (EDGSET)");
    s.pos = c.pos();
    if (ctx.model.sections.contains(s.id))
      throw duplicate_error(c, "SECID", "section", s.id, ctx.model.sections.at(s.id).pos.where());
    insert_unique(ctx.model.shell_sections, s.id, std::move(s), c, "SECID", "section");
  }
}

/// Repeating pairs: a heading card (always present, may be blank) and the data card.
void read_part(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef layout[] = {{"PID"},  {"SECID"}, {"MID"},    {"EOSID"},
                                        {"HGID"}, {"GRAV"},  {"ADPOPT"}, {"TMID"}};
  for (CardStream cards(block); cards.more();) {
    model::Part p;
    p.title = cards.next_title();
    const Card c = cards.next(layout);
    p.id = c.positive_id("PID");
    p.secid = c.id("SECID");
    p.mid = c.id("MID");
    p.eosid = c.id("EOSID");
    p.hgid = c.id("HGID");
    c.require_zero("ADPOPT", "adaptive remeshing");
    c.require_zero("TMID", "thermal material");
    // GRAV initializes the gravity stress of *LOAD_DENSITY_DEPTH, which is not read: no effect.
    p.pos = c.pos();
    if (block.has_option("CONTACT")) {
      // FS FD DC VC serve contacts with FS -1, which are refused; OPTT (contact thickness),
      // SFT (its scale) and SSF (penalty scale) would change every contact of the part.
      static constexpr FieldDef contact[] = {{"FS"},   {"FD"},  {"DC"},  {"VC"},
                                             {"OPTT"}, {"SFT"}, {"SSF"}, {"CPARM8"}};
      const Card k = cards.next(contact);
      k.require_zero("OPTT", "contact thickness of the part");
      k.require_default("SFT", 1.0, "contact thickness scale of the part");
      k.require_default("SSF", 1.0, "contact stiffness scale of the part");
      k.require_zero("CPARM8", "beam contact option of the part");
      for (const std::string_view f : {"FS", "FD", "DC", "VC"}) k.real(f); // checked numbers
    }
    // The rigid body's mass, centre, inertia and initial velocity (a *MAT_RIGID part: checked
    // by validate_model).
    if (block.has_option("INERTIA")) p.inertia = read_given_inertia(cards);
    insert_unique(ctx.model.parts, p.id, std::move(p), c, "PID", "part");
  }
}

void read_section_solid(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef layout[] = {{"SECID"},   {"ELFORM"},  {"AET"},    {"UNUSED4"},
                                        {"UNUSED5"}, {"UNUSED6"}, {"COHOFF"}, {"GASKETT"}};
  CardStream cards(block);
  if (block.has_option("TITLE")) cards.next_title();
  const Card c = cards.next(layout);
  model::SectionSolid s;
  s.id = c.positive_id("SECID");
  // ELFORM 0 is a real choice in the manual (honeycomb), but a blank field also reads as 0:
  // both are taken as the default 1.
  s.elform = c.integer("ELFORM", 1);
  if (s.elform == 0) s.elform = 1;
  if (s.elform != 1 && s.elform != 2 && s.elform != 10)
    throw c.error("ELFORM", "solid formulation " + c.text("ELFORM") +
                                " is not supported (ELFORM 1, the one-point hexahedron, 2, the "
                                "selectively reduced hexahedron, and 10, the one-point "
                                "tetrahedron)");
  s.pos = c.pos();
  cards.expect_end();
  if (ctx.model.shell_sections.contains(s.id))
    throw duplicate_error(c, "SECID", "section", s.id,
                          ctx.model.shell_sections.at(s.id).pos.where());
  insert_unique(ctx.model.sections, s.id, std::move(s), c, "SECID", "section");
}

/// `EID PID N1 N2 VID S PF OFFSET` (I8 x 5, E16, I8, E16): VID 0 (the nodes' axis) only;
/// S 0 is read as 1; PF (output flag) has no effect.
void read_element_discrete(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef layout[] = {{"EID", 8}, {"PID", 8}, {"N1", 8}, {"N2", 8},
                                        {"VID", 8}, {"S", 16},  {"PF", 8}, {"OFFSET", 16}};
  model::DiscreteElements& d = ctx.model.discretes;
  for (CardStream cards(block); cards.more();) {
    const Card c = cards.next(layout);
    const Id eid = c.positive_id("EID");
    c.require_zero("VID", "orientation vector (the spring acts along its nodes' axis)");
    c.integer("PF");
    const Id n1 = c.positive_id("N1"), n2 = c.positive_id("N2");
    if (n1 == n2) throw c.error("N2", "a discrete element needs two distinct nodes");
    const double sc = c.real("S");
    d.id.push_back(eid);
    d.part.push_back(c.positive_id("PID"));
    d.nodes.push_back({n1, n2});
    d.scale.push_back(sc == 0 ? 1.0 : sc);
    d.offset.push_back(c.real("OFFSET"));
    d.pos.push_back(c.where());
  }
}

/// Card 1 `SECID DRO KD V0 CL FD`, card 2 `CDL TDL`: DRO 0 (translational); the dynamic
/// magnification, clearance, failure and deflection limits must hold their defaults.
void read_section_discrete(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef card1[] = {{"SECID"}, {"DRO"}, {"KD"}, {"V0"}, {"CL"}, {"FD"}};
  static constexpr FieldDef card2[] = {{"CDL"}, {"TDL"}};
  CardStream cards(block);
  if (block.has_option("TITLE")) cards.next_title();
  while (cards.more()) {
    const Card c = cards.next(card1);
    model::SectionDiscrete s;
    s.id = c.positive_id("SECID");
    s.pos = c.pos();
    c.require_zero("DRO", "torsional discrete elements");
    c.require_zero("KD", "dynamic magnification factor");
    c.require_zero("V0", "test velocity of the dynamic magnification");
    c.require_zero("CL", "clearance");
    c.require_zero("FD", "failure deflection");
    if (const std::optional<Card> c2 = cards.next_optional(card2)) {
      c2->require_zero("CDL", "compressive deflection limit");
      c2->require_zero("TDL", "tensile deflection limit");
    }
    if (ctx.model.sections.contains(s.id) || ctx.model.shell_sections.contains(s.id))
      throw c.error("SECID", "section " + std::to_string(s.id) + " is defined twice");
    insert_unique(ctx.model.discrete_sections, s.id, std::move(s), c, "SECID", "section");
  }
}

} // namespace crumple::io::keyword
