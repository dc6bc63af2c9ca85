// Rigid bodies, rigid walls and contact interfaces: from the cards of io/contact_keywords.hpp to
// rigid::RigidSystem, contact::RigidWall and contact::ContactSystem in the Model (docs/contact.md).
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "contact/surface.hpp"
#include "io/raw_deck.hpp"
#include "rigid/rigid_body.hpp"

namespace myodyn::io::detail {

namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

// Bulk modulus of a material for the contact stiffness k0 = K A^2 / V (0: no solid stiffness).
real_t bulk_modulus_of(const MaterialLaw& law) {
    return std::visit(Overloaded{[](const ElasticMaterial& e) { return contact::bulk_modulus(e.young, e.poisson); },
                                 [](const RigidMaterial& r) { return contact::bulk_modulus(r.young, r.poisson); },
                                 [](const MuscleMaterial&) { return real_t{0}; },
                                 [](const auto& h) { return static_cast<real_t>(h.bulk); }},
                      law);
}

real_t density_of(const MaterialLaw& law) {
    return std::visit(Overloaded{[](const MuscleMaterial& x) { return x.params.ro / x.params.initial_stretch(); },
                                 [](const auto& x) { return static_cast<real_t>(x.density); }},
                      law);
}

// A contact surface on parts none of whose elements myodyn reads (shells, ...): the contact is
// reported as unsupported instead.
struct UnreadSurface {};

struct Mechanics {
    RawDeck& raw;
    Model& m;
    std::map<id_t, index_t> part_index;

    index_t node(id_t id, const SourceLoc& loc, const std::string& kw, const char* field) const {
        const index_t n = m.find_node(id);
        if (n == k_no_index) throw InputError(loc, kw, field, fmt::format("node {} does not exist", id));
        return n;
    }
    std::vector<index_t> node_set(id_t id, const SourceLoc& loc, const std::string& kw, const char* field) const {
        const auto it = raw.node_sets.find(id);
        if (it == raw.node_sets.end()) throw InputError(loc, kw, field, fmt::format("node set {} does not exist", id));
        std::vector<index_t> out;
        for (id_t n : it->second.members) out.push_back(node(n, it->second.loc, "SET_NODE_LIST", "NID"));
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }
    index_t part(id_t id, const SourceLoc& loc, const std::string& kw, const char* field) const {
        const auto it = part_index.find(id);
        if (it == part_index.end()) throw InputError(loc, kw, field, fmt::format("part {} does not exist", id));
        return it->second;
    }
    std::vector<index_t> part_set(id_t id, const SourceLoc& loc, const std::string& kw, const char* field) const {
        const auto it = raw.part_sets.find(id);
        if (it == raw.part_sets.end()) throw InputError(loc, kw, field, fmt::format("part set {} does not exist", id));
        std::vector<index_t> out;
        for (id_t p : it->second.members) out.push_back(part(p, it->second.loc, "SET_PART_LIST", "PID"));
        return out;
    }
    index_t curve(id_t id, const SourceLoc& loc, const std::string& kw, const char* field) const {
        for (std::size_t c = 0; c < m.curves.size(); ++c)
            if (m.curves[c].id == id) return static_cast<index_t>(c);
        throw InputError(loc, kw, field, fmt::format("curve {} does not exist (no *DEFINE_CURVE with LCID {})", id, id));
    }
    const MaterialLaw* law_of_part(index_t p) const {
        const index_t mat = m.parts[us(p)].material;
        return mat == k_no_index ? nullptr : &m.materials[us(mat)].law;
    }
    bool rigid_part(index_t p) const {
        const MaterialLaw* law = law_of_part(p);
        return law != nullptr && std::holds_alternative<RigidMaterial>(*law);
    }
    // Nodes of the elements of the given parts, ascending.
    std::vector<index_t> nodes_of_parts(const std::vector<index_t>& parts) const {
        std::vector<index_t> out;
        for (const ElementBlock& b : m.blocks)
            if (std::find(parts.begin(), parts.end(), b.part) != parts.end()) out.insert(out.end(), b.nodes.begin(), b.nodes.end());
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }
    std::vector<index_t> all_nodes() const {
        std::vector<index_t> out(us(m.n_nodes()));
        std::iota(out.begin(), out.end(), 0);
        return out;
    }

