// Readers for the keywords of contact, rigid walls and rigid bodies: each reads the cards of one
// keyword block into plain records (ids unresolved); the keyword table registers them, the compile
// step resolves ids and builds contact::ContactSystem / rigid::RigidSystem from them.
// Layouts: ../shared/reference/lsdyna-keywords.md sections 2.5, 5.2, 5.3, 6, 7 (sources S1, S2).
// Every error names file, line, keyword and field (io::Fields).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "contact/penalty_contact.hpp"
#include "core/error.hpp"
#include "core/types.hpp"
#include "io/deck.hpp"

namespace myodyn::io {

using Real3 = std::array<real_t, 3>;

// *MAT_RIGID / *MAT_020: card 1 MID RO E PR N COUPLE M ALIAS; card 2 CMO CON1 CON2.
struct MatRigidCard {
    id_t mid = 0;
    real_t density = 0, young = 0, poisson = 0;
    int cmo = 0;      // 0 none, +1 global constraints (-1 local, +-2 at a point: rejected)
    int con1 = 0;     // translations fixed, code 0..7 (rigid::constraint_axes)
    int con2 = 0;     // rotations fixed, code 0..7
    SourceLoc loc;
};

// *PART_INERTIA: heading; PID SECID MID ...; XC YC ZC TM IRCS NODEID; IXX IXY IXZ IYY IYZ IZZ;
// VTX VTY VTZ VRX VRY VRZ; (IRCS = 1: XL YL ZL XLIP YLIP ZLIP CID).
struct PartInertiaCard {
    std::string title;
    id_t pid = 0, secid = 0, mid = 0, hgid = 0;
    Real3 com{};
    real_t mass = 0;
    int ircs = 0;
    id_t node = 0;                    // NODEID: the centre of mass is this node's position
    std::array<real_t, 6> inertia{};  // IXX IXY IXZ IYY IYZ IZZ as written
    Real3 v{}, w{};
    Real3 local_x{}, local_xy{};      // IRCS = 1: principal axes (XL.., XLIP..)
    SourceLoc loc;
};

// *RIGIDWALL_PLANAR[_ID][_FINITE][_FORCES] (stationary).
struct RigidWallCard {
    id_t id = 0;
    std::string title;
    id_t nsid = 0, nsidex = 0, boxid = 0;
    real_t offset = 0, birth = 0, death = 1e20, rwksf = 1;
    Real3 tail{}, head{};
    real_t fric = 0, wvel = 0;
    bool finite = false;
    Real3 l_head{};
    real_t len_l = 0, len_m = 0;
    SourceLoc loc;
};

// *CONTACT_[AUTOMATIC_]{SURFACE_TO_SURFACE, NODES_TO_SURFACE, SINGLE_SURFACE}[_ID|_TITLE].
struct ContactCard {
    id_t id = 0;
    std::string title;
    contact::ContactType type = contact::ContactType::surface_to_surface;
    bool automatic = false;
    id_t surfa = 0, surfb = 0;
    int surfa_type = 0, surfb_type = 0;  // 0 segment set, 2 part set, 3 part, 4 node set, 5 all
    real_t fs = 0, fd = 0, dc = 0, vc = 0, vdc = 0, bt = 0, dt = 1e20;
    real_t sfs = 1, sfm = 1, sst = 0, mst = 0, sfst = 1, sfmt = 1, fsf = 1, vsf = 1;
    int soft = 0;
    real_t sofscl = 0.1;
    real_t penmax = 0;
    std::vector<std::string> ignored;    // options given but not modelled (for `myodyn check`)
    std::vector<std::string> notes;      // options read that cannot change the results (warnings)
    SourceLoc loc;
};

// *CONTROL_CONTACT card 1: SLSFAC RWPNAL ISLCHK SHLTHK PENOPT THKCHG ORIEN ENMASS.
struct ControlContactCard {
    real_t slsfac = 0.1, rwpnal = 0;
    int penopt = 1;
    SourceLoc loc;
};

// *CONSTRAINED_RIGID_BODIES: pairs PIDL (lead) PIDC (constrained) IFLAG.
struct RigidBodyMergeCard {
    id_t lead = 0, constrained = 0;
    SourceLoc loc;
};

// *CONSTRAINED_EXTRA_NODES_NODE / _SET: PID NID|NSID IFLAG.
struct ExtraNodesCard {
    id_t pid = 0, target = 0;
    bool is_set = false;
    int iflag = 0;  // 1: update *PART_INERTIA properties with the nodal masses
    SourceLoc loc;
};

// *CONSTRAINED_NODAL_RIGID_BODY[_TITLE]: PID CID NSID PNODE IPRT DRFLAG RRFLAG.
struct NodalRigidBodyCard {
    id_t pid = 0, cid = 0, nsid = 0, pnode = 0;
    SourceLoc loc;
};

// *INITIAL_VELOCITY_GENERATION: ID STYP OMEGA VX VY VZ IVATN ICID; XC YC ZC NX NY NZ PHASE IRIGID.
// v = (VX, VY, VZ) + OMEGA n x (x - xc), n the unit axis.
struct VelocityGenerationCard {
    id_t id = 0;
    int styp = 2;        // 1 part set, 2 part, 3 node set (ID 0: everything)
    real_t omega = 0;
    Real3 v{}, centre{}, axis{};
    int irigid = 0;
    SourceLoc loc;
};

// *BOUNDARY_PRESCRIBED_MOTION_RIGID[_ID]: PID DOF VAD LCID SF VID DEATH BIRTH.
struct PrescribedMotionRigidCard {
    id_t pid = 0;
    int dof = 0, vad = 0;
    id_t lcid = 0;
    real_t sf = 1, death = 1e28, birth = 0;
    SourceLoc loc;
};

// *SET_SEGMENT[_TITLE]: SID ...; then N1 N2 N3 N4 per segment (N4 = N3: triangle).
struct SegmentSetCard {
    id_t sid = 0;
    std::vector<std::array<id_t, 4>> segments;
    SourceLoc loc;
};

MatRigidCard read_mat_rigid(const Deck& deck, const KeywordBlock& kw);
PartInertiaCard read_part_inertia(const Deck& deck, const KeywordBlock& kw);
RigidWallCard read_rigidwall_planar(const Deck& deck, const KeywordBlock& kw);
ContactCard read_contact(const Deck& deck, const KeywordBlock& kw);
ControlContactCard read_control_contact(const Deck& deck, const KeywordBlock& kw);
std::vector<RigidBodyMergeCard> read_constrained_rigid_bodies(const Deck& deck, const KeywordBlock& kw);
std::vector<ExtraNodesCard> read_constrained_extra_nodes(const Deck& deck, const KeywordBlock& kw);
std::vector<NodalRigidBodyCard> read_constrained_nodal_rigid_body(const Deck& deck, const KeywordBlock& kw);
VelocityGenerationCard read_initial_velocity_generation(const Deck& deck, const KeywordBlock& kw);
std::vector<PrescribedMotionRigidCard> read_prescribed_motion_rigid(const Deck& deck, const KeywordBlock& kw);
SegmentSetCard read_set_segment(const Deck& deck, const KeywordBlock& kw);

// Contact parameters of a card with the *CONTROL_CONTACT settings (surfaces are built separately).
contact::ContactParameters contact_parameters(const ContactCard& card, const ControlContactCard& control);

}  // namespace myodyn::io
