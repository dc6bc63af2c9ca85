// Records read from keyword blocks before ids are resolved; internal to io/compile*.cpp.
#pragma once

#include <array>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "core/model.hpp"
#include "io/boundary_keywords.hpp"
#include "io/compile.hpp"
#include "io/solid_keywords.hpp"
#include "io/contact_keywords.hpp"
#include "io/fields.hpp"

namespace myodyn::io::detail {

// The card a record came from: an index into Deck::files (RawDeck::files) and a line. The
// million-record keywords (*NODE, *ELEMENT_*) keep this instead of a SourceLoc, whose file name
// would be copied once per record.
struct CardRef {
    int file = 0;
    int line = 0;
};

struct RawNode {
    id_t id;
    std::array<real_t, 3> x;
    int tc;
    CardRef ref;
};

struct RawElement {
    id_t id;
    id_t part;
    std::array<id_t, 10> nodes;  // N1..N10 (trusses: N1 N2); unused slots 0
    int n_nodes;                 // node slots read: 2 (beam), 8 or 10 (solid)
    bool is_beam;
    CardRef ref;
};

struct RawPart {
    id_t id, section, material;
    std::string title;
    SourceLoc loc;
    id_t hgid = 0;  // *HOURGLASS id (0: *CONTROL_HOURGLASS)
    bool averaged = false;          // *PART_AVERAGED
    bool has_contact_card = false;  // *PART_CONTACT
    PartContactCard contact{};
};

// *ELEMENT_SHELL(_THICKNESS), *ELEMENT_DISCRETE (read, not yet simulated).
struct RawShell {
    id_t id, part;
    std::array<id_t, 4> nodes;
    std::array<real_t, 4> thickness;
    real_t beta;
    SourceLoc loc;
};
struct RawDiscrete {
    id_t id, part, n1, n2, vid;
    real_t scale;
    int pf;
    real_t offset;
    SourceLoc loc;
};
struct RawGlobalDamping {
    id_t curve;  // 0: none
    GlobalDamping card;
    SourceLoc loc;
};

struct RawSet {
    std::vector<id_t> members;
    SourceLoc loc;
};

struct RawSpc {
    id_t target;  // node or node set id
    bool is_set;
    std::array<bool, 3> fixed;
    SourceLoc loc;
    std::string keyword;
};

struct RawVelocity {
    id_t target;  // node id, node set id or 0 = all nodes
    bool is_set;
    std::array<real_t, 3> v;
    SourceLoc loc;
    std::string keyword;
};

struct RawBodyLoad {
    int axis;
    id_t curve;
    real_t scale;
    SourceLoc loc;
    std::string keyword;
};

struct RawNodalLoad {
    id_t target;
    bool is_set;
    int dof;
    id_t curve;
    real_t scale;
    SourceLoc loc;
    std::string keyword;
};

struct RawHistory {
    std::vector<id_t> ids;
    bool is_set;
    SourceLoc loc;
    std::string keyword;
};

// Cards of rigid bodies, rigid walls and contact, resolved by resolve_mechanics.
struct RawMechanics {
    std::vector<PartInertiaCard> inertias;
    std::vector<RigidWallCard> walls;
    std::vector<ContactCard> contacts;
    std::vector<ControlContactCard> control_contact;   // the last one wins
    std::vector<RigidBodyMergeCard> merges;
    std::vector<ExtraNodesCard> extra_nodes;
    std::vector<NodalRigidBodyCard> nodal_rigid_bodies;
    std::vector<VelocityGenerationCard> velocity_generation;
    std::vector<PrescribedMotionRigidCard> rigid_motions;
    std::map<id_t, SegmentSetCard> segment_sets;
};

// A material whose law is built from a curve (*MAT_SIMPLIFIED_RUBBER/FOAM's LC/TBID, the fit of a
// *MAT_OGDEN_RUBBER with N > 0 to LCID1): raw.materials[slot] holds a placeholder until the
// resolver, with the curves indexed, builds the law (resolve_curve_materials).
struct CurveMaterial {
    std::size_t slot = 0;
    std::variant<material::OgdenParameters, material::SimplifiedRubberParameters> params;
    id_t curve = 0;
    SourceLoc loc;        // the card that names the curve
    std::string keyword;  // as written, for messages
    std::string field;    // "LC/TBID" or "LCID1"
};

struct RawDeck {
    std::vector<std::string> files;  // Deck::files, for CardRef
    SourceLoc loc(CardRef r) const { return {files.at(static_cast<std::size_t>(r.file)), r.line}; }
    std::vector<RawNode> nodes;
    std::vector<RawElement> elements;
    std::vector<RawPart> parts;
    std::vector<Section> sections;
    std::vector<Material> materials;
    std::vector<CurveMaterial> curve_materials;
    std::vector<std::pair<Curve, SourceLoc>> curves;
    std::map<id_t, RawSet> node_sets;
    std::map<id_t, RawSet> part_sets;
    // Read, not yet simulated: shells, discrete elements, element sets, controls, damping.
    std::vector<RawShell> shells;
    std::vector<RawDiscrete> discretes;
    std::map<id_t, RawSet> shell_sets, solid_sets;
    ControlSolid control_solid;
    ControlEnergy control_energy;
    ControlDamping control_damping;
    std::vector<RawGlobalDamping> global_damping;
    std::vector<UnsimulatedMaterial> unsimulated_materials;
    std::vector<RawSpc> spcs;
    std::vector<RawVelocity> velocities;
    std::vector<RawBodyLoad> body_loads;
    std::vector<RawNodalLoad> nodal_loads;
    std::vector<PrescribedMotionCard> prescribed_motions;  // *BOUNDARY_PRESCRIBED_MOTION_NODE/_SET
    std::vector<RawHistory> history_nodes, history_beams, history_solids;
    // Ids of materials and sections whose keyword is recognised but unsupported: parts that use
    // them are reported as unsupported rather than as dangling references.
    std::map<id_t, std::string> unsupported_materials, unsupported_sections;
    std::vector<UnreadKeyword> unread_materials, unread_sections;  // their blocks as text (Model)
    std::string title;
    ControlSettings control;
    OutputRequests output;
    std::vector<Unsupported> unsupported;
    std::vector<KeywordUse> keyword_uses;
    std::vector<std::string> warnings;
    SourceLoc lctm_loc;  // *CONTROL_TIMESTEP card, for messages about LCTM
    std::vector<Function> functions;                   // *DEFINE_FUNCTION
    std::vector<TabulatedFunction> tabulated_functions; // *DEFINE_FUNCTION_TABULATED
    std::vector<CurveFunction> curve_functions;         // *DEFINE_CURVE_FUNCTION
    std::vector<HourglassCard> hourglasses;             // *HOURGLASS
    ControlHourglassCard control_hourglass;             // *CONTROL_HOURGLASS (defaults without it)
    bool has_missing_includes = false;                  // read on past missing *INCLUDE files

