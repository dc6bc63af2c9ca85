#include "output/plots.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "output/file_io.hpp"

namespace myodyn::output {

namespace fs = std::filesystem;

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    int column(const std::string& name) const {
        const auto it = std::find(header.begin(), header.end(), name);
        return it == header.end() ? -1 : static_cast<int>(it - header.begin());
    }
};

// A history CSV (history_writers.hpp): a header row, then numbers; empty fields read as NaN.
bool read_table(const std::string& path, Table& t) {
    std::ifstream in(path);
    if (!in) return false;
    std::string line;
    if (!std::getline(in, line)) return false;
    std::stringstream hs(line);
    for (std::string f; std::getline(hs, f, ',');) t.header.push_back(f);
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::stringstream ls(line);
        for (std::string f; std::getline(ls, f, ',');) row.push_back(f.empty() ? k_nan : std::strtod(f.c_str(), nullptr));
        if (row.size() + 1 >= t.header.size()) {  // a trailing empty field is dropped by getline
            row.resize(t.header.size(), k_nan);
            t.rows.push_back(std::move(row));
        }
    }
    return true;
}

// A gnuplot single-quoted string ('' is a quote inside).
std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
}

std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string label(const std::string& what, const std::string& unit) {
    return unit.empty() ? what : fmt::format("{} [{}]", what, unit);
}

class Plotter {
public:
    Plotter(const PlotRequest& r, PlotReport& report)
        : req_(r), report_(report), units_(r.units.empty() ? recorded_units(r.dir) : unit_system(r.units)),
          plots_(fs::path(r.dir) / "plots") {
        fs::create_directories(plots_ / "data");
        terminal_ = std::system(fmt::format("{} -e 'set terminal pngcairo' >/dev/null 2>&1",
                                            shell_quote(r.gnuplot)).c_str()) == 0
                        ? "pngcairo size 1200,800 noenhanced font ',11'"
                        : "png size 1200,800 noenhanced";
        title_ = run_title(r.dir);
    }

    void energy() {
        const std::string csv = (fs::path(req_.dir) / "glstat.csv").string();
        Table t;
        if (!read_table(csv, t)) return skip("energy: no glstat.csv in " + req_.dir);
        std::string curves;
        for (const char* name : {"kinetic", "internal", "hourglass", "contact", "external_work", "damping", "total"}) {
            const int c = t.column(name);
            if (c < 0) continue;
            if (!curves.empty()) curves += ", \\\n     ";
            curves += fmt::format("{} using 1:{} every ::1 with lines lw 2 title {}", quote(csv), c + 1, quote(name));
        }
        draw("energy", fmt::format("set datafile separator ','\nset title {}\nset xlabel {}\nset ylabel {}\nplot {}\n",
                                   quote("Energies - " + title_), quote(label("time", units_.time)),
                                   quote(label("energy", units_.energy)), curves));
        const int r = t.column("energy_ratio");
        if (r >= 0)
            draw("energy_ratio",
                 fmt::format("set datafile separator ','\nset title {}\nset xlabel {}\nset ylabel {}\n"
                             "plot {} using 1:{} every ::1 with lines lw 2 title 'energy ratio'\n",
                             quote("Energy ratio - " + title_), quote(label("time", units_.time)),
                             quote("total / (initial + external work)"), quote(csv), r + 1));
    }

    void nodes() {
        Table t;
        if (!read_table((fs::path(req_.dir) / "nodout.csv").string(), t))
            return skip("nodes: no nodout.csv in " + req_.dir + " (the deck has no *DATABASE_NODOUT)");
        std::vector<id_t> ids = req_.nodes;
        if (ids.empty()) {
            for (const auto& row : t.rows) {
                const auto id = static_cast<id_t>(row[1]);
                if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
                if (ids.size() == 8) break;
            }
        }
        for (id_t id : ids) {
            const std::string data = (plots_ / "data" / fmt::format("node_{}.dat", id)).string();
            std::string text = "# time ux uy uz vx vy vz\n";
            for (const auto& row : t.rows)
                if (static_cast<id_t>(row[1]) == id)
                    text += fmt::format("{} {} {} {} {} {} {}\n", row[0], row[5], row[6], row[7], row[8], row[9], row[10]);
            if (text.find('\n') + 1 == text.size())
                throw PlotError(fmt::format("node {} has no history in nodout.csv (add it to *DATABASE_HISTORY_NODE)", id));
            write_file_atomically(data, text);
            const auto panel = [&](const std::string& what, const std::string& unit, int first) {
                return fmt::format("set title {}\nset ylabel {}\nplot {} using 1:{} w l lw 2 t 'x', '' using 1:{} w l lw 2 "
                                   "t 'y', '' using 1:{} w l lw 2 t 'z'\n",
                                   quote(fmt::format("node {} {} - {}", id, what, title_)), quote(label(what, unit)),
                                   quote(data), first, first + 1, first + 2);
            };
            draw(fmt::format("node_{}", id), "set multiplot layout 2,1\nset xlabel " + quote(label("time", units_.time)) +
                                                 "\n" + panel("displacement", units_.length, 2) +
                                                 panel("velocity", units_.velocity, 5) + "unset multiplot\n");
        }
    }

