// The Model: everything read from a deck, validated and immutable once compiled.
// Ids from the deck are kept for messages and output; inside, everything is a dense 0-based index.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "contact/penalty_contact.hpp"
#include "contact/rigid_wall.hpp"
#include "core/curve.hpp"
#include "core/error.hpp"
#include "core/prescribed_motion.hpp"
#include "core/types.hpp"
#include "rigid/rigid_body.hpp"
// Material laws are plain parameter structs that depend only on core/types.hpp and core/curve.hpp;
// the Model holds them by value (one variant per material).
#include "material/hyperelastic_rubber.hpp"
#include "material/mooney_rivlin.hpp"
#include "material/muscle_mat156.hpp"
#include "material/ogden.hpp"
#include "material/simplified_rubber.hpp"

namespace myodyn {

// hex8: 8-node hexahedra, and degenerate ones (wedges N1 N2 N3 N4 N5 N5 N6 N6) run by the same
// formulations (docs/elements.md).
enum class ElementType { truss, tet4, hex8 };

const char* to_string(ElementType t);
int nodes_per_element(ElementType t);

// *MAT_ELASTIC (001). Solids: hypoelastic, Jaumann rate; trusses: linear in engineering strain.
struct ElasticMaterial {
    real_t density = 0;  // RO
    real_t young = 0;    // E
    real_t poisson = 0;  // PR
};

// *MAT_MUSCLE / *MAT_156 as read: the card values and the curves its negative fields name
// (indices into Model::curves; k_no_index when the field is not a curve). The runtime law with
// resolved curve pointers is built by the solver (material::Mat156 holds non-owning pointers).
struct MuscleMaterial {
    material::Mat156Params params;
    index_t alm_curve = k_no_index, sfr_curve = k_no_index, svs_curve = k_no_index;
    index_t svr_curve = k_no_index, ssp_curve = k_no_index;
    index_t alm_function = k_no_index;  // ALM from a *DEFINE_CURVE_FUNCTION: index into Model::curve_functions
};

// *MAT_RIGID (020): density, and E, PR for contact stiffness; constraints of the body.
struct RigidMaterial {
    real_t density = 0, young = 0, poisson = 0;
    int cmo = 0, con1 = 0, con2 = 0;
};

using MaterialLaw = std::variant<ElasticMaterial, material::Ogden, material::HyperelasticRubber,
                                 material::MooneyRivlin, material::SimplifiedRubber, MuscleMaterial,
                                 RigidMaterial>;

struct Material {
    id_t id = 0;
    std::string keyword;  // e.g. "MAT_ELASTIC"
    SourceLoc loc;
    MaterialLaw law;
};

enum class SectionKind { solid, beam, shell, discrete };

// *SECTION_SHELL cards as read (shells are read, not yet simulated).
struct ShellSection {
    real_t shrf = 1;                    // SHRF shear correction factor
    real_t nip = 2;                     // NIP through-thickness integration points
    real_t propt = 1;                   // PROPT
    real_t qr_irid = 0;                 // QR/IRID quadrature rule
    int icomp = 0;                      // ICOMP 1: angles below
    int setyp = 1;                      // SETYP
    std::array<real_t, 4> thickness{};  // T1..T4 [length]
    real_t nloc = 0, marea = 0, idof = 0;
    id_t edgset = 0;                    // EDGSET node set
    std::vector<real_t> angles;         // ICOMP 1: B1..B(NIP) [deg]
};

// *SECTION_DISCRETE cards as read (discrete elements are read, not yet simulated).
struct DiscreteSection {
    int dro = 0;        // 0 translational spring/damper, 1 torsional
    real_t kd = 0;      // dynamic magnification factor
    real_t v0 = 0;      // test velocity
    real_t cl = 0;      // clearance
    real_t fd = 0;      // failure deflection
    real_t cdl = 0;     // compressive deflection limit
    real_t tdl = 0;     // tensile deflection limit
};

struct Section {
    id_t id = 0;
    SectionKind kind = SectionKind::solid;
    int elform = 0;
    real_t area = 0;  // trusses: cross-section area A
    SourceLoc loc;
    ShellSection shell{};        // kind shell only
    DiscreteSection discrete{};  // kind discrete only
};

// *PART_CONTACT card 3: the part's contact parameters (read, not yet simulated).
struct PartContactCard {
    real_t fs = 0, fd = 0, dc = 0, vc = 0, optt = 0, sft = 0, ssf = 0;
};

struct Part {
    id_t id = 0;
    std::string title;
    index_t section = k_no_index;
    index_t material = k_no_index;
    SourceLoc loc;
    // *HOURGLASS (HGID) completed by *CONTROL_HOURGLASS: used by hex8 ELFORM 1 only.
    int hourglass_ihq = 1;       // 1..5 (6+ reported unsupported where they would act)
    real_t hourglass_qm = 0.1;   // QM
    real_t bulk_q1 = -1;         // *HOURGLASS Q1/Q2 override of *CONTROL_BULK_VISCOSITY (< 0: none)
    real_t bulk_q2 = -1;
    // Read, not yet simulated: *PART_AVERAGED, *PART_CONTACT.
    bool averaged = false;
    bool has_contact_card = false;
    PartContactCard contact{};
    // The deck's SECID and MID: `section` / `material` are k_no_index when myodyn has no law for
    // them (*MAT_NULL, ... in unsimulated_materials), and io::write_deck still names them.
    id_t section_id = 0, material_id = 0;
    // *PART_INERTIA: the mass properties as read (inertia tensor in global axes), which replace
    // the elements' (the rigid body is built from them).
    bool has_inertia = false;
    rigid::InertiaOverride inertia{};
};

// Elements of one part: one element type, one section, one material.
struct ElementBlock {
    ElementType type = ElementType::tet4;
    index_t part = k_no_index;
    index_t n_elements = 0;
    int nodes_per_element = 0;
    std::vector<id_t> element_ids;   // (n_elements) deck ids
    std::vector<index_t> nodes;      // (n_elements x nodes_per_element) node indices
    index_t first_corner = 0;        // offset of this block's corners in the global corner array
};

// Node -> element-corner CSR for the deterministic gather of corner forces (LULESH's scheme):
// the corners of node n are corner_list[corner_start[n] .. corner_start[n+1]), in ascending order.
struct NodeGather {
    std::vector<index_t> corner_start;  // (n_nodes + 1)
    std::vector<index_t> corner_list;   // (n_corners) global corner slot numbers
};

struct NodalConstraint {
    index_t node = k_no_index;
    std::array<bool, 3> fixed{};  // translational x, y, z
};

// *LOAD_BODY_X/Y/Z: acceleration a(t) = -sf * curve(t) along the axis (LS-DYNA sign convention).
struct BodyLoad {
    int axis = 2;                   // 0 x, 1 y, 2 z
    index_t curve = k_no_index;     // k_no_index: constant sf
    real_t scale = 1;
};

// *LOAD_NODE_POINT/SET: force sf * curve(t) on one dof of a node.
struct NodalLoad {
    index_t node = k_no_index;
    int dof = 0;                    // 0 x, 1 y, 2 z
    index_t curve = k_no_index;
    real_t scale = 1;
};

// How the dampers of the *MAT_156 trusses (force-velocity curve, DMP) enter the step:
// implicit = backward Euler in the velocity update (solver/muscle_damping.hpp, the default),
// explicit = at v(n-1/2) like every other force (LS-DYNA's scheme; `myodyn run --muscle-damping explicit`).
enum class MuscleDampingScheme : unsigned char { implicit, explicit_ };

struct ControlSettings {
    real_t end_time = 0;             // *CONTROL_TERMINATION ENDTIM
    std::int64_t end_cycle = 0;      // ENDCYC (0 = none)
    real_t dt_min_factor = 0;        // DTMIN: stop when dt < DTMIN * dt(0); 0 = default
    real_t dt_init = 0;              // *CONTROL_TIMESTEP DTINIT (0 = from elements)
    real_t tssfac = 0.9;             // TSSFAC
    real_t dt2ms = 0;                // DT2MS (< 0: mass scaling below |DT2MS| only)
    index_t dt_max_curve = k_no_index;  // LCTM
    real_t bulk_q1 = 1.5;            // *CONTROL_BULK_VISCOSITY Q1 (quadratic)
    real_t bulk_q2 = 0.06;           // Q2 (linear)
    MuscleDampingScheme muscle_damping = MuscleDampingScheme::implicit;
    // *CONTROL_UNITS LENGTH TIME MASS TEMP as written (e.g. "mm" "ms" "kg"); empty without the
    // card. Names only: nothing is converted; the output labels axes with them.
    std::string unit_length, unit_time, unit_mass, unit_temperature;
};

// *CONTROL_CONTACT card 1 as used: SLSFAC and PENOPT reach every contact interface's
// parameters, RWPNAL the rigid walls' penalty on rigid-body nodes.
struct ControlContact {
    bool given = false;
    real_t slsfac = 0.1;
    real_t rwpnal = 0;
    int penopt = 1;
};

// One *DATABASE_<file> request: interval 0 = not requested.
struct OutputRequests {
    real_t glstat_dt = 0;
    real_t nodout_dt = 0;
    real_t elout_dt = 0;
    real_t spcforc_dt = 0;
    real_t matsum_dt = 0;
    real_t rcforc_dt = 0;                   // contact resultants
    real_t rwforc_dt = 0;                   // rigid-wall forces
    real_t d3plot_dt = 0;                   // *DATABASE_BINARY_D3PLOT: state (VTU) interval
    int d3plot_count = 0;                   // NPLTC: number of states over the run (overrides DT)
    std::vector<index_t> history_nodes;     // nodout
    std::vector<id_t> history_beams;        // elout (deck ids; resolved by the output layer)
    std::vector<id_t> history_solids;       // elout
};

// ---- Read, not yet simulated (myodyn run refuses them; io/keywords.cpp's table says which) ----

// *ELEMENT_SHELL(_THICKNESS): 3- and 4-node shells; a triangle repeats N3 as N4.
struct ShellElements {
    std::vector<id_t> ids;          // (n) deck ids
    std::vector<index_t> part;      // (n) index into Model::parts
    std::vector<index_t> nodes;     // (n x 4) node indices
    std::vector<real_t> thickness;  // (n x 4) _THICKNESS THIC1..4 [length]; 0: the section's
    std::vector<real_t> beta;       // (n) _THICKNESS BETA material angle [deg]
    index_t size() const { return static_cast<index_t>(ids.size()); }
};

// *ELEMENT_DISCRETE: springs and dampers between two nodes.
struct DiscreteElements {
    std::vector<id_t> ids;          // (n) deck ids
    std::vector<index_t> part;      // (n) index into Model::parts
    std::vector<index_t> nodes;     // (n x 2) N1 N2; N2 k_no_index: tied to ground (N2 = 0)
    std::vector<id_t> vid;          // (n) orientation (*DEFINE_SD_ORIENTATION id), 0: along N1-N2
    std::vector<real_t> scale;      // (n) S force scale factor
    std::vector<int> pf;            // (n) PF print flag
    std::vector<real_t> offset;     // (n) OFFSET initial offset [length]
    index_t size() const { return static_cast<index_t>(ids.size()); }
};

// *SET_SHELL_LIST(_GENERATE), *SET_SOLID(_GENERATE): element deck ids.
struct ElementSet {
    id_t id = 0;
    std::vector<id_t> elements;
    SourceLoc loc;
};

// *CONTROL_SOLID card 1 (card 2 PM1..PM10 kept as written).
struct ControlSolid {
    bool given = false;
    int esort = 0, fmatrx = 0, niptets = 4, swlocl = 1, psfail = 0;
    real_t t10jtol = 0;
    int icoh = 0, tet13k = 0;
    std::array<int, 10> pm{};
};

// *CONTROL_ENERGY (1: not computed, 2: computed and in the energy balance).
struct ControlEnergy {
    bool given = false;
    int hgen = 1, rwen = 2, slnten = 1, rylen = 1, irgen = 2, maten = 1, drlen = 1, disen = 1;
};

// *CONTROL_DAMPING (LS-DYNA's older name of *CONTROL_DYNAMIC_RELAXATION); 0: LS-DYNA's default.
struct ControlDamping {
    bool given = false;
    int nrcyck = 250;
    real_t drtol = 0.001, drfctr = 0.995, drterm = 0, tssfdr = 0;
    int irelal = 0;
    real_t edttl = 0.04;
    int idrflg = 0;
};

// *MAT_PLASTIC_KINEMATIC (003), *MAT_PIECEWISE_LINEAR_PLASTICITY (024), *MAT_NULL (009): read and
// checked, not yet simulated (DESIGN.md section 5, a later phase: bone, sheet metal, contact
// skins). A part using one has no law (Part::material is k_no_index) and `myodyn run` refuses the
// deck (exit 3), naming the keyword.
struct UnsimulatedMaterial {
    id_t id = 0;
    std::string keyword;                     // full name, e.g. "MAT_PIECEWISE_LINEAR_PLASTICITY"
    std::vector<std::vector<real_t>> cards;  // field values card by card (a blank field: its default)
    SourceLoc loc;
};

// A *MAT_ or *SECTION_ keyword block myodyn does not read (an unknown keyword, or one whose
// options it refuses), kept as text so that io::write_deck can write the parts that use it; the
// compile step reports it as unsupported each time it is read.
struct UnreadKeyword {
    std::string keyword;             // the keyword line without '*', format suffix included ("SECTION_BEAM +")
    std::vector<std::string> cards;  // its card lines as read, the ID field holding the resolved id
    id_t id = 0;
    SourceLoc loc;
};

// *DAMPING_GLOBAL: mass-weighted nodal damping.
struct GlobalDamping {
    index_t curve = k_no_index;          // LCID (damping vs time); k_no_index: constant VALDMP
    real_t valdmp = 0;                   // VALDMP [1/time]
    std::array<real_t, 6> scale{};       // STX STY STZ SRX SRY SRZ
};

// A compiled expression or function body (*PARAMETER_EXPRESSION, *DEFINE_CURVE_FUNCTION,
// *DEFINE_FUNCTION): stack bytecode built by io/expression.hpp and run by io::run_program, which
// never allocates. Slots 0..n_args-1 are the arguments; the other slots are locals, which keep
// their value from one call to the next (LS-DYNA *DEFINE_FUNCTION semantics).
enum class OpCode : std::uint8_t {
    constant,       // push constants[a]
    load,           // push slots[a]
    store,          // slots[a] = pop()
    store_int,      // slots[a] = trunc(pop()) (an int local)
    add, sub, mul, div, pow, neg,
    div_int,        // C division of two ints: trunc(a / b) (a and b hold integral values)
    less, less_equal, greater, greater_equal, equal, not_equal,
    logical_and, logical_or, logical_not,
    call_math,      // a = MathFunction, b = argument count
    call_external,  // a = index into Program::externals, b = argument count
    jump,           // pc = a
    jump_if_false,  // if pop() == 0: pc = a
    ret,            // return pop()
};

enum class MathFunction : std::uint8_t {
    sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, log10, sqrt, abs,
    min, max, pow, mod, sign, floor, ceil, trunc, round
};

struct Instruction {
    OpCode op = OpCode::ret;
    std::int32_t a = 0;
    std::int32_t b = 0;
};

// What an external name of a Program refers to, set when the deck is compiled.
struct ExternalLink {
    enum class Kind : std::uint8_t { curve, curve_function, function, tabulated_function };
    Kind kind = Kind::curve;
    index_t index = k_no_index;  // into Model::curves / curve_functions / functions / tabulated_functions
};

struct Program {
    std::vector<Instruction> code;
    std::vector<real_t> constants;
    std::vector<std::string> slot_names;  // (n_slots) arguments first, then locals
    int n_args = 0;
    int max_stack = 0;                    // operand stack depth run_program needs
    // Names this program calls that are not math functions (curves "LC12", *DEFINE_FUNCTIONs);
    // the caller links them to curve / function indices.
    std::vector<std::string> externals;
    std::vector<int> external_args;       // (externals.size()) argument count of each
    std::vector<ExternalLink> links;      // (externals.size()) resolved targets
    int n_slots() const { return static_cast<int>(slot_names.size()); }
};

// *DEFINE_FUNCTION: a C-like function of its arguments, with persistent locals.
struct Function {
    id_t id = 0;
    std::string name;      // the C name, e.g. "ode28990210"
    std::string heading;
    std::string source;    // the body as written
    Program program;
    SourceLoc loc;
};

// *DEFINE_FUNCTION_TABULATED: a named piecewise-linear function of one argument.
struct TabulatedFunction {
    id_t id = 0;
    std::string name;
    Curve table;
    SourceLoc loc;
};

// *DEFINE_CURVE_FUNCTION: curve value y(t) = SFO * (expr(t / SFA - OFFA) + OFFO), the same
// scaling a *DEFINE_CURVE point (a, o) -> (SFA (a + OFFA), SFO (o + OFFO)) gets.
// Externals of the program: "LCn" (curve n at TIME) or *DEFINE_FUNCTION names.
struct CurveFunction {
    id_t id = 0;
    std::string source;
    Program program;       // one argument: TIME
    real_t sfa = 1, sfo = 1, offa = 0, offo = 0;
    int sidr = 0, dattyp = 0;  // as read (only SIDR 0/2, DATTYP 0 are simulated; see Curve)
    SourceLoc loc;
};

struct Model {
    std::string title;
    std::string deck_path;

