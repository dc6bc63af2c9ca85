// io::write_deck, second half: rigid bodies, rigid walls and contact interfaces as the cards they
// were read from (*CONSTRAINED_RIGID_BODIES, *CONSTRAINED_NODAL_RIGID_BODY, *CONSTRAINED_EXTRA_NODES,
// *BOUNDARY_PRESCRIBED_MOTION_RIGID, *CONTROL_CONTACT, *RIGIDWALL_PLANAR(_FINITE)_ID,
// *CONTACT_..._ID with the sets they need). The bodies, walls and surfaces of the Model are built
// from these cards, so reading them back builds them again bit for bit. *MAT_RIGID and
// *PART_INERTIA belong to the parts and materials (write_deck.cpp).
#include "io/write_mechanics.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

namespace myodyn::io::detail {

namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }
using Vec3 = std::array<real_t, 3>;

struct MechanicsWriter {
    const Model& m;
    WriteReport& report;
    std::string& s;
    id_t node_sets = 0, part_sets = 0, segment_sets = 0;  // ids of the sets written so far

    void line(const std::string& l) {
        s += l;
        s += '\n';
    }
    void keyword(const std::string& k) { line("*" + k); }
    id_t node_id(index_t n) const { return m.node_ids[us(n)]; }
    id_t curve_id(index_t c) const { return m.curves[us(c)].id; }

    template <class T, class F>
    void id_lines(const std::vector<T>& items, F id_of) {
        for (std::size_t i = 0; i < items.size(); i += 8) {
            std::vector<OutField> f;
            for (std::size_t k = i; k < std::min(items.size(), i + 8); ++k) f.push_back(int_field(id_of(items[k])));
            line(card_line(f));
        }
    }
    id_t node_set(const std::vector<index_t>& nodes) {
        keyword("SET_NODE_LIST");
        line(card_line({int_field(++node_sets)}));
        id_lines(nodes, [&](index_t n) { return node_id(n); });
        return node_sets;
    }
    void rigid_bodies();
    void control_contact();
    void rigid_walls();
    std::pair<Vec3, Vec3> wall_points(const contact::RigidWall& w);
    void contacts();
    std::pair<id_t, int> surface(const contact::SurfaceSource& src, id_t iface);
};

void MechanicsWriter::rigid_bodies() {
    const rigid::RigidSystem& r = m.rigid;
    for (const rigid::NodalRigidBodyRecord& b : r.nodal_bodies) {
        const id_t nsid = node_set(b.nodes);
        keyword("CONSTRAINED_NODAL_RIGID_BODY");
        line(card_line({int_field(b.pid), int_field(0), int_field(nsid)}));
    }
    if (!r.extra_nodes.empty()) {
        // One card per node, in the order the nodes joined their bodies (the mass sums follow it).
        keyword("CONSTRAINED_EXTRA_NODES_NODE");
        for (const rigid::ExtraNodeRecord& e : r.extra_nodes)
            line(card_line({int_field(e.pid), int_field(node_id(e.node)), int_field(e.add_mass ? 1 : 0)}));
    }
    // Merges: every merged part into its body's lead part (the builder merges roots, so the chains
    // of the deck give the same bodies).
    bool any_merge = false;
    for (const rigid::RigidBody& b : r.bodies)
        for (id_t merged : b.merged_ids) {
            if (!any_merge) keyword("CONSTRAINED_RIGID_BODIES");
            any_merge = true;
            line(card_line({int_field(b.id), int_field(merged)}));
        }
    if (!r.motions.empty()) {
        keyword("BOUNDARY_PRESCRIBED_MOTION_RIGID");
        for (const rigid::RigidMotion& mo : r.motions) {
            const int dof = mo.dof < 3 ? mo.dof + 1 : mo.dof + 2;  // 1-3 translations, 5-7 rotations
            line(card_line({int_field(r.bodies[us(mo.body)].id), int_field(dof), int_field(mo.vad),
                            int_field(curve_id(mo.curve)), real_field(mo.scale), int_field(0), real_field(mo.death),
                            real_field(mo.birth)}));
        }
    }
}