    void elements() {
        Table t;
        if (!read_table((fs::path(req_.dir) / "elout.csv").string(), t))
            return skip("elements: no elout.csv in " + req_.dir + " (the deck has no *DATABASE_ELOUT)");
        // Truss rows fill axial_force and leave the stresses empty; solid rows the other way round.
        std::map<id_t, std::string> truss, solid;
        const int vm = t.column("von_mises"), p = t.column("pressure"), f = t.column("axial_force");
        for (const auto& row : t.rows) {
            const auto id = static_cast<id_t>(row[1]);
            if (!std::isnan(row[static_cast<std::size_t>(vm)]))
                solid[id] += fmt::format("{} {} {}\n", row[0], row[static_cast<std::size_t>(vm)],
                                         row[static_cast<std::size_t>(p)]);
            else
                truss[id] += fmt::format("{} {}\n", row[0], row[static_cast<std::size_t>(f)]);
        }
        const auto series = [&](const std::map<id_t, std::string>& set, const std::string& kind, int column) {
            std::string curves;
            for (const auto& [id, text] : set) {
                const std::string data = (plots_ / "data" / fmt::format("{}_{}.dat", kind, id)).string();
                write_file_atomically(data, text);
                if (!curves.empty()) curves += ", ";
                curves += fmt::format("{} using 1:{} w l lw 2 t '{} {}'", quote(data), column, kind, id);
            }
            return curves;
        };
        const std::string xl = "set xlabel " + quote(label("time", units_.time)) + "\n";
        muscle(t);
        if (!truss.empty())
            draw("truss_force", xl + fmt::format("set title {}\nset ylabel {}\nplot {}\n", quote("Truss axial force - " + title_),
                                                 quote(label("axial force", units_.force)), series(truss, "truss", 2)));
        if (!solid.empty())
            draw("solid_stress",
                 "set multiplot layout 2,1\n" + xl +
                     fmt::format("set title {}\nset ylabel {}\nplot {}\n", quote("Solid von Mises stress - " + title_),
                                 quote(label("von Mises stress", units_.stress)), series(solid, "solid", 2)) +
                     fmt::format("set title {}\nset ylabel {}\nplot {}\n", quote("Solid pressure - " + title_),
                                 quote(label("pressure", units_.stress)), series(solid, "solid", 3)) +
                     "unset multiplot\n");
    }