    std::vector<id_t> node_ids;      // (n_nodes) deck ids, ascending
    std::vector<real_t> x0;          // (n_nodes x 3) reference coordinates
    std::vector<real_t> v0;          // (n_nodes x 3) initial velocity

    std::vector<Material> materials;
    std::vector<Section> sections;
    std::vector<Part> parts;
    std::vector<ElementBlock> blocks;
    std::vector<Curve> curves;
    NodeGather gather;
    index_t n_corners = 0;

    std::vector<NodalConstraint> constraints;
    std::vector<BodyLoad> body_loads;
    std::vector<NodalLoad> nodal_loads;
    std::vector<PrescribedMotion> prescribed_motions;  // *BOUNDARY_PRESCRIBED_MOTION_NODE/_SET, per node and dof

    ControlSettings control;
    ControlContact control_contact;
    OutputRequests output;

    // Rigid bodies (*MAT_RIGID parts, nodal rigid bodies), rigid walls and contact interfaces
    // (docs/contact.md); all empty when the deck has none.
    rigid::RigidSystem rigid;
    std::vector<contact::RigidWall> rigid_walls;
    contact::ContactSystem contact;

    // Functions read from the deck (their physics use comes with the features that call them).
    std::vector<Function> functions;
    std::vector<TabulatedFunction> tabulated_functions;
    std::vector<CurveFunction> curve_functions;

    // Read, not yet simulated (see above).
    ShellElements shells;
    DiscreteElements discretes;
    std::vector<ElementSet> shell_sets, solid_sets;
    ControlSolid control_solid;
    ControlEnergy control_energy;
    ControlDamping control_damping;
    std::vector<GlobalDamping> global_damping;
    std::vector<UnsimulatedMaterial> unsimulated_materials;
    std::vector<UnreadKeyword> unread_materials, unread_sections;  // not read at all (see UnreadKeyword)

    index_t n_nodes() const { return static_cast<index_t>(node_ids.size()); }
    index_t n_elements() const;
    // Dense index of a deck node id, or k_no_index.
    index_t find_node(id_t id) const;
    // (block, element-in-block) of a deck element id, or {k_no_index, k_no_index}.
    std::pair<index_t, index_t> find_element(id_t id) const;
};

// Builds model.gather and the blocks' first_corner from the block connectivity.
void build_node_gather(Model& model);

}  // namespace myodyn