void MechanicsWriter::control_contact() {
    const ControlContact& c = m.control_contact;
    for (const contact::ContactInterface& f : m.contact.interfaces)
        if (f.p.slsfac != c.slsfac || f.p.penopt != c.penopt)
            report.omitted.push_back(fmt::format("contact {}: SLSFAC {} / PENOPT {} differ from the model's "
                                                 "*CONTROL_CONTACT (written with the latter)",
                                                 f.id, f.p.slsfac, f.p.penopt));
    if (!c.given) return;
    keyword("CONTROL_CONTACT");
    line(card_line({real_field(c.slsfac), real_field(c.rwpnal), int_field(0), int_field(0), int_field(c.penopt)}));
}

// The head points to write: the wall's own (as read) when they give back its normal and edge
// axes exactly, else tail + normal and tail + l (a wall made in code); reported if neither does.
std::pair<Vec3, Vec3> MechanicsWriter::wall_points(const contact::RigidWall& w) {
    const auto same_frame = [&](const Vec3& head, const Vec3& l_head) {
        contact::RigidWall r = contact::make_planar_wall(w.id, w.tail, head, w.friction, 1.0);
        if (r.normal != w.normal) return false;
        if (!w.finite) return true;
        contact::make_finite(r, l_head, w.len_l, w.len_m);
        return r.l_axis == w.l_axis && r.m_axis == w.m_axis;
    };
    if (same_frame(w.head, w.l_head)) return {w.head, w.l_head};
    Vec3 head{}, l_head{};
    for (std::size_t j = 0; j < 3; ++j) {
        head[j] = w.tail[j] + w.normal[j];
        l_head[j] = w.tail[j] + w.l_axis[j];
    }
    if (!same_frame(head, l_head))
        report.omitted.push_back(fmt::format("rigid wall {}: its normal / edge axes exactly (the points written give "
                                             "them to round-off)",
                                             w.id));
    return {head, l_head};
}

void MechanicsWriter::rigid_walls() {
    const real_t rwpnal = m.control_contact.rwpnal;
    index_t rigid_nodes = 0;
    for (index_t b : m.rigid.body_of_node) rigid_nodes += b != k_no_index ? 1 : 0;
    for (const contact::RigidWall& w : m.rigid_walls) {
        const real_t expected_scale = rwpnal > 0 ? w.rwksf * rwpnal : w.rwksf;
        if (w.penalty_scale != expected_scale)
            report.omitted.push_back(fmt::format("rigid wall {}: penalty scale {} is not RWKSF x RWPNAL (written "
                                                 "as RWKSF {})",
                                                 w.id, w.penalty_scale, w.rwksf));
        // NSID 0 (all nodes) when the wall holds every node the reader would give it.
        const std::size_t all = us(m.n_nodes()) - (rwpnal > 0 ? 0 : us(rigid_nodes));
        id_t nsid = 0;
        if (w.nodes.size() + w.penalty_nodes.size() != all) {
            std::vector<index_t> nodes = w.nodes;
            nodes.insert(nodes.end(), w.penalty_nodes.begin(), w.penalty_nodes.end());
            std::sort(nodes.begin(), nodes.end());
            nsid = node_set(nodes);
        }
        const auto [head, l_head] = wall_points(w);
        keyword(w.finite ? "RIGIDWALL_PLANAR_FINITE_ID" : "RIGIDWALL_PLANAR_ID");
        line(card_line({int_field(w.id)}));
        line(card_line({int_field(nsid), int_field(0), int_field(0), real_field(0), real_field(w.birth),
                        real_field(w.death), real_field(w.rwksf)}));
        line(card_line({real_field(w.tail[0]), real_field(w.tail[1]), real_field(w.tail[2]), real_field(head[0]),
                        real_field(head[1]), real_field(head[2]), real_field(w.friction)}));
        if (w.finite)
            line(card_line({real_field(l_head[0]), real_field(l_head[1]), real_field(l_head[2]), real_field(w.len_l),
                            real_field(w.len_m)}));
    }
}

