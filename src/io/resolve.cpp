// Resolves the ids of the raw records into dense indices and builds the Model.
#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <type_traits>

#include <fmt/format.h>

#include "element/hex8.hpp"
#include "io/material_keywords.hpp"
#include "io/raw_deck.hpp"

namespace myodyn::io::detail {

namespace {

std::string where(const SourceLoc& l) { return fmt::format("{}:{}", l.file, l.line); }

const char* section_keyword(SectionKind k) {
    switch (k) {
        case SectionKind::solid: return "SECTION_SOLID";
        case SectionKind::beam: return "SECTION_BEAM";
        case SectionKind::shell: return "SECTION_SHELL";
        case SectionKind::discrete: return "SECTION_DISCRETE";
    }
    return "SECTION";
}

// Dense index by id; a repeated id is an error at the second definition. `keyword` is the
// keyword name for messages, or a function of the item giving it.
template <class T, class Keyword>
std::string keyword_name(const Keyword& keyword, const T& item) {
    if constexpr (std::is_invocable_v<Keyword, const T&>) return keyword(item);
    else return std::string(keyword);
}

template <class T, class IdOf, class Keyword>
std::map<id_t, index_t> index_by_id(const std::vector<T>& items, IdOf id_of, const Keyword& keyword,
                                    const char* field, const char* what) {
    std::map<id_t, index_t> out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const auto [id, loc] = id_of(items[i]);
        const auto [it, fresh] = out.emplace(id, static_cast<index_t>(i));
        if (!fresh) {
            const auto prev = id_of(items[static_cast<std::size_t>(it->second)]).second;
            throw InputError(loc, keyword_name(keyword, items[i]), field,
                             fmt::format("{} {} is defined twice (first at {})", what, id, where(prev)));
        }
    }
    return out;
}

struct Resolver {
    RawDeck& raw;
    Model& m;

    std::map<id_t, index_t> curve_index;

    index_t node(id_t id, const SourceLoc& loc, const std::string& kw, const char* field) const {
        const index_t n = m.find_node(id);
        if (n == k_no_index) throw InputError(loc, kw, field, fmt::format("node {} does not exist", id));
        return n;
    }
    index_t curve(id_t id, const SourceLoc& loc, const std::string& kw, const char* field) const {
        const auto it = curve_index.find(id);
        if (it != curve_index.end()) return it->second;
        for (const auto& cf : m.curve_functions)
            if (cf.id == id) {
                // Read and linked, but loads evaluate only tabulated curves so far.
                raw.report_unsupported(fmt::format("*{} with a *DEFINE_CURVE_FUNCTION curve", kw), loc);
                return k_no_index;
            }
        throw InputError(loc, kw, field, fmt::format("curve {} does not exist (no *DEFINE_CURVE with LCID {})", id, id));
    }
    std::vector<index_t> node_set(id_t id, const SourceLoc& loc, const std::string& kw, const char* field) const {
        const auto it = raw.node_sets.find(id);
        if (it == raw.node_sets.end())
            throw InputError(loc, kw, field, fmt::format("node set {} does not exist", id));
        std::vector<index_t> out;
        for (id_t n : it->second.members) out.push_back(node(n, it->second.loc, "SET_NODE_LIST", "NID"));
        return out;
    }
    std::vector<index_t> nodes_of(id_t target, bool is_set, const SourceLoc& loc, const std::string& kw,
                                  const char* field) const {
        if (is_set) return node_set(target, loc, kw, field);
        return {node(target, loc, kw, field)};
    }

