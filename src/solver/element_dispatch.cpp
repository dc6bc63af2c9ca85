#include "solver/element_dispatch.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "element/hex8.hpp"
#include "element/tet4.hpp"
#include "element/tet4_hyper.hpp"
#include "element/tet4_nodal_pressure.hpp"
#include "element/truss.hpp"
#include "element/truss_muscle.hpp"
#include "solver/muscle_damping.hpp"
#include "material/elastic.hpp"
#include "solver/function_drives.hpp"

namespace myodyn::solver {

namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }

// Below these sizes the ELFORM 13 passes run on one thread (as the solver's own loops).
constexpr index_t k_parallel_min_nodes = 16384;
constexpr std::size_t k_parallel_min_tasks = 2;

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

const Curve* curve_or_null(const Model& m, index_t c) { return c == k_no_index ? nullptr : &m.curves[us(c)]; }

[[noreturn]] void refuse(const Model& m, const ElementBlock& b, const char* why) {
    const Part& p = m.parts[us(b.part)];
    const Material& mat = m.materials[us(p.material)];
    throw InputError(p.loc, "PART", "MID",
                     fmt::format("part {} has {} elements with material {} (*{}): {}", p.id, to_string(b.type), mat.id,
                                 mat.keyword, why));
}

const MaterialLaw& law_of(const Model& m, const ElementBlock& b) {
    return m.materials[us(m.parts[us(b.part)].material)].law;
}

int elform_of(const Model& m, const ElementBlock& b) {
    const Part& p = m.parts[us(b.part)];
    return p.section == k_no_index ? 0 : m.sections[us(p.section)].elform;
}

bool is_hyperelastic(const MaterialLaw& law) {
    return !std::holds_alternative<ElasticMaterial>(law) && !std::holds_alternative<MuscleMaterial>(law) &&
           !std::holds_alternative<RigidMaterial>(law);
}

// tet4 ELFORM 13 with a hyperelastic law: the blocks that take part in the nodal averaging.
bool is_nodal_pressure_block(const Model& m, const ElementBlock& b) {
    return b.type == ElementType::tet4 && elform_of(m, b) == 13 && is_hyperelastic(law_of(m, b));
}

index_t law_history_size(const MaterialLaw& law) {
    return std::visit(Overloaded{[](const ElasticMaterial&) { return index_t{0}; },
                                 [](const MuscleMaterial&) { return index_t{0}; },
                                 [](const RigidMaterial&) { return index_t{0}; },
                                 [](const auto& x) { return x.history_size(); }},
                      law);
}

// The step input of a part: its *HOURGLASS Q1/Q2 override *CONTROL_BULK_VISCOSITY.
element::StepInput part_input(const Part& p, const element::StepInput& in) {
    element::StepInput out = in;
    if (p.bulk_q1 >= 0) out.bulk_q1 = p.bulk_q1;
    if (p.bulk_q2 >= 0) out.bulk_q2 = p.bulk_q2;
    return out;
}

void initialise_hex_block(const Model& m, const ElementBlock& blk, BlockState& bs, const MaterialLaw& law, real_t rho,
                          std::span<real_t> node_mass) {
    const std::size_t ne = us(blk.n_elements);
    const int elform = elform_of(m, blk);
    if (elform != 1 && elform != 2)
        refuse(m, blk, "hexahedra need *SECTION_SOLID ELFORM 1 or 2");
    if (std::holds_alternative<MuscleMaterial>(law)) refuse(m, blk, "*MAT_156 is for truss elements only");
    bs.reference = element::hex8_reference_volumes(m, blk);
    element::hex8_add_lumped_mass(blk, bs.reference, rho, node_mass);
    for (std::size_t e = 0; e < ne; ++e) bs.mass[e] = rho * bs.reference[e];
    bs.stress.assign(6 * ne, 0);
    bs.bulk_q.assign(ne, 0);
    if (elform == 2) bs.point_stress.assign(48 * ne, 0);
    if (has_hourglass_control(m, blk)) bs.hourglass_energy.assign(ne, 0);  // per-element work, for output
    const Part& part = m.parts[us(blk.part)];
    if (std::holds_alternative<ElasticMaterial>(law)) {
        const element::HourglassControl hg{part.hourglass_ihq, part.hourglass_qm};
        if (elform == 1 && hg.stiffness()) bs.hourglass.assign(12 * ne, 0);
        return;
    }
    if (elform == 1) bs.grad0 = element::hex8_reference_cache(m, blk);  // reference dV0/dc0, c0_4..7
    // History per element (ELFORM 1) or per Gauss point (ELFORM 2).
    bs.history.assign(ne * (elform == 2 ? 8u : 1u) * us(law_history_size(law)), 0);
}

}  // namespace