// SURFA/SURFB and its type for a surface, writing the set it needs.
std::pair<id_t, int> MechanicsWriter::surface(const contact::SurfaceSource& src, id_t iface) {
    switch (src.type) {
        case 0:
            keyword("SET_SEGMENT");
            line(card_line({int_field(++segment_sets)}));
            for (const contact::SegmentNodes& n : src.segments)
                line(card_line({int_field(node_id(n[0])), int_field(node_id(n[1])), int_field(node_id(n[2])),
                                int_field(node_id(n[3]))}));
            return {segment_sets, 0};
        case 2:
            keyword("SET_PART_LIST");
            line(card_line({int_field(++part_sets)}));
            id_lines(src.parts, [](id_t p) { return p; });
            return {part_sets, 2};
        case 3:
            if (src.parts.size() != 1) break;
            return {src.parts[0], 3};
        case 4: return {node_set(src.nodes), 4};
        case 5: return {0, 5};
        default: break;
    }
    report.omitted.push_back(fmt::format("contact {}: a surface of type {} without its definition", iface, src.type));
    return {0, 5};
}

void MechanicsWriter::contacts() {
    for (const contact::ContactInterface& f : m.contact.interfaces) {
        const auto [surfa, typea] = surface(f.source_a, f.id);
        std::pair<id_t, int> b{0, 0};
        if (f.type != contact::ContactType::single_surface) b = surface(f.source_b, f.id);
        const char* type = f.type == contact::ContactType::surface_to_surface ? "SURFACE_TO_SURFACE"
                           : f.type == contact::ContactType::nodes_to_surface ? "NODES_TO_SURFACE"
                                                                              : "SINGLE_SURFACE";
        keyword(fmt::format("CONTACT_{}{}_ID", f.automatic ? "AUTOMATIC_" : "", type));
        // CID (I10) HEADING (A70); a comma would turn the card into free format.
        std::string title = f.title;
        if (title.find(',') != std::string::npos) {
            report.omitted.push_back(fmt::format("contact {}: the commas of its heading '{}'", f.id, f.title));
            title.erase(std::remove(title.begin(), title.end(), ','), title.end());
        }
        const std::string cid = fmt::format("{}", f.id);
        line(cid.size() <= 10 ? fmt::format("{:>10}{}", cid, title) : fmt::format("{},{}", cid, title));
        const contact::ContactParameters& p = f.p;
        line(card_line({int_field(surfa), int_field(b.first), int_field(typea), int_field(b.second)}));
        line(card_line({real_field(p.friction.fs), real_field(p.friction.fd), real_field(p.friction.dc),
                        real_field(p.friction.vc), real_field(p.vdc), int_field(0), real_field(p.birth),
                        real_field(p.death)}));
        line(card_line({real_field(p.sfs), real_field(p.sfm), real_field(p.sst), real_field(p.mst), real_field(1),
                        real_field(1), real_field(p.friction.fsf)}));
        line(card_line({int_field(p.soft), real_field(p.sofscl)}));                       // card A
        line(card_line({real_field(p.penmax)}));                                          // card B
        if (p.search_margin != contact::ContactParameters{}.search_margin)
            report.omitted.push_back(fmt::format("contact {}: search margin {} (not a deck field)", f.id,
                                                 p.search_margin));
    }
}

}  // namespace

void write_mechanics(const Model& model, WriteReport& report, std::string& out) {
    MechanicsWriter w{model, report, out};
    w.rigid_bodies();
    w.control_contact();
    w.rigid_walls();
    w.contacts();
}

}  // namespace myodyn::io::detail
