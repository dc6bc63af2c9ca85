// Field-by-field comparison of two Models read from decks (transform and writer round-trip tests).
// Exact: every real is compared with EXPECT_EQ, i.e. bit for bit (no NaN appears in a valid Model).
#pragma once

#include <gtest/gtest.h>

#include <tuple>
#include <variant>

#include "core/model.hpp"

namespace myodyn::test {

inline void expect_same_law(const MaterialLaw& a, const MaterialLaw& b, id_t mid) {
    ASSERT_EQ(a.index(), b.index()) << "material " << mid;
    if (const auto* x = std::get_if<ElasticMaterial>(&a)) {
        const auto& y = std::get<ElasticMaterial>(b);
        EXPECT_EQ(x->density, y.density);
        EXPECT_EQ(x->young, y.young);
        EXPECT_EQ(x->poisson, y.poisson);
        return;
    }
    if (const auto* x = std::get_if<material::Ogden>(&a)) {
        const auto& y = std::get<material::Ogden>(b);
        ASSERT_EQ(x->n_terms, y.n_terms);
        for (int i = 0; i < x->n_terms; ++i) {
            EXPECT_EQ(x->mu[i], y.mu[i]);
            EXPECT_EQ(x->alpha[i], y.alpha[i]);
        }
        EXPECT_EQ(x->shear, y.shear);
        EXPECT_EQ(x->bulk, y.bulk) << "material " << mid;
        EXPECT_EQ(x->density, y.density);
        ASSERT_EQ(x->prony.n_terms, y.prony.n_terms);
        for (int i = 0; i < x->prony.n_terms; ++i) {
            EXPECT_EQ(x->prony.g[i], y.prony.g[i]);
            EXPECT_EQ(x->prony.beta[i], y.prony.beta[i]);
        }
        return;
    }
    if (const auto* x = std::get_if<material::HyperelasticRubber>(&a)) {
        const auto& y = std::get<material::HyperelasticRubber>(b);
        EXPECT_EQ(x->c10, y.c10);
        EXPECT_EQ(x->c01, y.c01);
        EXPECT_EQ(x->c11, y.c11);
        EXPECT_EQ(x->c20, y.c20);
        EXPECT_EQ(x->c02, y.c02);
        EXPECT_EQ(x->c30, y.c30);
        EXPECT_EQ(x->bulk, y.bulk) << "material " << mid;
        EXPECT_EQ(x->density, y.density);
        EXPECT_EQ(x->prony.n_terms, y.prony.n_terms);
        return;
    }
    if (const auto* x = std::get_if<material::MooneyRivlin>(&a)) {
        const auto& y = std::get<material::MooneyRivlin>(b);
        EXPECT_EQ(x->a, y.a);
        EXPECT_EQ(x->b, y.b);
        EXPECT_EQ(x->c, y.c);
        EXPECT_EQ(x->d, y.d);
        EXPECT_EQ(x->bulk, y.bulk) << "material " << mid;
        EXPECT_EQ(x->density, y.density);
        return;
    }
    if (const auto* x = std::get_if<MuscleMaterial>(&a)) {
        const auto& y = std::get<MuscleMaterial>(b);
        const auto &p = x->params, &q = y.params;
        for (auto [u, v] : {std::pair{p.ro, q.ro}, {p.sno, q.sno}, {p.srm, q.srm}, {p.pis, q.pis}, {p.ssm, q.ssm},
                            {p.cer, q.cer}, {p.dmp, q.dmp}, {p.alm, q.alm}, {p.sfr, q.sfr}, {p.svs, q.svs},
                            {p.svr, q.svr}, {p.ssp, q.ssp}})
            EXPECT_EQ(u, v) << "material " << mid;
        EXPECT_EQ(x->alm_curve, y.alm_curve);
        EXPECT_EQ(x->sfr_curve, y.sfr_curve);
        EXPECT_EQ(x->svs_curve, y.svs_curve);
        EXPECT_EQ(x->svr_curve, y.svr_curve);
        EXPECT_EQ(x->ssp_curve, y.ssp_curve);
        return;
    }
    if (const auto* x = std::get_if<material::SimplifiedRubber>(&a)) {
        const auto& y = std::get<material::SimplifiedRubber>(b);
        EXPECT_EQ(x->x0, y.x0);
        EXPECT_EQ(x->dx, y.dx);
        EXPECT_EQ(x->f, y.f) << "material " << mid;
        EXPECT_EQ(x->w, y.w);
        EXPECT_EQ(x->shear, y.shear);
        EXPECT_EQ(x->bulk, y.bulk);
        EXPECT_EQ(x->density, y.density);
        EXPECT_EQ(x->damping, y.damping);
        ASSERT_EQ(x->prony.n_terms, y.prony.n_terms);
        for (int i = 0; i < x->prony.n_terms; ++i) {
            EXPECT_EQ(x->prony.g[i], y.prony.g[i]);
            EXPECT_EQ(x->prony.beta[i], y.prony.beta[i]);
        }
        EXPECT_EQ(x->source.lc_tbid, y.source.lc_tbid);
        return;
    }
    if (const auto* x = std::get_if<RigidMaterial>(&a)) {
        const auto& y = std::get<RigidMaterial>(b);
        EXPECT_EQ(x->density, y.density);
        EXPECT_EQ(x->young, y.young);
        EXPECT_EQ(x->poisson, y.poisson);
        EXPECT_EQ(x->cmo, y.cmo);
        EXPECT_EQ(x->con1, y.con1);
        EXPECT_EQ(x->con2, y.con2);
    }
}

// Rigid bodies as built (mass properties, frames, members, velocities) and the records they came from.
inline void expect_same_rigid(const rigid::RigidSystem& a, const rigid::RigidSystem& b) {
    ASSERT_EQ(a.bodies.size(), b.bodies.size());
    for (std::size_t i = 0; i < a.bodies.size(); ++i) {
        const rigid::RigidBody &x = a.bodies[i], &y = b.bodies[i];
        EXPECT_EQ(x.id, y.id);
        EXPECT_EQ(x.merged_ids, y.merged_ids);
        EXPECT_EQ(std::tuple(x.mass, x.com0, x.moments, x.q0), std::tuple(y.mass, y.com0, y.moments, y.q0))
            << "rigid body " << x.id;
        EXPECT_EQ(std::tuple(x.first_member, x.n_members, x.fix_translation, x.fix_rotation, x.v0, x.w0),
                  std::tuple(y.first_member, y.n_members, y.fix_translation, y.fix_rotation, y.v0, y.w0))
            << "rigid body " << x.id;
    }
    EXPECT_EQ(a.members, b.members);
    EXPECT_EQ(a.body_coords, b.body_coords);
    EXPECT_EQ(a.body_of_node, b.body_of_node);
    ASSERT_EQ(a.motions.size(), b.motions.size());
    for (std::size_t i = 0; i < a.motions.size(); ++i) {
        const rigid::RigidMotion &x = a.motions[i], &y = b.motions[i];
        EXPECT_EQ(std::tuple(x.body, x.dof, x.vad, x.curve, x.scale, x.birth, x.death),
                  std::tuple(y.body, y.dof, y.vad, y.curve, y.scale, y.birth, y.death));
    }
    ASSERT_EQ(a.extra_nodes.size(), b.extra_nodes.size());
    for (std::size_t i = 0; i < a.extra_nodes.size(); ++i)
        EXPECT_EQ(std::tuple(a.extra_nodes[i].pid, a.extra_nodes[i].node, a.extra_nodes[i].add_mass),
                  std::tuple(b.extra_nodes[i].pid, b.extra_nodes[i].node, b.extra_nodes[i].add_mass));
    ASSERT_EQ(a.nodal_bodies.size(), b.nodal_bodies.size());
    for (std::size_t i = 0; i < a.nodal_bodies.size(); ++i) {
        EXPECT_EQ(a.nodal_bodies[i].pid, b.nodal_bodies[i].pid);
        EXPECT_EQ(a.nodal_bodies[i].nodes, b.nodal_bodies[i].nodes);
    }
}

inline void expect_same_walls(const std::vector<contact::RigidWall>& a, const std::vector<contact::RigidWall>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        const contact::RigidWall &x = a[i], &y = b[i];
        EXPECT_EQ(x.id, y.id);
        EXPECT_EQ(x.nodes, y.nodes);
        EXPECT_EQ(x.penalty_nodes, y.penalty_nodes);
        EXPECT_EQ(std::tuple(x.tail, x.normal, x.head, x.finite, x.l_axis, x.m_axis, x.l_head, x.len_l, x.len_m),
                  std::tuple(y.tail, y.normal, y.head, y.finite, y.l_axis, y.m_axis, y.l_head, y.len_l, y.len_m))
            << "wall " << x.id;
        EXPECT_EQ(std::tuple(x.friction, x.birth, x.death, x.penalty_scale, x.behind_tolerance, x.rwksf),
                  std::tuple(y.friction, y.birth, y.death, y.penalty_scale, y.behind_tolerance, y.rwksf))
            << "wall " << x.id;
    }
}

