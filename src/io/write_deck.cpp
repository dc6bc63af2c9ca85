#include "io/write_deck.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "io/write_mechanics.hpp"
#include "material/hyperelastic_common.hpp"

namespace myodyn::io {

OutField int_field(id_t v, int width) { return {fmt::format("{}", v), width}; }

OutField real_field(real_t v, int width) {
    // fmt's default format is the shortest text that reads back as the same double.
    return {fmt::format("{}", v), width};
}

OutField text_field(std::string s, int width) { return {std::move(s), width}; }

std::string card_line(const std::vector<OutField>& fields) {
    bool fits = true;
    for (const auto& f : fields) fits = fits && static_cast<int>(f.text.size()) <= f.width;
    std::string out;
    if (fits) {
        for (const auto& f : fields) out += fmt::format("{:>{}}", f.text, f.width);
        while (!out.empty() && out.back() == ' ') out.pop_back();
        return out;
    }
    std::size_t last = fields.size();
    while (last > 0 && fields[last - 1].text.empty()) --last;
    for (std::size_t i = 0; i < last; ++i) {
        if (i > 0) out += ',';
        out += fields[i].text;
    }
    if (last == 1) out += ',';  // a single field: the comma marks the card as free format
    return out;
}

std::string card_line(std::initializer_list<OutField> fields) {
    return card_line(std::vector<OutField>(fields));
}

namespace {

// PR whose bulk modulus (and, for 027, D) recomputes to exactly the Model's: the closed-form
// inverse of K(G, PR), then the neighbouring doubles, a few ulps either way.
template <class Recompute>
real_t poisson_for(real_t shear, real_t bulk, Recompute same) {
    const real_t guess = (3 * bulk - 2 * shear) / (2 * (3 * bulk + shear));
    if (same(guess)) return guess;
    real_t up = guess, down = guess;
    for (int i = 0; i < 256; ++i) {
        up = std::nextafter(up, 1.0);
        down = std::nextafter(down, -1.0);
        if (same(up)) return up;
        if (same(down)) return down;
    }
    return guess;
}

struct Writer {
    const Model& m;
    WriteReport& report;
    std::string s;

    void line(const std::string& l) {
        s += l;
        s += '\n';
    }
    void keyword(const std::string& k) { line("*" + k); }
    id_t node_id(index_t n) const { return m.node_ids[static_cast<std::size_t>(n)]; }
    id_t curve_id(index_t c) const { return m.curves[static_cast<std::size_t>(c)].id; }

