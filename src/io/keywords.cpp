// Keyword handlers: each reads the cards of one keyword block into raw records (raw_deck.hpp).
// Field layouts follow the LS-DYNA keyword manual (see ../shared/reference/lsdyna-keywords.md).
#include <algorithm>
#include <functional>
#include <set>
#include <string_view>

#include <fmt/format.h>

#include "io/fields.hpp"
#include "io/parameters.hpp"
#include "io/material_keywords.hpp"
#include "io/raw_deck.hpp"
#include "io/text.hpp"

namespace myodyn::io::detail {

void RawDeck::report_unsupported(const std::string& what, const SourceLoc& loc) {
    for (auto& u : unsupported)
        if (u.what == what) {
            ++u.count;
            return;
        }
    unsupported.push_back(Unsupported{what, 1, loc});
}

namespace {

using Options = std::set<std::string>;

struct Context {
    RawDeck& raw;
    const Deck& deck;
    const KeywordBlock& kw;
    const Options& options;

    bool has(const char* option) const { return options.count(option) != 0; }
    SourceLoc loc() const { return deck.loc(kw); }
    SourceLoc loc(const Card& c) const { return deck.loc(c); }
    Fields fields(std::size_t card, std::initializer_list<const char*> names, int width = 10) const {
        const Card* c = kw.fixed_card(card);
        if (c == nullptr) fail("", fmt::format("missing card {}", card + 1));
        return Fields(deck, kw, *c, names, width);
    }
    [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
        throw InputError(loc(), kw.name, field, msg);
    }
    // Cards after the optional title card.
    std::size_t first_data_card() const { return has("TITLE") ? 1 : 0; }
    void require_cards(std::size_t n, const char* what) const {
        if (kw.n_fixed_cards() < n) fail("", fmt::format("missing card: {}", what));
    }
};

using Handler = std::function<void(const Context&)>;

// One row of the keyword table: the keyword, its options, its reader and whether the run
// simulates it. This table is the only place that says which keywords are simulated.
struct KeywordSpec {
    const char* base;
    std::set<std::string> options;  // allowed option suffixes
    Handler handler;
    KeywordSupport support = KeywordSupport::simulated;
    // Read, not simulated, but a request for an output myodyn does not write: it cannot change the
    // results, so it does not stop a run (a warning names it instead).
    bool output_only = false;
};

constexpr KeywordSupport read_only = KeywordSupport::read_not_simulated;

void read_node(const Context& c) {
    for (const auto& card : c.kw.cards) {
        if (trim(card.text).empty()) continue;
        Fields f(c.deck, c.kw, card, {{"NID", 8}, {"X", 16}, {"Y", 16}, {"Z", 16}, {"TC", 8}, {"RC", 8}});
        const id_t tc = f.integer(4, 0);
        if (tc < 0 || tc > 7) f.fail(4, fmt::format("constraint code {} is not in 0..7", tc));
        c.raw.nodes.push_back(RawNode{f.required_id(0, IdKind::node), f.position(1), static_cast<int>(tc),
                                      CardRef{card.file, card.line}});
    }
}

void read_element_solid(const Context& c) {
    const auto& cards = c.kw.cards;
    for (std::size_t i = 0; i < cards.size(); ++i) {
        if (trim(cards[i].text).empty()) continue;
        // Legacy one-line form: EID PID N1..N8 (10 x I8). Two-line form: EID PID / N1..N10.
        Fields head(c.deck, c.kw, cards[i], {"EID", "PID", "N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8"}, 8);
        RawElement e{head.required_id(0, IdKind::element), head.required_id(1, IdKind::part), {}, 0, false,
                     CardRef{cards[i].file, cards[i].line}};
        if (!head.blank(2) && head.integer(2) != 0) {
            for (std::size_t k = 2; k < 10; ++k) e.nodes[k - 2] = head.id(k, IdKind::node, 0);
            e.n_nodes = 8;
        } else {
            if (i + 1 >= cards.size())
                head.fail(2, "element card without its node card (two-line form)");
            ++i;
            Fields n(c.deck, c.kw, cards[i], {"N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8", "N9", "N10"}, 8);
            for (std::size_t k = 0; k < 10; ++k) e.nodes[k] = n.id(k, IdKind::node, 0);
            e.n_nodes = 10;
        }
        c.raw.elements.push_back(e);
    }
}

void read_element_beam(const Context& c) {
    for (const auto& card : c.kw.cards) {
        if (trim(card.text).empty()) continue;
        Fields f(c.deck, c.kw, card, {"EID", "PID", "N1", "N2", "N3"}, 8);
        c.raw.elements.push_back(RawElement{f.required_id(0, IdKind::element), f.required_id(1, IdKind::part),
                                            {f.required_id(2, IdKind::node), f.required_id(3, IdKind::node)}, 2, true,
                                            CardRef{card.file, card.line}});
    }
}

// *PART, *PART_AVERAGED: pairs of cards, heading then PID SECID MID EOSID HGID GRAV ADPOPT TMID;
// *PART_CONTACT: a third card FS FD DC VC OPTT SFT SSF.
void read_part(const Context& c, bool averaged = false, bool contact = false) {
    const std::size_t per_part = contact ? 3 : 2;
    const auto& cards = c.kw.cards;
    if (cards.size() < per_part)
        c.fail("PID", contact ? "missing card: *PART_CONTACT needs a heading, a data and a contact card"
                              : "missing card: *PART needs a heading card and a data card");
    for (std::size_t i = 0; i + per_part - 1 < cards.size(); i += per_part) {
        Fields f(c.deck, c.kw, cards[i + 1], {"PID", "SECID", "MID", "EOSID", "HGID", "GRAV", "ADPOPT", "TMID"});
        if (f.integer(3, 0) != 0) c.raw.report_unsupported("*PART EOSID (equation of state)", f.loc());
        c.raw.parts.push_back(RawPart{f.required_id(0, IdKind::part), f.required_id(1, IdKind::other),
                                      f.required_id(2, IdKind::material), trim(cards[i].text), f.loc()});
        RawPart& p = c.raw.parts.back();
        p.hgid = f.id(4, IdKind::other, 0);  // resolved against *HOURGLASS in resolve.cpp
        p.averaged = averaged;
        if (contact) {
            Fields g(c.deck, c.kw, cards[i + 2], {"FS", "FD", "DC", "VC", "OPTT", "SFT", "SSF"});
            p.has_contact_card = true;
            p.contact = PartContactCard{g.real(0), g.real(1), g.real(2), g.quantity(3, dim::stress),
                                        g.quantity(4, dim::length), g.real(5), g.real(6)};
        }
    }
    if (cards.size() % per_part != 0) {
        throw InputError(c.loc(cards.back()), c.kw.name, "PID",
                         contact ? "part without its data or contact card" : "heading card without its data card");
    }
}

void read_section_solid(const Context& c) {
    const std::size_t d = c.first_data_card();
    c.require_cards(d + 1, "SECID ELFORM AET");
    auto f = c.fields(d, {"SECID", "ELFORM", "AET"});
    Section s{f.required_id(0, IdKind::other), SectionKind::solid, static_cast<int>(f.integer(1, 1)), 0, f.loc()};
    // ELFORM 0 is run as the default 1 (LS-DYNA's corotational 0 differs only for honeycomb
    // materials, which myodyn does not have). 1, 2: hexahedra; 10, 13: tetrahedra (docs/elements.md).
    if (s.elform == 0) s.elform = 1;
    if (s.elform != 10 && s.elform != 1 && s.elform != 2 && s.elform != 13) {
        c.raw.unsupported_sections[s.id] = fmt::format("*SECTION_SOLID ELFORM {}", s.elform);
        c.raw.report_unsupported(c.raw.unsupported_sections[s.id], f.loc());
        keep_unread_block(c.raw, c.deck, c.kw, d, s.id, false);
        return;
    }
    c.raw.sections.push_back(s);
}

void read_section_beam(const Context& c) {
    const std::size_t d = c.first_data_card();
    c.require_cards(d + 1, "SECID ELFORM SHRF QR/IRID CST SCOOR NSM");
    auto f = c.fields(d, {"SECID", "ELFORM", "SHRF", "QR/IRID", "CST", "SCOOR", "NSM"});
    Section s{f.required_id(0, IdKind::other), SectionKind::beam, static_cast<int>(f.integer(1, 1)), 0, f.loc()};
    if (s.elform != 3) {
        c.raw.unsupported_sections[s.id] = fmt::format("*SECTION_BEAM ELFORM {}", s.elform);
        c.raw.report_unsupported(c.raw.unsupported_sections[s.id], f.loc());
        keep_unread_block(c.raw, c.deck, c.kw, d, s.id, false);
        return;
    }
    c.require_cards(d + 2, "A RAMPT STRESS (truss)");
    auto g = c.fields(d + 1, {"A", "RAMPT", "STRESS"});
    s.area = g.required_quantity(0, dim::area);
    if (!(s.area > 0)) g.fail(0, fmt::format("truss area must be positive, got {}", s.area));
    if (g.real(2, 0) != 0) g.fail(2, "initial truss stress is not supported; leave STRESS blank");
    c.raw.sections.push_back(s);
}

void read_mat_elastic(const Context& c) {
    const std::size_t d = c.first_data_card();
    c.require_cards(d + 1, "MID RO E PR DA DB");
    auto f = c.fields(d, {"MID", "RO", "E", "PR", "DA", "DB", "K"});
    ElasticMaterial m{f.required_quantity(1, dim::density), f.required_quantity(2, dim::stress), f.real(3, 0)};
    if (!(m.density > 0)) f.fail(1, fmt::format("density must be positive, got {}", m.density));
    if (!(m.young > 0)) f.fail(2, fmt::format("Young's modulus must be positive, got {}", m.young));
    if (!(m.poisson > -1 && m.poisson < 0.5))
        f.fail(3, fmt::format("Poisson's ratio must be in (-1, 0.5), got {}", m.poisson));
    c.raw.materials.push_back(Material{f.required_id(0, IdKind::material), "MAT_ELASTIC", f.loc(), m});
}

void read_set(const Context& c, std::map<id_t, RawSet>& sets, IdKind member) {
    const std::size_t d = c.first_data_card();
    c.require_cards(d + 1, "SID DA1 DA2 DA3 DA4");
    auto head = c.fields(d, {"SID", "DA1", "DA2", "DA3", "DA4"});
    const id_t sid = head.required_id(0, IdKind::set);
    RawSet set{{}, head.loc()};
    for (std::size_t i = d + 1; i < c.kw.cards.size(); ++i) {
        auto ids = read_id_list(c.deck, c.kw, c.kw.cards[i], 8, 10, c.has("GENERATE") ? "B" : "ID", member);
        if (!c.has("GENERATE")) {
            set.members.insert(set.members.end(), ids.begin(), ids.end());
            continue;
        }
        if (ids.size() % 2 != 0)
            throw InputError(c.loc(c.kw.cards[i]), c.kw.name, "E",
                             "ranges come in pairs (first, last)");
        for (std::size_t k = 0; k < ids.size(); k += 2) {
            if (ids[k + 1] < ids[k])
                throw InputError(c.loc(c.kw.cards[i]), c.kw.name, fmt::format("E{}", k / 2 + 1),
                                 fmt::format("range end {} is below its start {}", ids[k + 1], ids[k]));
            if (ids[k + 1] - ids[k] >= 100'000'000 ||
                set.members.size() + static_cast<std::size_t>(ids[k + 1] - ids[k]) >= 100'000'000)
                throw InputError(c.loc(c.kw.cards[i]), c.kw.name, fmt::format("E{}", k / 2 + 1),
                                 fmt::format("range {}..{} makes the set hold more than 10^8 ids", ids[k], ids[k + 1]));
            for (id_t n = ids[k]; n <= ids[k + 1]; ++n) set.members.push_back(n);
        }
    }
    if (!sets.emplace(sid, set).second)
        head.fail(0, fmt::format("set {} is defined twice", sid));
}

void read_spc(const Context& c, bool is_set) {
    std::size_t start = c.has("ID") ? 1 : 0;
    for (std::size_t i = start; i < c.kw.cards.size(); ++i) {
        if (trim(c.kw.cards[i].text).empty()) continue;
        Fields f(c.deck, c.kw, c.kw.cards[i],
                 {is_set ? "NSID" : "NID", "CID", "DOFX", "DOFY", "DOFZ", "DOFRX", "DOFRY", "DOFRZ"});
        if (f.integer(1, 0) != 0) {
            c.raw.report_unsupported("*BOUNDARY_SPC local coordinate system (CID)", f.loc());
            continue;
        }
        std::array<bool, 3> fixed{};
        for (std::size_t k = 0; k < 3; ++k) {
            const id_t v = f.integer(2 + k, 0);
            if (v != 0 && v != 1) f.fail(2 + k, fmt::format("must be 0 or 1, got {}", v));
            fixed[k] = v == 1;
        }
        c.raw.spcs.push_back(RawSpc{f.required_id(0, is_set ? IdKind::set : IdKind::node), is_set, fixed, f.loc(), c.kw.name});
    }
}

void read_initial_velocity(const Context& c) {
    c.require_cards(2, "NSID NSIDEX BOXID IRIGID ICID / VX VY VZ VXR VYR VZR");
    auto f = c.fields(0, {"NSID", "NSIDEX", "BOXID", "IRIGID", "ICID"});
    if (f.integer(1, 0) != 0 || f.integer(2, 0) != 0 || f.integer(4, 0) != 0)
        c.raw.report_unsupported("*INITIAL_VELOCITY NSIDEX/BOXID/ICID", f.loc());
    auto g = c.fields(1, {"VX", "VY", "VZ", "VXR", "VYR", "VZR"});
    if (g.real(3) != 0 || g.real(4) != 0 || g.real(5) != 0)
        c.raw.warnings.push_back(fmt::format("{}:{}: *INITIAL_VELOCITY rotational velocities "
                                             "ignored (solid and truss nodes have no rotations)",
                                             g.loc().file, g.loc().line));
    c.raw.velocities.push_back(RawVelocity{f.id(0, IdKind::set, 0), true, g.direction(0, dim::velocity),
                                           f.loc(), c.kw.name});
}

void read_initial_velocity_node(const Context& c) {
    for (const auto& card : c.kw.cards) {
        if (trim(card.text).empty()) continue;
        Fields f(c.deck, c.kw, card, {"NID", "VX", "VY", "VZ", "VXR", "VYR", "VZR", "ICID"});
        if (f.integer(7, 0) != 0) c.raw.report_unsupported("*INITIAL_VELOCITY_NODE ICID", f.loc());
        c.raw.velocities.push_back(RawVelocity{f.required_id(0, IdKind::node), false,
                                               f.direction(1, dim::velocity), f.loc(), c.kw.name});
    }
}

void read_load_body(const Context& c, int axis) {
    c.require_cards(1, "LCID SF LCIDDR XC YC ZC CID");
    auto f = c.fields(0, {"LCID", "SF", "LCIDDR", "XC", "YC", "ZC", "CID"});
    if (f.integer(2, 0) != 0 || f.integer(6, 0) != 0)
        c.raw.report_unsupported("*LOAD_BODY LCIDDR/CID", f.loc());
    const id_t lcid = f.required_id(0, IdKind::curve);
    c.raw.body_loads.push_back(RawBodyLoad{axis, lcid, f.quantity(1, dim::acceleration, 1.0), f.loc(), c.kw.name});
}

void read_load_node(const Context& c, bool is_set) {
    for (std::size_t i = c.has("ID") ? 1 : 0; i < c.kw.cards.size(); ++i) {
        if (trim(c.kw.cards[i].text).empty()) continue;
        Fields f(c.deck, c.kw, c.kw.cards[i], {is_set ? "NSID" : "NID", "DOF", "LCID", "SF", "CID", "M1", "M2", "M3"});
        const id_t dof = f.required_integer(1);
        if (dof < 1 || dof > 3) {
            c.raw.report_unsupported(fmt::format("*LOAD_NODE DOF {}", dof), f.loc());
            continue;
        }
        if (f.integer(4, 0) != 0) c.raw.report_unsupported("*LOAD_NODE CID", f.loc());
        c.raw.nodal_loads.push_back(RawNodalLoad{f.required_id(0, is_set ? IdKind::set : IdKind::node), is_set,
                                                 static_cast<int>(dof - 1), f.required_id(2, IdKind::curve),
                                                 f.quantity(3, dim::force, 1.0), f.loc(), c.kw.name});
    }
}

void read_define_curve(const Context& c) {
    const std::size_t d = c.first_data_card();
    c.require_cards(d + 1, "LCID SIDR SFA SFO OFFA OFFO DATTYP");
    auto f = c.fields(d, {"LCID", "SIDR", "SFA", "SFO", "OFFA", "OFFO", "DATTYP"});
    Curve curve;
    curve.id = f.required_id(0, IdKind::curve);
    curve.sidr = static_cast<int>(f.integer(1, 0));
    if (curve.sidr < 0 || curve.sidr > 2) f.fail(1, fmt::format("SIDR must be 0, 1 or 2, got {}", curve.sidr));
    if (curve.sidr == 1) c.raw.report_unsupported("*DEFINE_CURVE SIDR 1 (dynamic relaxation)", f.loc());
    curve.dattyp = read_dattyp(f, 6);
    if (curve.dattyp != 0) c.raw.report_unsupported(dattyp_refusal("DEFINE_CURVE", curve.dattyp), f.loc());
    real_t sfa = f.real(2, 1.0), sfo = f.real(3, 1.0);
    if (sfa == 0) sfa = 1.0;
    if (sfo == 0) sfo = 1.0;
    const real_t offa = f.real(4, 0.0), offo = f.real(5, 0.0);
    for (std::size_t i = d + 1; i < c.kw.cards.size(); ++i) {
        const auto& card = c.kw.cards[i];
        if (trim(card.text).empty()) continue;
        Fields p(c.deck, c.kw, card, {{"A1", 20}, {"O1", 20}});
        // LS-DYNA applies the offsets first, then the scale factors.
        const real_t a = sfa * (p.required_real(0) + offa);
        const real_t o = sfo * (p.required_real(1) + offo);
        if (!curve.x.empty() && !(a > curve.x.back()))
            p.fail(0, fmt::format("abscissa {} does not increase (previous {})", a, curve.x.back()));
        curve.x.push_back(a);
        curve.y.push_back(o);
    }
    if (curve.x.empty()) f.fail(0, fmt::format("curve {} has no points", curve.id));
    c.raw.curves.emplace_back(std::move(curve), f.loc());
}

void read_control_termination(const Context& c) {
    c.require_cards(1, "ENDTIM ENDCYC DTMIN ENDENG ENDMAS");
    auto f = c.fields(0, {"ENDTIM", "ENDCYC", "DTMIN", "ENDENG", "ENDMAS", "NOSOL"});
    c.raw.control.end_time = f.required_quantity(0, dim::time);
    if (!(c.raw.control.end_time > 0)) f.fail(0, "end time must be positive");
    c.raw.control.end_cycle = f.integer(1, 0);
    if (c.raw.control.end_cycle < 0) f.fail(1, "must not be negative");
    c.raw.control.dt_min_factor = f.real(2, 0.0);
    if (f.real(3, 0) != 0) c.raw.report_unsupported("*CONTROL_TERMINATION ENDENG", f.loc());
}

void read_control_timestep(const Context& c) {
    c.require_cards(1, "DTINIT TSSFAC ISDO TSLIMT DT2MS LCTM");
    auto f = c.fields(0, {"DTINIT", "TSSFAC", "ISDO", "TSLIMT", "DT2MS", "LCTM", "ERODE", "MS1ST"});
    auto& ctl = c.raw.control;
    ctl.dt_init = f.quantity(0, dim::time, 0.0);
    if (ctl.dt_init < 0) f.fail(0, "initial time step must not be negative");
    ctl.tssfac = f.real(1, 0.0);
    if (ctl.tssfac == 0) ctl.tssfac = 0.9;
    if (!(ctl.tssfac > 0 && ctl.tssfac <= 1.0)) f.fail(1, fmt::format("must be in (0, 1], got {}", ctl.tssfac));
    if (f.real(3, 0) != 0) c.raw.report_unsupported("*CONTROL_TIMESTEP TSLIMT", f.loc());
    ctl.dt2ms = f.quantity(4, dim::time, 0.0);
    c.raw.lctm_loc = f.loc();
    const id_t lctm = f.id(5, IdKind::curve, 0);
    // LCTM is resolved to an index later; keep the id in the index slot for now.
    ctl.dt_max_curve = static_cast<index_t>(lctm == 0 ? k_no_index : lctm);
}

void read_control_bulk_viscosity(const Context& c) {
    c.require_cards(1, "Q1 Q2 TYPE");
    auto f = c.fields(0, {"Q1", "Q2", "TYPE", "BTYPE"});
    c.raw.control.bulk_q1 = f.real(0, 1.5);
    c.raw.control.bulk_q2 = f.real(1, 0.06);
    if (c.raw.control.bulk_q1 < 0 || c.raw.control.bulk_q2 < 0) f.fail(0, "coefficients must not be negative");
    const id_t type = f.integer(2, 1);
    if (type != 1 && type != 0 && type != -1 && type != -2)
        f.fail(2, fmt::format("TYPE {} is not one of 1, -1, -2", type));
}

// *CONTROL_UNITS: LENGTH TIME MASS TEMP (A10 each; blank = LS-DYNA's defaults m sec kg k).
void read_control_units(const Context& c) {
    auto& ctl = c.raw.control;
    ctl.unit_length = "m", ctl.unit_time = "sec", ctl.unit_mass = "kg", ctl.unit_temperature = "k";
    if (c.kw.cards.empty()) return;
    auto f = c.fields(0, {"LENGTH", "TIME", "MASS", "TEMP"});
    std::string* into[4] = {&ctl.unit_length, &ctl.unit_time, &ctl.unit_mass, &ctl.unit_temperature};
    for (std::size_t i = 0; i < 4; ++i)
        if (!f.blank(i)) *into[i] = f.text(i);
}

void read_database(const Context& c, real_t OutputRequests::*interval) {
    c.require_cards(1, "DT BINARY LCUR IOOPT");
    auto f = c.fields(0, {"DT", "BINARY", "LCUR", "IOOPT"});
    const real_t dt = f.required_quantity(0, dim::time);
    if (!(dt > 0)) f.fail(0, fmt::format("output interval must be positive, got {}", dt));
    if (f.integer(2, 0) != 0) c.raw.report_unsupported("*DATABASE LCUR (output interval curve)", f.loc());
    c.raw.output.*interval = dt;
}

// An output request for a file myodyn does not write (LS-DYNA's binary databases, ASCII files of
// features myodyn has no counterpart for): every field must still be a number, an interval
// (first field) must not be negative, and a warning says the file is not written.
void read_output_only(const Context& c, bool interval_first) {
    static const std::initializer_list<const char*> generic = {"1", "2", "3", "4", "5", "6", "7", "8"};
    for (std::size_t k = 0; k < c.kw.cards.size(); ++k) {
        Fields f(c.deck, c.kw, c.kw.cards[k], generic);
        for (std::size_t i = 0; i < 8; ++i)
            if (!f.blank(i)) {
                const real_t v = f.real(i);
                if (k == 0 && i == 0 && interval_first && v < 0)
                    f.fail(0, fmt::format("the output interval must not be negative, got {}", v));
            }
    }
    c.raw.warnings.push_back(fmt::format("{}:{}: *{}: this output is not written by myodyn (read and checked; "
                                         "the results do not depend on it)",
                                         c.loc().file, c.loc().line, c.kw.name));
}

void read_history(const Context& c, std::vector<RawHistory>& into) {
    RawHistory h{{}, c.has("SET"), c.loc(), c.kw.name};
    const IdKind kind = c.has("SET") ? IdKind::set : &into == &c.raw.history_nodes ? IdKind::node : IdKind::element;
    for (const auto& card : c.kw.cards) {
        if (c.has("ID")) {
            // One id per card, with a heading.
            Fields f(c.deck, c.kw, card, {{"ID", 10}, {"HEADING", 70}});
            if (!f.blank(0)) h.ids.push_back(f.id(0, kind));
            continue;
        }
        auto ids = read_id_list(c.deck, c.kw, card, 8, 10, "ID", kind);
        h.ids.insert(h.ids.end(), ids.begin(), ids.end());
    }
    into.push_back(std::move(h));
}

void ignore(const Context&) {}

const std::vector<KeywordSpec>& keyword_table() {
    static const std::vector<KeywordSpec> table = {
        {"KEYWORD", {}, ignore},
        // Parameters are evaluated while the deck is read (io/parameters.cpp).
        {"PARAMETER", {"LOCAL"}, ignore},
        {"PARAMETER_EXPRESSION", {"LOCAL"}, ignore},
        {"PARAMETER_DUPLICATION", {}, ignore},
        {"DEFINE_FUNCTION", {}, [](const Context& c) { read_define_function(c.raw, c.deck, c.kw); }},
        {"DEFINE_FUNCTION_TABULATED", {}, [](const Context& c) { read_define_function_tabulated(c.raw, c.deck, c.kw); }},
        {"DEFINE_CURVE_FUNCTION", {"TITLE"},
         [](const Context& c) { read_define_curve_function(c.raw, c.deck, c.kw, c.has("TITLE")); }},
        // Read with the *INCLUDE_TRANSFORM that uses it (io/transform.cpp).
        {"DEFINE_TRANSFORMATION", {"TITLE"}, ignore},
        {"TITLE", {}, [](const Context& c) {
             if (!c.kw.cards.empty()) c.raw.title = trim(c.kw.cards[0].text);
         }},
        {"NODE", {}, read_node},
        {"ELEMENT_SOLID", {}, read_element_solid},
        {"ELEMENT_BEAM", {}, read_element_beam},
        {"PART", {}, [](const Context& c) { read_part(c); }},
        {"SECTION_SOLID", {"TITLE"}, read_section_solid},
        {"SECTION_BEAM", {"TITLE"}, read_section_beam},
        {"MAT_ELASTIC", {"TITLE"}, read_mat_elastic},
        {"MAT_OGDEN_RUBBER", {"TITLE"}, [](const Context& c) { read_mat_ogden(c.raw, c.deck, c.kw, c.has("TITLE")); }},
        {"MAT_HYPERELASTIC_RUBBER", {"TITLE"},
         [](const Context& c) { read_mat_hyperelastic_rubber(c.raw, c.deck, c.kw, c.has("TITLE")); }},
        {"MAT_MOONEY-RIVLIN_RUBBER", {"TITLE"},
         [](const Context& c) { read_mat_mooney_rivlin(c.raw, c.deck, c.kw, c.has("TITLE")); }},
        {"MAT_MUSCLE", {"TITLE"}, [](const Context& c) { read_mat_muscle(c.raw, c.deck, c.kw, c.has("TITLE")); }},
        {"MAT_RIGID", {"TITLE"}, [](const Context& c) { read_mat_rigid(c.raw, c.deck, c.kw, c.has("TITLE")); }},
        {"MAT_SIMPLIFIED_RUBBER/FOAM", {"TITLE"},
         [](const Context& c) { read_mat_simplified_rubber(c.raw, c.deck, c.kw, c.has("TITLE")); }},
        // Rigid bodies, rigid walls, contact (io/contact_keywords.cpp; resolved in mechanics_resolve.cpp).
        {"PART_INERTIA", {}, [](const Context& c) {
             const PartInertiaCard p = read_part_inertia(c.deck, c.kw);
             c.raw.parts.push_back(RawPart{p.pid, p.secid, p.mid, p.title, p.loc});
             c.raw.parts.back().hgid = p.hgid;
             c.raw.mech.inertias.push_back(p);
         }},
        {"RIGIDWALL_PLANAR", {"ID", "FINITE", "FORCES", "MOVING", "ORTHO"},
         [](const Context& c) { c.raw.mech.walls.push_back(read_rigidwall_planar(c.deck, c.kw)); }},
        {"CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", {"ID", "TITLE", "MPP"},
         [](const Context& c) { c.raw.mech.contacts.push_back(read_contact(c.deck, c.kw)); }},
        {"CONTACT_AUTOMATIC_NODES_TO_SURFACE", {"ID", "TITLE", "MPP"},
         [](const Context& c) { c.raw.mech.contacts.push_back(read_contact(c.deck, c.kw)); }},
        {"CONTACT_AUTOMATIC_SINGLE_SURFACE", {"ID", "TITLE", "MPP"},
         [](const Context& c) { c.raw.mech.contacts.push_back(read_contact(c.deck, c.kw)); }},
        {"CONTACT_SURFACE_TO_SURFACE", {"ID", "TITLE", "MPP"},
         [](const Context& c) { c.raw.mech.contacts.push_back(read_contact(c.deck, c.kw)); }},
        {"CONTACT_NODES_TO_SURFACE", {"ID", "TITLE", "MPP"},
         [](const Context& c) { c.raw.mech.contacts.push_back(read_contact(c.deck, c.kw)); }},
        {"CONTROL_CONTACT", {}, [](const Context& c) { c.raw.mech.control_contact.push_back(read_control_contact(c.deck, c.kw)); }},
        {"CONSTRAINED_RIGID_BODIES", {}, [](const Context& c) {
             for (const auto& r : read_constrained_rigid_bodies(c.deck, c.kw)) c.raw.mech.merges.push_back(r);
         }},
        {"CONSTRAINED_EXTRA_NODES_NODE", {}, [](const Context& c) {
             for (const auto& r : read_constrained_extra_nodes(c.deck, c.kw)) c.raw.mech.extra_nodes.push_back(r);
         }},
        {"CONSTRAINED_EXTRA_NODES_SET", {}, [](const Context& c) {
             for (const auto& r : read_constrained_extra_nodes(c.deck, c.kw)) c.raw.mech.extra_nodes.push_back(r);
         }},
        {"CONSTRAINED_NODAL_RIGID_BODY", {"TITLE", "INERTIA", "SPC"}, [](const Context& c) {
             if (c.has("INERTIA") || c.has("SPC")) {  // their extra cards are not modelled: not a bad deck
                 c.raw.report_unsupported(fmt::format("*{} (the _INERTIA and _SPC options)", c.kw.name), c.loc());
                 return;
             }
             for (const auto& r : read_constrained_nodal_rigid_body(c.deck, c.kw)) c.raw.mech.nodal_rigid_bodies.push_back(r);
         }},
        {"INITIAL_VELOCITY_GENERATION", {}, [](const Context& c) {
             c.raw.mech.velocity_generation.push_back(read_initial_velocity_generation(c.deck, c.kw));
         }},
        {"BOUNDARY_PRESCRIBED_MOTION_RIGID", {"ID"}, [](const Context& c) {
             for (const auto& r : read_prescribed_motion_rigid(c.deck, c.kw)) c.raw.mech.rigid_motions.push_back(r);
         }},
        {"SET_SEGMENT", {"TITLE"}, [](const Context& c) {
             SegmentSetCard s = read_set_segment(c.deck, c.kw);
             const id_t sid = s.sid;
             if (!c.raw.mech.segment_sets.emplace(sid, std::move(s)).second)
                 c.fail("SID", fmt::format("segment set {} is defined twice", sid));
         }},
        {"SET_NODE_LIST", {"TITLE", "GENERATE"}, [](const Context& c) { read_set(c, c.raw.node_sets, IdKind::node); }},
        {"SET_NODE", {"TITLE"}, [](const Context& c) { read_set(c, c.raw.node_sets, IdKind::node); }},
        {"SET_PART_LIST", {"TITLE", "GENERATE"}, [](const Context& c) { read_set(c, c.raw.part_sets, IdKind::part); }},
        {"SET_PART", {"TITLE"}, [](const Context& c) { read_set(c, c.raw.part_sets, IdKind::part); }},
        // Sets of shells and solids are data only: simulated as far as a set goes.
        {"SET_SHELL_LIST", {"TITLE", "GENERATE"}, [](const Context& c) { read_set(c, c.raw.shell_sets, IdKind::element); }},
        {"SET_SOLID", {"TITLE", "GENERATE"}, [](const Context& c) { read_set(c, c.raw.solid_sets, IdKind::element); }},
        {"BOUNDARY_SPC_NODE", {"ID"}, [](const Context& c) { read_spc(c, false); }},
        {"BOUNDARY_SPC_SET", {"ID"}, [](const Context& c) { read_spc(c, true); }},
        {"BOUNDARY_PRESCRIBED_MOTION_NODE", {"ID"}, [](const Context& c) { read_prescribed_motion(c.raw, c.deck, c.kw, false, c.has("ID")); }},
        {"BOUNDARY_PRESCRIBED_MOTION_SET", {"ID"}, [](const Context& c) { read_prescribed_motion(c.raw, c.deck, c.kw, true, c.has("ID")); }},
        {"INITIAL_VELOCITY", {}, read_initial_velocity},
        {"INITIAL_VELOCITY_NODE", {}, read_initial_velocity_node},
        {"LOAD_BODY_X", {}, [](const Context& c) { read_load_body(c, 0); }},
        {"LOAD_BODY_Y", {}, [](const Context& c) { read_load_body(c, 1); }},
        {"LOAD_BODY_Z", {}, [](const Context& c) { read_load_body(c, 2); }},
        {"LOAD_NODE_POINT", {"ID"}, [](const Context& c) { read_load_node(c, false); }},
        {"LOAD_NODE_SET", {"ID"}, [](const Context& c) { read_load_node(c, true); }},
        {"DEFINE_CURVE", {"TITLE"}, read_define_curve},
        {"CONTROL_TERMINATION", {}, read_control_termination},
        {"CONTROL_TIMESTEP", {}, read_control_timestep},
        {"CONTROL_BULK_VISCOSITY", {}, read_control_bulk_viscosity},
        {"CONTROL_UNITS", {}, read_control_units},
        {"HOURGLASS", {"TITLE"}, [](const Context& c) { c.raw.hourglasses.push_back(read_hourglass(c.deck, c.kw)); }},
        {"CONTROL_HOURGLASS", {}, [](const Context& c) { c.raw.control_hourglass = read_control_hourglass(c.deck, c.kw); }},
        {"DATABASE_GLSTAT", {}, [](const Context& c) { read_database(c, &OutputRequests::glstat_dt); }},
        {"DATABASE_NODOUT", {}, [](const Context& c) { read_database(c, &OutputRequests::nodout_dt); }},
        {"DATABASE_ELOUT", {}, [](const Context& c) { read_database(c, &OutputRequests::elout_dt); }},
        {"DATABASE_SPCFORC", {}, [](const Context& c) { read_database(c, &OutputRequests::spcforc_dt); }},
        {"DATABASE_MATSUM", {}, [](const Context& c) { read_database(c, &OutputRequests::matsum_dt); }},
        {"DATABASE_RCFORC", {}, [](const Context& c) { read_database(c, &OutputRequests::rcforc_dt); }},
        {"DATABASE_RWFORC", {}, [](const Context& c) { read_database(c, &OutputRequests::rwforc_dt); }},
        {"DATABASE_BINARY_D3PLOT", {}, [](const Context& c) {
             c.require_cards(1, "DT LCDT BEAM NPLTC");
             auto f = c.fields(0, {"DT", "LCDT", "BEAM", "NPLTC", "PSETID"});
             if (f.integer(1, 0) != 0) c.raw.report_unsupported("*DATABASE_BINARY_D3PLOT LCDT", f.loc());
             c.raw.output.d3plot_dt = f.quantity(0, dim::time, 0.0);
             c.raw.output.d3plot_count = static_cast<int>(f.integer(3, 0));
             if (c.raw.output.d3plot_dt < 0 || c.raw.output.d3plot_count < 0) f.fail(0, "must not be negative");
         }},
        {"DATABASE_HISTORY_NODE", {"SET", "ID"}, [](const Context& c) { read_history(c, c.raw.history_nodes); }},
        // Outputs myodyn does not write: read, checked, and no reason to refuse a run.
        {"DATABASE_EXTENT_BINARY", {}, [](const Context& c) { read_output_only(c, false); }, read_only, true},
        {"DATABASE_BINARY_D3THDT", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_BINARY_D3DUMP", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_BINARY_RUNRSF", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_BINARY_INTFOR", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_SLEOUT", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_ABSTAT", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_BNDOUT", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_DEFORC", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_JNTFORC", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_NODFOR", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_RBDOUT", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_SBTOUT", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_SECFORC", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_SWFORC", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_GCEOUT", {}, [](const Context& c) { read_output_only(c, true); }, read_only, true},
        {"DATABASE_HISTORY_BEAM", {"SET", "ID"}, [](const Context& c) { read_history(c, c.raw.history_beams); }},
        {"DATABASE_HISTORY_SOLID", {"SET", "ID"}, [](const Context& c) { read_history(c, c.raw.history_solids); }},
        // Read into the Model, not yet simulated (io/read_only_keywords.cpp): `run` refuses them.
        {"ELEMENT_SHELL", {"THICKNESS"},
         [](const Context& c) { read_element_shell(c.raw, c.deck, c.kw, c.has("THICKNESS")); }, read_only},
        {"ELEMENT_DISCRETE", {}, [](const Context& c) { read_element_discrete(c.raw, c.deck, c.kw); }, read_only},
        {"SECTION_SHELL", {"TITLE"}, [](const Context& c) { read_section_shell(c.raw, c.deck, c.kw, c.has("TITLE")); },
         read_only},
        {"SECTION_DISCRETE", {"TITLE"},
         [](const Context& c) { read_section_discrete(c.raw, c.deck, c.kw, c.has("TITLE")); }, read_only},
        {"PART_CONTACT", {}, [](const Context& c) { read_part(c, false, true); }, read_only},
        {"PART_AVERAGED", {}, [](const Context& c) { read_part(c, true, false); }, read_only},
        {"CONTROL_SOLID", {}, [](const Context& c) { read_control_solid(c.raw, c.deck, c.kw); }, read_only},
        {"CONTROL_ENERGY", {}, [](const Context& c) { read_control_energy(c.raw, c.deck, c.kw); }, read_only},
        {"CONTROL_DAMPING", {}, [](const Context& c) { read_control_damping(c.raw, c.deck, c.kw); }, read_only},
        {"DAMPING_GLOBAL", {}, [](const Context& c) { read_damping_global(c.raw, c.deck, c.kw); }, read_only},
        {"MAT_PLASTIC_KINEMATIC", {"TITLE"},
         [](const Context& c) { read_unsimulated_material(c.raw, c.deck, c.kw, c.has("TITLE"), "MAT_PLASTIC_KINEMATIC"); },
         read_only},
        {"MAT_PIECEWISE_LINEAR_PLASTICITY", {"TITLE"},
         [](const Context& c) {
             read_unsimulated_material(c.raw, c.deck, c.kw, c.has("TITLE"), "MAT_PIECEWISE_LINEAR_PLASTICITY");
         },
         read_only},
        {"MAT_NULL", {"TITLE"},
         [](const Context& c) { read_unsimulated_material(c.raw, c.deck, c.kw, c.has("TITLE"), "MAT_NULL"); }, read_only},
    };
    return table;
}

// Numeric material names LS-DYNA accepts for the same keyword (S1 class list, S2 dyna2rad map).
const std::pair<const char*, const char*> k_material_aliases[] = {
    {"MAT_001", "MAT_ELASTIC"},
    {"MAT_003", "MAT_PLASTIC_KINEMATIC"},
    {"MAT_009", "MAT_NULL"},
    {"MAT_020", "MAT_RIGID"},
    {"MAT_024", "MAT_PIECEWISE_LINEAR_PLASTICITY"},
    {"MAT_027", "MAT_MOONEY-RIVLIN_RUBBER"},
    {"MAT_077_H", "MAT_HYPERELASTIC_RUBBER"},
    {"MAT_077_O", "MAT_OGDEN_RUBBER"},
    {"MAT_156", "MAT_MUSCLE"},
    {"MAT_181", "MAT_SIMPLIFIED_RUBBER/FOAM"},
    {"MAT_S15", "MAT_SPRING_MUSCLE"},
};

std::string canonical_name(const std::string& name) {
    for (const auto& [alias, full] : k_material_aliases) {
        const std::string_view a(alias);
        if (name.compare(0, a.size(), a) == 0 && (name.size() == a.size() || name[a.size()] == '_'))
            return std::string(full) + name.substr(a.size());
    }
    return name;
}

// Splits NAME into a registered base and option tokens ("SET_NODE_LIST_TITLE" -> base
// "SET_NODE_LIST", options {TITLE}); the longest registered base wins.
const KeywordSpec* match(const std::string& name, Options& options) {
    const KeywordSpec* best = nullptr;
    for (const auto& spec : keyword_table()) {
        const std::string_view base(spec.base);
        if (name.compare(0, base.size(), base) != 0) continue;
        if (name.size() != base.size() && name[base.size()] != '_') continue;
        if (best == nullptr || base.size() > std::string_view(best->base).size()) best = &spec;
    }
    if (best == nullptr) return nullptr;
    options.clear();
    std::string rest = name.substr(std::string_view(best->base).size());
    std::size_t pos = 0;
    while (pos < rest.size()) {
        const std::size_t next = rest.find('_', pos + 1);
        options.insert(rest.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1));
        pos = next == std::string::npos ? rest.size() : next;
    }
    for (const auto& o : options)
        if (best->options.count(o) == 0) return nullptr;
    return best;
}

// For an unsupported *MAT_ / *SECTION_ keyword, remember its id so that parts using it are
// reported as unsupported, not as dangling references.
void note_unsupported_id(RawDeck& raw, const Deck& deck, const KeywordBlock& kw) {
    const bool is_mat = kw.name.rfind("MAT_", 0) == 0;
    const bool is_sec = kw.name.rfind("SECTION_", 0) == 0;
    if (!is_mat && !is_sec) return;
    const bool titled = kw.name.size() > 6 && kw.name.substr(kw.name.size() - 6) == "_TITLE";
    const std::size_t d = titled ? 1 : 0;
    if (kw.cards.size() <= d) return;
    // The id is the first field (10 columns, or up to the first comma); nothing else of the
    // unsupported keyword is read, so a malformed card here is not an error.
    const std::string& t = kw.cards[d].text;
    const std::size_t comma = t.find(',');
    std::string v = trim(comma != std::string::npos ? t.substr(0, comma)
                                                    : t.substr(0, static_cast<std::size_t>(field_width(10, kw.format))));
    try {
        substitute_parameter(deck, kw.cards[d], kw.name, "ID", v);
    } catch (const InputError&) {
        return;
    }
    const auto id = parse_integer(v);
    if (!id) return;
    const id_t resolved = offset_id(deck, kw, *id, is_mat ? IdKind::material : IdKind::other);
    (is_mat ? raw.unsupported_materials : raw.unsupported_sections)[resolved] = "*" + kw.name;
    keep_unread_block(raw, deck, kw, d, resolved, is_mat);
}

}  // namespace