    // Contact interface resultants (rcforc.csv: one curve per interface side and component) and
    // rigid-wall forces (rwforc.csv).
    void contact() {
        Table rc, rw;
        const bool has_rc = read_table((fs::path(req_.dir) / "rcforc.csv").string(), rc);
        const bool has_rw = read_table((fs::path(req_.dir) / "rwforc.csv").string(), rw);
        if (!has_rc && !has_rw)
            return skip("contact: no rcforc.csv or rwforc.csv in " + req_.dir +
                        " (the deck has no *DATABASE_RCFORC / *DATABASE_RWFORC)");
        const std::string xl = "set xlabel " + quote(label("time", units_.time)) + "\n";
        const std::string yl = "set ylabel " + quote(label("force", units_.force)) + "\n";
        if (has_rc) {
            // The side column is a word (slave / master): read the rows as text.
            std::map<std::string, std::string> series;
            std::ifstream in(fs::path(req_.dir) / "rcforc.csv");
            std::string line;
            std::getline(in, line);
            while (std::getline(in, line)) {
                std::vector<std::string> f;
                std::stringstream ls(line);
                for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
                if (f.size() == 6) series[f[1] + "_" + f[2]] += f[0] + " " + f[3] + " " + f[4] + " " + f[5] + "\n";
            }
            std::string curves;
            for (const auto& [key, text] : series) {
                const std::string data = (plots_ / "data" / fmt::format("contact_{}.dat", key)).string();
                write_file_atomically(data, text);
                for (int c = 0; c < 3; ++c)
                    curves += fmt::format("{}{} using 1:{} w l lw 2 t 'contact {} {}'", curves.empty() ? "" : ", ",
                                          quote(data), c + 2, key, "xyz"[c]);
            }
            if (!curves.empty())
                draw("contact_force", xl + yl + fmt::format("set title {}\nplot {}\n",
                                                            quote("Contact forces - " + title_), curves));
        }
        if (has_rw && !rw.rows.empty()) {
            std::map<id_t, std::string> walls;
            for (const auto& row : rw.rows)
                walls[static_cast<id_t>(row[1])] += fmt::format("{} {} {} {}\n", row[0], row[2], row[3], row[4]);
            std::string curves;
            for (const auto& [id, text] : walls) {
                const std::string data = (plots_ / "data" / fmt::format("wall_{}.dat", id)).string();
                write_file_atomically(data, text);
                for (int c = 0; c < 3; ++c)
                    curves += fmt::format("{}{} using 1:{} w l lw 2 t 'wall {} {}'", curves.empty() ? "" : ", ",
                                          quote(data), c + 2, id, "xyz"[c]);
            }
            draw("wall_force", xl + yl + fmt::format("set title {}\nplot {}\n", quote("Rigid-wall forces - " + title_),
                                                     curves));
        }
    }

private:
    void skip(const std::string& why) { report_.skipped.push_back(why); }

    // *MAT_156 history trusses (elout.csv's muscle columns): activation and total force.
    void muscle(const Table& t) {
        const int act = t.column("activation"), force = t.column("total_force");
        if (act < 0 || force < 0) return;
        std::map<id_t, std::string> rows;
        for (const auto& row : t.rows)
            if (!std::isnan(row[static_cast<std::size_t>(act)]))
                rows[static_cast<id_t>(row[1])] += fmt::format("{} {} {}\n", row[0], row[static_cast<std::size_t>(act)],
                                                               row[static_cast<std::size_t>(force)]);
        if (rows.empty()) return;
        std::string a, f;
        for (const auto& [id, text] : rows) {
            const std::string data = (plots_ / "data" / fmt::format("muscle_{}.dat", id)).string();
            write_file_atomically(data, text);
            a += fmt::format("{}{} using 1:2 w l lw 2 t 'truss {}'", a.empty() ? "" : ", ", quote(data), id);
            f += fmt::format("{}{} using 1:3 w l lw 2 t 'truss {}'", f.empty() ? "" : ", ", quote(data), id);
        }
        draw("muscle", "set multiplot layout 2,1\nset xlabel " + quote(label("time", units_.time)) + "\n" +
                           fmt::format("set title {}\nset ylabel 'activation'\nplot {}\n",
                                       quote("Muscle activation - " + title_), a) +
                           fmt::format("set title {}\nset ylabel {}\nplot {}\n", quote("Muscle force - " + title_),
                                       quote(label("total force", units_.force)), f) +
                           "unset multiplot\n");
    }

    // Writes NAME.gp and runs it into NAME.png (through a temporary file and a rename).
    void draw(const std::string& name, const std::string& body) {
        const std::string png = (plots_ / (name + ".png")).string();
        const std::string gp = (plots_ / (name + ".gp")).string();
        write_file_atomically(gp, fmt::format("# myodyn plot: {}\nset terminal {}\nif (!exists('out')) out = {}\n"
                                              "set output out\nset grid\nset key outside right\n{}",
                                              name, terminal_, quote(png), body));
        const std::string tmp = png + ".tmp";
        const std::string cmd = fmt::format("{} -e {} {} 2>&1", shell_quote(req_.gnuplot),
                                            shell_quote("out=" + quote(tmp)), shell_quote(gp));
        std::string log;
        if (FILE* p = popen(cmd.c_str(), "r")) {
            char buf[512];
            for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) log.append(buf, n);
            if (pclose(p) != 0 || !fs::exists(tmp)) throw PlotError(fmt::format("gnuplot failed on {}:\n{}", gp, log));
        } else {
            throw PlotError("cannot run " + req_.gnuplot);
        }
        fs::rename(tmp, png);
        report_.written.push_back(png);
    }

    static std::string run_title(const std::string& dir) {
        std::ifstream in(fs::path(dir) / "summary.json");
        if (!in) return fs::path(dir).filename().string();
        const auto j = nlohmann::json::parse(in, nullptr, false);
        if (j.is_discarded()) return dir;
        const std::string title = j.value("title", "");
        return title.empty() ? fs::path(j.value("deck", dir)).filename().string() : title;
    }

    const PlotRequest& req_;
    PlotReport& report_;
    UnitSystem units_;
    fs::path plots_;
    std::string terminal_, title_;
};

}  // namespace

