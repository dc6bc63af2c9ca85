#include "build/muscle_builder.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "io/write_deck.hpp"
#include "material/hyperelastic_common.hpp"

namespace myodyn::build {

namespace {

real_t distance(const Point& a, const Point& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

std::string id_list_cards(const std::vector<index_t>& nodes, id_t node_base) {
    std::string s;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        s += fmt::format("{:>10}", node_base + nodes[i] + 1);
        if (i % 8 == 7 || i + 1 == nodes.size()) s += "\n";
    }
    return s;
}

std::string ogden_card(id_t mid, const PassiveTissue& p, const std::string& title) {
    const auto r = [](real_t v) { return format_fixed_field(v, 10); };
    std::string s = fmt::format("*MAT_OGDEN_RUBBER_TITLE\n{}\n", title);
    s += "$#     mid        ro        pr         n        nv         g      sigf       ref\n";
    s += fmt::format("{:>10}{}{}{:>10}\n", mid, r(p.density), r(p.poisson), 0);
    s += "$#     mu1       mu2 ...\n";
    for (real_t m : p.mu) s += r(m);
    s += "\n$#  alpha1    alpha2 ...\n";
    for (real_t a : p.alpha) s += r(a);
    return s + "\n";
}

// *MAT_SIMPLIFIED_RUBBER/FOAM from the Ogden set's uniaxial response (see PassiveLaw).
std::string mat181_cards(id_t mid, id_t curve, const PassiveTissue& p, const std::string& title) {
    real_t shear = 0;
    for (std::size_t j = 0; j < p.mu.size(); ++j) shear += 0.5 * p.mu[j] * p.alpha[j];
    const real_t km = material::bulk_from_poisson(shear, p.poisson);
    // io::card_line: every real in its shortest exact form (free format if it does not fit).
    std::string s = fmt::format("*MAT_SIMPLIFIED_RUBBER/FOAM_TITLE\n{}\n", title);
    s += "$#     mid        ro        km        mu\n";
    s += io::card_line({io::int_field(mid), io::real_field(p.density), io::real_field(km), io::real_field(0.0)}) + "\n";
    s += "$#     sgl        sw        st      lcid\n";
    s += io::card_line({io::real_field(1.0), io::real_field(1.0), io::real_field(1.0), io::int_field(curve)}) + "\n";
    CurvePoints c;
    constexpr int n = 100;  // points each side of lambda = 1: ln lambda steps 7e-5 (at 1) to 0.014 (ends)
    for (int k = -n; k <= n; ++k) {
        const real_t u = static_cast<real_t>(k) / n;
        const real_t lambda = std::exp(std::log(2.0) * u * std::fabs(u));
        real_t nominal = 0;
        for (std::size_t j = 0; j < p.mu.size(); ++j)
            nominal += p.mu[j] * (std::pow(lambda, p.alpha[j] - 1) - std::pow(lambda, -0.5 * p.alpha[j] - 1));
        c.x.push_back(lambda - 1);
        c.y.push_back(nominal);
    }
    return s + define_curve_keyword(curve, c, title + " uniaxial force-deflection");
}

std::string points_cards(const std::vector<std::pair<real_t, real_t>>& points) {
    std::string s;
    for (const auto& [x, y] : points) s += fmt::format("{:.17g},{:.17g}\n", x, y);
    return s;
}

// First-order excitation -> activation filter (see ActiveFibres::excitation_curve): the excitation
// u(t) as a *DEFINE_FUNCTION_TABULATED (id c), the filter as a *DEFINE_FUNCTION whose locals
// persist between calls (c + 1), called once per cycle by the *DEFINE_CURVE_FUNCTION c + 2, and
// clamped to [0, 1] by c + 3, the ALM curve.
std::string excitation_filter_cards(id_t c, const ActiveFibres& a) {
    std::string s = fmt::format("*DEFINE_FUNCTION_TABULATED\n{}\nexcitation{}\n", c, c) + points_cards(a.excitation_curve);
    s += fmt::format(
        "*DEFINE_FUNCTION\n{0}\n"
        "float activation{0}(float u, float tau_a, float tau_d, float now)\n"
        "{{\n  float act, last, h, tau;\n  h = now - last;\n  last = now;\n"
        "  tau = tau_a;\n  if (u < act) tau = tau_d;\n  act = act + h*(u - act)/tau;\n  return act;\n}}\n",
        c + 1);
    s += fmt::format("*DEFINE_CURVE_FUNCTION\n{}\nactivation{}(excitation{}(TIME),{:.17g},{:.17g},TIME)\n", c + 2, c + 1,
                     c, a.tau_act, a.tau_deact);
    s += fmt::format("*DEFINE_CURVE_FUNCTION\n{}\nMIN(MAX(LC{},0.0),1.0)\n", c + 3, c + 2);
    return s;
}

}  // namespace

PassiveTissue passive_tissue_preset(std::string_view name) {
    PassiveTissue p;  // defaults are the VIVA+ set
    if (name == "viva") return p;
    if (name == "bosboom") {
        // Bosboom et al. 2001: W = 2 mu / alpha^2 (sum lambda_i^alpha - 3), mu = 15.6 kPa the initial
        // shear modulus; LS-DYNA's W = sum MU_j / ALPHA_j (...) so MU1 = 2 mu / alpha.
        constexpr real_t shear = 15.6e-6, alpha = 21.4;  // GPa, -
        p.mu = {2.0 * shear / alpha};
        p.alpha = {alpha};
        p.source = "Bosboom et al. 2001 transverse-compression Ogden set";
        return p;
    }
    throw std::runtime_error(fmt::format("unknown passive tissue set '{}': use viva or bosboom", name));
}

real_t tendon_radius_for_force(real_t peak_force) {
    return std::sqrt(peak_force / (std::numbers::pi * k_tendon_stress_at_peak_force));
}

FusiformShape fusiform_with_tendons(real_t length, real_t max_radius, real_t end_radius, real_t tendon_origin,
                                    real_t tendon_insertion) {
    if (!(tendon_origin >= 0) || !(tendon_insertion >= 0))
        throw std::runtime_error(fmt::format("tendon lengths must be zero or positive, got {} mm (origin) and {} mm "
                                             "(insertion)",
                                             tendon_origin, tendon_insertion));
    if (!(tendon_origin + tendon_insertion < length))
        throw std::runtime_error(fmt::format("the tendons ({} + {} = {} mm) are as long as the muscle ({} mm) or longer: "
                                             "no belly is left",
                                             tendon_origin, tendon_insertion, tendon_origin + tendon_insertion, length));
    FusiformShape s{length - tendon_origin - tendon_insertion, max_radius, end_radius, 0.75};
    s.tendon_origin = tendon_origin;
    s.tendon_insertion = tendon_insertion;
    return s;
}

namespace {

// The belly's tets as a mesh of their own (node indices local), and the global index of each
// local node.
TetMesh belly_submesh(const TetMesh& mesh, std::vector<index_t>& global_of_local) {
    std::vector<index_t> local(mesh.nodes.size(), -1);
    TetMesh belly;
    for (std::size_t e = 0; e < mesh.tets.size(); ++e)
        if (mesh.region[e] == TetRegion::belly)
            for (index_t n : mesh.tets[e]) local[n] = 0;
    global_of_local.clear();
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
        if (local[i] == 0) {
            local[i] = static_cast<index_t>(belly.nodes.size());
            belly.nodes.push_back(mesh.nodes[i]);
            global_of_local.push_back(static_cast<index_t>(i));
        }
    for (std::size_t e = 0; e < mesh.tets.size(); ++e)
        if (mesh.region[e] == TetRegion::belly) {
            auto t = mesh.tets[e];
            for (auto& n : t) n = local[n];
            belly.tets.push_back(t);
        }
    return belly;
}

// Fibres along the belly only, from junction disc to junction disc (nodes within 1e-6 of the belly
// length of each disc: on it), in the indices of the whole mesh; the junction nodes too.
std::vector<Fibre> trace_belly_fibres(const MuscleSpec& spec, BuiltMuscle& out) {
    std::vector<index_t> global;
    const TetMesh belly = belly_submesh(out.mesh, global);
    const FusiformShape& f = spec.fusiform;
    const Point start{0, 0, f.tendon_origin}, end{0, 0, f.tendon_origin + f.length};
    FibreOptions options = spec.fibres;
    if (!(options.end_tolerance > 0)) options.end_tolerance = 1e-6 * f.length;
    std::vector<Fibre> fibres = trace_fibres(belly, start, end, options);
    for (auto& fibre : fibres)
        for (auto& n : fibre.nodes) n = global[n];
    const MuscleEnds junction = find_ends(belly, start, end, 1e-6 * f.length);
    for (index_t n : junction.origin) out.junctions[0].push_back(global[n]);
    for (index_t n : junction.insertion) out.junctions[1].push_back(global[n]);
    return fibres;
}

}  // namespace

BuiltMuscle build_muscle(MuscleSpec& spec) {
    if (!(spec.peak_force > 0))
        throw std::runtime_error(fmt::format("muscle '{}': peak isometric force must be positive, got {}", spec.name,
                                             spec.peak_force));
    if (!(spec.active.sigma0 > 0))
        throw std::runtime_error(fmt::format("muscle '{}': peak isometric stress must be positive (a PCSA of zero?)",
                                             spec.name));
    if (!spec.active.excitation_curve.empty() && !(spec.active.tau_act > 0 && spec.active.tau_deact > 0))
        throw std::runtime_error(fmt::format("muscle '{}': activation time constants must be positive, got {} and {}",
                                             spec.name, spec.active.tau_act, spec.active.tau_deact));
    if (spec.passive.mu.empty() || spec.passive.mu.size() != spec.passive.alpha.size())
        throw std::runtime_error(fmt::format("muscle '{}': Ogden needs as many mu as alpha values", spec.name));
    const bool tendons = spec.surface_triangles.empty() && spec.fusiform.has_tendons();
    if (tendons && !(spec.tendon.young > 0 && spec.tendon.density > 0 && spec.tendon.poisson >= 0 &&
                     spec.tendon.poisson < 0.5))
        throw std::runtime_error(fmt::format("muscle '{}': tendon needs E > 0, density > 0 and 0 <= PR < 0.5, got E {} "
                                             "GPa, density {} kg/mm^3, PR {}",
                                             spec.name, spec.tendon.young, spec.tendon.density, spec.tendon.poisson));
    BuiltMuscle out;
    if (spec.surface_triangles.empty()) {
        out.mesh = mesh_fusiform(spec.fusiform, spec.element_size);
        spec.origin = {0, 0, 0};
        spec.insertion = {0, 0, tendons ? spec.fusiform.total_length() : spec.fusiform.length};
    } else {
        if (distance(spec.origin, spec.insertion) <= 0)
            throw std::runtime_error(fmt::format("muscle '{}': origin and insertion coincide", spec.name));
        out.mesh = mesh_closed_surface(spec.surface_vertices, spec.surface_triangles, spec.element_size);
    }
    out.fibres = tendons ? trace_belly_fibres(spec, out) : trace_fibres(out.mesh, spec.origin, spec.insertion, spec.fibres);
    out.ends = find_ends(out.mesh, spec.origin, spec.insertion, spec.fibres.end_tolerance);
    for (std::size_t e = 0; e < out.mesh.region.size(); ++e) {
        const auto region = out.mesh.region[e];
        if (region == TetRegion::belly) continue;
        const int k = region == TetRegion::origin_tendon ? 0 : 1;
        const auto& t = out.mesh.tets[e];
        ++out.n_tendon_tets[k];
        out.tendon_volume[k] += tet_volume(out.mesh.nodes[t[0]], out.mesh.nodes[t[1]], out.mesh.nodes[t[2]], out.mesh.nodes[t[3]]);
    }
    // Every fibre crosses every cross-section once, so N fibres of area A at the pennation angle
    // phi carry N A sigma0 cos(phi) along the line of action there: that is the muscle's F0.
    out.fibre_area = spec.peak_force / (static_cast<real_t>(out.fibres.size()) * spec.active.sigma0 *
                                        std::cos(spec.fibres.pennation_deg * std::numbers::pi / 180));
    out.quality = measure_quality(out.mesh);
    for (const auto& f : out.fibres)
        for (std::size_t k = 0; k + 1 < f.nodes.size(); ++k) {
            out.fibre_volume += out.fibre_area * distance(out.mesh.nodes[f.nodes[k]], out.mesh.nodes[f.nodes[k + 1]]);
            ++out.n_trusses;
        }
    return out;
}

std::string muscle_keywords(const MuscleSpec& spec, const BuiltMuscle& b, const IdBase& base) {
    const id_t tissue = base.part + 1, fibre = base.part + 2, tendon = base.part + 3;
    const std::size_t n_tendon_tets = b.n_tendon_tets[0] + b.n_tendon_tets[1];
    std::string s = fmt::format("$ muscle '{}': {} nodes, {} tets (part {}), {} fibres of {} trusses (part {})\n",
                                spec.name, b.mesh.nodes.size(), b.mesh.tets.size() - n_tendon_tets, tissue,
                                b.fibres.size(), b.n_trusses, fibre);
    if (n_tendon_tets > 0)
        s += fmt::format("$ tendons: {} tets (part {}), origin {:.6g} mm and insertion {:.6g} mm long, radius {:.6g} mm\n",
                         n_tendon_tets, tendon, spec.fusiform.tendon_origin, spec.fusiform.tendon_insertion,
                         spec.fusiform.end_radius);
    s += "*NODE\n";
    for (std::size_t i = 0; i < b.mesh.nodes.size(); ++i) {
        const auto& x = b.mesh.nodes[i];
        s += fmt::format("{:>8}{:>16}{:>16}{:>16}\n", base.node + static_cast<id_t>(i) + 1, format_fixed_field(x[0], 16),
                         format_fixed_field(x[1], 16), format_fixed_field(x[2], 16));
    }
    s += fmt::format("*PART\n{} passive tissue\n{:>10}{:>10}{:>10}\n", spec.name, tissue, base.section + 1,
                     base.material + 1);
    s += fmt::format("*SECTION_SOLID\n{:>10}{:>10}\n", base.section + 1, spec.passive.tet_elform);
    const std::string passive_title = spec.name + " passive (" + spec.passive.source + ")";
    s += spec.passive.law == PassiveLaw::mat181 ? mat181_cards(base.material + 1, base.curve + 7, spec.passive, passive_title)
                                                : ogden_card(base.material + 1, spec.passive, passive_title);
    s += fmt::format("*PART\n{} fibres\n{:>10}{:>10}{:>10}\n", spec.name, fibre, base.section + 2, base.material + 2);
    s += fmt::format("*SECTION_BEAM\n{:>10}{:>10}\n{}\n", base.section + 2, 3, format_fixed_field(b.fibre_area, 10));
    HillMat156Card card;
    card.mid = base.material + 2;
    card.ro = spec.active.density;
    card.sno = 1.0;  // the built shape is at optimal length
    card.sigma0 = spec.active.sigma0;
    card.max_strain_rate = spec.active.max_strain_rate;
    card.ssm = spec.active.ssm;
    card.cer = spec.active.cer;
    card.dmp = spec.active.dmp;
    card.svs_curve = base.curve + 1;
    card.svr_curve = base.curve + 2;
    card.shape = spec.active.shape;
    card.alm = spec.active.activation;
    // A negative PIS (the paper's way to make a muscle lengthen) needs SSP > 0: an exponential
    // passive element scaled by a negative PIS would push when stretched.
    card.ssp = spec.active.sigma0 < 0 ? 1.0 : 0.0;
    std::string activation;
    if (!spec.active.excitation_curve.empty()) {
        card.alm = -static_cast<real_t>(base.curve + 6);
        activation = excitation_filter_cards(base.curve + 3, spec.active);
    } else if (!spec.active.activation_curve.empty()) {
        card.alm = -static_cast<real_t>(base.curve + 3);
        CurvePoints p;
        for (const auto& [t, a] : spec.active.activation_curve) {
            p.x.push_back(t);
            p.y.push_back(a);
        }
        // Held after the last time given (curves are extrapolated with their end slope).
        activation = define_curve_keyword(base.curve + 3, p.x.size() >= 2 ? with_flat_ends(p) : p,
                                          spec.name + " activation a(t)");
    }
    s += hill_mat156_keywords(card) + activation;
    if (n_tendon_tets > 0) {
        const auto r = [](real_t v) { return format_fixed_field(v, 10); };
        s += fmt::format("*PART\n{} tendons\n{:>10}{:>10}{:>10}\n", spec.name, tendon, base.section + 3,
                         base.material + 3);
        s += fmt::format("*SECTION_SOLID\n{:>10}{:>10}\n", base.section + 3, 10);
        s += fmt::format("*MAT_ELASTIC_TITLE\n{} tendon ({})\n", spec.name, spec.tendon.source);
        s += "$#     mid        ro         e        pr\n";
        s += fmt::format("{:>10}{}{}{}\n", base.material + 3, r(spec.tendon.density), r(spec.tendon.young),
                         r(spec.tendon.poisson));
    }
    s += "*ELEMENT_SOLID\n";
    for (std::size_t e = 0; e < b.mesh.tets.size(); ++e) {
        const auto& t = b.mesh.tets[e];
        const id_t n4 = base.node + t[3] + 1;
        const bool in_tendon = !b.mesh.region.empty() && b.mesh.region[e] != TetRegion::belly;
        s += fmt::format("{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}\n", base.element + static_cast<id_t>(e) + 1,
                         in_tendon ? tendon : tissue, base.node + t[0] + 1, base.node + t[1] + 1, base.node + t[2] + 1,
                         n4, n4, n4, n4, n4);
    }
    s += "*ELEMENT_BEAM\n";
    id_t eid = base.element + static_cast<id_t>(b.mesh.tets.size());
    for (const auto& f : b.fibres)
        for (std::size_t k = 0; k + 1 < f.nodes.size(); ++k)
            s += fmt::format("{:>8}{:>8}{:>8}{:>8}\n", ++eid, fibre, base.node + f.nodes[k] + 1, base.node + f.nodes[k + 1] + 1);
    s += fmt::format("*SET_NODE_LIST_TITLE\n{} origin\n{:>10}\n", spec.name, base.set + 1);
    s += id_list_cards(b.ends.origin, base.node);
    s += fmt::format("*SET_NODE_LIST_TITLE\n{} insertion\n{:>10}\n", spec.name, base.set + 2);
    s += id_list_cards(b.ends.insertion, base.node);
    return s;
}

std::string muscle_report(const MuscleSpec& spec, const BuiltMuscle& b) {
    const real_t tendon_volume = b.tendon_volume[0] + b.tendon_volume[1];
    const real_t volume_fraction = b.fibre_volume / (b.quality.total_volume - tendon_volume);
    std::string tendons;
    if (b.n_tendon_tets[0] + b.n_tendon_tets[1] > 0) {
        const FusiformShape& f = spec.fusiform;
        const real_t area = std::numbers::pi * f.end_radius * f.end_radius;
        const real_t stress = spec.peak_force / area;  // GPa at F0
        tendons = fmt::format(
            "  tendons: origin {:.6g} mm ({} tets, {:.6g} mm^3), insertion {:.6g} mm ({} tets, {:.6g} mm^3), "
            "radius {:.4g} mm\n"
            "    belly {:.6g} mm; at the peak force the tendons carry {:.4g} MPa, strain {:.3g} % (E {:.4g} GPa)\n",
            f.tendon_origin, b.n_tendon_tets[0], b.tendon_volume[0], f.tendon_insertion, b.n_tendon_tets[1],
            b.tendon_volume[1], f.end_radius, f.length, stress * 1e3, 100 * stress / spec.tendon.young, spec.tendon.young);
    }
    return fmt::format(
        "muscle {}\n"
        "  nodes {}, tetrahedra {} (volume {:.6g} mm^3)\n"
        "  tet quality (mean ratio): min {:.3f}, mean {:.3f}, max {:.3f}\n"
        "  fibres {} ({} trusses) at {:.4g} deg pennation, area {:.6g} mm^2 each, total peak force {:.6g} kN\n"
        "    along the line of action\n"
        "  fibre volume / tissue volume {:.4f} (fibre areas sum to PCSA / cos(pennation); the fibres overlap the tets, as in the paper)\n"
        "  origin nodes {}, insertion nodes {}\n{}",
        spec.name, b.mesh.nodes.size(), b.mesh.tets.size(), b.quality.total_volume, b.quality.min_quality,
        b.quality.mean_quality, b.quality.max_quality, b.fibres.size(), b.n_trusses, spec.fibres.pennation_deg,
        b.fibre_area, b.fibre_area * spec.active.sigma0 * static_cast<real_t>(b.fibres.size()) *
                          std::cos(spec.fibres.pennation_deg * std::numbers::pi / 180),
        volume_fraction, b.ends.origin.size(),
        b.ends.insertion.size(), tendons);
}

}  // namespace myodyn::build