void keep_unread_block(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, std::size_t id_card, id_t id,
                       bool is_material) {
    auto& list = is_material ? raw.unread_materials : raw.unread_sections;
    for (const UnreadKeyword& k : list)
        if (k.id == id && k.loc.line == kw.line && k.loc.file == deck.loc(kw).file) return;  // refused twice
    UnreadKeyword u;
    u.keyword = kw.name + (kw.format == FieldFormat::long_format ? " +" : kw.format == FieldFormat::i10 ? " %" : "");
    u.id = id;
    u.loc = deck.loc(kw);
    for (const Card& c : kw.cards) u.cards.push_back(c.text);
    if (id_card < u.cards.size()) {
        std::string& t = u.cards[id_card];
        const std::size_t comma = t.find(',');
        const std::size_t w = static_cast<std::size_t>(field_width(10, kw.format));
        const std::string text = fmt::format("{}", id);
        if (comma != std::string::npos) t = text + t.substr(comma);
        else t = fmt::format("{:>{}}", text, w) + (t.size() > w ? t.substr(w) : std::string());
    }
    list.push_back(std::move(u));
}

// Keywords whose handlers convert every dimensioned field with the *INCLUDE_TRANSFORM unit factors
// (Fields::quantity / position / direction). Any other keyword in a unit-converted include is
// reported unsupported (its values would be read in the include's units).
bool converts_units(std::string_view base) {
    static const std::set<std::string, std::less<>> aware = {
        "KEYWORD", "TITLE", "PARAMETER", "PARAMETER_EXPRESSION", "PARAMETER_DUPLICATION", "DEFINE_TRANSFORMATION",
        "NODE", "ELEMENT_SOLID", "ELEMENT_BEAM", "PART", "SECTION_SOLID", "SECTION_BEAM", "MAT_ELASTIC",
        "MAT_OGDEN_RUBBER", "MAT_HYPERELASTIC_RUBBER", "MAT_MOONEY-RIVLIN_RUBBER", "MAT_MUSCLE", "MAT_RIGID",
        "SET_NODE_LIST", "SET_NODE", "SET_PART_LIST", "SET_PART", "BOUNDARY_SPC_NODE", "BOUNDARY_SPC_SET",
        "INITIAL_VELOCITY", "INITIAL_VELOCITY_NODE", "LOAD_BODY_X", "LOAD_BODY_Y", "LOAD_BODY_Z",
        "LOAD_NODE_POINT", "LOAD_NODE_SET", "CONTROL_TERMINATION", "CONTROL_TIMESTEP", "CONTROL_BULK_VISCOSITY",
        "CONTROL_UNITS",
        "DATABASE_GLSTAT", "DATABASE_NODOUT", "DATABASE_ELOUT", "DATABASE_SPCFORC", "DATABASE_MATSUM",
        "DATABASE_RCFORC", "DATABASE_RWFORC", "DATABASE_BINARY_D3PLOT", "DATABASE_HISTORY_NODE",
        "DATABASE_HISTORY_BEAM", "DATABASE_HISTORY_SOLID", "ELEMENT_SHELL", "ELEMENT_DISCRETE", "SECTION_SHELL",
        "SECTION_DISCRETE", "SET_SHELL_LIST", "SET_SOLID", "PART_CONTACT", "PART_AVERAGED", "CONTROL_SOLID",
        "CONTROL_ENERGY", "CONTROL_DAMPING", "DAMPING_GLOBAL"};
    return aware.count(base) != 0;
}