inline void expect_same_surface(const contact::Surface& a, const contact::Surface& b) {
    EXPECT_EQ(a.segments, b.segments);
    EXPECT_EQ(a.segment_k0, b.segment_k0);
    EXPECT_EQ(a.segment_depth, b.segment_depth);
    EXPECT_EQ(a.segment_solid, b.segment_solid);
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_EQ(a.node_k0, b.node_k0);
}

inline void expect_same_contact(const contact::ContactSystem& a, const contact::ContactSystem& b) {
    ASSERT_EQ(a.interfaces.size(), b.interfaces.size());
    for (std::size_t i = 0; i < a.interfaces.size(); ++i) {
        const contact::ContactInterface &x = a.interfaces[i], &y = b.interfaces[i];
        SCOPED_TRACE("contact " + std::to_string(x.id));
        EXPECT_EQ(std::tuple(x.id, x.title, x.type, x.automatic), std::tuple(y.id, y.title, y.type, y.automatic));
        expect_same_surface(x.a, y.a);
        expect_same_surface(x.b, y.b);
        for (auto [u, v] : {std::pair{&x.source_a, &y.source_a}, {&x.source_b, &y.source_b}})
            EXPECT_EQ(std::tuple(u->type, u->parts, u->nodes, u->segments), std::tuple(v->type, v->parts, v->nodes, v->segments));
        const contact::ContactParameters &p = x.p, &q = y.p;
        EXPECT_EQ(std::tuple(p.friction.fs, p.friction.fd, p.friction.dc, p.friction.vc, p.friction.fsf, p.vdc, p.birth,
                             p.death),
                  std::tuple(q.friction.fs, q.friction.fd, q.friction.dc, q.friction.vc, q.friction.fsf, q.vdc, q.birth,
                             q.death));
        EXPECT_EQ(std::tuple(p.sfs, p.sfm, p.sst, p.mst, p.soft, p.sofscl, p.penmax, p.penopt, p.slsfac, p.search_margin),
                  std::tuple(q.sfs, q.sfm, q.sst, q.mst, q.soft, q.sofscl, q.penmax, q.penopt, q.slsfac, q.search_margin));
    }
    ASSERT_EQ(a.passes.size(), b.passes.size());
    for (std::size_t i = 0; i < a.passes.size(); ++i)
        EXPECT_EQ(std::tuple(a.passes[i].iface, a.passes[i].reversed), std::tuple(b.passes[i].iface, b.passes[i].reversed));
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_EQ(a.local_of_node, b.local_of_node);
}

