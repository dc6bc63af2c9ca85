#include "output/history_writers.hpp"

#include <fmt/format.h>

#include "output/derived.hpp"

namespace myodyn::output {

namespace {

// Shortest text that reads back to the same double.
std::string num(real_t v) { return fmt::format("{}", v); }

class GlstatCsv final : public HistoryFile {
public:
    using HistoryFile::HistoryFile;

protected:
    std::string header(const Model&) override {
        return "time,dt,kinetic,internal,hourglass,contact,external_work,damping,total,energy_ratio,"
               "added_mass\n";
    }
    std::string rows(const Model&, const State& s) override {
        const Energies& e = s.energy;
        return fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", num(s.time), num(s.dt), num(e.kinetic),
                           num(e.internal), num(e.hourglass), num(e.contact), num(e.external_work),
                           num(e.damping), num(e.total), num(e.energy_ratio), num(e.added_mass));
    }
};

class NodoutCsv final : public HistoryFile {
public:
    using HistoryFile::HistoryFile;

protected:
    std::string header(const Model&) override { return "time,node,x,y,z,ux,uy,uz,vx,vy,vz,ax,ay,az\n"; }
    std::string rows(const Model& m, const State& s) override {
        std::string out;
        for (index_t n : m.output.history_nodes) {
            const std::size_t k = 3 * us(n);
            out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", num(s.time), m.node_ids[us(n)],
                               num(s.x[k]), num(s.x[k + 1]), num(s.x[k + 2]), num(s.x[k] - m.x0[k]),
                               num(s.x[k + 1] - m.x0[k + 1]), num(s.x[k + 2] - m.x0[k + 2]),
                               num(velocity_at_time(s, k)), num(velocity_at_time(s, k + 1)),
                               num(velocity_at_time(s, k + 2)), num(s.a[k]), num(s.a[k + 1]), num(s.a[k + 2]));
        }
        return out;
    }
};

class EloutCsv final : public HistoryFile {
public:
    EloutCsv(const std::string& dir, real_t interval, const Model& m)
        : HistoryFile(dir, "elout.csv", interval),
          beams_(history_elements(m, m.output.history_beams)),
          solids_(history_elements(m, m.output.history_solids)) {
        for (const auto& be : beams_) {
            const Part& p = m.parts[us(m.blocks[us(be.first)].part)];
            muscle_ = muscle_ || std::holds_alternative<MuscleMaterial>(m.materials[us(p.material)].law);
        }
    }

protected:
    std::string header(const Model& m) override {
        // One file for all kinds: truss rows fill axial_force, solid rows the stresses. When a
        // history beam is a *MAT_156 truss, eight muscle columns follow (the values LS-DYNA's elout
        // lists for material 156); other decks keep the foundation's eleven columns.
        (void)m;
        return muscle_ ? "time,element,axial_force,sxx,syy,szz,sxy,syz,szx,von_mises,pressure,length,activation,f_length,"
                         "strain_rate,passive_force,damping_force,active_force,total_force\n"
                       : "time,element,axial_force,sxx,syy,szz,sxy,syz,szx,von_mises,pressure\n";
    }
    std::string rows(const Model& m, const State& s) override {
        std::string out;
        constexpr std::size_t nm = 8;  // BlockState::muscle columns (element/truss_muscle.hpp)
        for (const auto& [b, e] : beams_) {
            const BlockState& bs = s.blocks[us(b)];
            out += fmt::format("{},{},{},,,,,,,,", num(s.time), m.blocks[us(b)].element_ids[us(e)], num(bs.stress[us(e)]));
            if (muscle_) {
                const bool is_muscle = bs.muscle.size() >= nm * (us(e) + 1);
                for (std::size_t k = 0; k < nm; ++k) {
                    out += ',';
                    if (is_muscle) out += num(bs.muscle[nm * us(e) + k]);
                }
            }
            out += "\n";
        }
        for (const auto& [b, e] : solids_) {
            const real_t* t = &s.blocks[us(b)].stress[6 * us(e)];
            out += fmt::format("{},{},,{},{},{},{},{},{},{},{}{}\n", num(s.time), m.blocks[us(b)].element_ids[us(e)],
                               num(t[0]), num(t[1]), num(t[2]), num(t[3]), num(t[4]), num(t[5]),
                               num(von_mises_of(t)), num(pressure_of(t)), muscle_ ? ",,,,,,,," : "");
        }
        return out;
    }

private:
    std::vector<std::pair<index_t, index_t>> beams_, solids_;
    bool muscle_ = false;  // muscle columns present (set with the header)
};

class SpcforcCsv final : public HistoryFile {
public:
    using HistoryFile::HistoryFile;

protected:
    std::string header(const Model&) override { return "time,node,fx,fy,fz\n"; }
    std::string rows(const Model& m, const State& s) override {
        std::string out;
        for (const auto& c : m.constraints) {
            const std::size_t k = 3 * us(c.node);
            out += fmt::format("{},{},{},{},{}\n", num(s.time), m.node_ids[us(c.node)], num(s.f_reaction[k]),
                               num(s.f_reaction[k + 1]), num(s.f_reaction[k + 2]));
        }
        return out;
    }
};

