// Penalty contact, node to segment (Hallquist, Goudreau & Benson, CMAME 51 (1985) 107-137;
// LS-DYNA Theory Manual, "Contact-Impact Algorithm", "Standard Penalty Formulation", "Soft
// Constraint Penalty Formulation"). Each pass checks the nodes of a slave surface against the
// segments of a master surface; *CONTACT_..._SURFACE_TO_SURFACE runs two symmetric passes (A on B,
// B on A), NODES_TO_SURFACE one, SINGLE_SURFACE one pass of the surface on itself (segments that
// contain the node excluded).
//
// Gap: the node's closest point on the best candidate segment, s = (x - x_c) . n, offset
// o = (t_slave + t_master) / 2 (contact thicknesses SST, MST; 0 for solids unless given):
//   one-sided (solid faces, and every segment of a non-automatic contact): penetration
//     p = o - s > 0, released when p > d_rel = PENMAX (default 0.5) x element thickness behind the face
//   two-sided (automatic contact, segment without a solid behind it and with a thickness): p = o - |s|,
//     the normal pointing to the node's side: orientation independent.
// Normal force f_n = k p + damping, pushed apart, f_n >= 0 (no adhesion).
// Stiffness (PENOPT 1, the LS-DYNA default: the smaller of slave node and master segment):
//   k = SLSFAC min(SF_slave k0_node, SF_master k0_segment),  k0 = K A^2 / V (surface.hpp)
//   SOFT = 1: k = max(k, SOFSCL k1), k1 = 0.5 m* / dt^2, m* = min(slave mass, master node masses)
//     (the soft-constraint stiffness: a spring-mass system with a Courant step matched to dt; dt is
//     the current step so that the stiffness never exceeds the stable value).
// Damping VDC (percent of critical): c = VDC/100 * 2 m_min w, w = sqrt(k (m_s + m_m) / (m_s m_m)),
//   m_m = sum_j w_j m_j the master mass at the contact point; f_d = -c v_rel . n.
// Friction: friction.hpp (FS, FD, DC, VC, FSF; elastic-slip return mapping with k_t = k).
// Reactions -w_j f go to the segment nodes (weights sum to one: linear momentum is exact).
//
// Determinism: the search (bucket_search.hpp) and the per-slave narrow phase run in parallel, each
// slave writing only its own result slot; forces are then summed into the nodes in a fixed serial
// order (pass, slave, then segment corner), so the result is bit-identical at any thread count.
// The search is refreshed when the travel bound 2 max|v| sum(dt) since the last search exceeds the
// search margin (0.3 x the mean master segment size by default).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "contact/bucket_search.hpp"
#include "contact/friction.hpp"
#include "contact/surface.hpp"
#include "core/error.hpp"
#include "core/types.hpp"