inline void expect_same_model(const Model& a, const Model& b) {
    EXPECT_EQ(a.title, b.title);
    ASSERT_EQ(a.node_ids, b.node_ids);
    EXPECT_EQ(a.x0, b.x0);
    EXPECT_EQ(a.v0, b.v0);
    ASSERT_EQ(a.parts.size(), b.parts.size());
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
        EXPECT_EQ(a.parts[i].id, b.parts[i].id);
        EXPECT_EQ(a.parts[i].title, b.parts[i].title);
        EXPECT_EQ(a.parts[i].section, b.parts[i].section);
        EXPECT_EQ(a.parts[i].material, b.parts[i].material);
        EXPECT_EQ(a.parts[i].averaged, b.parts[i].averaged);
        EXPECT_EQ(a.parts[i].has_contact_card, b.parts[i].has_contact_card);
        EXPECT_EQ(a.parts[i].section_id, b.parts[i].section_id);
        EXPECT_EQ(a.parts[i].material_id, b.parts[i].material_id);
        EXPECT_EQ(a.parts[i].hourglass_ihq, b.parts[i].hourglass_ihq);
        EXPECT_EQ(a.parts[i].hourglass_qm, b.parts[i].hourglass_qm);
        EXPECT_EQ(a.parts[i].bulk_q1, b.parts[i].bulk_q1);
        EXPECT_EQ(a.parts[i].bulk_q2, b.parts[i].bulk_q2);
        EXPECT_EQ(a.parts[i].has_inertia, b.parts[i].has_inertia);
        const rigid::InertiaOverride &ia = a.parts[i].inertia, &ib = b.parts[i].inertia;
        EXPECT_EQ(std::tuple(ia.mass, ia.com, ia.inertia, ia.has_velocity, ia.v, ia.w),
                  std::tuple(ib.mass, ib.com, ib.inertia, ib.has_velocity, ib.v, ib.w))
            << "part " << a.parts[i].id;
        const PartContactCard &x = a.parts[i].contact, &y = b.parts[i].contact;
        for (auto [u, v] : {std::pair{x.fs, y.fs}, {x.fd, y.fd}, {x.dc, y.dc}, {x.vc, y.vc}, {x.optt, y.optt},
                            {x.sft, y.sft}, {x.ssf, y.ssf}})
            EXPECT_EQ(u, v) << "part " << a.parts[i].id;
    }
    ASSERT_EQ(a.sections.size(), b.sections.size());
    for (std::size_t i = 0; i < a.sections.size(); ++i) {
        EXPECT_EQ(a.sections[i].id, b.sections[i].id);
        EXPECT_EQ(a.sections[i].kind, b.sections[i].kind);
        EXPECT_EQ(a.sections[i].elform, b.sections[i].elform);
        EXPECT_EQ(a.sections[i].area, b.sections[i].area);
        const ShellSection &x = a.sections[i].shell, &y = b.sections[i].shell;
        EXPECT_EQ(x.shrf, y.shrf);
        EXPECT_EQ(x.nip, y.nip);
        EXPECT_EQ(x.propt, y.propt);
        EXPECT_EQ(x.qr_irid, y.qr_irid);
        EXPECT_EQ(x.icomp, y.icomp);
        EXPECT_EQ(x.setyp, y.setyp);
        EXPECT_EQ(x.thickness, y.thickness);
        EXPECT_EQ(x.nloc, y.nloc);
        EXPECT_EQ(x.marea, y.marea);
        EXPECT_EQ(x.idof, y.idof);
        EXPECT_EQ(x.edgset, y.edgset);
        EXPECT_EQ(x.angles, y.angles);
        const DiscreteSection &u = a.sections[i].discrete, &v = b.sections[i].discrete;
        EXPECT_EQ(u.dro, v.dro);
        EXPECT_EQ(u.kd, v.kd);
        EXPECT_EQ(u.v0, v.v0);
        EXPECT_EQ(u.cl, v.cl);
        EXPECT_EQ(u.fd, v.fd);
        EXPECT_EQ(u.cdl, v.cdl);
        EXPECT_EQ(u.tdl, v.tdl);
    }
    ASSERT_EQ(a.materials.size(), b.materials.size());
    for (std::size_t i = 0; i < a.materials.size(); ++i) {
        EXPECT_EQ(a.materials[i].id, b.materials[i].id);
        EXPECT_EQ(a.materials[i].keyword, b.materials[i].keyword);
        expect_same_law(a.materials[i].law, b.materials[i].law, a.materials[i].id);
    }
    ASSERT_EQ(a.blocks.size(), b.blocks.size());
    for (std::size_t i = 0; i < a.blocks.size(); ++i) {
        EXPECT_EQ(a.blocks[i].type, b.blocks[i].type);
        EXPECT_EQ(a.blocks[i].part, b.blocks[i].part);
        EXPECT_EQ(a.blocks[i].element_ids, b.blocks[i].element_ids);
        EXPECT_EQ(a.blocks[i].nodes, b.blocks[i].nodes);
    }
    ASSERT_EQ(a.curves.size(), b.curves.size());
    for (std::size_t i = 0; i < a.curves.size(); ++i) {
        EXPECT_EQ(a.curves[i].id, b.curves[i].id);
        EXPECT_EQ(a.curves[i].x, b.curves[i].x);
        EXPECT_EQ(a.curves[i].y, b.curves[i].y);
        EXPECT_EQ(a.curves[i].sidr, b.curves[i].sidr);
        EXPECT_EQ(a.curves[i].dattyp, b.curves[i].dattyp);
    }
    ASSERT_EQ(a.constraints.size(), b.constraints.size());
    for (std::size_t i = 0; i < a.constraints.size(); ++i) {
        EXPECT_EQ(a.constraints[i].node, b.constraints[i].node);
        EXPECT_EQ(a.constraints[i].fixed, b.constraints[i].fixed);
    }
    ASSERT_EQ(a.body_loads.size(), b.body_loads.size());
    for (std::size_t i = 0; i < a.body_loads.size(); ++i) {
        EXPECT_EQ(a.body_loads[i].axis, b.body_loads[i].axis);
        EXPECT_EQ(a.body_loads[i].curve, b.body_loads[i].curve);
        EXPECT_EQ(a.body_loads[i].scale, b.body_loads[i].scale);
    }
    ASSERT_EQ(a.nodal_loads.size(), b.nodal_loads.size());
    for (std::size_t i = 0; i < a.nodal_loads.size(); ++i) {
        EXPECT_EQ(a.nodal_loads[i].node, b.nodal_loads[i].node);
        EXPECT_EQ(a.nodal_loads[i].dof, b.nodal_loads[i].dof);
        EXPECT_EQ(a.nodal_loads[i].curve, b.nodal_loads[i].curve);
        EXPECT_EQ(a.nodal_loads[i].scale, b.nodal_loads[i].scale);
    }
    const ControlSettings &c = a.control, &d = b.control;
    EXPECT_EQ(c.end_time, d.end_time);
    EXPECT_EQ(c.end_cycle, d.end_cycle);
    EXPECT_EQ(c.dt_min_factor, d.dt_min_factor);
    EXPECT_EQ(c.dt_init, d.dt_init);
    EXPECT_EQ(c.tssfac, d.tssfac);
    EXPECT_EQ(c.dt2ms, d.dt2ms);
    EXPECT_EQ(c.dt_max_curve, d.dt_max_curve);
    EXPECT_EQ(c.bulk_q1, d.bulk_q1);
    EXPECT_EQ(c.bulk_q2, d.bulk_q2);
    EXPECT_EQ(std::tuple(c.unit_length, c.unit_time, c.unit_mass, c.unit_temperature),
              std::tuple(d.unit_length, d.unit_time, d.unit_mass, d.unit_temperature));
    EXPECT_EQ(std::tuple(a.control_contact.given, a.control_contact.slsfac, a.control_contact.rwpnal,
                         a.control_contact.penopt),
              std::tuple(b.control_contact.given, b.control_contact.slsfac, b.control_contact.rwpnal,
                         b.control_contact.penopt));
    const OutputRequests &o = a.output, &p = b.output;
    EXPECT_EQ(o.glstat_dt, p.glstat_dt);
    EXPECT_EQ(o.nodout_dt, p.nodout_dt);
    EXPECT_EQ(o.elout_dt, p.elout_dt);
    EXPECT_EQ(o.spcforc_dt, p.spcforc_dt);
    EXPECT_EQ(o.matsum_dt, p.matsum_dt);
    EXPECT_EQ(o.rcforc_dt, p.rcforc_dt);
    EXPECT_EQ(o.rwforc_dt, p.rwforc_dt);
    EXPECT_EQ(o.d3plot_dt, p.d3plot_dt);
    EXPECT_EQ(o.d3plot_count, p.d3plot_count);
    EXPECT_EQ(o.history_nodes, p.history_nodes);
    EXPECT_EQ(o.history_beams, p.history_beams);
    EXPECT_EQ(o.history_solids, p.history_solids);
    ASSERT_EQ(a.functions.size(), b.functions.size());
    for (std::size_t i = 0; i < a.functions.size(); ++i) {
        EXPECT_EQ(a.functions[i].id, b.functions[i].id);
        EXPECT_EQ(a.functions[i].source, b.functions[i].source);
    }
    ASSERT_EQ(a.curve_functions.size(), b.curve_functions.size());
    for (std::size_t i = 0; i < a.curve_functions.size(); ++i) {
        EXPECT_EQ(a.curve_functions[i].id, b.curve_functions[i].id);
        EXPECT_EQ(a.curve_functions[i].source, b.curve_functions[i].source);
        EXPECT_EQ(a.curve_functions[i].sfa, b.curve_functions[i].sfa);
        EXPECT_EQ(a.curve_functions[i].sfo, b.curve_functions[i].sfo);
        EXPECT_EQ(a.curve_functions[i].offa, b.curve_functions[i].offa);
        EXPECT_EQ(a.curve_functions[i].offo, b.curve_functions[i].offo);
        EXPECT_EQ(a.curve_functions[i].sidr, b.curve_functions[i].sidr);
        EXPECT_EQ(a.curve_functions[i].dattyp, b.curve_functions[i].dattyp);
    }
    // Read, not yet simulated.
    EXPECT_EQ(a.shells.ids, b.shells.ids);
    EXPECT_EQ(a.shells.part, b.shells.part);
    EXPECT_EQ(a.shells.nodes, b.shells.nodes);
    EXPECT_EQ(a.shells.thickness, b.shells.thickness);
    EXPECT_EQ(a.shells.beta, b.shells.beta);
    EXPECT_EQ(a.discretes.ids, b.discretes.ids);
    EXPECT_EQ(a.discretes.part, b.discretes.part);
    EXPECT_EQ(a.discretes.nodes, b.discretes.nodes);
    EXPECT_EQ(a.discretes.vid, b.discretes.vid);
    EXPECT_EQ(a.discretes.scale, b.discretes.scale);
    EXPECT_EQ(a.discretes.pf, b.discretes.pf);
    EXPECT_EQ(a.discretes.offset, b.discretes.offset);
    for (auto [x, y] : {std::pair{&a.shell_sets, &b.shell_sets}, {&a.solid_sets, &b.solid_sets}}) {
        ASSERT_EQ(x->size(), y->size());
        for (std::size_t i = 0; i < x->size(); ++i) {
            EXPECT_EQ((*x)[i].id, (*y)[i].id);
            EXPECT_EQ((*x)[i].elements, (*y)[i].elements);
        }
    }
    {
        const ControlSolid &x = a.control_solid, &y = b.control_solid;
        EXPECT_EQ(x.given, y.given);
        EXPECT_EQ(std::tuple(x.esort, x.fmatrx, x.niptets, x.swlocl, x.psfail, x.icoh, x.tet13k),
                  std::tuple(y.esort, y.fmatrx, y.niptets, y.swlocl, y.psfail, y.icoh, y.tet13k));
        EXPECT_EQ(x.t10jtol, y.t10jtol);
        EXPECT_EQ(x.pm, y.pm);
        const ControlEnergy &e = a.control_energy, &f = b.control_energy;
        EXPECT_EQ(std::tuple(e.given, e.hgen, e.rwen, e.slnten, e.rylen, e.irgen, e.maten, e.drlen, e.disen),
                  std::tuple(f.given, f.hgen, f.rwen, f.slnten, f.rylen, f.irgen, f.maten, f.drlen, f.disen));
        const ControlDamping &g = a.control_damping, &h = b.control_damping;
        EXPECT_EQ(std::tuple(g.given, g.nrcyck, g.irelal, g.idrflg), std::tuple(h.given, h.nrcyck, h.irelal, h.idrflg));
        EXPECT_EQ(std::tuple(g.drtol, g.drfctr, g.drterm, g.tssfdr, g.edttl),
                  std::tuple(h.drtol, h.drfctr, h.drterm, h.tssfdr, h.edttl));
    }
    ASSERT_EQ(a.prescribed_motions.size(), b.prescribed_motions.size());
    for (std::size_t i = 0; i < a.prescribed_motions.size(); ++i) {
        const PrescribedMotion &pa = a.prescribed_motions[i], &pb = b.prescribed_motions[i];
        EXPECT_EQ(pa.node, pb.node);
        EXPECT_EQ(pa.dof, pb.dof);
        EXPECT_EQ(pa.kind, pb.kind);
        EXPECT_EQ(pa.curve, pb.curve);
        EXPECT_EQ(pa.scale, pb.scale);
        EXPECT_EQ(pa.birth, pb.birth);
        EXPECT_EQ(pa.death, pb.death);
    }
    ASSERT_EQ(a.global_damping.size(), b.global_damping.size());
    for (std::size_t i = 0; i < a.global_damping.size(); ++i) {
        EXPECT_EQ(a.global_damping[i].curve, b.global_damping[i].curve);
        EXPECT_EQ(a.global_damping[i].valdmp, b.global_damping[i].valdmp);
        EXPECT_EQ(a.global_damping[i].scale, b.global_damping[i].scale);
    }
    ASSERT_EQ(a.tabulated_functions.size(), b.tabulated_functions.size());
    for (std::size_t i = 0; i < a.tabulated_functions.size(); ++i) {
        EXPECT_EQ(a.tabulated_functions[i].id, b.tabulated_functions[i].id);
        EXPECT_EQ(a.tabulated_functions[i].name, b.tabulated_functions[i].name);
        EXPECT_EQ(a.tabulated_functions[i].table.x, b.tabulated_functions[i].table.x);
        EXPECT_EQ(a.tabulated_functions[i].table.y, b.tabulated_functions[i].table.y);
    }
    ASSERT_EQ(a.unsimulated_materials.size(), b.unsimulated_materials.size());
    for (std::size_t i = 0; i < a.unsimulated_materials.size(); ++i) {
        EXPECT_EQ(a.unsimulated_materials[i].id, b.unsimulated_materials[i].id);
        EXPECT_EQ(a.unsimulated_materials[i].keyword, b.unsimulated_materials[i].keyword);
        EXPECT_EQ(a.unsimulated_materials[i].cards, b.unsimulated_materials[i].cards);
    }
    for (auto [x, y] : {std::pair{&a.unread_materials, &b.unread_materials}, {&a.unread_sections, &b.unread_sections}}) {
        ASSERT_EQ(x->size(), y->size());
        for (std::size_t i = 0; i < x->size(); ++i)
            EXPECT_EQ(std::tuple((*x)[i].keyword, (*x)[i].cards, (*x)[i].id), std::tuple((*y)[i].keyword, (*y)[i].cards, (*y)[i].id));
    }
    expect_same_rigid(a.rigid, b.rigid);
    expect_same_walls(a.rigid_walls, b.rigid_walls);
    expect_same_contact(a.contact, b.contact);
}

}  // namespace myodyn::test
