#include "output/checkpoint.hpp"

#include <filesystem>
#include <variant>

#include <fmt/format.h>

#include "output/derived.hpp"
#include "solver/element_dispatch.hpp"

namespace myodyn::output {

namespace {

constexpr char k_magic[8] = {'M', 'Y', 'O', 'D', 'Y', 'N', 'C', 'P'};
constexpr std::uint32_t k_byte_order = 0x01020304;

// *MAT_156 element state: the activation filter and the cached curve segments.
void put_muscle_state(ByteWriter& w, const material::Mat156::State& ms) {
    w.put(ms.activation.time);
    w.put(ms.activation.excitation);
    w.put(ms.activation.activation);
    for (index_t seg : {ms.svs_segment, ms.svr_segment, ms.ssp_segment, ms.sfr_segment}) w.put(seg);
}

void get_muscle_state(ByteReader& r, material::Mat156::State& ms) {
    ms.activation.time = r.get<real_t>();
    ms.activation.excitation = r.get<real_t>();
    ms.activation.activation = r.get<real_t>();
    for (index_t* seg : {&ms.svs_segment, &ms.svr_segment, &ms.ssp_segment, &ms.sfr_segment}) *seg = r.get<index_t>();
}

template <std::size_t N>
void put_array(ByteWriter& w, const std::array<real_t, N>& a) {
    for (real_t x : a) w.put(x);
}
template <std::size_t N>
void get_array(ByteReader& r, std::array<real_t, N>& a) {
    for (real_t& x : a) x = r.get<real_t>();
}
template <std::size_t N>
void put_arrays(ByteWriter& w, const std::vector<std::array<real_t, N>>& v) {
    w.put<std::uint64_t>(v.size());
    for (const auto& a : v) put_array(w, a);
}
template <std::size_t N>
std::vector<std::array<real_t, N>> get_arrays(ByteReader& r) {
    const auto n = r.get<std::uint64_t>();
    if (n > r.remaining() / (N * sizeof(real_t))) throw std::runtime_error("truncated data");
    std::vector<std::array<real_t, N>> v(n);
    for (auto& a : v) get_array(r, a);
    return v;
}
void put_nested(ByteWriter& w, const std::vector<std::vector<real_t>>& v) {
    w.put<std::uint64_t>(v.size());
    for (const auto& x : v) w.put_vector(x);
}
std::vector<std::vector<real_t>> get_nested(ByteReader& r) {
    const auto n = r.get<std::uint64_t>();
    if (n > r.remaining() / sizeof(std::uint64_t)) throw std::runtime_error("truncated data");
    std::vector<std::vector<real_t>> v(n);
    for (auto& x : v) x = r.get_vector<real_t>();
    return v;
}

// Rigid bodies, contact and rigid walls (k_rigid_*, k_contact_*, k_wall_* fields).
void put_mechanics(ByteWriter& w, const State& s) {
    w.put<std::uint64_t>(s.rigid.bodies.size());
    for (const rigid::RigidBodyState& b : s.rigid.bodies) {
        put_array(w, b.x);
        put_array(w, b.q);
        put_array(w, b.v);
        put_array(w, b.L);
        put_array(w, b.force);
        put_array(w, b.moment);
        put_array(w, b.body_force);
    }
    w.put(s.rigid.external_work);
    const contact::ContactState& c = s.contact;
    put_nested(w, c.tangential);
    w.put_vector(c.travel);
    w.put_vector(c.force);
    w.put<std::uint64_t>(c.resultants.size());
    for (const contact::ContactResultant& res : c.resultants) {
        put_array(w, res.slave);
        put_array(w, res.master);
    }
    w.put(c.energy);
    w.put(c.n_active);
    w.put(c.n_searches);
    w.put(c.last_dt);
    const contact::RigidWallState& rw = s.walls;
    put_arrays(w, rw.constraint_force);
    put_arrays(w, rw.penalty_force);
    put_nested(w, rw.tangential);
    put_nested(w, rw.penalty_prev);
    w.put(rw.energy);
    w.put_vector(rw.wall_energy);
    w.put_vector(s.f_contact);
}

void get_mechanics(ByteReader& r, State& s) {
    const auto n_bodies = r.get<std::uint64_t>();
    if (n_bodies > r.remaining()) throw std::runtime_error("truncated data");
    s.rigid.bodies.resize(n_bodies);
    for (rigid::RigidBodyState& b : s.rigid.bodies) {
        get_array(r, b.x);
        get_array(r, b.q);
        get_array(r, b.v);
        get_array(r, b.L);
        get_array(r, b.force);
        get_array(r, b.moment);
        get_array(r, b.body_force);
    }
    s.rigid.external_work = r.get<real_t>();
    contact::ContactState& c = s.contact;
    c.tangential = get_nested(r);
    c.travel = r.get_vector<real_t>();
    c.force = r.get_vector<real_t>();
    const auto n_res = r.get<std::uint64_t>();
    if (n_res > r.remaining()) throw std::runtime_error("truncated data");
    c.resultants.resize(n_res);
    for (contact::ContactResultant& res : c.resultants) {
        get_array(r, res.slave);
        get_array(r, res.master);
    }
    c.energy = r.get<real_t>();
    c.n_active = r.get<index_t>();
    c.n_searches = r.get<std::int64_t>();
    c.last_dt = r.get<real_t>();
    contact::RigidWallState& rw = s.walls;
    rw.constraint_force = get_arrays<3>(r);
    rw.penalty_force = get_arrays<3>(r);
    rw.tangential = get_nested(r);
    rw.penalty_prev = get_nested(r);
    rw.energy = r.get<real_t>();
    rw.wall_energy = r.get_vector<real_t>();
    s.f_contact = r.get_vector<real_t>();
}

// Every field of core/state.hpp, in declaration order (k_*_fields counts them).
void put_state(ByteWriter& w, const State& s) {
    w.put(s.time);
    w.put(s.dt);
    w.put(s.dt_prev);
    w.put(s.dt_first);
    w.put(s.cycle);
    w.put_vector(s.x);
    w.put_vector(s.v);
    w.put_vector(s.a);
    w.put_vector(s.f_int);
    w.put_vector(s.f_ext);
    w.put_vector(s.f_reaction);
    w.put_vector(s.mass);
    w.put_vector(s.base_mass);
    w.put<std::uint64_t>(s.blocks.size());
    for (const BlockState& b : s.blocks) {
        w.put_vector(b.stress);
        w.put_vector(b.bulk_q);
        w.put_vector(b.grad0);
        w.put_vector(b.history);
        w.put_vector(b.muscle);
        w.put<std::uint64_t>(b.muscle_state.size());
        for (const material::Mat156::State& ms : b.muscle_state) put_muscle_state(w, ms);
        w.put_vector(b.reference);
        w.put_vector(b.mass);
        w.put_vector(b.added_mass);
        w.put_vector(b.hourglass);
        w.put_vector(b.hourglass_energy);
        w.put_vector(b.point_stress);
    }
    put_mechanics(w, s);
    w.put_vector(s.function_locals);
    const Energies& e = s.energy;
    for (real_t v : {e.kinetic, e.internal, e.hourglass, e.contact, e.external_work, e.damping, e.total,
                     e.initial_total, e.energy_ratio, e.added_mass})
        w.put(v);
    w.put<std::int32_t>(static_cast<std::int32_t>(s.diag.failure));
    w.put(s.diag.block);
    w.put(s.diag.element);
    w.put(s.diag.value);
}

State get_state(ByteReader& r) {
    State s;
    s.time = r.get<real_t>();
    s.dt = r.get<real_t>();
    s.dt_prev = r.get<real_t>();
    s.dt_first = r.get<real_t>();
    s.cycle = r.get<std::int64_t>();
    s.x = r.get_vector<real_t>();
    s.v = r.get_vector<real_t>();
    s.a = r.get_vector<real_t>();
    s.f_int = r.get_vector<real_t>();
    s.f_ext = r.get_vector<real_t>();
    s.f_reaction = r.get_vector<real_t>();
    s.mass = r.get_vector<real_t>();
    s.base_mass = r.get_vector<real_t>();
    const auto n_blocks = r.get<std::uint64_t>();
    if (n_blocks > r.remaining()) throw std::runtime_error("truncated data");
    s.blocks.resize(n_blocks);
    for (BlockState& b : s.blocks) {
        b.stress = r.get_vector<real_t>();
        b.bulk_q = r.get_vector<real_t>();
        b.grad0 = r.get_vector<real_t>();
        b.history = r.get_vector<real_t>();
        b.muscle = r.get_vector<real_t>();
        const auto n_muscle = r.get<std::uint64_t>();
        if (n_muscle > r.remaining()) throw std::runtime_error("truncated data");
        b.muscle_state.resize(n_muscle);
        for (material::Mat156::State& ms : b.muscle_state) get_muscle_state(r, ms);
        b.reference = r.get_vector<real_t>();
        b.mass = r.get_vector<real_t>();
        b.added_mass = r.get_vector<real_t>();
        b.hourglass = r.get_vector<real_t>();
        b.hourglass_energy = r.get_vector<real_t>();
        b.point_stress = r.get_vector<real_t>();
    }
    get_mechanics(r, s);
    s.function_locals = r.get_vector<real_t>();
    Energies& e = s.energy;
    for (real_t* v : {&e.kinetic, &e.internal, &e.hourglass, &e.contact, &e.external_work, &e.damping, &e.total,
                      &e.initial_total, &e.energy_ratio, &e.added_mass})
        *v = r.get<real_t>();
    s.diag.failure = static_cast<Failure>(r.get<std::int32_t>());
    s.diag.block = r.get<index_t>();
    s.diag.element = r.get<index_t>();
    s.diag.value = r.get<real_t>();
    return s;
}

// The State must fit the Model: array sizes per node and per element.
void check_shapes(const Model& m, const State& s, const std::string& path) {
    const std::size_t n = us(m.n_nodes());
    bool ok = s.x.size() == 3 * n && s.v.size() == 3 * n && s.a.size() == 3 * n && s.f_int.size() == 3 * n &&
              s.f_ext.size() == 3 * n && s.f_reaction.size() == 3 * n && s.mass.size() == n &&
              s.base_mass.size() == n && s.blocks.size() == m.blocks.size() && s.f_contact.size() == 3 * n &&
              s.rigid.bodies.size() == m.rigid.bodies.size();
    for (std::size_t b = 0; ok && b < m.blocks.size(); ++b) {
        const std::size_t ne = us(m.blocks[b].n_elements);
        const BlockState& bs = s.blocks[b];
        // The kernels write hourglass_energy of the blocks with hourglass control without checking its size.
        const std::size_t ne_hg = solver::has_hourglass_control(m, m.blocks[b]) ? ne : 0;
        ok = bs.reference.size() == ne && bs.mass.size() == ne && bs.added_mass.size() == ne &&
             bs.hourglass_energy.size() == ne_hg;
    }
    if (!ok) throw CheckpointError(fmt::format("checkpoint '{}': its state does not fit this deck's mesh", path));
}

}  // namespace

std::uint64_t model_fingerprint(const Model& m) {
    Fnv1a h;
    h.add_vector(m.node_ids);
    h.add_vector(m.x0);
    h.add_vector(m.v0);
    h.add<std::uint64_t>(m.blocks.size());
    for (const ElementBlock& b : m.blocks) {
        h.add<std::int32_t>(static_cast<std::int32_t>(b.type));
        h.add(b.part);
        h.add_vector(b.element_ids);
        h.add_vector(b.nodes);
    }
    for (const Part& p : m.parts) {
        h.add(p.id);
        h.add(p.section);
        h.add(p.material);
    }
    for (const Section& s : m.sections) {
        h.add(s.id);
        h.add<std::int32_t>(static_cast<std::int32_t>(s.kind));
        h.add(s.elform);
        h.add(s.area);
    }
    for (const Material& mat : m.materials) {
        h.add(mat.id);
        h.add(mat.keyword.data(), mat.keyword.size());
        h.add<std::uint64_t>(mat.law.index());
        if (const auto* el = std::get_if<ElasticMaterial>(&mat.law)) {
            h.add(el->density);
            h.add(el->young);
            h.add(el->poisson);
        }
    }
    for (const NodalConstraint& c : m.constraints) {
        h.add(c.node);
        for (bool f : c.fixed) h.add<std::uint8_t>(f ? 1 : 0);
    }
    for (const BodyLoad& l : m.body_loads) {
        h.add(l.axis);
        h.add(l.curve);
        h.add(l.scale);
    }
    for (const NodalLoad& l : m.nodal_loads) {
        h.add(l.node);
        h.add(l.dof);
        h.add(l.curve);
        h.add(l.scale);
    }
    for (const PrescribedMotion& p : m.prescribed_motions)
        for (real_t v : {real_t(p.node), real_t(p.dof), real_t(static_cast<int>(p.kind)), real_t(p.curve), p.scale, p.birth, p.death}) h.add(v);
    const ControlSettings& c = m.control;
    for (real_t v : {c.dt_min_factor, c.dt_init, c.tssfac, c.dt2ms, c.bulk_q1, c.bulk_q2}) h.add(v);
    h.add(c.dt_max_curve);
    // Rigid bodies, walls and contact interfaces (their state is sized by them).
    h.add<std::uint64_t>(m.rigid.bodies.size());
    h.add_vector(m.rigid.members);
    h.add<std::uint64_t>(m.rigid_walls.size());
    for (const auto& w : m.rigid_walls) h.add_vector(w.nodes);
    h.add<std::uint64_t>(m.contact.interfaces.size());
    h.add_vector(m.contact.nodes);
    return h.value();
}

std::string encode_checkpoint(const Model& m, const State& s, real_t end_time,
                              const std::vector<const OutputWriter*>& writers, real_t checkpoint_every) {
    ByteWriter w;
    for (char c : k_magic) w.put(c);
    w.put(k_checkpoint_format);
    w.put(k_byte_order);
    w.put_string(MYODYN_VERSION);
    w.put(model_fingerprint(m));
    w.put<std::int64_t>(m.n_nodes());
    w.put<std::int64_t>(m.n_elements());
    w.put_string(m.deck_path);
    w.put(end_time);
    w.put(checkpoint_every);
    put_state(w, s);
    w.put<std::uint64_t>(writers.size());
    for (const OutputWriter* o : writers) {
        ByteWriter progress;
        o->save_resume(progress);
        w.put_string(o->resume_key());
        w.put_string(progress.bytes());
    }
    Fnv1a sum;
    sum.add(w.bytes().data(), w.bytes().size());
    w.put(sum.value());
    return w.take();
}

Checkpoint decode_checkpoint(const Model& m, std::string_view bytes, const std::string& path) {
    if (bytes.size() < sizeof k_magic + 8 || bytes.substr(0, sizeof k_magic) != std::string_view(k_magic, 8))
        throw CheckpointError(fmt::format("'{}' is not a myodyn checkpoint", path));
    try {
        ByteReader r(bytes.substr(sizeof k_magic));
        const auto format = r.get<std::uint32_t>();
        const auto order = r.get<std::uint32_t>();
        if (format != k_checkpoint_format || order != k_byte_order)
            throw CheckpointError(fmt::format(
                "checkpoint '{}' has format {} (byte order {:08x}); myodyn {} reads format {} (byte order {:08x})",
                path, format, order, MYODYN_VERSION, k_checkpoint_format, k_byte_order));
        Fnv1a sum;
        sum.add(bytes.data(), bytes.size() - 8);
        ByteReader tail(bytes.substr(bytes.size() - 8));
        if (tail.get<std::uint64_t>() != sum.value())
            throw CheckpointError(fmt::format("checkpoint '{}' is damaged or incomplete (checksum mismatch)", path));
        const std::string version = r.get_string();
        if (version != MYODYN_VERSION)
            throw CheckpointError(fmt::format("checkpoint '{}' was written by myodyn {}; this is myodyn {}: "
                                              "restart with the version that wrote it",
                                              path, version, MYODYN_VERSION));
        const auto fingerprint = r.get<std::uint64_t>();
        const auto nodes = r.get<std::int64_t>();
        const auto elements = r.get<std::int64_t>();
        const std::string deck = r.get_string();
        if (fingerprint != model_fingerprint(m) || nodes != m.n_nodes() || elements != m.n_elements())
            throw CheckpointError(fmt::format(
                "checkpoint '{}' belongs to a different deck: it was written for '{}' ({} nodes, {} elements, "
                "model fingerprint {:016x}); '{}' has {} nodes, {} elements, model fingerprint {:016x}",
                path, deck, nodes, elements, fingerprint, m.deck_path, m.n_nodes(), m.n_elements(),
                model_fingerprint(m)));
        Checkpoint cp;
        cp.end_time = r.get<real_t>();
        cp.checkpoint_every = r.get<real_t>();
        cp.state = get_state(r);
        check_shapes(m, cp.state, path);
        const auto n_outputs = r.get<std::uint64_t>();
        for (std::uint64_t i = 0; i < n_outputs; ++i) {
            std::string key = r.get_string();
            cp.outputs.emplace_back(std::move(key), r.get_string());
        }
        if (r.remaining() != 8) throw std::runtime_error("unexpected trailing data");
        return cp;
    } catch (const CheckpointError&) {
        throw;
    } catch (const std::exception& e) {
        throw CheckpointError(fmt::format("checkpoint '{}' cannot be read: {}", path, e.what()));
    }
}

Checkpoint read_checkpoint(const Model& m, const std::string& path) {
    std::string bytes;
    try {
        bytes = read_whole_file(path);
    } catch (const std::exception& e) {
        throw CheckpointError(e.what());
    }
    return decode_checkpoint(m, bytes, path);
}

void restore_outputs(const Checkpoint& cp, const std::vector<OutputWriter*>& writers) {
    for (OutputWriter* o : writers)
        for (const auto& [key, progress] : cp.outputs)
            if (key == o->resume_key()) {
                ByteReader r(progress);
                o->restore_resume(r);
            }
}

bool has_output(const Checkpoint& cp, const std::string& key) {
    for (const auto& [k, progress] : cp.outputs)
        if (k == key) return true;
    return false;
}

void verify_output_folder(const Checkpoint& cp, const std::string& dir) {
    for (const auto& [key, progress] : cp.outputs)
        if (!std::filesystem::exists(std::filesystem::path(dir) / key))
            throw CheckpointError(fmt::format("cannot restart into '{}': it lacks '{}', which the checkpoint continues; "
                                              "write the restart into the folder of the checkpointed run",
                                              dir, key));
}

void CheckpointWriter::on_start(const Model&, const State& s) {
    clock_.due(s.time);  // the start state (t = 0 or the restored one) needs no checkpoint
}

void CheckpointWriter::on_cycle(const Model& m, const State& s) {
    if (clock_.due(s.time)) write_now(m, s);
}

void CheckpointWriter::write_now(const Model& m, const State& s) {
    write_file_atomically(path_, encode_checkpoint(m, s, end_time_, writers_, clock_.interval()), true);
    ++written_;
}

}  // namespace myodyn::output