UnitSystem unit_system(const std::string& name) {
    // time, length, velocity, acceleration, force, stress, energy
    static const std::map<std::string, UnitSystem> k_systems = {
        {"mm-ms-kg", {"ms", "mm", "mm/ms", "mm/ms^2", "kN", "GPa", "J"}},
        {"mm-s-t", {"s", "mm", "mm/s", "mm/s^2", "N", "MPa", "mJ"}},
        {"mm-ms-g", {"ms", "mm", "mm/ms", "mm/ms^2", "N", "MPa", "mJ"}},
        {"m-s-kg", {"s", "m", "m/s", "m/s^2", "N", "Pa", "J"}},
    };
    if (name.empty()) return {};
    const auto it = k_systems.find(name);
    if (it == k_systems.end())
        throw PlotError(fmt::format("unknown unit system '{}' (known: {})", name, known_unit_systems()));
    return it->second;
}

std::string known_unit_systems() { return "mm-ms-kg, mm-s-t, mm-ms-g, m-s-kg"; }

UnitSystem unit_system_from_names(const std::string& length, const std::string& time, const std::string& mass) {
    const auto lower = [](std::string x) {
        for (char& c : x) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return x;
    };
    const std::string l = lower(length), m = lower(mass);
    std::string t = lower(time);
    if (t == "sec" || t == "second") t = "s";
    if (t == "micro_s") t = "us";
    const std::string ton = m == "mtrc_ton" ? "t" : m;
    static const std::map<std::string, std::string> k_named = {
        {"mm ms kg", "mm-ms-kg"}, {"mm s t", "mm-s-t"}, {"mm ms g", "mm-ms-g"}, {"m s kg", "m-s-kg"}};
    if (const auto it = k_named.find(l + " " + t + " " + ton); it != k_named.end()) return unit_system(it->second);
    if (l.empty() || t.empty() || m.empty()) return {};
    const std::string v = l + "/" + t, a = l + "/" + t + "^2";
    return {t, l, v, a, m + "*" + a, m + "/(" + l + "*" + t + "^2)", m + "*" + l + "^2/" + t + "^2"};
}

UnitSystem recorded_units(const std::string& dir) {
    std::ifstream in(fs::path(dir) / "run.log");
    std::string found;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("units: ", 0) == 0) found = line.substr(7);
    std::stringstream ss(found);
    std::string length, time, mass;
    ss >> length >> time >> mass;
    return unit_system_from_names(length, time, mass);
}

PlotReport make_plots(const PlotRequest& r) {
    if (!fs::is_directory(r.dir)) throw PlotError(fmt::format("'{}' is not a folder", r.dir));
    if (!fs::exists(fs::path(r.dir) / "glstat.csv"))
        throw PlotError(fmt::format("'{}' holds no run output (no glstat.csv)", r.dir));
    static const char* k_what[] = {"energy", "nodes", "elements", "contact", "all"};
    if (std::find(std::begin(k_what), std::end(k_what), r.what) == std::end(k_what))
        throw PlotError(fmt::format("--what {}: expected energy, nodes, elements, contact or all", r.what));
    PlotReport report;
    Plotter p(r, report);
    if (r.what == "energy" || r.what == "all") p.energy();
    if (r.what == "nodes" || r.what == "all" || !r.nodes.empty()) p.nodes();
    if (r.what == "elements" || r.what == "all") p.elements();
    if (r.what == "contact" || (r.what == "all" && (fs::exists(fs::path(r.dir) / "rcforc.csv") ||
                                                    fs::exists(fs::path(r.dir) / "rwforc.csv"))))
        p.contact();
    return report;
}

}  // namespace myodyn::output
