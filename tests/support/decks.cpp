#include <cstdint>
#include "support/decks.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/compile.hpp"

namespace myodyn::test {

std::string TetBox::mesh_cards(int pid) const {
    std::string s = "*NODE\n";
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i)
                s += fmt::format("{:>8}{:>16.9g}{:>16.9g}{:>16.9g}\n", node_id(i, j, k), lx * i / nx,
                                 ly * j / ny, lz * k / nz);
    s += "*ELEMENT_SOLID\n";
    int eid = 1;
    // Kuhn split of the cube along its main diagonal c0 -> c6 into 6 positive tets.
    static const int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const int c[8] = {node_id(i, j, k),         node_id(i + 1, j, k),     node_id(i + 1, j + 1, k),
                                  node_id(i, j + 1, k),     node_id(i, j, k + 1),     node_id(i + 1, j, k + 1),
                                  node_id(i + 1, j + 1, k + 1), node_id(i, j + 1, k + 1)};
                for (const auto& t : tets) {
                    const int n4 = c[t[3]];
                    s += fmt::format("{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}\n", eid++, pid, c[t[0]],
                                     c[t[1]], c[t[2]], n4, n4, n4, n4, n4);
                }
            }
    return s;
}

std::string truss_chain_cards(int n, double length, int pid) {
    std::string s = "*NODE\n";
    for (int i = 0; i <= n; ++i) s += fmt::format("{:>8}{:>16.9g}{:>16}{:>16}\n", i + 1, length * i / n, 0.0, 0.0);
    s += "*ELEMENT_BEAM\n";
    for (int i = 0; i < n; ++i) s += fmt::format("{:>8}{:>8}{:>8}{:>8}\n", i + 1, pid, i + 1, i + 2);
    return s;
}

std::string elastic_solid_part(int id, double rho, double e, double nu) {
    return fmt::format("*PART\npart {0}\n{0},{0},{0}\n*SECTION_SOLID\n{0},10\n*MAT_ELASTIC\n{0},{1:.17g},{2:.17g},{3:.17g}\n",
                       id, rho, e, nu);
}

std::string elastic_truss_part(int id, double rho, double e, double nu, double area) {
    return fmt::format(
        "*PART\npart {0}\n{0},{0},{0}\n*SECTION_BEAM\n{0},3\n{4:.17g}\n*MAT_ELASTIC\n{0},{1:.17g},{2:.17g},{3:.17g}\n", id,
        rho, e, nu, area);
}

Model compile_text(const std::string& deck, const std::string& name) {
    io::CompileResult r = io::compile_deck(io::read_deck_from_string(deck, name));
    if (!r.unsupported.empty()) throw std::runtime_error("test deck uses unsupported keyword " + r.unsupported[0].what);
    return std::move(r.model);
}

Recorded run_model(const Model& model, const solver::RunOptions& options) {
    Recorded rec;
    Workspace ws;
    rec.result = solver::run(model, rec.state, ws, {}, options);
    return rec;
}