bool has_hourglass_control(const Model& m, const ElementBlock& b) {
    if (b.type != ElementType::hex8 || elform_of(m, b) != 1) return false;
    const MaterialLaw& law = law_of(m, b);
    return !std::holds_alternative<RigidMaterial>(law) && !std::holds_alternative<MuscleMaterial>(law);
}

real_t material_density(const MaterialLaw& law) {
    return std::visit(Overloaded{[](const ElasticMaterial& x) { return x.density; },
                                 [](const MuscleMaterial& x) { return x.params.ro / x.params.initial_stretch(); },
                                 [](const RigidMaterial& x) { return x.density; },
                                 [](const auto& x) { return x.density; }},
                      law);
}

void initialise_block(const Model& m, index_t b, State& s, std::span<real_t> node_mass) {
    const ElementBlock& blk = m.blocks[us(b)];
    BlockState& bs = s.blocks[us(b)];
    const Part& part = m.parts[us(blk.part)];
    const MaterialLaw& law = m.materials[us(part.material)].law;
    const real_t rho = material_density(law);
    const std::size_t ne = us(blk.n_elements);
    bs.added_mass.assign(ne, 0);
    bs.mass.resize(ne);
    if (std::holds_alternative<RigidMaterial>(law)) {
        // A rigid part's elements only give their nodes a lumped mass (used by contact stiffness
        // and rigid-wall penalties); the body itself moves with rigid::RigidSystem. Solids keep a
        // zero stress for output.
        if (blk.type == ElementType::tet4) {
            bs.reference = element::tet4_reference_volumes(m, blk);
            element::tet4_add_lumped_mass(blk, bs.reference, rho, node_mass);
            for (std::size_t e = 0; e < ne; ++e) bs.mass[e] = rho * bs.reference[e];
            bs.stress.assign(6 * ne, 0);
        } else if (blk.type == ElementType::hex8) {
            bs.reference = element::hex8_reference_volumes(m, blk);
            element::hex8_add_lumped_mass(blk, bs.reference, rho, node_mass);
            for (std::size_t e = 0; e < ne; ++e) bs.mass[e] = rho * bs.reference[e];
            bs.stress.assign(6 * ne, 0);
        } else {
            const real_t area = m.sections[us(part.section)].area;
            bs.reference = element::truss_reference_lengths(m, blk);
            element::truss_add_lumped_mass(blk, bs.reference, rho, area, node_mass);
            for (std::size_t e = 0; e < ne; ++e) bs.mass[e] = rho * area * bs.reference[e];
        }
        return;
    }
    if (blk.type == ElementType::hex8) {
        initialise_hex_block(m, blk, bs, law, rho, node_mass);
        return;
    }
    if (blk.type == ElementType::tet4) {
        if (std::holds_alternative<MuscleMaterial>(law)) refuse(m, blk, "*MAT_156 is for truss elements only");
        if (elform_of(m, blk) == 13 && std::holds_alternative<ElasticMaterial>(law))
            refuse(m, blk, "ELFORM 13 (nodal-pressure tetrahedron) runs the hyperelastic laws only");
        bs.reference = element::tet4_reference_volumes(m, blk);
        bs.stress.assign(6 * ne, 0);
        bs.bulk_q.assign(ne, 0);
        element::tet4_add_lumped_mass(blk, bs.reference, rho, node_mass);
        for (std::size_t e = 0; e < ne; ++e) bs.mass[e] = rho * bs.reference[e];
        if (!std::holds_alternative<ElasticMaterial>(law)) {
            bs.grad0 = element::tet4_reference_gradients(m, blk);
            bs.history.assign(ne * us(law_history_size(law)), 0);
        }
        return;
    }
    // Trusses.
    const real_t area = m.sections[us(part.section)].area;
    bs.reference = element::truss_reference_lengths(m, blk);
    bs.stress.assign(ne, 0);
    if (const auto* mm = std::get_if<MuscleMaterial>(&law)) {
        // Mass RO A l_orig = (RO/SNO) A L(t=0).
        element::truss_add_lumped_mass(blk, bs.reference, rho, area, node_mass);
        bs.muscle.assign(ne * us(element::k_muscle_fields), 0);
        (void)mm;
    } else if (std::holds_alternative<ElasticMaterial>(law)) {
        element::truss_add_lumped_mass(blk, bs.reference, rho, area, node_mass);
    } else {
        refuse(m, blk, "this law is for solid elements only");
    }
    for (std::size_t e = 0; e < ne; ++e) bs.mass[e] = rho * area * bs.reference[e];
}