    // 6 V = (x2-x1) . ((x3-x1) x (x4-x1)) must be positive (LS-DYNA's node order).
    void check_tet_orientation(const RawElement& e, const index_t* n) const {
        real_t d[3][3];
        for (int a = 0; a < 3; ++a)
            for (int j = 0; j < 3; ++j)
                d[a][j] = m.x0[3 * static_cast<std::size_t>(n[a + 1]) + j] - m.x0[3 * static_cast<std::size_t>(n[0]) + j];
        const real_t six_v = d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) -
                             d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
                             d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
        if (!(six_v > 0))
            throw InputError(raw.loc(e.ref), "ELEMENT_SOLID", "N1",
                             fmt::format("tetrahedron {} has {} volume {:.6g}: order N1 N2 N3 so that N4 lies "
                                         "on the side of face N1 N2 N3 given by the right-hand rule",
                                         e.id, six_v == 0 ? "zero" : "negative", six_v / 6));
    }
    void check_truss_length(const RawElement& e, const index_t* n) const {
        real_t len2 = 0;
        for (int j = 0; j < 3; ++j) {
            const real_t d = m.x0[3 * static_cast<std::size_t>(n[1]) + j] - m.x0[3 * static_cast<std::size_t>(n[0]) + j];
            len2 += d * d;
        }
        if (!(len2 > 0))
            throw InputError(raw.loc(e.ref), "ELEMENT_BEAM", "N2",
                             fmt::format("truss {} has zero length: nodes {} and {} are at the same place", e.id,
                                         e.nodes[0], e.nodes[1]));
    }
    // A *MAT_MUSCLE curve slot holding a *DEFINE_CURVE_FUNCTION id (the MAT_156 decks drive ALM
    // that way): ALM becomes MuscleMaterial::alm_function (evaluated once per cycle by the solver);
    // the other fields evaluate only tabulated curves, so that use is reported and the slot cleared.
    void report_curve_function_material_curves() {
        auto is_curve_function = [&](index_t id) {
            return std::any_of(m.curve_functions.begin(), m.curve_functions.end(),
                               [&](const CurveFunction& c) { return c.id == id; });
        };
        for (auto& mat : raw.materials) {
            auto* mm = std::get_if<MuscleMaterial>(&mat.law);
            if (mm == nullptr) continue;
            for (auto [slot, field] : {std::pair{&mm->alm_curve, "ALM"}, std::pair{&mm->sfr_curve, "SFR"},
                                       std::pair{&mm->svs_curve, "SVS"}, std::pair{&mm->svr_curve, "SVR"},
                                       std::pair{&mm->ssp_curve, "SSP"}})
                if (*slot != k_no_index && curve_index.count(*slot) == 0 && is_curve_function(*slot)) {
                    if (slot == &mm->alm_curve) {  // activation: evaluated once per cycle (solver/function_drives.hpp)
                        const auto wanted = *slot;  // (clang 14 cannot capture a structured binding)
                        const auto it = std::find_if(m.curve_functions.begin(), m.curve_functions.end(),
                                                     [wanted](const CurveFunction& c) { return c.id == wanted; });
                        mm->alm_function = static_cast<index_t>(it - m.curve_functions.begin());
                        *slot = k_no_index;
                        continue;
                    }
                    raw.report_unsupported(fmt::format("*{} {} from a *DEFINE_CURVE_FUNCTION", mat.keyword, field),
                                           mat.loc);
                    *slot = k_no_index;
                }
        }
    }
    // *PART HGID -> the part's hourglass type, coefficient and bulk-viscosity override.
    void resolve_part_hourglass(const RawPart& p, Part& part) const {
        const HourglassCard* card = nullptr;
        if (p.hgid != 0) {
            for (const auto& h : raw.hourglasses)
                if (h.hgid == p.hgid) card = &h;
            if (card == nullptr && raw.has_missing_includes) {
                // A deck read on past missing includes (check of a fragment): the card may be in one.
                raw.warnings.push_back(fmt::format("{}:{}: part {} refers to *HOURGLASS {}, which was not read (missing "
                                                   "include?): the *CONTROL_HOURGLASS settings are used",
                                                   p.loc.file, p.loc.line, p.id, p.hgid));
            } else if (card == nullptr) {
                throw InputError(p.loc, "PART", "HGID",
                                 fmt::format("part {} refers to *HOURGLASS {}, which does not exist", p.id, p.hgid));
            }
        }
        const ResolvedHourglass r = resolve_hourglass(card, raw.control_hourglass);
        part.hourglass_ihq = r.ihq;
        part.hourglass_qm = r.qm;
        if (r.q1) part.bulk_q1 = *r.q1;
        if (r.q2) part.bulk_q2 = *r.q2;
    }
    // An 8-node solid (hexahedron or degenerate: wedge N1 N2 N3 N4 N5 N5 N6 N6): positive exact
    // volume and positive Jacobian at the 8 Gauss points (the corner Jacobians of a wedge vanish).
    void check_hex_shape(const RawElement& e, const Part& part, const index_t* n) const {
        real_t X[8][3];
        for (int a = 0; a < 8; ++a)
            for (int j = 0; j < 3; ++j) X[a][j] = m.x0[3 * static_cast<std::size_t>(n[a]) + j];
        real_t volume = 0, det_min = 0;
        element::hex8_shape(X, volume, det_min);
        if (!(volume > 0) || !(det_min > 0))
            throw InputError(raw.loc(e.ref), "ELEMENT_SOLID", "N1",
                             fmt::format("hexahedron {} of part {} is inverted or too distorted (volume {:.6g}, "
                                         "smallest Gauss-point Jacobian {:.6g}): N1 N2 N3 N4 must run "
                                         "counter-clockwise seen from N5 N6 N7 N8 (wedges: N1 N2 N3 N4 N5 N5 N6 N6)",
                                         e.id, part.id, volume, det_min));
    }
    // Element shape / section / material combinations that myodyn cannot run, reported by name.
    void report_unsupported_solids();
    void check_unique_element_ids() const;
    void nodes_();
    void curves_();
    void parts_();
    void elements_();
    void conditions_();
    void outputs_();
};