CliResult run_cli(const std::vector<std::string>& args) {
    std::string cmd = MYODYN_EXE;
    for (const auto& a : args) cmd += " '" + a + "'";
    cmd += " 2>&1";
    CliResult r;
    FILE* p = popen(cmd.c_str(), "r");
    if (p == nullptr) throw std::runtime_error("cannot start " + cmd);
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
    const int status = pclose(p);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string temp_dir(const std::string& name) {
    // ctest runs every test in its own process, in parallel: tests that share a folder name must
    // not share (and remove) each other's folder. The folder is therefore keyed by the running
    // test (or by the process outside a test body, e.g. in SetUpTestSuite).
    std::string key;
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
        key = std::string(info->test_suite_name()) + "." + info->name();
    else
        key = "pid" + std::to_string(::getpid());
    for (char& c : key)
        if (c == '/' || c == '\\' || c == ' ') c = '_';
    const std::filesystem::path p = std::filesystem::path(MYODYN_TEST_TMP) / name / key;
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p.string();
}

void write_file(const std::string& path, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream out(path, std::ios::trunc);
    out << text;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::size_t Csv::column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
    throw std::runtime_error("no CSV column " + name);
}

// A number, or for a word (rcforc's side "slave"/"master") a code that is the same for the same
// word: -(1 + FNV-1a hash mod 2^20), so that comparisons of rows still see a changed word.
static double csv_number(const std::string& f) {
    std::size_t used = 0;
    try {
        const double v = std::stod(f, &used);
        if (used == f.size()) return v;
    } catch (const std::exception&) {
    }
    std::uint32_t h = 2166136261u;
    for (unsigned char c : f) h = (h ^ c) * 16777619u;
    return -(1.0 + static_cast<double>(h % (1u << 20)));
}

Csv read_csv(const std::string& path) {
    Csv csv;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::string line;
    std::getline(in, line);
    std::stringstream hs(line);
    for (std::string f; std::getline(hs, f, ',');) csv.header.push_back(f);
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::stringstream ls(line);
        for (std::string f; std::getline(ls, f, ',');) row.push_back(f.empty() ? 0.0 : csv_number(f));
        // getline drops a trailing empty field: pad so that every row is as long as the header.
        if (row.size() < csv.header.size()) row.resize(csv.header.size(), 0.0);
        csv.rows.push_back(row);
    }
    return csv;
}


// --- Added for the verification suite (additive) ---

std::string tet_box_cards_at(const TetBox& box, int pid, int node_offset, int element_offset,
                             const std::array<double, 3>& origin) {
    std::string s = "*NODE\n";
    for (int k = 0; k <= box.nz; ++k)
        for (int j = 0; j <= box.ny; ++j)
            for (int i = 0; i <= box.nx; ++i)
                s += fmt::format("{:>8}{:>16.9g}{:>16.9g}{:>16.9g}\n", node_offset + box.node_id(i, j, k),
                                 origin[0] + box.lx * i / box.nx, origin[1] + box.ly * j / box.ny,
                                 origin[2] + box.lz * k / box.nz);
    // Reuse the element cards of mesh_cards with the ids shifted.
    const std::string base = box.mesh_cards(pid);
    const std::size_t at = base.find("*ELEMENT_SOLID\n");
    s += "*ELEMENT_SOLID\n";
    std::stringstream lines(base.substr(at + 15));
    for (std::string line; std::getline(lines, line);) {
        if (line.empty()) continue;
        std::stringstream f(line);
        long v[10];
        for (long& x : v) f >> x;
        s += fmt::format("{:>8}{:>8}", v[0] + element_offset, v[1]);
        for (int k = 2; k < 10; ++k) s += fmt::format("{:>8}", v[k] + node_offset);
        s += "\n";
    }
    return s;
}

std::string node_set_cards(int sid, const std::vector<int>& ids) {
    std::string s = fmt::format("*SET_NODE_LIST\n{}\n", sid);
    for (std::size_t i = 0; i < ids.size(); ++i) {
        s += fmt::format("{:>10}", ids[i]);
        if (i % 8 == 7 || i + 1 == ids.size()) s += "\n";
    }
    return s;
}

namespace {
class CallbackObserver final : public solver::Observer {
public:
    explicit CallbackObserver(const CycleCallback& cb) : cb_(cb) {}
    void on_start(const Model& m, const State& s) override { cb_(m, s); }
    void on_cycle(const Model& m, const State& s) override { cb_(m, s); }
    void on_finish(const Model&, const State&, solver::RunStatus) override {}

private:
    const CycleCallback& cb_;
};
}  // namespace

Recorded run_model_observed(const Model& model, const solver::RunOptions& options,
                            const CycleCallback& on_cycle) {
    Recorded rec;
    Workspace ws;
    CallbackObserver obs(on_cycle);
    solver::Observer* list[] = {&obs};
    rec.result = solver::run(model, rec.state, ws, list, options);
    return rec;
}

}  // namespace myodyn::test