    void prony(const material::Prony& p) {
        for (int i = 0; i < p.n_terms; ++i) line(card_line({real_field(p.g[i]), real_field(p.beta[i])}));
    }
    void title_and_controls();
    void nodes();
    void parts_sections_materials(std::vector<bool>& part_written);
    id_t hourglass(const Part& p, id_t& last_hgid);
    void material(const Material& mat);
    void elements(const std::vector<bool>& part_written);
    void section(const Section& sec);
    void read_only_elements(const std::vector<bool>& part_written);
    void read_only_controls();
    void curves();
    void conditions();
    void outputs();
};

void Writer::title_and_controls() {
    line("*KEYWORD");
    if (!m.title.empty()) {
        keyword("TITLE");
        line(m.title);
    }
    const ControlSettings& c = m.control;
    if (c.end_time > 0) {
        keyword("CONTROL_TERMINATION");
        line(card_line({real_field(c.end_time), int_field(c.end_cycle), real_field(c.dt_min_factor)}));
    } else if (c.end_cycle > 0) {
        report.omitted.push_back("ENDCYC without an end time (*CONTROL_TERMINATION needs ENDTIM > 0)");
    }
    keyword("CONTROL_TIMESTEP");
    line(card_line({real_field(c.dt_init), real_field(c.tssfac), blank_field(), blank_field(), real_field(c.dt2ms),
                    c.dt_max_curve == k_no_index ? blank_field() : int_field(curve_id(c.dt_max_curve))}));
    keyword("CONTROL_BULK_VISCOSITY");
    line(card_line({real_field(c.bulk_q1), real_field(c.bulk_q2)}));
    if (!c.unit_length.empty() || !c.unit_time.empty() || !c.unit_mass.empty() || !c.unit_temperature.empty()) {
        keyword("CONTROL_UNITS");
        line(card_line({text_field(c.unit_length), text_field(c.unit_time), text_field(c.unit_mass),
                        text_field(c.unit_temperature)}));
    }
}

void Writer::nodes() {
    // Long format (20 columns): most doubles fit in their shortest form.
    keyword("NODE +");
    for (std::size_t i = 0; i < m.node_ids.size(); ++i)
        line(card_line({int_field(m.node_ids[i], 20), real_field(m.x0[3 * i], 20), real_field(m.x0[3 * i + 1], 20),
                        real_field(m.x0[3 * i + 2], 20)}));
}

void Writer::material(const Material& mat) {
    const std::string mid = fmt::format("{}", mat.id);
    if (const auto* e = std::get_if<ElasticMaterial>(&mat.law)) {
        keyword("MAT_ELASTIC");
        line(card_line({int_field(mat.id), real_field(e->density), real_field(e->young), real_field(e->poisson)}));
    } else if (const auto* o = std::get_if<material::Ogden>(&mat.law)) {
        const real_t pr = poisson_for(o->shear, o->bulk, [&](real_t p) {
            return material::bulk_from_poisson(o->shear, p) == o->bulk;
        });
        keyword("MAT_OGDEN_RUBBER");
        line(card_line({int_field(mat.id), real_field(o->density), real_field(pr), int_field(0)}));
        std::vector<OutField> mu, alpha;
        for (int i = 0; i < o->n_terms; ++i) {
            mu.push_back(real_field(o->mu[i]));
            alpha.push_back(real_field(o->alpha[i]));
        }
        line(card_line(mu));
        line(card_line(alpha));
        prony(o->prony);
    } else if (const auto* h = std::get_if<material::HyperelasticRubber>(&mat.law)) {
        const real_t pr = poisson_for(h->shear, h->bulk, [&](real_t p) {
            return material::bulk_from_poisson(h->shear, p) == h->bulk;
        });
        keyword("MAT_HYPERELASTIC_RUBBER");
        line(card_line({int_field(mat.id), real_field(h->density), real_field(pr), int_field(0)}));
        line(card_line({real_field(h->c10), real_field(h->c01), real_field(h->c11), real_field(h->c20),
                        real_field(h->c02), real_field(h->c30)}));
        prony(h->prony);
    } else if (const auto* r = std::get_if<material::MooneyRivlin>(&mat.law)) {
        const real_t pr = poisson_for(r->shear, r->bulk, [&](real_t p) {
            const real_t d = (r->a * (5 * p - 2) + r->b * (11 * p - 5)) / (2 * (1 - 2 * p));
            return material::bulk_from_poisson(r->shear, p) == r->bulk && d == r->d;
        });
        keyword("MAT_MOONEY-RIVLIN_RUBBER");
        line(card_line({int_field(mat.id), real_field(r->density), real_field(pr), real_field(r->a), real_field(r->b)}));
    } else if (const auto* mm = std::get_if<MuscleMaterial>(&mat.law)) {
        const auto& p = mm->params;
        keyword("MAT_MUSCLE");
        line(card_line({int_field(mat.id), real_field(p.ro), real_field(p.sno), real_field(p.srm), real_field(p.pis),
                        real_field(p.ssm), real_field(p.cer), real_field(p.dmp)}));
        line(card_line({real_field(p.alm), real_field(p.sfr), real_field(p.svs), real_field(p.svr), real_field(p.ssp)}));
    } else if (const auto* sr = std::get_if<material::SimplifiedRubber>(&mat.law)) {
        // The card as read (the law keeps a table built from it and the curve, which is written
        // with the curves).
        const auto& q = sr->source;
        keyword("MAT_SIMPLIFIED_RUBBER/FOAM");
        line(card_line({int_field(mat.id), real_field(q.ro), real_field(q.km), real_field(q.mu), real_field(q.g),
                        real_field(q.sigf), real_field(q.ref), real_field(q.prten)}));
        line(card_line({real_field(q.sgl), real_field(q.sw), real_field(q.st), int_field(q.lc_tbid),
                        real_field(q.tension), real_field(q.rtype), real_field(q.avgopt), real_field(q.pr)}));
        line(card_line({int_field(q.lcunld), real_field(q.hu), real_field(q.shape), real_field(q.stol),
                        real_field(q.visco), real_field(q.hisout)}));
        for (int i = 0; i < q.prony.n_terms; ++i)
            line(card_line({real_field(q.prony.gi[i]), real_field(q.prony.betai[i]),
                            i == 0 ? int_field(q.prony.vflag) : blank_field()}));
    } else if (const auto* g = std::get_if<RigidMaterial>(&mat.law)) {
        keyword("MAT_RIGID");
        line(card_line({int_field(mat.id), real_field(g->density), real_field(g->young), real_field(g->poisson)}));
        line(card_line({int_field(g->cmo), int_field(g->con1), int_field(g->con2)}));
    } else {
        report.omitted.push_back(fmt::format("material {} (*{}): its law keeps a table, not the deck's curve",
                                             mid, mat.keyword));
    }
}

// *HOURGLASS for a part whose settings are not the defaults (IHQ 1, QM 0.1, no Q1/Q2 override);
// returns its HGID (0: none needed). IHQ and QM are written, so *CONTROL_HOURGLASS does not enter.
id_t Writer::hourglass(const Part& p, id_t& last_hgid) {
    if (p.hourglass_ihq == 1 && p.hourglass_qm == 0.1 && p.bulk_q1 < 0 && p.bulk_q2 < 0) return 0;
    keyword("HOURGLASS");
    const bool q = p.bulk_q1 >= 0 || p.bulk_q2 >= 0;
    if (q && (p.bulk_q1 <= 0 || p.bulk_q2 <= 0))
        report.omitted.push_back(fmt::format("part {}: bulk-viscosity override Q1 {} Q2 {} (*HOURGLASS reads 0 as "
                                             "the default)",
                                             p.id, p.bulk_q1, p.bulk_q2));
    line(card_line({int_field(++last_hgid), int_field(p.hourglass_ihq), real_field(p.hourglass_qm), blank_field(),
                    q ? real_field(p.bulk_q1) : blank_field(), q ? real_field(p.bulk_q2) : blank_field()}));
    return last_hgid;
}

void Writer::parts_sections_materials(std::vector<bool>& part_written) {
    part_written.assign(m.parts.size(), false);
    id_t last_hgid = 0;
    for (std::size_t i = 0; i < m.parts.size(); ++i) {
        const Part& p = m.parts[i];
        // A material or section without a law in myodyn is written when the Model keeps its cards.
        const auto kept = [](const auto& list, id_t id) {
            return std::any_of(list.begin(), list.end(), [&](const auto& u) { return u.id == id; });
        };
        const bool section_kept = p.section != k_no_index || kept(m.unread_sections, p.section_id);
        const bool material_kept = p.material != k_no_index || kept(m.unsimulated_materials, p.material_id) ||
                                   kept(m.unread_materials, p.material_id);
        if (!section_kept || !material_kept) {
            report.omitted.push_back(fmt::format("part {} and its elements: its {} {} is not in the Model", p.id,
                                                 !section_kept ? "section" : "material",
                                                 !section_kept ? p.section_id : p.material_id));
            continue;
        }
        const id_t mid =
            p.material == k_no_index ? p.material_id : m.materials[static_cast<std::size_t>(p.material)].id;
        const id_t secid = p.section == k_no_index ? p.section_id : m.sections[static_cast<std::size_t>(p.section)].id;
        part_written[i] = true;
        const id_t hgid = hourglass(p, last_hgid);
        keyword(p.has_inertia        ? "PART_INERTIA"
                : p.has_contact_card ? "PART_CONTACT"
                : p.averaged         ? "PART_AVERAGED"
                                     : "PART");
        if (static_cast<int>(p.has_inertia) + static_cast<int>(p.has_contact_card) + static_cast<int>(p.averaged) > 1)
            report.omitted.push_back(fmt::format("part {}: more than one of *PART_INERTIA, _CONTACT, _AVERAGED "
                                                 "(written as *{})",
                                                 p.id, p.has_inertia ? "PART_INERTIA" : "PART_CONTACT"));
        line(p.title);
        line(card_line({int_field(p.id), int_field(secid), int_field(mid), int_field(0),
                        hgid == 0 ? blank_field() : int_field(hgid)}));
        if (p.has_inertia) {
            // Global axes (IRCS 0); the tensor is stored xx yy zz xy yz zx, the card is IXX IXY IXZ IYY IYZ IZZ.
            const rigid::InertiaOverride& o = p.inertia;
            line(card_line({real_field(o.com[0]), real_field(o.com[1]), real_field(o.com[2]), real_field(o.mass),
                            int_field(0), int_field(0)}));
            line(card_line({real_field(o.inertia[0]), real_field(o.inertia[3]), real_field(o.inertia[5]),
                            real_field(o.inertia[1]), real_field(o.inertia[4]), real_field(o.inertia[2])}));
            line(card_line({real_field(o.v[0]), real_field(o.v[1]), real_field(o.v[2]), real_field(o.w[0]),
                            real_field(o.w[1]), real_field(o.w[2])}));
        } else if (p.has_contact_card) {
            const PartContactCard& c = p.contact;
            line(card_line({real_field(c.fs), real_field(c.fd), real_field(c.dc), real_field(c.vc), real_field(c.optt),
                            real_field(c.sft), real_field(c.ssf)}));
        }
    }
    for (const Section& sec : m.sections) section(sec);
    for (const Material& mat : m.materials) material(mat);
    // Keywords myodyn does not read, as they were read (reported unsupported again on reading).
    for (const auto* list : {&m.unread_sections, &m.unread_materials})
        for (const UnreadKeyword& u : *list) {
            keyword(u.keyword);
            for (const std::string& c : u.cards) line(c);
        }
}

void Writer::section(const Section& sec) {
    switch (sec.kind) {
        case SectionKind::beam:
            keyword("SECTION_BEAM");
            line(card_line({int_field(sec.id), int_field(sec.elform)}));
            line(card_line({real_field(sec.area)}));
            return;
        case SectionKind::solid:
            keyword("SECTION_SOLID");
            line(card_line({int_field(sec.id), int_field(sec.elform)}));
            return;
        case SectionKind::shell: {
            const ShellSection& h = sec.shell;
            keyword("SECTION_SHELL");
            line(card_line({int_field(sec.id), int_field(sec.elform), real_field(h.shrf), real_field(h.nip),
                            real_field(h.propt), real_field(h.qr_irid), int_field(h.icomp), int_field(h.setyp)}));
            line(card_line({real_field(h.thickness[0]), real_field(h.thickness[1]), real_field(h.thickness[2]),
                            real_field(h.thickness[3]), real_field(h.nloc), real_field(h.marea), real_field(h.idof),
                            int_field(h.edgset)}));
            for (std::size_t i = 0; i < h.angles.size(); i += 8) {
                std::vector<OutField> f;
                for (std::size_t k = i; k < std::min(h.angles.size(), i + 8); ++k) f.push_back(real_field(h.angles[k]));
                line(card_line(f));
            }
            return;
        }
        case SectionKind::discrete: {
            const DiscreteSection& d = sec.discrete;
            keyword("SECTION_DISCRETE");
            line(card_line({int_field(sec.id), int_field(d.dro), real_field(d.kd), real_field(d.v0), real_field(d.cl),
                            real_field(d.fd)}));
            line(card_line({real_field(d.cdl), real_field(d.tdl)}));
            return;
        }
    }
}

// Shells, discrete elements and element sets (read, not yet simulated).
void Writer::read_only_elements(const std::vector<bool>& part_written) {
    const ShellElements& sh = m.shells;
    bool any_thickness = false;
    for (real_t t : sh.thickness) any_thickness = any_thickness || t != 0 || std::signbit(t);
    for (real_t b : sh.beta) any_thickness = any_thickness || b != 0 || std::signbit(b);
    bool dropped = false;
    if (sh.size() > 0) keyword(any_thickness ? "ELEMENT_SHELL_THICKNESS" : "ELEMENT_SHELL");
    for (std::size_t e = 0; e < sh.ids.size(); ++e) {
        if (!part_written[static_cast<std::size_t>(sh.part[e])]) {
            dropped = true;
            continue;
        }
        std::vector<OutField> f{int_field(sh.ids[e], 8), int_field(m.parts[static_cast<std::size_t>(sh.part[e])].id, 8)};
        for (std::size_t k = 0; k < 4; ++k) f.push_back(int_field(node_id(sh.nodes[4 * e + k]), 8));
        line(card_line(f));
        if (any_thickness)
            line(card_line({real_field(sh.thickness[4 * e], 16), real_field(sh.thickness[4 * e + 1], 16),
                            real_field(sh.thickness[4 * e + 2], 16), real_field(sh.thickness[4 * e + 3], 16),
                            real_field(sh.beta[e], 16)}));
    }
    const DiscreteElements& de = m.discretes;
    if (de.size() > 0) keyword("ELEMENT_DISCRETE");
    for (std::size_t e = 0; e < de.ids.size(); ++e) {
        if (!part_written[static_cast<std::size_t>(de.part[e])]) {
            dropped = true;
            continue;
        }
        const index_t n2 = de.nodes[2 * e + 1];
        line(card_line({int_field(de.ids[e], 8), int_field(m.parts[static_cast<std::size_t>(de.part[e])].id, 8),
                        int_field(node_id(de.nodes[2 * e]), 8), int_field(n2 == k_no_index ? 0 : node_id(n2), 8),
                        int_field(de.vid[e], 8), real_field(de.scale[e], 16), int_field(de.pf[e], 8),
                        real_field(de.offset[e], 16)}));
    }
    if (dropped) report.omitted.push_back("shells or discrete elements of parts that are not written");
    // A set is written when all its members are (the reader refuses a set with a missing member
    // unless includes are missing, as when the Model was read with --allow-missing-includes).
    std::vector<id_t> written_shells, written_solids;
    for (std::size_t e = 0; e < sh.ids.size(); ++e)
        if (part_written[static_cast<std::size_t>(sh.part[e])]) written_shells.push_back(sh.ids[e]);
    for (const ElementBlock& b : m.blocks)
        if (b.type != ElementType::truss && part_written[static_cast<std::size_t>(b.part)])
            written_solids.insert(written_solids.end(), b.element_ids.begin(), b.element_ids.end());
    std::sort(written_shells.begin(), written_shells.end());
    std::sort(written_solids.begin(), written_solids.end());
    auto sets = [&](const char* name, const std::vector<ElementSet>& list, const std::vector<id_t>& written) {
        for (const ElementSet& set : list) {
            const auto missing = std::find_if(set.elements.begin(), set.elements.end(), [&](id_t e) {
                return !std::binary_search(written.begin(), written.end(), e);
            });
            if (missing != set.elements.end()) {
                report.omitted.push_back(fmt::format("*{} {}: its element {} is not in the deck (not read, or "
                                                     "of a part that is not written)",
                                                     name, set.id, *missing));
                continue;
            }
            keyword(name);
            line(card_line({int_field(set.id)}));
            for (std::size_t i = 0; i < set.elements.size(); i += 8) {
                std::vector<OutField> f;
                for (std::size_t k = i; k < std::min(set.elements.size(), i + 8); ++k)
                    f.push_back(int_field(set.elements[k]));
                line(card_line(f));
            }
        }
    };
    sets("SET_SHELL_LIST", m.shell_sets, written_shells);
    sets("SET_SOLID", m.solid_sets, written_solids);
}

void Writer::read_only_controls() {
    if (const ControlSolid& c = m.control_solid; c.given) {
        keyword("CONTROL_SOLID");
        line(card_line({int_field(c.esort), int_field(c.fmatrx), int_field(c.niptets), int_field(c.swlocl),
                        int_field(c.psfail), real_field(c.t10jtol), int_field(c.icoh), int_field(c.tet13k)}));
        std::vector<OutField> pm;
        for (int v : c.pm) pm.push_back(int_field(v, 8));
        line(card_line(pm));
    }
    if (const ControlEnergy& c = m.control_energy; c.given) {
        keyword("CONTROL_ENERGY");
        line(card_line({int_field(c.hgen), int_field(c.rwen), int_field(c.slnten), int_field(c.rylen),
                        int_field(c.irgen), int_field(c.maten), int_field(c.drlen), int_field(c.disen)}));
    }
    if (const ControlDamping& c = m.control_damping; c.given) {
        keyword("CONTROL_DAMPING");
        line(card_line({int_field(c.nrcyck), real_field(c.drtol), real_field(c.drfctr), real_field(c.drterm),
                        real_field(c.tssfdr), int_field(c.irelal), real_field(c.edttl), int_field(c.idrflg)}));
    }
    for (const UnsimulatedMaterial& u : m.unsimulated_materials) {  // parts name them by MID
        keyword(u.keyword);
        for (std::size_t c = 0; c < u.cards.size(); ++c) {
            std::vector<OutField> f;
            for (std::size_t i = 0; i < u.cards[c].size(); ++i)
                f.push_back(c == 0 && i == 0 ? int_field(u.id) : real_field(u.cards[c][i]));
            line(card_line(f));
        }
    }
    for (const GlobalDamping& d : m.global_damping) {
        keyword("DAMPING_GLOBAL");
        std::vector<OutField> f{int_field(d.curve == k_no_index ? 0 : curve_id(d.curve)), real_field(d.valdmp)};
        for (real_t v : d.scale) f.push_back(real_field(v));
        line(card_line(f));
    }
}

void Writer::elements(const std::vector<bool>& part_written) {
    for (const ElementBlock& b : m.blocks) {
        if (!part_written[static_cast<std::size_t>(b.part)]) continue;
        const id_t pid = m.parts[static_cast<std::size_t>(b.part)].id;
        const int npe = b.nodes_per_element;
        keyword(b.type == ElementType::truss ? "ELEMENT_BEAM" : "ELEMENT_SOLID");
        for (index_t e = 0; e < b.n_elements; ++e) {
            const index_t* n = &b.nodes[static_cast<std::size_t>(e) * static_cast<std::size_t>(npe)];
            std::vector<OutField> f{int_field(b.element_ids[static_cast<std::size_t>(e)], 8), int_field(pid, 8)};
            if (b.type == ElementType::truss) {
                f.push_back(int_field(node_id(n[0]), 8));
                f.push_back(int_field(node_id(n[1]), 8));
            } else {
                // N1..N8; a tetrahedron repeats N4 (LS-DYNA's degenerate form).
                for (int k = 0; k < 8; ++k) f.push_back(int_field(node_id(n[std::min(k, npe - 1)]), 8));
            }
            line(card_line(f));
        }
    }
}

void Writer::curves() {
    for (const Curve& c : m.curves) {
        keyword("DEFINE_CURVE");
        // The points are written scaled and offset: SFA SFO 1, OFFA OFFO 0.
        if (c.sidr != 0 || c.dattyp != 0)
            line(card_line({int_field(c.id), int_field(c.sidr), real_field(1), real_field(1), real_field(0),
                            real_field(0), int_field(c.dattyp)}));
        else
            line(card_line({int_field(c.id)}));
        for (std::size_t i = 0; i < c.x.size(); ++i) line(card_line({real_field(c.x[i], 20), real_field(c.y[i], 20)}));
    }
    for (const CurveFunction& c : m.curve_functions) {
        keyword("DEFINE_CURVE_FUNCTION");
        line(card_line({int_field(c.id), int_field(c.sidr), real_field(c.sfa), real_field(c.sfo), real_field(c.offa),
                        real_field(c.offo), c.dattyp == 0 ? blank_field() : int_field(c.dattyp)}));
        line(c.source);
    }
    for (const Function& f : m.functions) {
        keyword("DEFINE_FUNCTION");
        line(fmt::format("{},{}", f.id, f.heading));  // free format: a heading may hold anything
        line(f.source);
    }
    for (const TabulatedFunction& t : m.tabulated_functions) {
        keyword("DEFINE_FUNCTION_TABULATED");
        line(fmt::format("{:>10}", t.id));
        line(t.name);
        for (std::size_t i = 0; i < t.table.x.size(); ++i)
            line(card_line({real_field(t.table.x[i], 20), real_field(t.table.y[i], 20)}));
    }
}

void Writer::conditions() {
    if (!m.constraints.empty()) {
        keyword("BOUNDARY_SPC_NODE");
        for (const NodalConstraint& c : m.constraints)
            line(card_line({int_field(node_id(c.node)), int_field(0), int_field(c.fixed[0] ? 1 : 0),
                            int_field(c.fixed[1] ? 1 : 0), int_field(c.fixed[2] ? 1 : 0)}));
    }
    if (!m.prescribed_motions.empty()) {  // sets were expanded on reading: one card per node and dof
        keyword("BOUNDARY_PRESCRIBED_MOTION_NODE");
        for (const PrescribedMotion& p : m.prescribed_motions)
            line(card_line({int_field(node_id(p.node)), int_field(p.dof + 1), int_field(static_cast<int>(p.kind)),
                            int_field(curve_id(p.curve)), real_field(p.scale), int_field(0), real_field(p.death),
                            real_field(p.birth)}));
    }
    bool any_velocity = false;
    for (std::size_t i = 0; i < m.node_ids.size(); ++i) {
        const real_t* v = &m.v0[3 * i];
        // A bitwise test: -0.0 must be written too.
        if (!(std::signbit(v[0]) || std::signbit(v[1]) || std::signbit(v[2]) || v[0] != 0 || v[1] != 0 || v[2] != 0))
            continue;
        if (!any_velocity) keyword("INITIAL_VELOCITY_NODE");
        any_velocity = true;
        line(card_line({int_field(m.node_ids[i]), real_field(v[0]), real_field(v[1]), real_field(v[2])}));
    }
    id_t spare_curve = 0;
    for (const Curve& c : m.curves) spare_curve = std::max(spare_curve, c.id);
    for (const CurveFunction& c : m.curve_functions) spare_curve = std::max(spare_curve, c.id);
    for (const BodyLoad& b : m.body_loads) {
        id_t lcid = 0;
        if (b.curve == k_no_index) {
            lcid = ++spare_curve;
            keyword("DEFINE_CURVE");
            line(card_line({int_field(lcid)}));
            line(card_line({real_field(0, 20), real_field(1, 20)}));
            line(card_line({real_field(1, 20), real_field(1, 20)}));
            report.omitted.push_back(fmt::format("a body load without a curve is written with the constant "
                                                 "curve {} (the Model read back has that extra curve)",
                                                 lcid));
        } else {
            lcid = curve_id(b.curve);
        }
        keyword(fmt::format("LOAD_BODY_{}", "XYZ"[b.axis]));
        line(card_line({int_field(lcid), real_field(b.scale)}));
    }
    if (!m.nodal_loads.empty()) {
        keyword("LOAD_NODE_POINT");
        for (const NodalLoad& l : m.nodal_loads) {
            if (l.curve == k_no_index) {
                report.omitted.push_back(fmt::format("nodal load on node {} without a curve", node_id(l.node)));
                continue;
            }
            line(card_line({int_field(node_id(l.node)), int_field(l.dof + 1), int_field(curve_id(l.curve)),
                            real_field(l.scale)}));
        }
    }
}

void Writer::outputs() {
    const OutputRequests& o = m.output;
    const std::pair<const char*, real_t> files[] = {
        {"DATABASE_GLSTAT", o.glstat_dt},   {"DATABASE_NODOUT", o.nodout_dt}, {"DATABASE_ELOUT", o.elout_dt},
        {"DATABASE_SPCFORC", o.spcforc_dt}, {"DATABASE_MATSUM", o.matsum_dt}, {"DATABASE_RCFORC", o.rcforc_dt},
        {"DATABASE_RWFORC", o.rwforc_dt}};
    for (const auto& [name, dt] : files)
        if (dt > 0) {
            keyword(name);
            line(card_line({real_field(dt)}));
        }
    if (o.d3plot_dt != 0 || o.d3plot_count != 0) {
        keyword("DATABASE_BINARY_D3PLOT");
        line(card_line({real_field(o.d3plot_dt), blank_field(), blank_field(), int_field(o.d3plot_count)}));
    }
    auto list = [&](const char* name, const std::vector<id_t>& ids) {
        if (ids.empty()) return;
        keyword(name);
        for (std::size_t i = 0; i < ids.size(); i += 8) {
            std::vector<OutField> f;
            for (std::size_t k = i; k < std::min(ids.size(), i + 8); ++k) f.push_back(int_field(ids[k]));
            line(card_line(f));
        }
    };
    std::vector<id_t> nodes;
    for (index_t n : o.history_nodes) nodes.push_back(node_id(n));
    list("DATABASE_HISTORY_NODE", nodes);
    list("DATABASE_HISTORY_BEAM", o.history_beams);
    list("DATABASE_HISTORY_SOLID", o.history_solids);
}

}  // namespace

std::string deck_text(const Model& model, WriteReport* report) {
    WriteReport local;
    Writer w{model, report != nullptr ? *report : local, {}};
    w.s.reserve(static_cast<std::size_t>(model.n_nodes()) * 90 + static_cast<std::size_t>(model.n_elements()) * 82);
    w.title_and_controls();
    w.outputs();
    w.nodes();
    std::vector<bool> part_written;
    w.parts_sections_materials(part_written);
    w.elements(part_written);
    w.read_only_elements(part_written);
    w.read_only_controls();
    w.curves();
    w.conditions();
    detail::write_mechanics(model, w.report, w.s);
    w.line("*END");
    return std::move(w.s);
}

WriteReport write_deck(const Model& model, const std::string& path) {
    WriteReport report;
    const std::string text = deck_text(model, &report);
    std::ofstream out(path, std::ios::binary);
    if (!out) throw std::runtime_error(fmt::format("cannot write deck '{}'", path));
    out << text;
    if (!out) throw std::runtime_error(fmt::format("error writing deck '{}'", path));
    return report;
}

}  // namespace myodyn::io