void prepare_runtime_laws(const Model& m, Workspace& ws) {
    ws.muscle_laws.assign(m.blocks.size(), std::nullopt);
    for (std::size_t b = 0; b < m.blocks.size(); ++b) {
        const Part& part = m.parts[us(m.blocks[b].part)];
        const auto* mm = std::get_if<MuscleMaterial>(&m.materials[us(part.material)].law);
        if (mm == nullptr) continue;
        material::Mat156 law;
        law.params = mm->params;
        law.curves = {curve_or_null(m, mm->sfr_curve), curve_or_null(m, mm->svs_curve), curve_or_null(m, mm->svr_curve),
                      curve_or_null(m, mm->ssp_curve)};
        law.activation = mm->alm_function != k_no_index ? function_activation(m, ws, mm->alm_function)  // solver/function_drives.hpp
                                                        : material::mat156_activation(mm->params, curve_or_null(m, mm->alm_curve));
        if (const auto err = law.validate()) {
            const Material& mat = m.materials[us(part.material)];
            throw InputError(mat.loc, "MAT_MUSCLE", err->field, err->message);
        }
        ws.muscle_laws[b] = law;
    }
    // ELFORM 13: reference nodal volumes V0_b of the nodal-pressure elements (once per run).
    ws.corner_value.clear();
    ws.node_ref_volume.clear();
    ws.node_j.clear();
    ws.node_p.clear();
    bool any = false;
    for (const ElementBlock& blk : m.blocks) any = any || is_nodal_pressure_block(m, blk);
    if (!any) return;
    const index_t nn = m.n_nodes();
    ws.corner_value.assign(us(m.n_corners), 0);
    ws.node_ref_volume.assign(us(nn), 0);
    ws.node_j.assign(us(nn), 1);
    ws.node_p.assign(us(nn), 0);
    for (const ElementBlock& blk : m.blocks)
        if (is_nodal_pressure_block(m, blk))
            element::tet4np_corner_reference_volumes(blk, element::tet4_reference_volumes(m, blk),
                                                     ws.corner_value.data() + us(blk.first_corner));
    element::gather_nodal_ratio(m.gather, ws.corner_value.data(), nullptr, 0, ws.node_ref_volume.data(), 0, nn);
}

void nodal_pressure_volumes(const Model& m, State& s, Workspace& ws, const element::StepInput& in) {
    if (ws.node_ref_volume.empty()) return;
    const std::size_t n_tasks = ws.tasks.size();
#pragma omp parallel for schedule(static) if (n_tasks >= k_parallel_min_tasks)
    for (std::size_t i = 0; i < n_tasks; ++i) {
        const ElementTask& t = ws.tasks[i];
        const ElementBlock& b = m.blocks[us(t.block)];
        ws.task_diag[i] = Diagnostics{};
        if (!is_nodal_pressure_block(m, b)) continue;
        ws.task_diag[i] = element::tet4np_corner_volumes(b, in, t.first, t.last,
                                                         ws.corner_value.data() + us(b.first_corner)).diag;
        ws.task_diag[i].block = t.block;
    }
    for (std::size_t i = 0; i < n_tasks; ++i)
        if (s.diag.failure == Failure::none && ws.task_diag[i].failure != Failure::none) s.diag = ws.task_diag[i];
    const index_t nn = m.n_nodes();
    // Nodes of no ELFORM 13 element keep J = 1 (their slots are not read).
#pragma omp parallel for schedule(static) if (nn >= k_parallel_min_nodes)
    for (index_t c = 0; c < nn; c += 4096)
        element::gather_nodal_ratio(m.gather, ws.corner_value.data(), ws.node_ref_volume.data(), 1.0,
                                    ws.node_j.data(), c, std::min(nn, c + 4096));
}