void Resolver::nodes_() {
    // Stable, so that of two nodes with one id the later in the deck is the one reported.
    // (Decks usually list nodes in id order: then there is nothing to sort.)
    const auto by_id = [](const RawNode& a, const RawNode& b) { return a.id < b.id; };
    if (!std::is_sorted(raw.nodes.begin(), raw.nodes.end(), by_id))
        std::stable_sort(raw.nodes.begin(), raw.nodes.end(), by_id);
    for (std::size_t i = 1; i < raw.nodes.size(); ++i)
        if (raw.nodes[i].id == raw.nodes[i - 1].id)
            throw InputError(raw.loc(raw.nodes[i].ref), "NODE", "NID",
                             fmt::format("node {} is defined twice (first at {})", raw.nodes[i].id,
                                         where(raw.loc(raw.nodes[i - 1].ref))));
    const std::size_t n = raw.nodes.size();
    m.node_ids.resize(n);
    m.x0.resize(3 * n);
    m.v0.assign(3 * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        m.node_ids[i] = raw.nodes[i].id;
        for (int k = 0; k < 3; ++k) m.x0[3 * i + k] = raw.nodes[i].x[k];
        if (raw.nodes[i].tc != 0) {
            NodalConstraint c{static_cast<index_t>(i), {}};
            const int tc = raw.nodes[i].tc;
            c.fixed = {tc == 1 || tc == 4 || tc == 6 || tc == 7, tc == 2 || tc == 4 || tc == 5 || tc == 7,
                       tc == 3 || tc == 5 || tc == 6 || tc == 7};
            m.constraints.push_back(c);
        }
    }
}

void Resolver::curves_() {
    curve_index = index_by_id(raw.curves, [](const auto& c) { return std::pair{c.first.id, c.second}; },
                              "DEFINE_CURVE", "LCID", "curve");
    for (auto& c : raw.curves) m.curves.push_back(std::move(c.first));
    m.functions = std::move(raw.functions);
    m.tabulated_functions = std::move(raw.tabulated_functions);
    m.curve_functions = std::move(raw.curve_functions);
    link_functions(m);
    report_curve_function_material_curves();
    resolve_material_curves(raw.materials, curve_index);
    resolve_curve_materials(raw, m.curves, curve_index);
}

