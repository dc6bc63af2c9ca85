#include "output/lsdyna_ascii.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <tuple>
#include <variant>

#include <fmt/format.h>

#include "element/truss_muscle.hpp"
#include "output/derived.hpp"
#include "output/history_writers.hpp"

namespace myodyn::output {

namespace {

constexpr auto k_muscle_fields = static_cast<std::size_t>(element::k_muscle_fields);  // BlockState::muscle columns

// Fortran-like E fields: "{:12.4E}" is printf's %12.4E.
std::string e(real_t v, int width, int precision) {
    return fmt::format("{:{}.{}E}", ascii_value(v), width, precision);
}

// The common header: title (72 characters) and the program line.
std::string file_header(const Model& m) {
    const std::time_t now = std::time(nullptr);
    char date[16] = "";
    std::strftime(date, sizeof date, "%m/%d/%Y", std::localtime(&now));
    return fmt::format(" {:.72}\n                         myodyn {:<10} date {}\n", m.title, MYODYN_VERSION, date);
}

// A glstat line: the label padded with dots to 32 characters, then the value.
std::string glstat_line(const std::string& label, const std::string& value) {
    std::string s = " " + label;
    if (s.size() < 32) s.append(32 - s.size(), '.');
    return s + value + "\n";
}

class GlstatAscii final : public HistoryFile {
public:
    GlstatAscii(const std::string& dir, real_t interval, const Workspace* ws)
        : HistoryFile(dir, "glstat", interval), ws_(ws) {}

protected:
    std::string header(const Model& m) override { return file_header(m); }
    std::string rows(const Model& m, const State& s) override {
        const Energies& en = s.energy;
        real_t mass = 0, base = 0, mv[3] = {0, 0, 0};
        for (std::size_t n = 0; n < s.mass.size(); ++n) {
            mass += s.mass[n];
            base += s.base_mass[n];
            for (std::size_t j = 0; j < 3; ++j) mv[j] += s.mass[n] * velocity_at_time(s, 3 * n + j);
        }
        const auto val = [](real_t v) { return e(v, 14, 5); };
        DtControl control;
        if (ws_ != nullptr) control = find_dt_control(m, s, *ws_);
        std::string b = glstat_dt_line(m, s, ws_ != nullptr ? &control : nullptr);
        b += glstat_line("time", val(s.time));
        b += glstat_line("time step", val(s.dt));
        b += glstat_line("kinetic energy", val(en.kinetic));
        b += glstat_line("internal energy", val(en.internal));
        // Energies::contact = penalty contact + rigid walls (glstat.csv's contact column); here
        // they are apart: the walls' energy on the stonewall line, the contact's on the sliding
        // interface line, so that the lines still add up to the total: one line per wall, as
        // LS-DYNA writes them (RigidWallState::wall_energy, numbered in deck order).
        for (std::size_t iw = 0; iw < m.rigid_walls.size(); ++iw)
            b += glstat_line("stonewall energy", val(iw < s.walls.wall_energy.size() ? s.walls.wall_energy[iw] : 0.0) +
                                                     fmt::format(" wall#{:2d}", iw + 1));
        b += glstat_line("hourglass energy ", val(en.hourglass));
        b += glstat_line("system damping energy", val(en.damping));
        b += glstat_line("sliding interface energy", val(en.contact - s.walls.energy));
        b += glstat_line("external work", val(en.external_work));
        b += glstat_line("total energy", val(en.total));
        b += glstat_line("total energy / initial energy", val(en.energy_ratio));
        for (int j = 0; j < 3; ++j)
            b += glstat_line(fmt::format("global {} velocity", "xyz"[j]), val(mass > 0 ? mv[j] / mass : 0));
        b += glstat_line("number of nodes", fmt::format("{:14d}", m.n_nodes()));
        b += glstat_line("number of elements", fmt::format("{:14d}", m.n_elements()));
        b += glstat_line("time per zone cycle.(nanosec)", fmt::format("{:14d}", zone_cycle_ns(m, s)));
        if (m.control.dt2ms != 0) {
            b += glstat_line("added mass", val(en.added_mass));
            b += glstat_line("percentage increase", val(base > 0 ? 100.0 * en.added_mass / base : 0));
        }
        return b;
    }

private:
    // Wall time per element and cycle since the previous block (0 for the first).
    long zone_cycle_ns(const Model& m, const State& s) {
        const auto now = std::chrono::steady_clock::now();
        long ns = 0;
        if (has_last_ && s.cycle > last_cycle_ && m.n_elements() > 0) {
            const double dt = std::chrono::duration<double, std::nano>(now - last_).count();
            ns = std::lround(dt / (static_cast<double>(s.cycle - last_cycle_) * m.n_elements()));
        }
        last_ = now;
        last_cycle_ = s.cycle;
        has_last_ = true;
        return ns;
    }
    const Workspace* ws_;
    std::chrono::steady_clock::time_point last_;
    std::int64_t last_cycle_ = 0;
    bool has_last_ = false;
};

class NodoutAscii final : public HistoryFile {
public:
    using HistoryFile::HistoryFile;

protected:
    std::string header(const Model& m) override { return file_header(m); }
    std::string rows(const Model& m, const State& s) override {
        std::string b = fmt::format(
            "\n\n\n n o d a l   p r i n t   o u t   f o r   t i m e  s t e p{:8d}                              "
            "( at time{} )\n",
            s.cycle, e(s.time, 14, 7));
        b += "\n nodal point  x-disp     y-disp      z-disp      x-vel       y-vel       z-vel      x-accl      "
             "y-accl      z-accl      x-coor      y-coor      z-coor\n";
        for (index_t n : m.output.history_nodes) {
            const std::size_t k = 3 * us(n);
            b += fmt::format("{:9d}{}{}{} {}{}{} {}{}{} {}{}{}\n", m.node_ids[us(n)], e(s.x[k] - m.x0[k], 13, 4),
                             e(s.x[k + 1] - m.x0[k + 1], 12, 4), e(s.x[k + 2] - m.x0[k + 2], 12, 4),
                             e(velocity_at_time(s, k), 12, 4), e(velocity_at_time(s, k + 1), 12, 4),
                             e(velocity_at_time(s, k + 2), 12, 4), e(s.a[k], 12, 4), e(s.a[k + 1], 12, 4),
                             e(s.a[k + 2], 12, 4), e(s.x[k], 12, 4), e(s.x[k + 1], 12, 4), e(s.x[k + 2], 12, 4));
        }
        return b;
    }
};

// elout: the truss block (resultants: only the axial force of a truss is non-zero), then the
// solid block (one integration point).
class EloutAscii final : public HistoryFile {
public:
    EloutAscii(const std::string& dir, real_t interval, const Model& m)
        : HistoryFile(dir, "elout", interval),
          beams_(history_elements(m, m.output.history_beams)),
          solids_(history_elements(m, m.output.history_solids)) {}

protected:
    std::string header(const Model& m) override { return file_header(m); }
    std::string rows(const Model& m, const State& s) override {
        std::string b;
        if (!beams_.empty()) {
            b += fmt::format(
                " r e s u l t a n t s   a n d   s t r e s s e s   f o r   t i m e  s t e p{:9d}   ( at time{} )\n",
                s.cycle, e(s.time, 12, 5));
            for (const auto& [bi, ei] : beams_) {
                const ElementBlock& blk = m.blocks[us(bi)];
                const Part& part = m.parts[us(blk.part)];
                b += fmt::format("\n\n beam/truss # ={:8d}      part ID  ={:10d}      material type={:8d}\n",
                                 blk.element_ids[us(ei)], part.id,
                                 material_type_number(m.materials[us(part.material)]));
                const BlockState& bs = s.blocks[us(bi)];
                if (bs.muscle.size() == k_muscle_fields * us(blk.n_elements)) {
                    // *MAT_156: length, activation, force-length factor, strain rate, passive,
                    // damping, active and total force (element/truss_muscle.hpp order).
                    b += "\n muscle data    length   actlevel  lgth coef    epsrate   pass frc   visc frc  activ frc"
                         "  total frc\n           ";
                    for (std::size_t k = 0; k < k_muscle_fields; ++k) b += e(bs.muscle[k_muscle_fields * us(ei) + k], 11, 3);
                    b += "\n";
                    continue;
                }
                b += "\n resultants      axial    shear-s    shear-t    moment-s   moment-t   torsion\n";
                b += fmt::format("           {}{}{}{}{}{}\n", e(bs.stress[us(ei)], 11, 3), e(0, 11, 3), e(0, 11, 3),
                                 e(0, 11, 3), e(0, 11, 3), e(0, 11, 3));
            }
        }
        if (!solids_.empty()) {
            b += fmt::format(
                "\n\n\n e l e m e n t   s t r e s s   c a l c u l a t i o n s   f o r   t i m e  s t e p{:9d}   "
                "( at time{} )\n",
                s.cycle, e(s.time, 12, 5));
            b += "\n element  materl\n"
                 "     ipt  stress       sig-xx      sig-yy      sig-zz      sig-xy      sig-yz      sig-zx"
                 "                       yield\n"
                 "           state                                                                           "
                 "       effsg      function\n";
            for (const auto& [bi, ei] : solids_) {
                const ElementBlock& blk = m.blocks[us(bi)];
                const real_t* t = &s.blocks[us(bi)].stress[6 * us(ei)];
                b += fmt::format("{:8d}-{:7d}\n", blk.element_ids[us(ei)], part_id_of(m, blk));
                b += fmt::format("       1 {:<7} {}{}{}{}{}{}{}{}\n", "elastic", e(t[0], 12, 4), e(t[1], 12, 4),
                                 e(t[2], 12, 4), e(t[3], 12, 4), e(t[4], 12, 4), e(t[5], 12, 4),
                                 e(von_mises_of(t), 14, 4), e(0, 14, 4));
            }
        }
        return b;
    }

private:
    std::vector<std::pair<index_t, index_t>> beams_, solids_;
};

class SpcforcAscii final : public HistoryFile {
public:
    using HistoryFile::HistoryFile;

protected:
    std::string header(const Model& m) override { return file_header(m); }
    std::string rows(const Model& m, const State& s) override {
        std::string b = fmt::format(" output at time ={}\n", e(s.time, 14, 5));
        real_t sum[3] = {0, 0, 0};
        for (const auto& c : m.constraints) {
            const real_t* f = &s.f_reaction[3 * us(c.node)];
            for (int j = 0; j < 3; ++j) sum[j] += f[j];
            b += fmt::format(" node={:8d} local x,y,z forces ={}{}{}  setid={:8d}\n", m.node_ids[us(c.node)],
                             e(f[0], 14, 4), e(f[1], 14, 4), e(f[2], 14, 4), 0);
        }
        b += fmt::format("             force resultants   ={}{}{}\n", e(sum[0], 14, 4), e(sum[1], 14, 4),
                         e(sum[2], 14, 4));
        return b;
    }
};

// matsum. With the Workspace, each part's internal and hourglass energy is the sum over the run
// of its blocks' per-task stress and hourglass work (Workspace::task_internal, task_hourglass,
// read after every cycle: a task lies in one block, a block in one part), so the parts add up to
// glstat's totals for every material law. The sums are part of the checkpoint record.
class MatsumAscii final : public HistoryFile {
public:
    MatsumAscii(const std::string& dir, real_t interval, const Model& m, const Workspace* ws)
        : HistoryFile(dir, "matsum", interval), ws_(ws) {
        if (ws_ != nullptr) work_.assign(2 * m.parts.size(), 0);
    }
    void on_start(const Model& m, const State& s) override {
        if (!resumed_) last_cycle_ = s.cycle;
        HistoryFile::on_start(m, s);
    }
    void on_cycle(const Model& m, const State& s) override {
        add_work(m, s);
        HistoryFile::on_cycle(m, s);
    }
    void on_finish(const Model& m, const State& s, solver::RunStatus status) override {
        add_work(m, s);  // an unstable run stops before the observers see its last cycle
        HistoryFile::on_finish(m, s, status);
    }
    void save_resume(ByteWriter& w) const override {
        HistoryFile::save_resume(w);
        w.put<std::int64_t>(last_cycle_);
        w.put<std::uint64_t>(work_.size());
        for (real_t v : work_) w.put(v);
    }
    void restore_resume(ByteReader& r) override {
        HistoryFile::restore_resume(r);
        last_cycle_ = r.get<std::int64_t>();
        work_.assign(r.get<std::uint64_t>(), 0);
        for (real_t& v : work_) v = r.get<real_t>();
        resumed_ = true;
    }

protected:
    std::string header(const Model& m) override {
        std::string h = file_header(m);
        bool titled = false;
        for (const Part& p : m.parts) titled = titled || !p.title.empty();
        if (!titled) return h;
        h += "{BEGIN LEGEND}\n Entity #        Title\n";
        for (const Part& p : m.parts) h += fmt::format("{:9d}     {:.70}\n", p.id, p.title);
        return h + "{END LEGEND}\n";
    }
    std::string rows(const Model& m, const State& s) override {
        const std::vector<PartSums> sums = compute_part_sums(m, s, ws_ != nullptr ? &work_ : nullptr);
        std::string b = fmt::format("\n\n time ={}\n", e(s.time, 13, 4));
        for (std::size_t p = 0; p < sums.size(); ++p) {
            const PartSums& q = sums[p];
            b += fmt::format(" mat.#={:5d}             inten={}     kinen={}\n", m.parts[p].id, e(q.internal, 13, 4),
                             e(q.kinetic, 13, 4));
            b += fmt::format("                         x-mom={}     y-mom={}     z-mom={}\n", e(q.momentum[0], 13, 4),
                             e(q.momentum[1], 13, 4), e(q.momentum[2], 13, 4));
            b += fmt::format("                         hgeng={}     +mass={}\n", e(q.hourglass, 13, 4),
                             e(q.added_mass, 13, 4));
        }
        return b;
    }

private:
    // Adds the work of the cycle the Workspace holds, once per cycle.
    void add_work(const Model& m, const State& s) {
        if (ws_ == nullptr || s.cycle == last_cycle_ || ws_->task_internal.size() != ws_->tasks.size()) return;
        for (std::size_t i = 0; i < ws_->tasks.size(); ++i) {
            const std::size_t p = us(m.blocks[us(ws_->tasks[i].block)].part);
            work_[2 * p] += ws_->task_internal[i];
            work_[2 * p + 1] += ws_->task_hourglass[i];
        }
        last_cycle_ = s.cycle;
    }
    const Workspace* ws_;
    std::vector<real_t> work_;  // (n_parts x 2) stress work, hourglass work since t = 0
    std::int64_t last_cycle_ = 0;
    bool resumed_ = false;
};

// Mass of the nodes of surface `side` that carry a contact force at the last contact call
// (ContactState::force, the sum over all interfaces: a node shared by two interfaces counts in
// both when either pushes it), summed in node order.
real_t contact_mass(const Model& m, const State& s, const contact::Surface& side) {
    const auto& local = m.contact.local_of_node;
    const auto& force = s.contact.force;
    real_t mass = 0;
    for (index_t n : side.nodes) {
        const index_t k = us(n) < local.size() ? local[us(n)] : k_no_index;
        if (k == k_no_index || 3 * us(k) + 2 >= force.size() || us(n) >= s.mass.size()) continue;
        const real_t* f = &force[3 * us(k)];
        if (f[0] != 0 || f[1] != 0 || f[2] != 0) mass += s.mass[us(n)];
    }
    return mass;
}

// rcforc: per interface, the slave side's line, then the master side's (the contact force on
// that side's nodes, rcforc.csv's values; mass: that of the side's nodes in contact, see
// contact_mass). Single-surface contacts get LS-DYNA's note line instead.
class RcforcAscii final : public HistoryFile {
public:
    using HistoryFile::HistoryFile;

protected:
    std::string header(const Model& m) override {
        std::string h = file_header(m);
        bool titled = false;
        for (const auto& c : m.contact.interfaces) titled = titled || !c.title.empty();
        if (!titled) return h;
        h += "\n{BEGIN LEGEND}\n Entity #        Title\n";
        for (const auto& c : m.contact.interfaces) h += fmt::format("{:9d}     {:.70}\n", c.id, c.title);
        return h + "{END LEGEND}\n\n";
    }
    std::string rows(const Model& m, const State& s) override {
        std::string b;
        for (std::size_t i = 0; i < m.contact.interfaces.size() && i < s.contact.resultants.size(); ++i) {
            const auto& c = m.contact.interfaces[i];
            if (c.type == contact::ContactType::single_surface) {
                b += fmt::format(" interface number, {:9d},is single surface-resultants are undefined\n", c.id);
                continue;
            }
            const auto& r = s.contact.resultants[i];
            const real_t mass[2] = {contact_mass(m, s, c.a), contact_mass(m, s, c.b)};
            for (const auto& [side, f, mi] : {std::tuple{"slave ", &r.slave, 0}, std::tuple{"master", &r.master, 1}})
                b += fmt::format("  {}{:11d} time{}  x {}  y {}  z {} mass {}\n", side, c.id, e(s.time, 12, 5),
                                 e((*f)[0], 12, 5), e((*f)[1], 12, 5), e((*f)[2], 12, 5), e(mass[mi], 12, 5));
        }
        return b;
    }
};

// rwforc: the column header once, then per wall and output time
// "%12.5E%8d%15.6E%15.6E%15.6E%15.6E": time, wall id, normal force (along the wall normal, the
// side the structure stays on), x, y, z force of the wall on the structure (rwforc.csv's values).
class RwforcAscii final : public HistoryFile {
public:
    using HistoryFile::HistoryFile;

protected:
    std::string header(const Model& m) override {
        return file_header(m) + "\n\n    time       wall#   normal-force    x-force        y-force        z-force\n";
    }
    std::string rows(const Model& m, const State& s) override {
        std::string b;
        for (std::size_t w = 0; w < m.rigid_walls.size() && w < s.walls.constraint_force.size(); ++w) {
            const auto f = contact::rigid_wall_force(s.walls, w);
            const auto& n = m.rigid_walls[w].normal;
            const real_t fn = f[0] * n[0] + f[1] * n[1] + f[2] * n[2];
            b += fmt::format("{}{:8d}{}{}{}{}\n", e(s.time, 12, 5), m.rigid_walls[w].id, e(fn, 15, 6), e(f[0], 15, 6),
                             e(f[1], 15, 6), e(f[2], 15, 6));
        }
        return b;
    }
};

// Strain energy of an elastic element from its stress: trusses F^2 L0 / (2 E A) (exact for the
// linear truss), solids V0 / (2E) [(1 + nu) s:s - nu tr(s)^2] (the small-strain energy density).
real_t elastic_energy(const Model& m, const ElementBlock& blk, const BlockState& bs, std::size_t e) {
    const Part& part = m.parts[us(blk.part)];
    const auto* mat = std::get_if<ElasticMaterial>(&m.materials[us(part.material)].law);
    if (mat == nullptr || !(mat->young > 0)) return 0;
    if (blk.type == ElementType::truss) {
        const real_t area = m.sections[us(part.section)].area;
        const real_t f = bs.stress[e];
        return area > 0 ? f * f * bs.reference[e] / (2 * mat->young * area) : 0;
    }
    const real_t* t = &bs.stress[6 * e];
    const real_t tr = t[0] + t[1] + t[2];
    const real_t ss = t[0] * t[0] + t[1] * t[1] + t[2] * t[2] + 2 * (t[3] * t[3] + t[4] * t[4] + t[5] * t[5]);
    return bs.reference[e] / (2 * mat->young) * ((1 + mat->poisson) * ss - mat->poisson * tr * tr);
}

}  // namespace

real_t ascii_value(real_t v) { return std::fabs(v) < 1e-99 ? 0.0 : v; }

std::vector<real_t> elastic_part_energy(const Model& m, const State& s) {
    std::vector<real_t> out(m.parts.size(), 0);
    for (std::size_t b = 0; b < m.blocks.size(); ++b)
        for (std::size_t e = 0; e < us(m.blocks[b].n_elements); ++e)
            out[us(m.blocks[b].part)] += elastic_energy(m, m.blocks[b], s.blocks[b], e);
    return out;
}

DtControl find_dt_control(const Model& m, const State& s, const Workspace& ws) {
    DtControl out;
    real_t best = std::numeric_limits<real_t>::infinity();
    const bool scaled = m.control.dt2ms != 0;
    for (std::size_t b = 0; b < m.blocks.size() && b < ws.elem_dt.size(); ++b) {
        const std::vector<real_t>& dt = ws.elem_dt[b];
        const BlockState& bs = s.blocks[b];
        for (std::size_t e = 0; e < dt.size(); ++e) {
            real_t d = dt[e];
            if (!std::isfinite(d)) continue;  // rigid elements
            // Mass scaling: the element's step with its added mass (solver's apply_mass_scaling).
            if (scaled && bs.mass[e] > 0) d *= std::sqrt((bs.mass[e] + bs.added_mass[e]) / bs.mass[e]);
            if (d < best) {
                best = d;
                out.block = static_cast<index_t>(b);
                out.element = static_cast<index_t>(e);
            }
        }
    }
    if (m.control.dt_max_curve != k_no_index &&
        m.curves[us(m.control.dt_max_curve)].evaluate(s.time) < m.control.tssfac * best)
        out.curve = true;
    return out;
}

std::string glstat_dt_line(const Model& m, const State& s, const DtControl* c) {
    if (c == nullptr || (c->block == k_no_index && !c->curve)) return fmt::format("\n\n dt of cycle{:8d}\n\n", s.cycle);
    if (c->curve) return fmt::format("\n\n dt of cycle{:8d} is controlled by load curve\n\n", s.cycle);
    const ElementBlock& blk = m.blocks[us(c->block)];
    // LS-DYNA's element type names: trusses are beam elements there.
    const char* type = blk.type == ElementType::truss ? "beam" : "solid";
    return fmt::format("\n\n dt of cycle{:8d} is controlled by {:<10}{:10d} of part{:10d}\n\n", s.cycle, type,
                       blk.element_ids[us(c->element)], part_id_of(m, blk));
}

std::vector<PartSums> compute_part_sums(const Model& m, const State& s, const std::vector<real_t>* work) {
    std::vector<PartSums> sums(m.parts.size());
    if (work != nullptr && work->size() == 2 * sums.size()) {
        for (std::size_t p = 0; p < sums.size(); ++p) {
            sums[p].internal = (*work)[2 * p];
            sums[p].hourglass = (*work)[2 * p + 1];
        }
    } else {
        const std::vector<real_t> elastic = elastic_part_energy(m, s);
        for (std::size_t p = 0; p < sums.size(); ++p) sums[p].internal = elastic[p];
    }
    // Lumped mass each node receives from all elements: the denominator of the parts' shares.
    std::vector<real_t> node_share(us(m.n_nodes()), 0);
    for (std::size_t b = 0; b < m.blocks.size(); ++b) {
        const ElementBlock& blk = m.blocks[b];
        const BlockState& bs = s.blocks[b];
        const int npe = blk.nodes_per_element;
        for (std::size_t e = 0; e < us(blk.n_elements); ++e)
            for (int c = 0; c < npe; ++c)
                node_share[us(blk.nodes[e * us(npe) + us(c)])] += (bs.mass[e] + bs.added_mass[e]) / npe;
    }
    for (std::size_t b = 0; b < m.blocks.size(); ++b) {
        const ElementBlock& blk = m.blocks[b];
        const BlockState& bs = s.blocks[b];
        PartSums& q = sums[us(blk.part)];
        const int npe = blk.nodes_per_element;
        for (std::size_t e = 0; e < us(blk.n_elements); ++e) {
            q.added_mass += bs.added_mass[e];
            for (int c = 0; c < npe; ++c) {
                const std::size_t n = us(blk.nodes[e * us(npe) + us(c)]);
                const real_t w = (bs.mass[e] + bs.added_mass[e]) / npe / node_share[n];
                real_t v2 = 0;
                for (std::size_t j = 0; j < 3; ++j) {
                    const real_t v = velocity_at_time(s, 3 * n + j);
                    q.momentum[j] += w * s.mass[n] * v;
                    v2 += v * v;
                }
                q.kinetic += 0.5 * w * s.mass[n] * v2;
            }
        }
    }
    return sums;
}

std::vector<std::unique_ptr<OutputWriter>> make_ascii_histories(const Model& m, const std::string& dir,
                                                                real_t end_time, const Workspace* ws) {
    std::vector<std::unique_ptr<OutputWriter>> out;
    const auto& o = m.output;
    const real_t glstat_dt = glstat_interval(m, end_time);
    out.push_back(std::make_unique<GlstatAscii>(dir, glstat_dt, ws));
    if (o.nodout_dt > 0 && !o.history_nodes.empty())
        out.push_back(std::make_unique<NodoutAscii>(dir, "nodout", o.nodout_dt));
    if (o.elout_dt > 0 && (!o.history_beams.empty() || !o.history_solids.empty()))
        out.push_back(std::make_unique<EloutAscii>(dir, o.elout_dt, m));
    if (o.spcforc_dt > 0 && !m.constraints.empty())
        out.push_back(std::make_unique<SpcforcAscii>(dir, "spcforc", o.spcforc_dt));
    if (o.matsum_dt > 0 && !m.parts.empty()) out.push_back(std::make_unique<MatsumAscii>(dir, o.matsum_dt, m, ws));
    if (o.rcforc_dt > 0 && !m.contact.empty()) out.push_back(std::make_unique<RcforcAscii>(dir, "rcforc", o.rcforc_dt));
    if (o.rwforc_dt > 0 && !m.rigid_walls.empty())
        out.push_back(std::make_unique<RwforcAscii>(dir, "rwforc", o.rwforc_dt));
    return out;
}

}  // namespace myodyn::output