void nodal_pressure_forces(const Model& m, State& s, Workspace& ws, const element::StepInput& in) {
    if (ws.node_ref_volume.empty()) return;
    const index_t nn = m.n_nodes();
#pragma omp parallel for schedule(static) if (nn >= k_parallel_min_nodes)
    for (index_t c = 0; c < nn; c += 4096)
        element::gather_nodal_ratio(m.gather, ws.corner_value.data(), ws.node_ref_volume.data(), 0.0,
                                    ws.node_p.data(), c, std::min(nn, c + 4096));
    const std::size_t n_tasks = ws.tasks.size();
#pragma omp parallel for schedule(static) if (n_tasks >= k_parallel_min_tasks)
    for (std::size_t i = 0; i < n_tasks; ++i) {
        const ElementTask& t = ws.tasks[i];
        const ElementBlock& b = m.blocks[us(t.block)];
        if (!is_nodal_pressure_block(m, b)) continue;
        const element::RangeResult r =
            element::tet4np_pressure_forces(b, s.blocks[us(t.block)], part_input(m.parts[us(b.part)], in),
                                            ws.node_p.data(), t.first, t.last,
                                            ws.corner_force.data() + 3 * us(b.first_corner));
        ws.task_internal[i] += r.internal_work;
        if (ws.task_diag[i].failure == Failure::none && r.diag.failure != Failure::none) {
            ws.task_diag[i] = r.diag;
            ws.task_diag[i].block = t.block;
        }
    }
}

element::RangeResult compute_task_forces(const Model& m, State& s, Workspace& ws, const ElementTask& t,
                                         const element::StepInput& step) {
    const ElementBlock& b = m.blocks[us(t.block)];
    BlockState& bs = s.blocks[us(t.block)];
    real_t* corner = ws.corner_force.data() + 3 * us(b.first_corner);
    real_t* dt = ws.elem_dt[us(t.block)].data();
    const Part& part = m.parts[us(b.part)];
    const MaterialLaw& law = m.materials[us(part.material)].law;
    if (std::holds_alternative<RigidMaterial>(law)) {
        // No deformation, no stress, no step limit: the corner forces stay zero.
        for (index_t e = t.first; e < t.last; ++e) dt[us(e)] = std::numeric_limits<real_t>::infinity();
        return element::RangeResult{};
    }
    if (b.type == ElementType::truss) {
        const real_t area = m.sections[us(part.section)].area;
        if (const auto* e = std::get_if<ElasticMaterial>(&law))
            return element::truss_elastic_forces(b, e->young, e->density, area, bs, step, t.first, t.last, corner, dt);
        element::MuscleStepInput mi{s.mass.data(), s.time};
        if (ws.muscle_damping) ws.muscle_damping->bind(t.block, mi);
        return element::truss_muscle_forces(b, *ws.muscle_laws[us(t.block)], area, bs, bs.muscle_state, step, mi,
                                            t.first, t.last, corner, dt);
    }
    const element::StepInput in = part_input(part, step);
    const int elform = elform_of(m, b);
    if (b.type == ElementType::hex8) {
        const element::HexArrays arr{m.x0.data(), bs.hourglass.empty() ? nullptr : bs.hourglass.data(),
                                     bs.point_stress.empty() ? nullptr : bs.point_stress.data(),
                                     bs.hourglass_energy.empty() ? nullptr : bs.hourglass_energy.data()};
        const element::HourglassControl hg{part.hourglass_ihq, part.hourglass_qm};
        return std::visit(
            Overloaded{[&](const ElasticMaterial& e) {
                           const auto mat = material::ElasticSolid::from(e);
                           if (elform == 2)
                               return element::hex8sri_elastic_forces(b, mat, bs, arr, in, t.first, t.last, corner, dt);
                           return element::hex8_elastic_forces(b, mat, hg, bs, arr, in, t.first, t.last, corner, dt);
                       },
                       [&](const MuscleMaterial&) { return element::RangeResult{}; },
                       [&](const RigidMaterial&) { return element::RangeResult{}; },
                       [&](const auto& hyper) {
                           if (elform == 2)
                               return element::hex8sri_hyperelastic_forces(b, hyper, bs, arr, in, t.first, t.last,
                                                                           corner, dt);
                           return element::hex8_hyperelastic_forces(b, hyper, hg, bs, arr, in, t.first, t.last, corner,
                                                                    dt);
                       }},
            law);
    }
    return std::visit(
        Overloaded{[&](const ElasticMaterial& e) {
                       return element::tet4_elastic_forces(b, material::ElasticSolid::from(e), bs, in, t.first, t.last,
                                                           corner, dt);
                   },
                   [&](const MuscleMaterial&) { return element::RangeResult{}; },
                   [&](const RigidMaterial&) { return element::RangeResult{}; },
                   [&](const auto& hyper) {
                       if (elform == 13)
                           return element::tet4np_stress_forces(b, hyper, bs, in, ws.node_j.data(), t.first, t.last,
                                                                corner, ws.corner_value.data() + us(b.first_corner),
                                                                dt);
                       return element::tet4_hyperelastic_forces(b, hyper, bs, in, t.first, t.last, corner, dt);
                   }},
        law);
}

}  // namespace myodyn::solver