void Resolver::parts_() {
    m.materials = raw.materials;
    m.sections = raw.sections;
    m.unread_materials = raw.unread_materials;
    m.unread_sections = raw.unread_sections;
    const auto mat_index = index_by_id(
        m.materials, [](const Material& x) { return std::pair{x.id, x.loc}; },
        [](const Material& x) { return x.keyword; }, "MID", "material");
    const auto sec_index = index_by_id(
        m.sections, [](const Section& x) { return std::pair{x.id, x.loc}; },
        [](const Section& x) { return std::string(section_keyword(x.kind)); },
        "SECID", "section");
    index_by_id(raw.parts, [](const RawPart& p) { return std::pair{p.id, p.loc}; }, "PART", "PID", "part");
    for (const auto& p : raw.parts) {
        Part part{p.id, p.title, k_no_index, k_no_index, p.loc};
        part.averaged = p.averaged;
        part.has_contact_card = p.has_contact_card;
        part.contact = p.contact;
        part.section_id = p.section;
        part.material_id = p.material;
        if (const auto it = sec_index.find(p.section); it != sec_index.end()) {
            part.section = it->second;
        } else if (raw.unsupported_sections.count(p.section) == 0) {
            throw InputError(p.loc, "PART", "SECID",
                             fmt::format("part {} refers to section {}, which does not exist", p.id, p.section));
        }
        if (const auto it = mat_index.find(p.material); it != mat_index.end()) {
            part.material = it->second;
        } else if (raw.unsupported_materials.count(p.material) == 0) {
            throw InputError(p.loc, "PART", "MID",
                             fmt::format("part {} refers to material {}, which does not exist", p.id, p.material));
        }
        resolve_part_hourglass(p, part);
        m.parts.push_back(part);
    }
}

const char* const k_node_fields[] = {"N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8", "N9", "N10"};

// Distinct nonzero nodes of a solid's node slots, in order (trailing repeats and zeros dropped).
struct NodeIds {
    std::array<id_t, 10> id{};
    std::array<int, 10> slot{};  // the first slot (N1 = 0) holding id[i]
    std::size_t n = 0;
};
NodeIds distinct_solid_nodes(const RawElement& e) {
    NodeIds out;
    for (int k = 0; k < e.n_nodes; ++k) {
        const id_t n = e.nodes[static_cast<std::size_t>(k)];
        if (n == 0) continue;
        const auto end = out.id.begin() + static_cast<std::ptrdiff_t>(out.n);
        if (std::find(out.id.begin(), end, n) == end) {
            out.slot[out.n] = k;
            out.id[out.n++] = n;
        }
    }
    return out;
}

// A repeated element id is an error at its earliest second definition in the deck.
void Resolver::check_unique_element_ids() const {
    std::vector<std::pair<id_t, std::size_t>> ids(raw.elements.size());  // (id, deck order)
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = {raw.elements[i].id, i};
    std::sort(ids.begin(), ids.end());
    std::size_t second = ids.size(), first = 0;
    for (std::size_t k = 1; k < ids.size(); ++k)
        if (ids[k].first == ids[k - 1].first && (k < 2 || ids[k - 2].first != ids[k].first) && ids[k].second < second) {
            second = ids[k].second;
            first = ids[k - 1].second;
        }
    if (second == ids.size()) return;
    const RawElement& e = raw.elements[second];
    throw InputError(raw.loc(e.ref), e.is_beam ? "ELEMENT_BEAM" : "ELEMENT_SOLID", "EID",
                     fmt::format("element {} is defined twice (first at {})", e.id,
                                 where(raw.loc(raw.elements[first].ref))));
}