    std::vector<real_t> lumped_masses() const;
    void velocity_generation();
    void rigid_bodies();
    void rigid_walls();
    void contacts();
    contact::Surface surface(id_t id, int type, bool slave_side, const ContactCard& c, const std::string& kw,
                             const char* field) const;
    contact::SurfaceSource surface_source(id_t id, int type, const ContactCard& c, const std::string& kw,
                                          const char* field) const;
};

// Lumped nodal masses of the deformable and rigid elements (tets: V/4 a corner; 8-node solids:
// V/8; trusses: half each end): the weights of extra nodes and nodal rigid bodies.
std::vector<real_t> Mechanics::lumped_masses() const {
    std::vector<real_t> mass(us(m.n_nodes()), 0);
    const auto p = [&](index_t n, int j) { return m.x0[3 * us(n) + us(j)]; };
    for (const ElementBlock& b : m.blocks) {
        const Part& part = m.parts[us(b.part)];
        const MaterialLaw* law = law_of_part(b.part);
        if (law == nullptr) continue;
        const real_t rho = density_of(*law);
        const int npe = b.nodes_per_element;
        for (index_t e = 0; e < b.n_elements; ++e) {
            const index_t* n = &b.nodes[us(e) * us(npe)];
            real_t mass_e = 0;
            if (npe == 2) {
                real_t l2 = 0;
                for (int j = 0; j < 3; ++j) l2 += (p(n[1], j) - p(n[0], j)) * (p(n[1], j) - p(n[0], j));
                const real_t area = part.section == k_no_index ? 0 : m.sections[us(part.section)].area;
                mass_e = rho * area * std::sqrt(l2);
            } else {
                // Volume of a tet, or of a hex split into 6 tets about the diagonal 0-6.
                static const int tets_hex[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                                   {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
                static const int tets_tet[1][4] = {{0, 1, 2, 3}};
                const int (*tets)[4] = npe == 8 ? tets_hex : tets_tet;
                const int nt = npe == 8 ? 6 : 1;
                real_t vol = 0;
                for (int t = 0; t < nt; ++t) {
                    Eigen::Matrix3d d;
                    for (int a = 0; a < 3; ++a)
                        for (int j = 0; j < 3; ++j) d(j, a) = p(n[tets[t][a + 1]], j) - p(n[tets[t][0]], j);
                    vol += d.determinant() / 6.0;
                }
                mass_e = rho * std::fabs(vol);
            }
            for (int k = 0; k < npe; ++k) mass[us(n[k])] += mass_e / npe;
        }
    }
    return mass;
}

// *INITIAL_VELOCITY_GENERATION: v = (VX, VY, VZ) + OMEGA n x (x - xc) on the selected nodes
// (after *INITIAL_VELOCITY, which it overrides). Rigid bodies then take the rigid motion of their
// members' velocities, which is exactly this one.
void Mechanics::velocity_generation() {
    for (const VelocityGenerationCard& g : raw.mech.velocity_generation) {
        const std::string kw = "INITIAL_VELOCITY_GENERATION";
        std::vector<index_t> nodes;
        if (g.id == 0) nodes = all_nodes();
        else if (g.styp == 1) nodes = nodes_of_parts(part_set(g.id, g.loc, kw, "ID"));
        else if (g.styp == 2) nodes = nodes_of_parts({part(g.id, g.loc, kw, "ID")});
        else nodes = node_set(g.id, g.loc, kw, "ID");
        for (index_t n : nodes) {
            const real_t r[3] = {m.x0[3 * us(n)] - g.centre[0], m.x0[3 * us(n) + 1] - g.centre[1],
                                 m.x0[3 * us(n) + 2] - g.centre[2]};
            const real_t w[3] = {g.omega * g.axis[0], g.omega * g.axis[1], g.omega * g.axis[2]};
            m.v0[3 * us(n)] = g.v[0] + w[1] * r[2] - w[2] * r[1];
            m.v0[3 * us(n) + 1] = g.v[1] + w[2] * r[0] - w[0] * r[2];
            m.v0[3 * us(n) + 2] = g.v[2] + w[0] * r[1] - w[1] * r[0];
        }
    }
}

// *PART_INERTIA inertia tensor in global axes (IRCS = 1: given in the principal frame XL, XLIP).
rigid::Sym3 inertia_tensor(const PartInertiaCard& p) {
    Eigen::Matrix3d t;
    t << p.inertia[0], p.inertia[1], p.inertia[2], p.inertia[1], p.inertia[3], p.inertia[4], p.inertia[2],
        p.inertia[4], p.inertia[5];
    if (p.ircs == 1) {
        const Eigen::Vector3d e1 = Eigen::Vector3d(p.local_x[0], p.local_x[1], p.local_x[2]).normalized();
        Eigen::Vector3d e2(p.local_xy[0], p.local_xy[1], p.local_xy[2]);
        e2 = (e2 - e2.dot(e1) * e1).normalized();
        Eigen::Matrix3d q;
        q.col(0) = e1;
        q.col(1) = e2;
        q.col(2) = e1.cross(e2);
        t = q * t * q.transpose();
    }
    return {t(0, 0), t(1, 1), t(2, 2), t(0, 1), t(1, 2), t(2, 0)};
}

void Mechanics::rigid_bodies() {
    const auto& mech = raw.mech;
    rigid::RigidSystemBuilder builder(m.x0);
    // A rigid part whose elements myodyn does not read (shells, ...) has no mass: it is left out,
    // with every card that refers to it reported as unsupported (the run refuses the deck).
    std::vector<bool> has_elements(m.parts.size(), false);
    for (const ElementBlock& b : m.blocks) has_elements[us(b.part)] = true;
    std::vector<id_t> skipped;
    for (std::size_t p = 0; p < m.parts.size(); ++p) {
        if (!rigid_part(static_cast<index_t>(p))) continue;
        const Part& part = m.parts[p];
        const bool inertia = std::any_of(mech.inertias.begin(), mech.inertias.end(),
                                         [&](const PartInertiaCard& c) { return c.pid == part.id; });
        if (!has_elements[p] && !inertia) {
            skipped.push_back(part.id);
            continue;
        }
        const index_t body = builder.add_body(part.id, part.loc);
        const auto& r = std::get<RigidMaterial>(m.materials[us(part.material)].law);
        if (r.cmo == 1) builder.set_constraints(body, rigid::constraint_axes(r.con1), rigid::constraint_axes(r.con2));
    }
    for (const ElementBlock& b : m.blocks) {
        if (!rigid_part(b.part)) continue;
        const Part& part = m.parts[us(b.part)];
        const index_t body = builder.find_body(part.id);
        const real_t rho = std::get<RigidMaterial>(m.materials[us(part.material)].law).density;
        for (index_t e = 0; e < b.n_elements; ++e) {
            const index_t* n = &b.nodes[us(e) * us(b.nodes_per_element)];
            if (b.nodes_per_element == 4) builder.add_tet4(body, n, rho);
            else if (b.nodes_per_element == 8) builder.add_hex8(body, n, rho);
            else if (b.nodes_per_element == 2) builder.add_truss(body, n, rho, m.sections[us(part.section)].area);
        }
    }
    const auto is_skipped = [&](id_t pid, const std::string& kw, const SourceLoc& loc) {
        if (std::find(skipped.begin(), skipped.end(), pid) == skipped.end()) return false;
        raw.report_unsupported(fmt::format("*{} on a rigid part without supported elements", kw), loc);
        return true;
    };
    const bool need_masses = !mech.extra_nodes.empty() || !mech.nodal_rigid_bodies.empty();
    const std::vector<real_t> nodal_mass = need_masses ? lumped_masses() : std::vector<real_t>{};
    std::vector<bool> has_inertia;
    for (const PartInertiaCard& p : mech.inertias) {
        const index_t body = builder.find_body(p.pid);
        if (body == k_no_index)
            throw InputError(p.loc, "PART_INERTIA", "MID",
                             fmt::format("part {} has *PART_INERTIA but its material is not *MAT_RIGID (inertia "
                                         "of deformable parts is not supported)",
                                         p.pid));
        rigid::InertiaOverride o;
        o.mass = p.mass;
        if (p.node != 0) {
            const index_t n = node(p.node, p.loc, "PART_INERTIA", "NODEID");
            o.com = {m.x0[3 * us(n)], m.x0[3 * us(n) + 1], m.x0[3 * us(n) + 2]};
        } else {
            o.com = p.com;
        }
        o.inertia = inertia_tensor(p);
        o.has_velocity = std::any_of(p.v.begin(), p.v.end(), [](real_t x) { return x != 0; }) ||
                         std::any_of(p.w.begin(), p.w.end(), [](real_t x) { return x != 0; });
        o.v = p.v;
        o.w = p.w;
        builder.set_inertia(body, o);
        Part& part = m.parts[us(this->part(p.pid, p.loc, "PART_INERTIA", "PID"))];
        part.has_inertia = true;
        part.inertia = o;
        if (has_inertia.size() <= us(body)) has_inertia.resize(us(body) + 1, false);
        has_inertia[us(body)] = true;
    }
    std::vector<rigid::ExtraNodeRecord> extra_records;
    std::vector<rigid::NodalRigidBodyRecord> nodal_records;
    for (const NodalRigidBodyCard& c : mech.nodal_rigid_bodies) {
        if (builder.find_body(c.pid) != k_no_index)
            throw InputError(c.loc, "CONSTRAINED_NODAL_RIGID_BODY", "PID",
                             fmt::format("PID {} is already a rigid body (a *MAT_RIGID part or another nodal rigid body)", c.pid));
        const index_t body = builder.add_body(c.pid, c.loc);
        nodal_records.push_back({c.pid, node_set(c.nsid, c.loc, "CONSTRAINED_NODAL_RIGID_BODY", "NSID")});
        for (index_t n : nodal_records.back().nodes) builder.add_extra_node(body, n, nodal_mass[us(n)]);
    }
    for (const ExtraNodesCard& c : mech.extra_nodes) {
        const char* kw = c.is_set ? "CONSTRAINED_EXTRA_NODES_SET" : "CONSTRAINED_EXTRA_NODES_NODE";
        if (is_skipped(c.pid, kw, c.loc)) continue;
        const index_t body = builder.find_body(c.pid);
        if (body == k_no_index)
            throw InputError(c.loc, kw, "PID", fmt::format("part {} is not a rigid body (*MAT_RIGID)", c.pid));
        const bool inertia_body = us(body) < has_inertia.size() && has_inertia[us(body)];
        const std::vector<index_t> nodes =
            c.is_set ? node_set(c.target, c.loc, kw, "NSID") : std::vector<index_t>{node(c.target, c.loc, kw, "NID")};
        for (index_t n : nodes) {
            const bool add_mass = !inertia_body || c.iflag == 1;
            builder.add_extra_node(body, n, nodal_mass[us(n)], add_mass);
            extra_records.push_back({c.pid, n, add_mass});
        }
    }
    for (const RigidBodyMergeCard& c : mech.merges) {
        if (is_skipped(c.lead, "CONSTRAINED_RIGID_BODIES", c.loc) || is_skipped(c.constrained, "CONSTRAINED_RIGID_BODIES", c.loc))
            continue;
        const index_t lead = builder.find_body(c.lead), other = builder.find_body(c.constrained);
        if (lead == k_no_index)
            throw InputError(c.loc, "CONSTRAINED_RIGID_BODIES", "PIDL", fmt::format("part {} is not a rigid body", c.lead));
        if (other == k_no_index)
            throw InputError(c.loc, "CONSTRAINED_RIGID_BODIES", "PIDC",
                             fmt::format("part {} is not a rigid body", c.constrained));
        builder.merge(lead, other, c.loc);
    }
    for (const PrescribedMotionRigidCard& c : mech.rigid_motions) {
        const std::string kw = "BOUNDARY_PRESCRIBED_MOTION_RIGID";
        if (is_skipped(c.pid, kw, c.loc)) continue;
        const index_t body = builder.find_body(c.pid);
        if (body == k_no_index) throw InputError(c.loc, kw, "PID", fmt::format("part {} is not a rigid body", c.pid));
        rigid::RigidMotion motion;
        motion.body = body;
        motion.dof = c.dof <= 3 ? c.dof - 1 : c.dof - 2;
        motion.vad = c.vad;
        motion.curve = curve(c.lcid, c.loc, kw, "LCID");
        motion.scale = c.sf;
        motion.birth = c.birth;
        motion.death = c.death;
        builder.add_motion(motion);
    }
    if (builder.n_bodies() == 0) return;
    m.rigid = builder.build(m.v0, nodal_mass);
    m.rigid.extra_nodes = std::move(extra_records);
    m.rigid.nodal_bodies = std::move(nodal_records);
    // SPCs on rigid-body nodes would fight the body: LS-DYNA ignores them with a warning; here
    // they are dropped with a warning (constrain the body with *MAT_RIGID CMO/CON1/CON2).
    std::vector<NodalConstraint> kept;
    std::size_t dropped = 0;
    for (const NodalConstraint& c : m.constraints) {
        if (m.rigid.body_of_node[us(c.node)] == k_no_index) kept.push_back(c);
        else ++dropped;
    }
    if (dropped > 0) {
        raw.warnings.push_back(fmt::format("{} nodal constraint(s) on rigid-body nodes ignored: constrain rigid bodies "
                                           "with *MAT_RIGID CMO = 1, CON1, CON2",
                                           dropped));
        m.constraints = std::move(kept);
    }
}

void Mechanics::rigid_walls() {
    if (raw.mech.walls.empty()) return;
    const real_t rwpnal = raw.mech.control_contact.empty() ? 0.0 : raw.mech.control_contact.back().rwpnal;
    // Length scale of the model (bounding-box diagonal) for the wall's behind-tolerance.
    real_t lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (index_t n = 0; n < m.n_nodes(); ++n)
        for (int j = 0; j < 3; ++j) {
            lo[j] = std::min(lo[j], m.x0[3 * us(n) + us(j)]);
            hi[j] = std::max(hi[j], m.x0[3 * us(n) + us(j)]);
        }
    real_t diag = 0;
    for (int j = 0; j < 3; ++j) diag += m.n_nodes() > 0 ? (hi[j] - lo[j]) * (hi[j] - lo[j]) : 0;
    diag = std::sqrt(diag);
    std::size_t i = 0;
    for (const RigidWallCard& c : raw.mech.walls) {
        const std::string kw = "RIGIDWALL_PLANAR";
        ++i;
        if (c.offset != 0) raw.report_unsupported("*RIGIDWALL_PLANAR OFFSET (node selection by distance)", c.loc);
        if (c.wvel != 0) raw.report_unsupported("*RIGIDWALL_PLANAR WVEL (wall failure velocity)", c.loc);
        contact::RigidWall w =
            contact::make_planar_wall(c.id != 0 ? c.id : static_cast<id_t>(i), c.tail, c.head, c.fric, diag > 0 ? diag : 1.0);
        if (c.finite) contact::make_finite(w, c.l_head, c.len_l, c.len_m);
        w.birth = c.birth;
        w.death = c.death;
        w.penalty_scale = c.rwksf;
        w.rwksf = c.rwksf;
        w.head = c.head;
        w.l_head = c.l_head;
        const std::vector<index_t> candidates = c.nsid != 0 ? node_set(c.nsid, c.loc, kw, "NSID") : all_nodes();
        const std::vector<index_t> exempt = c.nsidex != 0 ? node_set(c.nsidex, c.loc, kw, "NSIDEX") : std::vector<index_t>{};
        contact::assign_wall_nodes(w, candidates, exempt, m.rigid.body_of_node, rwpnal);
        if (w.nodes.empty() && w.penalty_nodes.empty()) {
            const bool rigid_only = !m.rigid.empty() && rwpnal == 0;
            raw.warnings.push_back(fmt::format(
                "*RIGIDWALL_PLANAR {} (line {} of {}) acts on no node{}", w.id, c.loc.line, c.loc.file,
                rigid_only ? ": rigid-body nodes need *CONTROL_CONTACT RWPNAL > 0, as in LS-DYNA" : ""));
        }
        m.rigid_walls.push_back(std::move(w));
    }
}

contact::Surface Mechanics::surface(id_t id, int type, bool slave_side, const ContactCard& c, const std::string& kw,
                                    const char* field) const {
    // The solid blocks of a selection of parts, with their materials' bulk moduli.
    const auto views_of = [&](const std::vector<index_t>& parts) {
        std::vector<contact::SolidBlockView> views;
        for (const ElementBlock& b : m.blocks) {
            if (std::find(parts.begin(), parts.end(), b.part) == parts.end()) continue;
            if (b.nodes_per_element != 4 && b.nodes_per_element != 8) continue;
            const MaterialLaw* law = law_of_part(b.part);
            views.push_back({b.nodes_per_element == 4 ? contact::SolidShape::tet4 : contact::SolidShape::hex8, b.part,
                             b.nodes, law != nullptr ? bulk_modulus_of(*law) : 0.0});
        }
        return views;
    };
    const auto faces_of_parts = [&](const std::vector<index_t>& parts) {
        const auto views = views_of(parts);
        const bool any_elements = std::any_of(m.blocks.begin(), m.blocks.end(), [&](const ElementBlock& b) {
            return std::find(parts.begin(), parts.end(), b.part) != parts.end();
        });
        if (views.empty() && !any_elements) throw UnreadSurface{};
        if (views.empty()) {
            std::string ids;
            for (index_t p : parts) ids += fmt::format("{}{}", ids.empty() ? "" : ", ", m.parts[us(p)].id);
            throw InputError(c.loc, kw, field,
                             fmt::format("surface of part(s) {} has no solid elements (only solid faces make "
                                         "contact segments in this version)",
                                         ids));
        }
        return contact::extract_exterior_faces(views, m.x0);
    };
    std::vector<index_t> parts;
    switch (type) {
        case 0: {
            const auto it = raw.mech.segment_sets.find(id);
            if (it == raw.mech.segment_sets.end())
                throw InputError(c.loc, kw, field, fmt::format("segment set {} does not exist", id));
            std::vector<contact::SegmentNodes> segs;
            for (const auto& s : it->second.segments) {
                contact::SegmentNodes n{};
                for (int k = 0; k < 4; ++k) n[us(k)] = node(s[us(k)], it->second.loc, "SET_SEGMENT", "N1");
                segs.push_back(n);
            }
            std::vector<index_t> solids;
            for (std::size_t p = 0; p < m.parts.size(); ++p) solids.push_back(static_cast<index_t>(p));
            const auto views = views_of(solids);
            const contact::FaceSet all = views.empty() ? contact::FaceSet{} : contact::extract_exterior_faces(views, m.x0);
            // Free segments take the stiffest solid bulk modulus as their K.
            real_t k_fallback = 0;
            for (const auto& v : views) k_fallback = std::max(k_fallback, v.bulk_modulus);
            return contact::surface_from_segments(segs, all, k_fallback, m.x0);
        }
        case 2: parts = part_set(id, c.loc, kw, field); break;
        case 3: parts = {part(id, c.loc, kw, field)}; break;
        case 4:
            if (!slave_side)
                throw InputError(c.loc, kw, field, "a node set (type 4) can only be surface A (the slave side)");
        {
            // A slave node's stiffness is the mean k0 of the solid faces it lies on (as a part
            // surface gives it); without one the master segment's stiffness is used, which for a
            // rigid master made of steel would be far beyond what the node's mass can take.
            contact::Surface surf = contact::surface_from_nodes(node_set(id, c.loc, kw, field));
            std::vector<index_t> solids;
            for (std::size_t p = 0; p < m.parts.size(); ++p) solids.push_back(static_cast<index_t>(p));
            const auto views = views_of(solids);
            if (!views.empty()) {
                const contact::FaceSet all = contact::extract_exterior_faces(views, m.x0);
                std::vector<real_t> sum(us(m.n_nodes()), 0);
                std::vector<int> count(us(m.n_nodes()), 0);
                for (std::size_t f = 0; f < all.faces.size(); ++f) {
                    const auto& q = all.faces[f];
                    const int nc = q[3] == q[2] ? 3 : 4;
                    for (int k = 0; k < nc; ++k) {
                        sum[us(q[us(k)])] += all.k0[f];
                        ++count[us(q[us(k)])];
                    }
                }
                for (std::size_t i = 0; i < surf.nodes.size(); ++i) {
                    const std::size_t n = us(surf.nodes[i]);
                    if (count[n] > 0) surf.node_k0[i] = sum[n] / count[n];
                }
            }
            return surf;
        }
        case 5:
            for (std::size_t p = 0; p < m.parts.size(); ++p) parts.push_back(static_cast<index_t>(p));
            break;
        case 1: case 6: case 7:
            // Shell element sets, part sets excluded / box: reported as unsupported (the
            // contact card reader noted the type).
            throw UnreadSurface{};
        default:
            throw InputError(c.loc, kw, field, fmt::format("surface type {} is not supported (0, 2, 3, 4 or 5)", type));
    }
    return contact::surface_from_faces(faces_of_parts(parts));
}

// What a surface was made of, for io::write_deck (called once `surface` has accepted it).
contact::SurfaceSource Mechanics::surface_source(id_t id, int type, const ContactCard& c, const std::string& kw,
                                                 const char* field) const {
    contact::SurfaceSource s;
    s.type = type;
    if (type == 0) {
        for (const auto& seg : raw.mech.segment_sets.at(id).segments) {
            contact::SegmentNodes n{};
            for (int k = 0; k < 4; ++k) n[us(k)] = m.find_node(seg[us(k)]);
            s.segments.push_back(n);
        }
    } else if (type == 2) {
        for (index_t p : part_set(id, c.loc, kw, field)) s.parts.push_back(m.parts[us(p)].id);
    } else if (type == 3) {
        s.parts = {id};
    } else if (type == 4) {
        s.nodes = node_set(id, c.loc, kw, field);
    }
    return s;
}

void Mechanics::contacts() {
    if (raw.mech.contacts.empty()) return;
    const ControlContactCard control =
        raw.mech.control_contact.empty() ? ControlContactCard{} : raw.mech.control_contact.back();
    std::vector<contact::ContactInterface> interfaces;
    std::size_t i = 0;
    for (const ContactCard& c : raw.mech.contacts) {
        ++i;
        const std::string kw = fmt::format("CONTACT_{}{}", c.automatic ? "AUTOMATIC_" : "",
                                           c.type == contact::ContactType::surface_to_surface ? "SURFACE_TO_SURFACE"
                                           : c.type == contact::ContactType::nodes_to_surface ? "NODES_TO_SURFACE"
                                                                                               : "SINGLE_SURFACE");
        for (const std::string& what : c.ignored) raw.report_unsupported(fmt::format("*{} {}", kw, what), c.loc);
        for (const std::string& what : c.notes)
            raw.warnings.push_back(fmt::format("{}:{}: *{} {}: read, not needed by myodyn", c.loc.file, c.loc.line, kw, what));
        contact::ContactInterface f;
        f.id = c.id != 0 ? c.id : static_cast<id_t>(i);
        f.title = c.title;
        f.type = c.type;
        f.automatic = c.automatic;
        f.loc = c.loc;
        f.p = contact_parameters(c, control);
        const int type_a = c.type == contact::ContactType::single_surface && c.surfa == 0 ? 5 : c.surfa_type;
        try {
            f.a = surface(c.surfa, type_a, true, c, kw, "SURFA");
            f.source_a = surface_source(c.surfa, type_a, c, kw, "SURFA");
            if (c.type != contact::ContactType::single_surface) {
                f.b = surface(c.surfb, c.surfb_type, false, c, kw, "SURFB");
                f.source_b = surface_source(c.surfb, c.surfb_type, c, kw, "SURFB");
            }
        } catch (const UnreadSurface&) {
            raw.report_unsupported(fmt::format("*{} on a surface without solid elements (shells, element sets)", kw), c.loc);
            continue;
        }
        interfaces.push_back(std::move(f));
    }
    if (!interfaces.empty()) m.contact = contact::build_contact_system(std::move(interfaces), m.n_nodes());
}

}  // namespace

void resolve_mechanics(RawDeck& raw, Model& model) {
    Mechanics mech{raw, model, {}};
    if (!raw.mech.control_contact.empty()) {
        const ControlContactCard& c = raw.mech.control_contact.back();
        model.control_contact = ControlContact{true, c.slsfac, c.rwpnal, c.penopt};
    }
    for (std::size_t p = 0; p < model.parts.size(); ++p) mech.part_index[model.parts[p].id] = static_cast<index_t>(p);
    mech.velocity_generation();
    mech.rigid_bodies();
    mech.rigid_walls();
    mech.contacts();
}

}  // namespace myodyn::io::detail
