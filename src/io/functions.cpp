// *DEFINE_FUNCTION, *DEFINE_FUNCTION_TABULATED and *DEFINE_CURVE_FUNCTION: compiled once into
// programs (io/expression.hpp), then linked to the curves and functions they call.
#include <algorithm>
#include <functional>
#include <map>

#include <fmt/format.h>

#include "io/expression.hpp"
#include "io/fields.hpp"
#include "io/parameters.hpp"
#include "io/raw_deck.hpp"
#include "io/text.hpp"

namespace myodyn::io::detail {

namespace {

// Parameters are visible in function text as &name (or a bare name no variable shadows).
ExpressionScope function_scope(const Deck& deck, int file) {
    ExpressionScope scope;
    scope.constant = [&deck, file](const std::string& name) -> std::optional<real_t> {
        const Parameter* p = deck.find_parameter(name, file);
        if (p == nullptr || p->type == 'C') return std::nullopt;
        return p->value;
    };
    scope.curve_references = true;
    scope.allow_external_calls = true;
    return scope;
}

// Card 1 of the function keywords: FID (I10) and HEADING (A70); free format splits at the first
// comma only, since a heading may contain commas.
std::pair<id_t, std::string> read_id_and_heading(const Deck& deck, const KeywordBlock& kw) {
    if (kw.cards.empty()) throw InputError(deck.loc(kw), kw.name, "FID", "missing card: FID HEADING");
    const Card& card = kw.cards[0];
    const std::size_t comma = card.text.find(',');
    const std::size_t w = static_cast<std::size_t>(field_width(10, kw.format));
    std::string id_text = trim(comma != std::string::npos ? card.text.substr(0, comma) : card.text.substr(0, w));
    const std::string heading = trim(comma != std::string::npos ? card.text.substr(comma + 1)
                                     : card.text.size() > w ? card.text.substr(w) : std::string());
    substitute_parameter(deck, card, kw.name, "FID", id_text);
    const auto id = parse_integer(id_text);
    if (!id || *id <= 0)
        throw InputError(deck.loc(card), kw.name, "FID",
                         fmt::format("'{}' is not a positive function id", id_text));
    return {offset_id(deck, kw, *id, IdKind::curve), heading};
}

// In a transformed include, curve references LCn of an expression take the curve id offset.
void offset_curve_references(const Deck& deck, const KeywordBlock& kw, Program& p) {
    const IncludeTransform* t = deck.transform_of(kw);
    if (t == nullptr || t->offset(IdKind::curve) == 0) return;
    for (std::size_t i = 0; i < p.externals.size(); ++i) {
        const std::string upper = to_upper(p.externals[i]);
        if (p.external_args[i] != 0 || upper.size() <= 2 || upper.compare(0, 2, "LC") != 0) continue;
        if (const auto id = parse_integer(upper.substr(2)))
            p.externals[i] = fmt::format("LC{}", t->apply(*id, IdKind::curve));
    }
}

// The cards from `first` on, joined by newlines (so line k of the text is card first + k - 1).
std::string join_cards(const KeywordBlock& kw, std::size_t first) {
    std::string out;
    for (std::size_t i = first; i < kw.cards.size(); ++i) {
        if (i > first) out += '\n';
        out += kw.cards[i].text;
    }
    return out;
}

[[noreturn]] void fail_in_text(const Deck& deck, const KeywordBlock& kw, std::size_t first, const char* field,
                               const std::string& what, const ExpressionError& e) {
    const std::size_t card = std::min(kw.cards.size() - 1, first + static_cast<std::size_t>(e.line() - 1));
    throw InputError(deck.loc(kw.cards[card]), kw.name, field,
                     fmt::format("{}, line {} of its text, column {}, at '{}': {}", what, e.line(), e.column(),
                                 e.token(), e.message()));
}

}  // namespace

void read_define_function(RawDeck& raw, const Deck& deck, const KeywordBlock& kw) {
    const auto [id, heading] = read_id_and_heading(deck, kw);
    if (kw.cards.size() < 2)
        throw InputError(deck.loc(kw.cards[0]), kw.name, "FUNCTION",
                         fmt::format("function {} has no body (expected e.g. 'float f(float x) {{ return x; }}')", id));
    Function f;
    f.id = id;
    f.heading = heading;
    f.source = join_cards(kw, 1);
    f.loc = deck.loc(kw.cards[0]);
    try {
        f.program = compile_function(f.source, function_scope(deck, kw.file), f.name);
        offset_curve_references(deck, kw, f.program);
    } catch (const ExpressionError& e) {
        fail_in_text(deck, kw, 1, "FUNCTION", fmt::format("function {}", id), e);
    }
    raw.functions.push_back(std::move(f));
}

void read_define_function_tabulated(RawDeck& raw, const Deck& deck, const KeywordBlock& kw) {
    const auto [id, heading] = read_id_and_heading(deck, kw);
    (void)heading;
    if (kw.cards.size() < 3)
        throw InputError(deck.loc(kw.cards[0]), kw.name, "FUNCTION",
                         fmt::format("tabulated function {} needs a name card and at least one point", id));
    TabulatedFunction t;
    t.id = id;
    t.name = trim(kw.cards[1].text);
    t.loc = deck.loc(kw.cards[0]);
    t.table.id = id;
    for (char c : t.name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
            throw InputError(deck.loc(kw.cards[1]), kw.name, "FUNCTION",
                             fmt::format("'{}' is not a function name (letters, digits and '_')", t.name));
    for (std::size_t i = 2; i < kw.cards.size(); ++i) {
        if (trim(kw.cards[i].text).empty()) continue;
        Fields p(deck, kw, kw.cards[i], {{"A1", 20}, {"O1", 20}});
        const real_t a = p.required_real(0);
        if (!t.table.x.empty() && !(a > t.table.x.back()))
            p.fail(0, fmt::format("abscissa {} does not increase (previous {})", a, t.table.x.back()));
        t.table.x.push_back(a);
        t.table.y.push_back(p.required_real(1));
    }
    raw.tabulated_functions.push_back(std::move(t));
}

int read_dattyp(const Fields& f, std::size_t i) {
    const id_t v = f.integer(i, 0);
    if (v < -100 || v > 100) f.fail(i, fmt::format("data type must be an integer in -100..100, got {}", v));
    return static_cast<int>(v);
}

std::string dattyp_refusal(const char* keyword, int dattyp) {
    return fmt::format("*{} DATTYP {} (a data type other than 0 changes how LS-DYNA reads the points and "
                       "offsets; not documented in the keyword reference myodyn follows)",
                       keyword, dattyp);
}

void read_define_curve_function(RawDeck& raw, const Deck& deck, const KeywordBlock& kw, bool titled) {
    const std::size_t d = titled ? 1 : 0;
    if (kw.cards.size() < d + 2)
        throw InputError(deck.loc(kw), kw.name, "FUNCTION",
                         "missing card: LCID SIDR SFA SFO OFFA OFFO DATTYP, then the expression card");
    Fields f(deck, kw, kw.cards[d], {"LCID", "SIDR", "SFA", "SFO", "OFFA", "OFFO", "DATTYP"});
    CurveFunction c;
    c.id = f.required_id(0, IdKind::curve);
    c.sfa = f.real(2, 1.0);
    c.sfo = f.real(3, 1.0);
    if (c.sfa == 0) c.sfa = 1.0;
    if (c.sfo == 0) c.sfo = 1.0;
    c.offa = f.real(4, 0.0);
    c.offo = f.real(5, 0.0);
    c.sidr = static_cast<int>(f.integer(1, 0));
    if (c.sidr < 0 || c.sidr > 2) f.fail(1, fmt::format("SIDR must be 0, 1 or 2, got {}", c.sidr));
    if (c.sidr == 1) raw.report_unsupported("*DEFINE_CURVE_FUNCTION SIDR 1 (dynamic relaxation)", f.loc());
    c.dattyp = read_dattyp(f, 6);
    if (c.dattyp != 0) raw.report_unsupported(dattyp_refusal("DEFINE_CURVE_FUNCTION", c.dattyp), f.loc());
    c.source = join_cards(kw, d + 1);
    c.loc = f.loc();
    ExpressionScope scope = function_scope(deck, kw.file);
    scope.arguments = {"TIME"};
    try {
        c.program = compile_expression(c.source, scope);
        offset_curve_references(deck, kw, c.program);
    } catch (const ExpressionError& e) {
        fail_in_text(deck, kw, d + 1, "FUNCTION", fmt::format("curve function {}", c.id), e);
    }
    raw.curve_functions.push_back(std::move(c));
}

namespace {

struct Linker {
    Model& m;
    std::map<id_t, index_t> curves, curve_functions;
    std::map<std::string, index_t> functions, tabulated;

    void index_all();
    void link(Program& p, const SourceLoc& loc, const char* keyword, const std::string& owner);
    void refuse_recursion();
};

void Linker::index_all() {
    for (std::size_t i = 0; i < m.curves.size(); ++i) curves[m.curves[i].id] = static_cast<index_t>(i);
    for (std::size_t i = 0; i < m.curve_functions.size(); ++i) {
        const CurveFunction& c = m.curve_functions[i];
        if (curves.count(c.id) != 0 || !curve_functions.emplace(c.id, static_cast<index_t>(i)).second)
            throw InputError(c.loc, "DEFINE_CURVE_FUNCTION", "LCID",
                             fmt::format("curve {} is defined twice (curve ids are shared by *DEFINE_CURVE "
                                         "and *DEFINE_CURVE_FUNCTION)",
                                         c.id));
    }
    std::map<id_t, SourceLoc> ids;
    auto claim_id = [&](id_t id, const SourceLoc& loc, const char* keyword) {
        if (const auto [it, fresh] = ids.emplace(id, loc); !fresh)
            throw InputError(loc, keyword, "FID",
                             fmt::format("function id {} is defined twice (first at {}:{})", id, it->second.file,
                                         it->second.line));
    };
    for (std::size_t i = 0; i < m.functions.size(); ++i) {
        const Function& f = m.functions[i];
        claim_id(f.id, f.loc, "DEFINE_FUNCTION");
        if (!functions.emplace(to_upper(f.name), static_cast<index_t>(i)).second)
            throw InputError(f.loc, "DEFINE_FUNCTION", "FUNCTION",
                             fmt::format("function name '{}' is defined twice", f.name));
    }
    for (std::size_t i = 0; i < m.tabulated_functions.size(); ++i) {
        const TabulatedFunction& t = m.tabulated_functions[i];
        claim_id(t.id, t.loc, "DEFINE_FUNCTION_TABULATED");
        if (functions.count(to_upper(t.name)) != 0 || !tabulated.emplace(to_upper(t.name), static_cast<index_t>(i)).second)
            throw InputError(t.loc, "DEFINE_FUNCTION_TABULATED", "FUNCTION",
                             fmt::format("function name '{}' is defined twice", t.name));
    }
}

void Linker::link(Program& p, const SourceLoc& loc, const char* keyword, const std::string& owner) {
    p.links.assign(p.externals.size(), ExternalLink{});
    for (std::size_t i = 0; i < p.externals.size(); ++i) {
        const std::string upper = to_upper(p.externals[i]);
        const int argc = p.external_args[i];
        ExternalLink& l = p.links[i];
        if (argc == 0 && upper.size() > 2 && upper.compare(0, 2, "LC") == 0 && parse_integer(upper.substr(2))) {
            const id_t id = *parse_integer(upper.substr(2));
            if (const auto it = curves.find(id); it != curves.end()) {
                l = {ExternalLink::Kind::curve, it->second};
            } else if (const auto jt = curve_functions.find(id); jt != curve_functions.end()) {
                l = {ExternalLink::Kind::curve_function, jt->second};
            } else {
                throw InputError(loc, keyword, "FUNCTION",
                                 fmt::format("{} refers to curve {} ({}), which does not exist", owner, id,
                                             p.externals[i]));
            }
            continue;
        }
        if (const auto it = functions.find(upper); it != functions.end()) {
            const Function& f = m.functions[static_cast<std::size_t>(it->second)];
            if (argc != f.program.n_args)
                throw InputError(loc, keyword, "FUNCTION",
                                 fmt::format("{} calls {} with {} argument(s); *DEFINE_FUNCTION {} takes {}", owner,
                                             f.name, argc, f.id, f.program.n_args));
            l = {ExternalLink::Kind::function, it->second};
        } else if (const auto jt = tabulated.find(upper); jt != tabulated.end()) {
            if (argc != 1)
                throw InputError(loc, keyword, "FUNCTION",
                                 fmt::format("{} calls tabulated function {} with {} arguments; it takes 1", owner,
                                             p.externals[i], argc));
            l = {ExternalLink::Kind::tabulated_function, jt->second};
        } else {
            throw InputError(loc, keyword, "FUNCTION",
                             fmt::format("{} calls '{}', which is neither a math function nor a "
                                         "*DEFINE_FUNCTION / *DEFINE_FUNCTION_TABULATED name",
                                         owner, p.externals[i]));
        }
    }
}

// Functions and curve functions form a call graph; a cycle would make evaluation never end
// (and the persistent locals ill-defined), so it is refused.
void Linker::refuse_recursion() {
    const std::size_t nf = m.functions.size();
    const std::size_t n = nf + m.curve_functions.size();
    auto program_of = [&](std::size_t v) -> const Program& {
        return v < nf ? m.functions[v].program : m.curve_functions[v - nf].program;
    };
    auto name_of = [&](std::size_t v) {
        return v < nf ? m.functions[v].name : fmt::format("LC{}", m.curve_functions[v - nf].id);
    };
    std::vector<int> state(n, 0);  // 0 new, 1 on the path, 2 done
    std::vector<std::size_t> path;
    std::function<void(std::size_t)> visit = [&](std::size_t v) {
        state[v] = 1;
        path.push_back(v);
        for (const auto& l : program_of(v).links) {
            std::size_t w = n;
            if (l.kind == ExternalLink::Kind::function) w = static_cast<std::size_t>(l.index);
            if (l.kind == ExternalLink::Kind::curve_function) w = nf + static_cast<std::size_t>(l.index);
            if (w == n || state[w] == 2) continue;
            if (state[w] == 1) {
                std::string chain;
                for (auto it = std::find(path.begin(), path.end(), w); it != path.end(); ++it)
                    chain += name_of(*it) + " -> ";
                const bool is_fn = w < nf;
                throw InputError(is_fn ? m.functions[w].loc : m.curve_functions[w - nf].loc,
                                 is_fn ? "DEFINE_FUNCTION" : "DEFINE_CURVE_FUNCTION", "FUNCTION",
                                 fmt::format("recursion is not supported: {}{}", chain, name_of(w)));
            }
            visit(w);
        }
        path.pop_back();
        state[v] = 2;
    };
    for (std::size_t v = 0; v < n; ++v)
        if (state[v] == 0) visit(v);
}

}  // namespace

void link_functions(Model& m) {
    Linker l{m, {}, {}, {}, {}};
    l.index_all();
    for (auto& f : m.functions)
        l.link(f.program, f.loc, "DEFINE_FUNCTION", fmt::format("function {} ({})", f.id, f.name));
    for (auto& c : m.curve_functions)
        l.link(c.program, c.loc, "DEFINE_CURVE_FUNCTION", fmt::format("curve function {}", c.id));
    l.refuse_recursion();
}

}  // namespace myodyn::io::detail