void Resolver::elements_() {
    check_unique_element_ids();
    std::map<id_t, index_t> part_index;
    for (std::size_t i = 0; i < m.parts.size(); ++i) part_index[m.parts[i].id] = static_cast<index_t>(i);
    std::map<std::pair<index_t, ElementType>, index_t> block_of_part;  // one block per part and element type
    auto last_part = part_index.end();  // elements of one part usually come together
    for (const auto& e : raw.elements) {
        const char* kw = e.is_beam ? "ELEMENT_BEAM" : "ELEMENT_SOLID";
        if (last_part == part_index.end() || last_part->first != e.part) last_part = part_index.find(e.part);
        const auto pit = last_part;
        if (pit == part_index.end())
            throw InputError(raw.loc(e.ref), kw, "PID",
                             fmt::format("element {} refers to part {}, which does not exist", e.id, e.part));
        const Part& part = m.parts[static_cast<std::size_t>(pit->second)];
        std::array<index_t, 8> nodes{};
        int nn = 0;
        ElementType type{};
        if (e.is_beam) {
            type = ElementType::truss;
            for (std::size_t k = 0; k < 2; ++k) nodes[k] = node(e.nodes[k], raw.loc(e.ref), kw, k == 0 ? "N1" : "N2");
            nn = 2;
            if (nodes[0] == nodes[1])
                throw InputError(raw.loc(e.ref), kw, "N2", fmt::format("truss {} has both ends on node {}", e.id, e.nodes[0]));
            check_truss_length(e, nodes.data());
        } else {
            // A missing node is an error whatever the element shape turns out to be.
            std::array<index_t, 10> slot_node{};
            for (std::size_t k = 0; k < static_cast<std::size_t>(e.n_nodes); ++k) {
                if (e.nodes[k] == 0) continue;
                slot_node[k] = m.find_node(e.nodes[k]);
                if (slot_node[k] == k_no_index) node(e.nodes[k], raw.loc(e.ref), kw, k_node_fields[k]);
            }
            const NodeIds distinct = distinct_solid_nodes(e);
            // 8 node slots N1..N8 given and no N9/N10: a hexahedron, or a degenerate one (5-7
            // distinct nodes: pyramid, wedge N1 N2 N3 N4 N5 N5 N6 N6), run by the hex formulations.
            const auto slots = e.nodes.begin();
            const bool hex_slots = e.n_nodes >= 8 && std::all_of(slots, slots + 8, [](id_t n) { return n != 0; }) &&
                                   std::all_of(slots + 8, slots + e.n_nodes, [](id_t n) { return n == 0; });
            if (distinct.n == 4) {
                type = ElementType::tet4;
                for (std::size_t k = 0; k < 4; ++k) nodes[k] = slot_node[static_cast<std::size_t>(distinct.slot[k])];
                nn = 4;
                check_tet_orientation(e, nodes.data());
            } else if (distinct.n >= 5 && hex_slots) {
                type = ElementType::hex8;
                for (std::size_t k = 0; k < 8; ++k) nodes[k] = slot_node[k];
                nn = 8;
                check_hex_shape(e, part, nodes.data());
            } else {
                raw.report_unsupported(fmt::format("*ELEMENT_SOLID with {} distinct nodes (4-node tetrahedra and "
                                                   "8-node hexahedra only)",
                                                   distinct.n),
                                       raw.loc(e.ref));
                continue;
            }
        }
        if (part.section != k_no_index) {
            const Section& s = m.sections[static_cast<std::size_t>(part.section)];
            const SectionKind want = type == ElementType::truss ? SectionKind::beam : SectionKind::solid;
            if (s.kind != want)
                throw InputError(raw.loc(e.ref), kw, "PID",
                                 fmt::format("element {} is a {} but part {} has a *{} ({})", e.id,
                                             to_string(type), part.id, section_keyword(s.kind), where(s.loc)));
        }
        auto [bit, fresh] = block_of_part.emplace(std::pair{pit->second, type}, static_cast<index_t>(m.blocks.size()));
        if (fresh) {
            ElementBlock b;
            b.type = type;
            b.part = pit->second;
            b.nodes_per_element = nodes_per_element(type);
            m.blocks.push_back(b);
        }
        ElementBlock& b = m.blocks[static_cast<std::size_t>(bit->second)];
        if (b.type != type)
            throw InputError(raw.loc(e.ref), kw, "PID",
                             fmt::format("part {} mixes {} and {} elements", part.id, to_string(b.type), to_string(type)));
        b.element_ids.push_back(e.id);
        b.nodes.insert(b.nodes.end(), nodes.begin(), nodes.begin() + nn);
        ++b.n_elements;
    }
    // Parts with an unsupported material or section were reported with their keyword.
    report_unsupported_solids();
    build_node_gather(m);
}

