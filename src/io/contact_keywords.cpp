#include "io/contact_keywords.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "io/fields.hpp"
#include "io/text.hpp"

namespace myodyn::io {

namespace {

using contact::ContactType;

std::set<std::string> tokens(const std::string& name) {
    std::set<std::string> out;
    std::size_t start = 0;
    while (start <= name.size()) {
        std::size_t end = name.find('_', start);
        if (end == std::string::npos) end = name.size();
        out.insert(name.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

bool has(const KeywordBlock& kw, const char* option) { return tokens(kw.name).count(option) != 0; }

[[noreturn]] void fail(const Deck& deck, const KeywordBlock& kw, const std::string& field, const std::string& msg) {
    throw InputError(deck.loc(kw), kw.name, field, msg);
}

const Card& card(const Deck& deck, const KeywordBlock& kw, std::size_t i, const char* what) {
    const Card* c = kw.fixed_card(i);
    if (c == nullptr) fail(deck, kw, "", fmt::format("missing card: {}", what));
    return *c;
}

int small_int(const Fields& f, std::size_t i, id_t fallback, id_t lo, id_t hi) {
    const id_t v = f.integer(i, fallback);
    if (v < lo || v > hi) f.fail(i, fmt::format("must be in {}..{}, got {}", lo, hi, v));
    return static_cast<int>(v);
}

// A real that LS-DYNA replaces by its default when zero or blank.
real_t nonzero(const Fields& f, std::size_t i, real_t fallback) {
    const real_t v = f.real(i, fallback);
    return v == 0 ? fallback : v;
}

void read_contact_card1(const Deck& deck, const KeywordBlock& kw, const Card& c, ContactCard& out) {
    Fields f(deck, kw, c, {"SURFA", "SURFB", "SURFATYP", "SURFBTYP", "SABOXID", "SBBOXID", "SAPR", "SBPR"});
    out.surfa_type = small_int(f, 2, 0, 0, 7);
    out.surfb_type = small_int(f, 3, 0, 0, 7);
    // *INCLUDE_TRANSFORM offsets: type 3 is a part id, 5 "all", the others set ids.
    auto surface_kind = [](int t) { return t == 3 ? IdKind::part : t == 5 ? IdKind::none : IdKind::set; };
    out.surfa = f.id(0, surface_kind(out.surfa_type), 0);
    out.surfb = f.id(1, surface_kind(out.surfb_type), 0);
    for (int t : {out.surfa_type, out.surfb_type})
        if (t == 1 || t == 6 || t == 7) out.ignored.push_back(fmt::format("surface type {}", t));
    if (f.integer(4, 0) != 0 || f.integer(5, 0) != 0) out.ignored.push_back("SABOXID/SBBOXID");
    if (out.type != ContactType::single_surface && out.surfa_type != 5 && out.surfa == 0)
        f.fail(0, "surface A is required");
    if (out.type != ContactType::single_surface && out.surfb == 0 && out.surfb_type != 5)
        f.fail(1, "surface B is required");
    if (out.type == ContactType::nodes_to_surface && out.surfa_type != 4 && out.surfa_type != 2 && out.surfa_type != 3 &&
        out.surfa_type != 5)
        f.fail(2, fmt::format("SURFATYP {} is not a node set, part or part set", out.surfa_type));
}

void read_contact_card2(const Deck& deck, const KeywordBlock& kw, const Card& c, ContactCard& out) {
    Fields f(deck, kw, c, {"FS", "FD", "DC", "VC", "VDC", "PENCHK", "BT", "DT"});
    out.fs = f.real(0, 0);
    out.fd = f.real(1, 0);
    out.dc = f.real(2, 0);
    out.vc = f.real(3, 0);
    out.vdc = f.real(4, 0);
    if (out.fs < 0) f.fail(0, fmt::format("static friction must not be negative, got {}", out.fs));
    if (out.fd < 0) f.fail(1, fmt::format("dynamic friction must not be negative, got {}", out.fd));
    if (out.dc < 0) f.fail(2, fmt::format("decay coefficient must not be negative, got {}", out.dc));
    if (out.vc < 0) f.fail(3, fmt::format("must not be negative, got {}", out.vc));
    if (out.vdc < 0 || out.vdc > 100) f.fail(4, fmt::format("must be in [0, 100] percent, got {}", out.vdc));
    if (f.integer(5, 0) != 0) out.ignored.push_back("PENCHK");
    out.bt = f.real(6, 0);
    out.dt = nonzero(f, 7, 1e20);
}

void read_contact_card3(const Deck& deck, const KeywordBlock& kw, const Card& c, ContactCard& out) {
    Fields f(deck, kw, c, {"SFSA", "SFSB", "SAST", "SBST", "SFSAT", "SFSBT", "FSF", "VSF"});
    out.sfs = nonzero(f, 0, 1);
    out.sfm = nonzero(f, 1, 1);
    if (out.sfs < 0) f.fail(0, "must be positive");
    if (out.sfm < 0) f.fail(1, "must be positive");
    out.sst = f.real(2, 0);
    out.mst = f.real(3, 0);
    out.sfst = nonzero(f, 4, 1);
    out.sfmt = nonzero(f, 5, 1);
    out.fsf = nonzero(f, 6, 1);
    out.vsf = nonzero(f, 7, 1);
    if (out.sst < 0 || out.mst < 0) out.ignored.push_back("negative SST/MST");
}

void read_contact_optional(const Deck& deck, const KeywordBlock& kw, std::size_t first, ContactCard& out) {
    if (first < kw.cards.size()) {
        Fields a(deck, kw, kw.cards[first], {"SOFT", "SOFSCL", "LCIDAB", "MAXPAR", "SBOPT", "DEPTH", "BSORT", "FRCFRQ"});
        out.soft = small_int(a, 0, 0, 0, 6);
        out.sofscl = nonzero(a, 1, 0.1);
        if (out.soft == 2) out.ignored.push_back("SOFT 2 (segment-based contact): treated as SOFT 1");
        if (out.soft > 2) out.ignored.push_back(fmt::format("SOFT {}", out.soft));
        if (out.soft >= 2) out.soft = 1;
        if (!a.blank(6) && a.integer(6, 0) != 0) out.ignored.push_back("BSORT (search interval is automatic)");
    }
    if (first + 1 < kw.cards.size()) {
        Fields b(deck, kw, kw.cards[first + 1], {"PENMAX", "THKOPT", "SHLTHK", "SNLOG", "ISYM", "I2D3D", "SLDTHK", "SLDSTF"});
        out.penmax = b.real(0, 0);
        if (out.penmax < 0) b.fail(0, "must not be negative");
        if (b.real(6, 0) != 0 || b.real(7, 0) != 0) out.ignored.push_back("SLDTHK/SLDSTF");
    }
    // Card C: IGAP IGNORE DPRFAC DTSTIF EDGEK - FLANGL CID_RCF; card D: Q2TRI DTPCHK SFNBR FNLSCL
    // DNLSCL TCSO TIEDID SHLEDG; card E: SHAREC CPARM8 IPBACK SRNDE FRICSF ICOR FTORQ REGION; card
    // F: PSTIFF IGNROFF - FSTOL 2DBINR SSFTYP SWTPR TETFAC; card G: - SHLOFF (lsdyna-keywords.md
    // 6.1). Set (nonzero) fields that would change the results of a solid-face penalty contact are
    // listed as not modelled (the run refuses): IGNORE, DPRFAC, DTSTIF, FNLSCL, DNLSCL, TCSO, and
    // FRICSF (frictional stiffness), ICOR (VDC as a coefficient of restitution), REGION (contact
    // limited to a region), PSTIFF (another penalty-stiffness method), TETFAC (tetrahedron
    // stiffness factor). The others are notes: they act only on what myodyn's contact does not
    // have (implicit convergence IGAP, SOFT = 2 options EDGEK SHAREC SSFTYP, shells SRNDE SHLEDG
    // IGNROFF SHLOFF, beams and spot welds CPARM8 FTORQ SWTPR, tied contact IPBACK TIEDID FSTOL, 2D
    // 2DBINR) or only on output and checking (FLANGL CID_RCF Q2TRI DTPCHK SFNBR).
    struct Opt {
        const char* name;
        bool changes_results;
    };
    const auto card_fields = [&](std::size_t k, const char* label, std::initializer_list<const char*> names,
                                 const Opt (&opts)[8]) {
        if (k >= kw.cards.size()) return;
        Fields f(deck, kw, kw.cards[k], names);
        for (std::size_t i = 0; i < 8; ++i) {
            if (opts[i].name == nullptr || f.blank(i) || f.real(i, 0) == 0) continue;
            (opts[i].changes_results ? out.ignored : out.notes)
                .push_back(fmt::format("optional card {} {}", label, opts[i].name));
        }
    };
    static const Opt card_c[8] = {{"IGAP", false},   {"IGNORE", true}, {"DPRFAC", true}, {"DTSTIF", true},
                                  {"EDGEK", false},  {nullptr, false}, {"FLANGL", false}, {"CID_RCF", false}};
    static const Opt card_d[8] = {{"Q2TRI", false},  {"DTPCHK", false}, {"SFNBR", false}, {"FNLSCL", true},
                                  {"DNLSCL", true},  {"TCSO", true},    {"TIEDID", false}, {"SHLEDG", false}};
    static const Opt card_e[8] = {{"SHAREC", false}, {"CPARM8", false}, {"IPBACK", false}, {"SRNDE", false},
                                  {"FRICSF", true},  {"ICOR", true},    {"FTORQ", false},  {"REGION", true}};
    static const Opt card_f[8] = {{"PSTIFF", true}, {"IGNROFF", false}, {nullptr, false},  {"FSTOL", false},
                                  {"2DBINR", false}, {"SSFTYP", false},  {"SWTPR", false},  {"TETFAC", true}};
    static const Opt card_g[8] = {{nullptr, false}, {"SHLOFF", false}, {nullptr, false}, {nullptr, false},
                                  {nullptr, false}, {nullptr, false},  {nullptr, false}, {nullptr, false}};
    card_fields(first + 2, "C", {"IGAP", "IGNORE", "DPRFAC", "DTSTIF", "EDGEK", "-", "FLANGL", "CID_RCF"}, card_c);
    card_fields(first + 3, "D", {"Q2TRI", "DTPCHK", "SFNBR", "FNLSCL", "DNLSCL", "TCSO", "TIEDID", "SHLEDG"}, card_d);
    card_fields(first + 4, "E", {"SHAREC", "CPARM8", "IPBACK", "SRNDE", "FRICSF", "ICOR", "FTORQ", "REGION"}, card_e);
    card_fields(first + 5, "F", {"PSTIFF", "IGNROFF", "-", "FSTOL", "2DBINR", "SSFTYP", "SWTPR", "TETFAC"}, card_f);
    card_fields(first + 6, "G", {"-", "SHLOFF", "-", "-", "-", "-", "-", "-"}, card_g);
    if (first + 7 < kw.cards.size()) out.ignored.push_back("cards after optional card G");
}

// _MPP: MPP card 1 (IGNORE BCKT LCBCKT NS2TRK INITITR PARMAX - CPARM8), then MPP card 2 (CHKSEG
// PENSF GRPABLE) only when the line starts with '&'; they come after the _ID card and before card 1
// (lsdyna-keywords.md 1.4). Most of them tune LS-DYNA's MPP decomposition and bucket sort, which
// cannot change the results (myodyn's search interval is automatic): a note. IGNORE (keep initial
// penetrations instead of removing them) would change them: listed as not modelled.
void read_contact_mpp(const Deck& deck, const KeywordBlock& kw, std::size_t& i, ContactCard& out) {
    Fields m(deck, kw, card(deck, kw, i++, "IGNORE BCKT LCBCKT NS2TRK INITITR PARMAX - CPARM8"),
             {"IGNORE", "BCKT", "LCBCKT", "NS2TRK", "INITITR", "PARMAX", "UNUSED", "CPARM8"});
    if (!m.blank(0) && m.real(0, 0) != 0) out.ignored.push_back("_MPP IGNORE (initial penetrations kept)");
    const char* names[] = {nullptr, "BCKT", "LCBCKT", "NS2TRK", "INITITR", "PARMAX", nullptr, "CPARM8"};
    for (std::size_t f = 0; f < 8; ++f)
        if (names[f] != nullptr && !m.blank(f) && m.real(f, 0) != 0)
            out.notes.push_back(fmt::format("_MPP {} (MPP decomposition and bucket-sort control)", names[f]));
    if (i < kw.cards.size()) {
        const std::string t = trim(kw.cards[i].text);
        if (!t.empty() && t[0] == '&') {
            out.notes.push_back("_MPP card 2 (CHKSEG PENSF GRPABLE)");
            ++i;
        }
    }
}

ContactType contact_type(const Deck& deck, const KeywordBlock& kw, bool& automatic) {
    const std::string& n = kw.name;
    automatic = n.rfind("CONTACT_AUTOMATIC_", 0) == 0;
    if (n.find("SURFACE_TO_SURFACE") != std::string::npos) return ContactType::surface_to_surface;
    if (n.find("NODES_TO_SURFACE") != std::string::npos) return ContactType::nodes_to_surface;
    if (n.find("SINGLE_SURFACE") != std::string::npos) return ContactType::single_surface;
    fail(deck, kw, "", "unsupported contact type");
}

}  // namespace

MatRigidCard read_mat_rigid(const Deck& deck, const KeywordBlock& kw) {
    const std::size_t d = has(kw, "TITLE") ? 1 : 0;
    Fields f(deck, kw, card(deck, kw, d, "MID RO E PR N COUPLE M ALIAS"),
             {"MID", "RO", "E", "PR", "N", "COUPLE", "M", "ALIAS"});
    MatRigidCard m;
    m.mid = f.required_id(0, IdKind::material);
    m.density = f.required_real(1);
    m.young = f.required_real(2);
    m.poisson = f.real(3, 0);
    m.loc = f.loc();
    if (!(m.density > 0)) f.fail(1, fmt::format("density must be positive, got {}", m.density));
    if (!(m.young > 0)) f.fail(2, fmt::format("Young's modulus must be positive (it sets contact stiffness), got {}", m.young));
    if (!(m.poisson > -1 && m.poisson < 0.5)) f.fail(3, fmt::format("Poisson's ratio must be in (-1, 0.5), got {}", m.poisson));
    if (d + 1 < kw.cards.size()) {
        Fields g(deck, kw, kw.cards[d + 1], {"CMO", "CON1", "CON2"});
        const real_t cmo = g.real(0, 0);
        if (cmo != 0 && cmo != 1) g.fail(0, fmt::format("CMO {} (local or point constraints) is not supported; use 0 or 1", cmo));
        m.cmo = static_cast<int>(cmo);
        if (m.cmo == 1) {
            m.con1 = small_int(g, 1, 0, 0, 7);
            m.con2 = small_int(g, 2, 0, 0, 7);
        }
    }
    return m;
}

PartInertiaCard read_part_inertia(const Deck& deck, const KeywordBlock& kw) {
    PartInertiaCard p;
    p.title = trim(card(deck, kw, 0, "heading").text);
    Fields a(deck, kw, card(deck, kw, 1, "PID SECID MID"), {"PID", "SECID", "MID", "EOSID", "HGID", "GRAV", "ADPOPT", "TMID"});
    p.pid = a.required_id(0, IdKind::part);
    p.secid = a.required_id(1, IdKind::other);
    p.mid = a.required_id(2, IdKind::material);
    p.hgid = a.id(4, IdKind::other, 0);  // as on *PART
    p.loc = a.loc();
    Fields b(deck, kw, card(deck, kw, 2, "XC YC ZC TM IRCS NODEID"), {"XC", "YC", "ZC", "TM", "IRCS", "NODEID"});
    p.com = b.position(0);
    p.mass = b.required_real(3);
    if (!(p.mass > 0)) b.fail(3, fmt::format("translational mass must be positive, got {}", p.mass));
    p.ircs = small_int(b, 4, 0, 0, 1);
    p.node = b.id(5, IdKind::node, 0);
    Fields c(deck, kw, card(deck, kw, 3, "IXX IXY IXZ IYY IYZ IZZ"), {"IXX", "IXY", "IXZ", "IYY", "IYZ", "IZZ"});
    for (std::size_t i = 0; i < 6; ++i) p.inertia[i] = c.real(i, 0);
    if (!(p.inertia[0] > 0)) c.fail(0, "IXX must be positive");
    Fields v(deck, kw, card(deck, kw, 4, "VTX VTY VTZ VRX VRY VRZ"), {"VTX", "VTY", "VTZ", "VRX", "VRY", "VRZ"});
    p.v = {v.real(0), v.real(1), v.real(2)};
    p.w = {v.real(3), v.real(4), v.real(5)};
    if (p.ircs == 1) {
        Fields l(deck, kw, card(deck, kw, 5, "XL YL ZL XLIP YLIP ZLIP CID"), {"XL", "YL", "ZL", "XLIP", "YLIP", "ZLIP", "CID"});
        p.local_x = {l.real(0), l.real(1), l.real(2)};
        p.local_xy = {l.real(3), l.real(4), l.real(5)};
        if (l.integer(6, 0) != 0) l.fail(6, "CID is not supported; give XL..ZLIP");
    }
    return p;
}

RigidWallCard read_rigidwall_planar(const Deck& deck, const KeywordBlock& kw) {
    if (has(kw, "MOVING") || has(kw, "ORTHO")) fail(deck, kw, "", "_MOVING and _ORTHO rigid walls are not supported");
    RigidWallCard w;
    std::size_t i = 0;
    if (has(kw, "ID")) {
        Fields id(deck, kw, card(deck, kw, i++, "ID TITLE"), {{"ID", 10}, {"TITLE", 70}});
        w.id = id.id(0, IdKind::part, 0);  // IDPOFF covers rigid walls
        w.title = id.text(1);
    }
    Fields a(deck, kw, card(deck, kw, i++, "NSID NSIDEX BOXID OFFSET BIRTH DEATH RWKSF"),
             {"NSID", "NSIDEX", "BOXID", "OFFSET", "BIRTH", "DEATH", "RWKSF"});
    w.nsid = a.id(0, IdKind::set, 0);
    w.nsidex = a.id(1, IdKind::set, 0);
    w.boxid = a.id(2, IdKind::define, 0);
    if (w.boxid != 0) a.fail(2, "BOXID is not supported");
    w.offset = a.real(3, 0);
    w.birth = a.real(4, 0);
    w.death = nonzero(a, 5, 1e20);
    w.rwksf = nonzero(a, 6, 1);
    w.loc = a.loc();
    Fields b(deck, kw, card(deck, kw, i++, "XT YT ZT XH YH ZH FRIC WVEL"), {"XT", "YT", "ZT", "XH", "YH", "ZH", "FRIC", "WVEL"});
    w.tail = {b.real(0), b.real(1), b.real(2)};
    w.head = {b.real(3), b.real(4), b.real(5)};
    const Real3 n{w.head[0] - w.tail[0], w.head[1] - w.tail[1], w.head[2] - w.tail[2]};
    if (!(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] > 0)) b.fail(3, "the head point coincides with the tail: no normal");
    w.fric = b.real(6, 0);
    if (w.fric < 0 || w.fric > 1) b.fail(6, fmt::format("FRIC {} is not in [0, 1] (2 and 3, welds, are not supported)", w.fric));
    w.wvel = b.real(7, 0);
    if (has(kw, "FINITE")) {
        Fields c(deck, kw, card(deck, kw, i++, "XHEV YHEV ZHEV LENL LENM"), {"XHEV", "YHEV", "ZHEV", "LENL", "LENM"});
        w.finite = true;
        w.l_head = {c.real(0), c.real(1), c.real(2)};
        w.len_l = c.real(3, 0);
        w.len_m = c.real(4, 0);
        if (!(w.len_l > 0) || !(w.len_m > 0)) c.fail(3, "a finite wall needs positive LENL and LENM");
    }
    return w;
}

ContactCard read_contact(const Deck& deck, const KeywordBlock& kw) {
    ContactCard c;
    c.type = contact_type(deck, kw, c.automatic);
    std::size_t i = 0;
    if (has(kw, "ID") || has(kw, "TITLE")) {
        Fields id(deck, kw, card(deck, kw, i++, "CID HEADING"), {{"CID", 10}, {"HEADING", 70}});
        c.id = id.id(0, IdKind::other, 0);
        c.title = id.text(1);
    }
    if (has(kw, "MPP")) read_contact_mpp(deck, kw, i, c);
    c.loc = deck.loc(card(deck, kw, i, "SURFA SURFB SURFATYP SURFBTYP"));
    read_contact_card1(deck, kw, kw.cards[i++], c);
    read_contact_card2(deck, kw, card(deck, kw, i++, "FS FD DC VC VDC PENCHK BT DT"), c);
    read_contact_card3(deck, kw, card(deck, kw, i++, "SFSA SFSB SAST SBST SFSAT SFSBT FSF VSF"), c);
    read_contact_optional(deck, kw, i, c);
    return c;
}

ControlContactCard read_control_contact(const Deck& deck, const KeywordBlock& kw) {
    Fields f(deck, kw, card(deck, kw, 0, "SLSFAC RWPNAL ISLCHK SHLTHK PENOPT"),
             {"SLSFAC", "RWPNAL", "ISLCHK", "SHLTHK", "PENOPT", "THKCHG", "ORIEN", "ENMASS"});
    ControlContactCard c;
    c.slsfac = nonzero(f, 0, 0.1);
    if (c.slsfac < 0) f.fail(0, "must be positive");
    c.rwpnal = f.real(1, 0);
    const int penopt = small_int(f, 4, 0, 0, 5);
    c.penopt = penopt == 0 ? 1 : penopt;
    if (c.penopt > 3) f.fail(4, fmt::format("PENOPT {} is not supported (1, 2 or 3)", penopt));
    c.loc = f.loc();
    return c;
}

std::vector<RigidBodyMergeCard> read_constrained_rigid_bodies(const Deck& deck, const KeywordBlock& kw) {
    std::vector<RigidBodyMergeCard> out;
    for (const Card& c : kw.cards) {
        if (trim(c.text).empty()) continue;
        Fields f(deck, kw, c, {"PIDL", "PIDC", "IFLAG"});
        out.push_back({f.required_id(0, IdKind::part), f.required_id(1, IdKind::part), f.loc()});
        if (out.back().lead == out.back().constrained) f.fail(1, "a rigid body cannot be merged into itself");
    }
    return out;
}

std::vector<ExtraNodesCard> read_constrained_extra_nodes(const Deck& deck, const KeywordBlock& kw) {
    const bool is_set = has(kw, "SET");
    std::vector<ExtraNodesCard> out;
    for (const Card& c : kw.cards) {
        if (trim(c.text).empty()) continue;
        Fields f(deck, kw, c, {"PID", is_set ? "NSID" : "NID", "IFLAG"});
        out.push_back({f.required_id(0, IdKind::part), f.required_id(1, is_set ? IdKind::set : IdKind::node), is_set,
                       small_int(f, 2, 0, 0, 1), f.loc()});
    }
    return out;
}

std::vector<NodalRigidBodyCard> read_constrained_nodal_rigid_body(const Deck& deck, const KeywordBlock& kw) {
    if (has(kw, "INERTIA") || has(kw, "SPC")) fail(deck, kw, "", "the _INERTIA and _SPC options are not supported");
    std::vector<NodalRigidBodyCard> out;
    for (std::size_t i = has(kw, "TITLE") ? 1 : 0; i < kw.cards.size(); ++i) {
        if (trim(kw.cards[i].text).empty()) continue;
        Fields f(deck, kw, kw.cards[i], {"PID", "CID", "NSID", "PNODE", "IPRT", "DRFLAG", "RRFLAG"});
        NodalRigidBodyCard r{f.required_id(0, IdKind::part), f.id(1, IdKind::define, 0), f.required_id(2, IdKind::set),
                             f.id(3, IdKind::node, 0), f.loc()};
        if (r.cid != 0) f.fail(1, "CID (output coordinate system) is not supported");
        if (f.integer(5, 0) != 0 || f.integer(6, 0) != 0) f.fail(5, "DRFLAG/RRFLAG release conditions are not supported");
        out.push_back(r);
    }
    return out;
}

VelocityGenerationCard read_initial_velocity_generation(const Deck& deck, const KeywordBlock& kw) {
    Fields a(deck, kw, card(deck, kw, 0, "ID STYP OMEGA VX VY VZ IVATN ICID"),
             {"ID", "STYP", "OMEGA", "VX", "VY", "VZ", "IVATN", "ICID"});
    VelocityGenerationCard g;
    g.styp = small_int(a, 1, 2, 1, 3);
    g.id = a.id(0, g.styp == 2 ? IdKind::part : IdKind::set, 0);  // STYP 1 part set, 2 part, 3 node set
    g.omega = a.real(2, 0);
    g.v = {a.real(3), a.real(4), a.real(5)};
    if (a.integer(7, 0) != 0) a.fail(7, "ICID (local coordinate system) is not supported");
    g.loc = a.loc();
    // Card 2 (centre, axis, PHASE, IRIGID) may be left out when nothing rotates (LS-DYNA reads
    // it as blank, as real decks rely on).
    if (kw.cards.size() < 2) {
        if (g.omega != 0) fail(deck, kw, "NX", "OMEGA is set but card 2 (XC YC ZC NX NY NZ) is missing");
        return g;
    }
    Fields b(deck, kw, kw.cards[1], {"XC", "YC", "ZC", "NX", "NY", "NZ", "PHASE", "IRIGID"});
    g.centre = {b.real(0), b.real(1), b.real(2)};
    g.axis = {b.real(3), b.real(4), b.real(5)};
    if (g.axis[0] == -999) b.fail(3, "NX = -999 (axis through two nodes) is not supported");
    const real_t len = std::sqrt(g.axis[0] * g.axis[0] + g.axis[1] * g.axis[1] + g.axis[2] * g.axis[2]);
    if (g.omega != 0 && !(len > 0)) b.fail(3, "the rotation axis NX NY NZ is zero");
    if (len > 0)
        for (auto& c : g.axis) c /= len;
    if (b.integer(6, 0) != 0) b.fail(6, "PHASE 1 (after dynamic relaxation) is not supported");
    g.irigid = static_cast<int>(b.integer(7, 0));
    return g;
}

std::vector<PrescribedMotionRigidCard> read_prescribed_motion_rigid(const Deck& deck, const KeywordBlock& kw) {
    std::vector<PrescribedMotionRigidCard> out;
    for (std::size_t i = has(kw, "ID") ? 1 : 0; i < kw.cards.size(); ++i) {
        if (trim(kw.cards[i].text).empty()) continue;
        Fields f(deck, kw, kw.cards[i], {"PID", "DOF", "VAD", "LCID", "SF", "VID", "DEATH", "BIRTH"});
        PrescribedMotionRigidCard m;
        m.pid = f.required_id(0, IdKind::part);
        m.dof = static_cast<int>(f.required_integer(1));
        if (!((m.dof >= 1 && m.dof <= 3) || (m.dof >= 5 && m.dof <= 7)))
            f.fail(1, fmt::format("DOF {} is not supported (1-3 translations, 5-7 rotations)", m.dof));
        m.vad = small_int(f, 2, 0, 0, 2);
        m.lcid = f.required_id(3, IdKind::curve);
        m.sf = nonzero(f, 4, 1);
        if (f.integer(5, 0) != 0) f.fail(5, "VID is not supported");
        m.death = nonzero(f, 6, 1e28);
        m.birth = f.real(7, 0);
        m.loc = f.loc();
        out.push_back(m);
    }
    return out;
}

SegmentSetCard read_set_segment(const Deck& deck, const KeywordBlock& kw) {
    const std::size_t d = has(kw, "TITLE") ? 1 : 0;
    Fields head(deck, kw, card(deck, kw, d, "SID DA1 DA2 DA3 DA4"), {"SID", "DA1", "DA2", "DA3", "DA4", "SOLVER"});
    SegmentSetCard s;
    s.sid = head.required_id(0, IdKind::set);
    s.loc = head.loc();
    for (std::size_t i = d + 1; i < kw.cards.size(); ++i) {
        if (trim(kw.cards[i].text).empty()) continue;
        Fields f(deck, kw, kw.cards[i], {"N1", "N2", "N3", "N4", "A1", "A2", "A3", "A4"});
        std::array<id_t, 4> n{f.required_id(0, IdKind::node), f.required_id(1, IdKind::node), f.required_id(2, IdKind::node),
                              f.id(3, IdKind::node, 0)};
        if (n[3] == 0) n[3] = n[2];
        s.segments.push_back(n);
    }
    if (s.segments.empty()) head.fail(0, fmt::format("segment set {} has no segments", s.sid));
    return s;
}

contact::ContactParameters contact_parameters(const ContactCard& c, const ControlContactCard& control) {
    contact::ContactParameters p;
    p.friction.fs = c.fs;
    p.friction.fd = c.fd;
    p.friction.dc = c.dc;
    p.friction.vc = c.vc;
    p.friction.fsf = c.fsf;
    p.vdc = c.vdc;
    p.birth = c.bt;
    p.death = c.dt;
    p.sfs = c.sfs;
    p.sfm = c.sfm;
    p.sst = c.sst * c.sfst;
    p.mst = c.mst * c.sfmt;
    p.soft = c.soft;
    p.sofscl = c.sofscl;
    p.penmax = c.penmax;
    p.penopt = control.penopt;
    p.slsfac = control.slsfac;
    return p;
}

}  // namespace myodyn::io