namespace myodyn::contact {

enum class ContactType { nodes_to_surface, surface_to_surface, single_surface };

struct ContactParameters {
    FrictionLaw friction;           // FS FD DC VC, FSF
    real_t vdc = 0;                 // viscous damping, percent of critical
    real_t birth = 0, death = 1e20; // BT DT
    real_t sfs = 1, sfm = 1;        // stiffness scale, slave (A) and master (B) side
    real_t sst = 0, mst = 0;        // contact thickness of side A and side B (0: none / solid)
    int soft = 0;                   // 0 penalty, 1 soft constraint
    real_t sofscl = 0.1;            // SOFSCL
    real_t penmax = 0;              // release depth factor on the element thickness (0: 0.5)
    int penopt = 1;                 // *CONTROL_CONTACT PENOPT: 1 min(node, segment), 2 segment, 3 node
    real_t slsfac = 0.1;            // *CONTROL_CONTACT SLSFAC
    real_t search_margin = 0.3;     // search margin as a fraction of the mean master segment size
};

// A contact surface as the deck named it (io::write_deck writes it back; `Surface` is built from it).
struct SurfaceSource {
    int type = 3;                           // 0 segment set, 2 part set, 3 part, 4 node set, 5 all parts
    std::vector<id_t> parts;                // types 2, 3: part ids, in the set's order
    std::vector<index_t> nodes;             // type 4: node indices, ascending
    std::vector<SegmentNodes> segments;     // type 0: node indices as given (N4 = N3: triangle)
};

struct ContactInterface {
    id_t id = 0;
    std::string title;
    ContactType type = ContactType::surface_to_surface;
    bool automatic = true;
    Surface a;   // slave side (SURFA)
    Surface b;   // master side (SURFB); unused for single surface
    SurfaceSource source_a, source_b;
    ContactParameters p;
    SourceLoc loc;
};

// One direction of one interface: the nodes of one surface against the segments of another.
struct ContactPass {
    index_t iface = 0;
    bool reversed = false;  // slave = b, master = a
};

struct ContactSystem {
    std::vector<ContactInterface> interfaces;
    std::vector<ContactPass> passes;
    std::vector<index_t> nodes;          // (n_contact_nodes) all surface nodes, ascending
    std::vector<index_t> local_of_node;  // (n_nodes) index into `nodes`, or k_no_index
    bool empty() const { return interfaces.empty(); }
};

// Validates the interfaces (non-empty surfaces, FS >= 0 ...; InputError at the interface's loc)
// and sets up the passes and node maps.
ContactSystem build_contact_system(std::vector<ContactInterface> interfaces, index_t n_nodes);

// Per-interface resultants for rcforc: the contact force on the nodes of side A ("slave") and of
// side B ("master").
struct ContactResultant {
    std::array<real_t, 3> slave{};
    std::array<real_t, 3> master{};
};

struct ContactState {
    std::vector<std::vector<real_t>> tangential;  // per pass: (n_slaves x 3) elastic-slip friction force
    std::vector<real_t> travel;                   // (n_passes) travel bound since the last search
    std::vector<real_t> force;                    // (n_contact_nodes x 3) contact force at the last call
    std::vector<ContactResultant> resultants;     // (n_interfaces)
    real_t energy = 0;      // work absorbed by contact since t = 0 (stored + dissipated): glstat
    index_t n_active = 0;   // slave nodes in contact at the last call
    std::int64_t n_searches = 0;  // bucket searches so far (diagnostics, tests)
    real_t last_dt = 0;     // last positive step (soft-constraint stiffness at t = 0 calls)
};

// Per-slave result of the narrow phase.
struct SlaveContact {
    index_t segment = k_no_index;
    real_t weight[4];
    real_t force[3];   // on the slave node; -weight[j] force on segment node j
};

// Per master segment, the constants of the candidate tests: the edge tolerance and the squared
// reach in front of and behind the plane (contact_reach in penalty_contact.cpp).
struct SegmentReach {
    real_t tol;     // a projection may fall this far outside the segment
    real_t front2;  // (offset + slack)^2
    real_t behind2; // (offset + release depth + slack)^2, or front2 for a two-sided segment
};

struct PassWorkspace {
    BucketGrid grid;
    std::vector<real_t> boxes;     // (n_master_segments x 6) inflated bounding boxes
    std::vector<real_t> seg_size;  // (n_master_segments) sqrt(reference area), for the edge tolerance
    std::vector<SegmentReach> seg_reach;  // (n_master_segments)
    CandidateList candidates;
    std::vector<SlaveContact> result;  // (n_slaves)
    real_t margin = 0;             // search margin of this pass
    real_t reach = 0;              // contact reach beyond the segment (release depth, offset)
    bool valid = false;            // false: search before the next use
};

struct ContactWorkspace {
    std::vector<PassWorkspace> passes;
    std::vector<real_t> force_new;  // (n_contact_nodes x 3)
};

// Sizes the state and workspace (a restart restores the state and takes a fresh workspace: the
// first call then searches).
void initialise_contact_state(const ContactSystem& sys, ContactState& st);
void prepare_contact_workspace(const ContactSystem& sys, std::span<const real_t> x0, ContactWorkspace& ws);

// Penalty stiffness against the time step (LS-DYNA does not reduce dt for penalty contact; it is
// the user's to choose SFS/SFM, SOFT = 1 or TSSFAC). A slave node of mass m on a spring k is
// stable when w^2 dt^2 < 4; it also carries its elements, whose frequency the step already uses to
// (TSSFAC)^2 of that bound, so the contact part is safe below
//   k dt^2 / m < 4 (1 - TSSFAC^2)      (0.76 for the default TSSFAC 0.9),
// k the largest pair stiffness the node can get (PENOPT rule, SLSFAC, SFS/SFM), checked for the
// slave nodes and (through their segments) the master nodes of every pass. Nodes of rigid bodies
// (`rigid_body_of_node`, empty or n_nodes, k_no_index for deformable nodes) move with their body
// and are skipped. Returns one warning per interface over the limit, naming the contact id, the
// worst node (`node_ids`) and the TSSFAC that would make it safe. SOFT = 1 adds a stiffness of at
// most SOFSCL/2 m / dt^2, stable by construction, so only the standard part is checked.
std::vector<std::string> penalty_stability_warnings(const ContactSystem& sys, std::span<const real_t> mass,
                                                    std::span<const index_t> rigid_body_of_node,
                                                    std::span<const id_t> node_ids, real_t dt, real_t tssfac);

// Phase compute_contact_forces at t(n+1): x (n_nodes x 3) at n+1, v at n+1/2, nodal mass
// (n_nodes), dt = dt(n+1/2). Adds the contact forces to f_con (n_nodes x 3; the caller zeroes it)
// and updates the contact energy and resultants.
void compute_contact_forces(const ContactSystem& sys, ContactState& st, ContactWorkspace& ws, const real_t* x,
                            const real_t* v, const real_t* mass, real_t time, real_t dt, real_t* f_con);

}  // namespace myodyn::contact