void Resolver::report_unsupported_solids() {
    for (const ElementBlock& b : m.blocks) {
        if (b.type == ElementType::truss) continue;
        const Part& part = m.parts[static_cast<std::size_t>(b.part)];
        if (part.material != k_no_index) {
            const Material& mat = m.materials[static_cast<std::size_t>(part.material)];
            if (std::holds_alternative<MuscleMaterial>(mat.law))
                throw InputError(part.loc, "PART", "MID",
                                 fmt::format("part {} has {} elements (element {}) but material {} (*{}) is for "
                                             "truss elements (*SECTION_BEAM ELFORM 3) only",
                                             part.id, to_string(b.type), b.element_ids.front(), mat.id, mat.keyword));
        }
        if (part.section == k_no_index) continue;
        const Section& sec = m.sections[static_cast<std::size_t>(part.section)];
        const bool tet_form = sec.elform == 10 || sec.elform == 13;
        if (b.type == ElementType::hex8 && tet_form)
            raw.report_unsupported(fmt::format("*SECTION_SOLID ELFORM {} with hexahedra or pentahedra (10 and 13 "
                                               "are tetrahedron formulations)",
                                               sec.elform),
                                   sec.loc);
        if (b.type == ElementType::hex8 && sec.elform == 1 && part.hourglass_ihq > 5)
            raw.report_unsupported(fmt::format("*HOURGLASS IHQ {} (on hexahedra with ELFORM 1)", part.hourglass_ihq),
                                   part.loc);
        if (b.type == ElementType::tet4 && sec.elform == 13 && part.material != k_no_index &&
            std::holds_alternative<ElasticMaterial>(m.materials[static_cast<std::size_t>(part.material)].law))
            raw.report_unsupported("*SECTION_SOLID ELFORM 13 with *MAT_ELASTIC (hyperelastic laws only)", sec.loc);
    }
}

void Resolver::conditions_() {
    for (const auto& s : raw.spcs) {
        for (index_t n : nodes_of(s.target, s.is_set, s.loc, s.keyword, s.is_set ? "NSID" : "NID"))
            m.constraints.push_back(NodalConstraint{n, s.fixed});
    }
    // Merge constraints per node so each node appears once.
    std::sort(m.constraints.begin(), m.constraints.end(),
              [](const NodalConstraint& a, const NodalConstraint& b) { return a.node < b.node; });
    std::vector<NodalConstraint> merged;
    for (const auto& c : m.constraints) {
        if (!merged.empty() && merged.back().node == c.node) {
            for (int k = 0; k < 3; ++k) merged.back().fixed[k] = merged.back().fixed[k] || c.fixed[k];
        } else {
            merged.push_back(c);
        }
    }
    m.constraints = std::move(merged);

    for (const auto& v : raw.velocities) {
        std::vector<index_t> targets;
        if (v.is_set && v.target == 0) {
            targets.resize(static_cast<std::size_t>(m.n_nodes()));
            std::iota(targets.begin(), targets.end(), 0);
        } else {
            targets = nodes_of(v.target, v.is_set, v.loc, v.keyword, v.is_set ? "NSID" : "NID");
        }
        for (index_t n : targets)
            for (int k = 0; k < 3; ++k) m.v0[3 * static_cast<std::size_t>(n) + k] = v.v[k];
    }
    for (const auto& b : raw.body_loads)
        m.body_loads.push_back(BodyLoad{b.axis, curve(b.curve, b.loc, b.keyword, "LCID"), b.scale});
    for (const auto& l : raw.nodal_loads) {
        const index_t lc = curve(l.curve, l.loc, l.keyword, "LCID");
        for (index_t n : nodes_of(l.target, l.is_set, l.loc, l.keyword, l.is_set ? "NSID" : "NID"))
            m.nodal_loads.push_back(NodalLoad{n, l.dof, lc, l.scale});
    }
    if (m.control.dt_max_curve != k_no_index)
        m.control.dt_max_curve = curve(m.control.dt_max_curve, raw.lctm_loc, "CONTROL_TIMESTEP", "LCTM");
}