// rcforc.csv: per contact interface and side, the contact force on that side's nodes.
class RcforcCsv final : public HistoryFile {
public:
    using HistoryFile::HistoryFile;

protected:
    std::string header(const Model&) override { return "time,contact,side,fx,fy,fz\n"; }
    std::string rows(const Model& m, const State& s) override {
        std::string out;
        for (std::size_t i = 0; i < m.contact.interfaces.size() && i < s.contact.resultants.size(); ++i) {
            const auto& r = s.contact.resultants[i];
            const id_t id = m.contact.interfaces[i].id;
            out += fmt::format("{},{},slave,{},{},{}\n", num(s.time), id, num(r.slave[0]), num(r.slave[1]),
                               num(r.slave[2]));
            out += fmt::format("{},{},master,{},{},{}\n", num(s.time), id, num(r.master[0]), num(r.master[1]),
                               num(r.master[2]));
        }
        return out;
    }
};

// rwforc.csv: per rigid wall, the force the wall exerts on the structure.
class RwforcCsv final : public HistoryFile {
public:
    using HistoryFile::HistoryFile;

protected:
    std::string header(const Model&) override { return "time,wall,fx,fy,fz\n"; }
    std::string rows(const Model& m, const State& s) override {
        std::string out;
        for (std::size_t w = 0; w < m.rigid_walls.size() && w < s.walls.constraint_force.size(); ++w) {
            const auto f = contact::rigid_wall_force(s.walls, w);
            out += fmt::format("{},{},{},{},{}\n", num(s.time), m.rigid_walls[w].id, num(f[0]), num(f[1]), num(f[2]));
        }
        return out;
    }
};

}  // namespace

bool OutputClock::due(real_t time) {
    if (interval_ <= 0) return false;
    // Round-off guard: a time within 1e-9 of an interval counts as reaching it.
    if (written_ && time < next_ - 1e-9 * interval_) return false;
    while (next_ <= time + 1e-9 * interval_) next_ += interval_;
    last_ = time;
    written_ = true;
    return true;
}

void OutputClock::save(ByteWriter& w) const {
    w.put(interval_);
    w.put(next_);
    w.put(last_);
    w.put<std::uint8_t>(written_ ? 1 : 0);
}

void OutputClock::restore(ByteReader& r) {
    interval_ = r.get<real_t>();
    next_ = r.get<real_t>();
    last_ = r.get<real_t>();
    written_ = r.get<std::uint8_t>() != 0;
}

void HistoryFile::on_start(const Model& m, const State& s) {
    if (resumed_) {
        file_.resume(path_, resume_size_);
        return;
    }
    file_.create(path_);
    std::string block = header(m);
    if (clock_.due(s.time)) block += rows(m, s);
    file_.append(block);
}

void HistoryFile::on_cycle(const Model& m, const State& s) {
    if (clock_.due(s.time)) file_.append(rows(m, s));
}

void HistoryFile::on_finish(const Model& m, const State& s, solver::RunStatus) {
    if (!file_.is_open()) return;
    if (!clock_.wrote_at(s.time)) file_.append(rows(m, s));
    file_.close();
}

void HistoryFile::save_resume(ByteWriter& w) const {
    clock_.save(w);
    w.put<std::uint64_t>(file_.size());
}

void HistoryFile::restore_resume(ByteReader& r) {
    clock_.restore(r);
    resume_size_ = r.get<std::uint64_t>();
    resumed_ = true;
}

real_t glstat_interval(const Model& m, real_t end_time) {
    return m.output.glstat_dt > 0 ? m.output.glstat_dt : end_time / 100.0;
}

std::vector<std::pair<index_t, index_t>> history_elements(const Model& m, const std::vector<id_t>& ids) {
    std::vector<std::pair<index_t, index_t>> out;
    for (id_t id : ids) {
        const auto be = m.find_element(id);
        if (be.first != k_no_index) out.push_back(be);
    }
    return out;
}

std::vector<std::unique_ptr<OutputWriter>> make_csv_histories(const Model& m, const std::string& dir,
                                                              real_t end_time) {
    std::vector<std::unique_ptr<OutputWriter>> out;
    const auto& o = m.output;
    out.push_back(std::make_unique<GlstatCsv>(dir, "glstat.csv", glstat_interval(m, end_time)));
    if (o.nodout_dt > 0 && !o.history_nodes.empty())
        out.push_back(std::make_unique<NodoutCsv>(dir, "nodout.csv", o.nodout_dt));
    if (o.elout_dt > 0 && (!o.history_beams.empty() || !o.history_solids.empty()))
        out.push_back(std::make_unique<EloutCsv>(dir, o.elout_dt, m));
    if (o.spcforc_dt > 0 && !m.constraints.empty())
        out.push_back(std::make_unique<SpcforcCsv>(dir, "spcforc.csv", o.spcforc_dt));
    if (o.rcforc_dt > 0 && !m.contact.empty())
        out.push_back(std::make_unique<RcforcCsv>(dir, "rcforc.csv", o.rcforc_dt));
    if (o.rwforc_dt > 0 && !m.rigid_walls.empty())
        out.push_back(std::make_unique<RwforcCsv>(dir, "rwforc.csv", o.rwforc_dt));
    return out;
}

}  // namespace myodyn::output
