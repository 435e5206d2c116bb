/// *MAT_ELASTIC (001), *MAT_PLASTIC_KINEMATIC (003), *MAT_PIECEWISE_LINEAR_PLASTICITY (024),
/// *MAT_RIGID (020), *HOURGLASS. Physical ranges are checked later, in validate_model.
#include "io/keyword/handlers.hpp"

#include <cmath>

namespace crumple::io::keyword {
namespace {

/// Title (with _TITLE) and the MID RO E PR fields common to every material.
model::Material read_common(const Block& block, const Card& c, std::string title,
                            model::MaterialKind kind) {
  model::Material m;
  m.id = c.positive_id("MID");
  m.kind = kind;
  m.keyword = block.name;
  m.title = std::move(title);
  m.ro = c.real("RO");
  m.e = c.real("E");
  m.pr = c.real("PR");
  m.pos = c.pos();
  return m;
}

std::string optional_title(CardStream& cards, const Block& block) {
  return block.has_option("TITLE") ? cards.next_title() : std::string();
}

void add_material(ReadContext& ctx, model::Material m, const Card& c) {
  const Id id = m.id;
  insert_unique(ctx.model.materials, id, std::move(m), c, "MID", "material");
}

} // namespace

void read_mat_elastic(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef layout[] = {{"MID"}, {"RO"}, {"E"}, {"PR"}, {"DA"}, {"DB"}, {"K"}};
  CardStream cards(block);
  std::string title = optional_title(cards, block);
  const Card c = cards.next(layout);
  model::Material m = read_common(block, c, std::move(title), model::MaterialKind::Elastic);
  if (m.e < 0) throw c.unsupported("E", c.text("E") + " (E<0: modulus from a curve)");
  cards.expect_end();
  add_material(ctx, std::move(m), c);
}

/// `MID RO E PR K N SRC SRP`, then `SIGY VP EPSF`: sigma_y = K (eps_yp + eps_p)^N with
/// Cowper-Symonds rate effects; eps_yp from SIGY (a strain below 0.02, else (SIGY/K)^(1/N)) or,
/// SIGY 0, where the power law meets the elastic line, (E/K)^(1/(N-1)). EPSF: failure strain.
void read_mat_power_law_plasticity(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef card1[] = {{"MID"}, {"RO"}, {"E"},   {"PR"},
                                       {"K"},   {"N"},  {"SRC"}, {"SRP"}};
  static constexpr FieldDef card2[] = {{"SIGY"}, {"VP"}, {"EPSF"}};
  CardStream cards(block);
  std::string title = optional_title(cards, block);
  const Card c = cards.next(card1);
  model::Material m =
      read_common(block, c, std::move(title), model::MaterialKind::PowerLawPlasticity);
  m.k = c.real("K");
  m.n = c.real("N");
  if (!(m.k > 0.0 && m.k <= 1e100))
    throw c.error("K", "strength coefficient must be positive, got '" + c.text("K") + "'");
  if (!(m.n >= 0.0 && m.n < 1.0))
    throw c.error("N", "hardening exponent must be in [0, 1), got '" + c.text("N") + "'");
  m.src = c.real("SRC");
  m.srp = c.real("SRP");
  if (const std::optional<Card> c2 = cards.next_optional(card2)) {
    m.sigy = c2->real("SIGY");
    if (m.sigy < 0) throw c2->error("SIGY", "must not be negative, got '" + c2->text("SIGY") + "'");
    if (c2->real("VP") != 0) throw c2->unsupported("VP", c2->text("VP") + " (viscoplastic)");
    m.fail = c2->real("EPSF");
    if (m.fail < 0) throw c2->error("EPSF", "must not be negative, got '" + c2->text("EPSF") + "'");
  }
  cards.expect_end();
  add_material(ctx, std::move(m), c);
}

void read_mat_plastic_kinematic(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef card1[] = {{"MID"},  {"RO"},   {"E"},   {"PR"},
                                       {"SIGY"}, {"ETAN"}, {"BETA"}};
  static constexpr FieldDef card2[] = {{"SRC"}, {"SRP"}, {"FS"}, {"VP"}};
  CardStream cards(block);
  std::string title = optional_title(cards, block);
  const Card c = cards.next(card1);
  model::Material m =
      read_common(block, c, std::move(title), model::MaterialKind::PlasticKinematic);
  m.sigy = c.real("SIGY");
  m.etan = c.real("ETAN");
  m.beta = c.real("BETA");
  if (const std::optional<Card> c2 = cards.next_optional(card2)) {
    m.src = c2->real("SRC");
    m.srp = c2->real("SRP");
    m.fail = c2->real("FS");
    if (m.fail < 0)
      throw c2->unsupported("FS", c2->text("FS") + " (negative failure strain: other criteria)");
    if (c2->real("VP") != 0) throw c2->unsupported("VP", c2->text("VP") + " (viscoplastic)");
  }
  cards.expect_end();
  add_material(ctx, std::move(m), c);
}

void read_mat_piecewise_linear_plasticity(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef card1[] = {{"MID"},  {"RO"},   {"E"},    {"PR"},
                                       {"SIGY"}, {"ETAN"}, {"FAIL"}, {"TDEL"}};
  static constexpr FieldDef card2[] = {{"C"},  {"P"},       {"LCSS"},  {"LCSR"},
                                       {"VP"}, {"UNUSED6"}, {"RFILTF"}};
  static constexpr FieldDef eps_card[] = {{"EPS1"}, {"EPS2"}, {"EPS3"}, {"EPS4"},
                                          {"EPS5"}, {"EPS6"}, {"EPS7"}, {"EPS8"}};
  static constexpr FieldDef es_card[] = {{"ES1"}, {"ES2"}, {"ES3"}, {"ES4"},
                                         {"ES5"}, {"ES6"}, {"ES7"}, {"ES8"}};
  CardStream cards(block);
  std::string title = optional_title(cards, block);
  const Card c = cards.next(card1);
  model::Material m =
      read_common(block, c, std::move(title), model::MaterialKind::PiecewiseLinearPlasticity);
  m.sigy = c.real("SIGY");
  m.etan = c.real("ETAN");
  m.fail = c.real("FAIL");
  if (m.fail < 0)
    throw c.unsupported("FAIL", c.text("FAIL") + " (user-defined failure subroutine)");
  m.tdel = c.real("TDEL");
  if (m.tdel < 0) throw c.error("TDEL", "must not be negative, got '" + c.text("TDEL") + "'");
  const Card c2 = cards.next(card2);
  m.src = c2.real("C");
  m.srp = c2.real("P");
  m.lcss = c2.id("LCSS");
  if (c2.id("LCSR") != 0)
    throw c2.unsupported("LCSR", c2.text("LCSR") + " (yield scale curve vs strain rate)");
  if (c2.real("VP") != 0) throw c2.unsupported("VP", c2.text("VP") + " (viscoplastic)");
  const std::optional<Card> eps = cards.next_optional(eps_card);
  const std::optional<Card> es = cards.next_optional(es_card);
  if (eps && !es) throw InputError(block.pos, "", block.name + " gives EPS1-8 without ES1-8");
  if (eps) {
    // Pre-processors write all eight pairs, unused ones as 0: the table ends at the last pair
    // with a non-zero value (EPS1 = 0 is the normal first point).
    std::size_t n = 0;
    for (std::size_t i = 0; i < 8; ++i)
      if (eps->real(eps_card[i].name) != 0 || es->real(es_card[i].name) != 0) n = i + 1;
    for (std::size_t i = 0; i < n; ++i) {
      m.eps.push_back(eps->real(eps_card[i].name));
      m.es.push_back(es->real(es_card[i].name));
    }
  }
  cards.expect_end();
  add_material(ctx, std::move(m), c);
}

/// Card 1 MID RO E PR N COUPLE M ALIAS, optional card 2 CMO CON1 CON2 (SPCNID XSPC YSPC ZSPC
/// only matter for |CMO| = 2), optional card 3 (output system) skipped. E and PR only set the
/// contact stiffness; mass and inertia come from the elements.
void read_mat_rigid(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef card1[] = {{"MID"}, {"RO"},     {"E"}, {"PR"},
                                       {"N"},   {"COUPLE"}, {"M"}, {"ALIAS"}};
  static constexpr FieldDef card2[] = {{"CMO"},  {"CON1"}, {"CON2"}, {"SPCNID"},
                                       {"XSPC"}, {"YSPC"}, {"ZSPC"}};
  static constexpr FieldDef card3[] = {{"LCO"}, {"A2"}, {"A3"},     {"V1"},
                                       {"V2"},  {"V3"}, {"BNDLCO"}, {"UNUSED8"}};
  CardStream cards(block);
  std::string title = optional_title(cards, block);
  const Card c = cards.next(card1);
  model::Material m = read_common(block, c, std::move(title), model::MaterialKind::Rigid);
  c.require_zero("N", "MADYMO coupling");
  c.require_zero("COUPLE", "MADYMO coupling option");
  c.require_zero("M", "MADYMO/CAL3D coupling system");
  // ALIAS (VDA surface name) has no effect on the mechanics.
  if (const std::optional<Card> c2 = cards.next_optional(card2)) {
    const double cmo = c2->real("CMO");
    if (cmo == -1)
      throw c2->unsupported("CMO", c2->text("CMO") + " (constraints in a local system)");
    if (cmo == 2 || cmo == -2)
      throw c2->unsupported("CMO", c2->text("CMO") + " (constraints at a point or node)");
    if (cmo != 0 && cmo != 1)
      throw c2->error("CMO", "must be 0 (no constraints) or 1 (CON1/CON2 codes), got '" +
                                 c2->text("CMO") + "'");
    m.cmo = static_cast<int>(cmo);
    const auto code = [&](std::string_view field) {
      const double v = c2->real(field);
      if (v != std::trunc(v) || v < 0 || v > 7)
        throw c2->error(field, "constraint code must be 0-7, got '" + c2->text(field) + "'");
      if (v != 0 && m.cmo == 0)
        throw c2->error(field, "constraint code " + c2->text(field) +
                                   " has no effect with CMO = 0 (set CMO = 1)");
      return static_cast<int>(v);
    };
    m.con1 = code("CON1");
    m.con2 = code("CON2");
  }
  cards.next_optional(card3); // output coordinate system: no effect on the mechanics
  cards.expect_end();
  add_material(ctx, std::move(m), c);
}

void read_hourglass(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef layout[] = {{"HGID"}, {"IHQ"}, {"QM"}, {"IBQ"},
                                        {"Q1"},   {"Q2"},  {"QB"}, {"QW"}};
  CardStream cards(block);
  if (block.has_option("TITLE")) cards.next_title();
  const Card c = cards.next(layout);
  model::Hourglass h;
  h.id = c.positive_id("HGID");
  h.ihq = c.integer("IHQ");
  if (h.ihq < 0 || h.ihq > 5)
    throw c.error("IHQ", "hourglass type " + c.text("IHQ") + " is not supported (0-5)");
  h.qh = c.real("QM");
  if (h.qh == 0) h.qh = 0.1;
  h.q1 = c.real("Q1");
  if (h.q1 == 0) h.q1 = 1.5;
  h.q2 = c.real("Q2");
  if (h.q2 == 0) h.q2 = 0.06;
  h.pos = c.pos();
  cards.expect_end();
  insert_unique(ctx.model.hourglass, h.id, std::move(h), c, "HGID", "hourglass");
}

namespace {

/// A discrete element's material: MID and title (no density or modulus).
model::Material discrete_material(const Block& block, const Card& c, std::string title,
                                  model::MaterialKind kind) {
  model::Material m;
  m.id = c.positive_id("MID");
  m.kind = kind;
  m.keyword = block.name;
  m.title = std::move(title);
  m.pos = c.pos();
  return m;
}

} // namespace

/// `MID K`: F = K delta.
void read_mat_spring_elastic(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef layout[] = {{"MID"}, {"K"}};
  CardStream cards(block);
  std::string title = optional_title(cards, block);
  const Card card = cards.next(layout);
  const Card* c = &card;
  model::Material m =
      discrete_material(block, card, std::move(title), model::MaterialKind::SpringElastic);
  m.k = c->real("K");
  if (!(m.k > 0 && m.k <= 1e100)) throw c->error("K", "stiffness must be positive");
  cards.expect_end();
  add_material(ctx, std::move(m), *c);
}

/// `MID DC`: F = DC rate.
void read_mat_damper_viscous(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef layout[] = {{"MID"}, {"DC"}};
  CardStream cards(block);
  std::string title = optional_title(cards, block);
  const Card card = cards.next(layout);
  const Card* c = &card;
  model::Material m =
      discrete_material(block, card, std::move(title), model::MaterialKind::DamperViscous);
  m.dc = c->real("DC");
  if (!(m.dc > 0 && m.dc <= 1e100)) throw c->error("DC", "damping constant must be positive");
  cards.expect_end();
  add_material(ctx, std::move(m), *c);
}

/// `MID LCD LCR`: F = LCD(delta); LCR (rate effects) must be 0.
void read_mat_spring_nonlinear_elastic(ReadContext& ctx, const Block& block) {
  static constexpr FieldDef layout[] = {{"MID"}, {"LCD"}, {"LCR"}};
  CardStream cards(block);
  std::string title = optional_title(cards, block);
  const Card card = cards.next(layout);
  const Card* c = &card;
  model::Material m =
      discrete_material(block, card, std::move(title), model::MaterialKind::SpringNonlinearElastic);
  m.lcd = c->positive_id("LCD");
  c->require_zero("LCR", "rate effects on the force");
  cards.expect_end();
  add_material(ctx, std::move(m), *c);
}

} // namespace crumple::io::keyword