void Resolver::outputs_() {
    for (const auto& h : raw.history_nodes)
        for (id_t id : h.ids)
            for (index_t n : nodes_of(id, h.is_set, h.loc, h.keyword, h.is_set ? "NSID" : "ID"))
                m.output.history_nodes.push_back(n);
    auto check_elements = [&](const std::vector<RawHistory>& hs, std::vector<id_t>& into, ElementType type) {
        for (const auto& h : hs) {
            if (h.is_set) {
                raw.report_unsupported("*" + h.keyword + " (element sets)", h.loc);
                continue;
            }
            for (id_t id : h.ids) {
                const auto [b, e] = m.find_element(id);
                if (b == k_no_index || m.blocks[static_cast<std::size_t>(b)].type != type)
                    throw InputError(h.loc, h.keyword, "ID",
                                     fmt::format("{} element {} does not exist", to_string(type), id));
                into.push_back(id);
            }
        }
    };
    check_elements(raw.history_beams, m.output.history_beams, ElementType::truss);
    // Solids: tetrahedra and hexahedra.
    auto check_solid_elements = [&](const std::vector<RawHistory>& hs, std::vector<id_t>& into) {
        for (const auto& h : hs) {
            if (h.is_set) {
                raw.report_unsupported("*" + h.keyword + " (element sets)", h.loc);
                continue;
            }
            for (id_t id : h.ids) {
                const auto [b, e] = m.find_element(id);
                if (b == k_no_index || m.blocks[static_cast<std::size_t>(b)].type == ElementType::truss)
                    throw InputError(h.loc, h.keyword, "ID", fmt::format("solid element {} does not exist", id));
                into.push_back(id);
            }
        }
    };
    check_solid_elements(raw.history_solids, m.output.history_solids);
}

}  // namespace

CompileResult resolve(RawDeck raw, const std::string& deck_path) {
    CompileResult out;
    Model& m = out.model;
    m.title = raw.title;
    m.deck_path = deck_path;
    m.control = raw.control;
    m.output = raw.output;
    Resolver r{raw, m, {}};
    r.nodes_();
    r.curves_();
    r.parts_();
    r.elements_();
    resolve_read_only(raw, m, r.curve_index);  // io/read_only_keywords.cpp
    r.conditions_();
    resolve_prescribed_motion(raw, m);  // io/boundary_keywords.cpp
    r.outputs_();
    resolve_mechanics(raw, m);
    out.unsupported = raw.unsupported;
    out.warnings = raw.warnings;
    out.keywords = std::move(raw.keyword_uses);
    if (m.control.end_time <= 0 && m.control.end_cycle <= 0)
        out.warnings.push_back("no *CONTROL_TERMINATION: the run needs --end-time");
    return out;
}

}  // namespace myodyn::io::detail

namespace myodyn::io {

const char* to_string(KeywordSupport s) {
    switch (s) {
        case KeywordSupport::simulated: return "simulated";
        case KeywordSupport::read_not_simulated: return "read, not yet simulated";
        case KeywordSupport::unknown: return "unknown";
    }
    return "?";
}

CompileResult compile_deck(const Deck& deck) {
    return detail::resolve(detail::read_keywords(deck), deck.files.empty() ? "" : deck.files.front());
}

CompileResult load_deck(const std::string& path) { return compile_deck(read_deck(path)); }

}  // namespace myodyn::io