RawDeck read_keywords(const Deck& deck) {
    RawDeck raw;
    raw.files = deck.files;
    raw.has_missing_includes = !deck.missing_includes.empty();
    for (const auto& tb : deck.transforms)
        for (const auto& [what, loc] : tb.t.unsupported) raw.report_unsupported(what, loc);
    for (const auto& [what, loc] : deck.unsupported) raw.report_unsupported(what, loc);
    std::map<std::string, std::size_t, std::less<>> use_of;  // keyword name -> index in raw.keyword_uses
    for (const auto& kw : deck.keywords) {
        Options options;
        const std::string name = canonical_name(kw.name);
        const KeywordSpec* spec = match(name, options);
        const KeywordSupport support = spec == nullptr ? KeywordSupport::unknown : spec->support;
        const auto [use, fresh] = use_of.try_emplace(kw.name, raw.keyword_uses.size());
        if (fresh) raw.keyword_uses.push_back(KeywordUse{"*" + kw.name, support, 0, deck.loc(kw)});
        ++raw.keyword_uses[use->second].count;
        if (spec == nullptr) {
            raw.report_unsupported(name == kw.name ? "*" + kw.name : fmt::format("*{} (= *{})", kw.name, name),
                                   deck.loc(kw));
            note_unsupported_id(raw, deck, kw);
            continue;
        }
        if (!kw.args.empty() && spec->base != std::string_view("KEYWORD") &&
            spec->base != std::string_view("TITLE")) {
            raw.report_unsupported(fmt::format("*{} {} (format suffix)", kw.name, kw.args), deck.loc(kw));
            continue;
        }
        if (const IncludeTransform* t = deck.transform_of(kw); t != nullptr && t->converts_units() &&
                                                              !converts_units(spec->base) && !spec->output_only)
            raw.report_unsupported(fmt::format("*{} in an *INCLUDE_TRANSFORM with unit factors (FCTMAS FCTTIM "
                                               "FCTLEN; its values are not converted)",
                                               spec->base),
                                   deck.loc(kw));
        spec->handler(Context{raw, deck, kw, options});
        if (support == KeywordSupport::read_not_simulated && !spec->output_only)
            raw.report_unsupported(fmt::format("*{} (read, not yet simulated)", kw.name), deck.loc(kw));
    }
    // The reader's warnings (parameters, spilling fields) first.
    raw.warnings.insert(raw.warnings.begin(), deck.warnings.begin(), deck.warnings.end());
    return raw;
}

}  // namespace myodyn::io::detail