    RawMechanics mech;                                  // rigid bodies, walls, contact

    void report_unsupported(const std::string& what, const SourceLoc& loc);
};

// Rigid bodies, rigid walls and contact interfaces of the Model (io/mechanics_resolve.cpp); runs
// after nodes, parts, elements and initial velocities are resolved.
void resolve_mechanics(RawDeck& raw, Model& model);

// Keeps a *MAT_ / *SECTION_ block that is not read into the Model (unknown keyword, refused
// option) as text in raw.unread_materials / unread_sections, the ID field of card `id_card`
// (10 columns, or up to its first comma) replaced by `id`, the id as resolved (parameters,
// *INCLUDE_TRANSFORM offsets): io::write_deck writes it back for the parts that use it.
void keep_unread_block(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, std::size_t id_card, id_t id,
                       bool is_material);

// *DEFINE_CURVE(_FUNCTION) DATTYP (field i of card 1): an integer in LS-DYNA's range of data
// types (-100..100, else an input error naming the field). Only 0 is simulated.
int read_dattyp(const Fields& f, std::size_t i);
// The unsupported-list entry for a curve with DATTYP != 0: a data type other than 0 changes how
// LS-DYNA reads the points or applies the offsets (non-time abscissae, fabric strain measures...),
// and no DATTYP value is documented in the reference myodyn follows
// (../shared/reference/lsdyna-keywords.md 5.5), so such a curve is not run as a plain curve.
std::string dattyp_refusal(const char* keyword, int dattyp);

// *DEFINE_FUNCTION, *DEFINE_FUNCTION_TABULATED, *DEFINE_CURVE_FUNCTION (io/functions.cpp).
void read_define_function(RawDeck& raw, const Deck& deck, const KeywordBlock& kw);
void read_define_function_tabulated(RawDeck& raw, const Deck& deck, const KeywordBlock& kw);
void read_define_curve_function(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled);
// Links the external names of every function program to curves and functions of `model`
// (curves already in place) and refuses recursion.
void link_functions(Model& model);

// Keywords read into the Model whose physics comes later (io/read_only_keywords.cpp): the
// keyword table marks them "read, not yet simulated".
void read_element_shell(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool thickness);
void read_element_discrete(RawDeck& raw, const Deck& deck, const KeywordBlock& kw);
void read_section_shell(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled);
void read_section_discrete(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled);
void read_control_solid(RawDeck& raw, const Deck& deck, const KeywordBlock& kw);
void read_control_energy(RawDeck& raw, const Deck& deck, const KeywordBlock& kw);
void read_control_damping(RawDeck& raw, const Deck& deck, const KeywordBlock& kw);
void read_damping_global(RawDeck& raw, const Deck& deck, const KeywordBlock& kw);
// *MAT_PLASTIC_KINEMATIC, *MAT_PIECEWISE_LINEAR_PLASTICITY, *MAT_NULL; `base`: the full name (the
// block may use the numeric one).
void read_unsimulated_material(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled,
                               const std::string& base);
// Shells, discrete elements, element sets, controls and damping into the Model (after parts
// and curves are resolved).
void resolve_read_only(RawDeck& raw, Model& m, const std::map<id_t, index_t>& curve_index);

// Interprets every keyword block of the deck into raw records.
RawDeck read_keywords(const Deck& deck);

// Resolves ids and builds the Model.
CompileResult resolve(RawDeck raw, const std::string& deck_path);

}  // namespace myodyn::io::detail
