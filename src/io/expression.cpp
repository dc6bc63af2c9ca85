// Recursive-descent compiler from expression / C-like function text to stack bytecode, and the
// bytecode interpreter. See expression.hpp for the language.
#include "io/expression.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "io/text.hpp"

namespace myodyn::io {

ExpressionError::ExpressionError(int line, int column, std::string token, const std::string& message)
    : std::runtime_error(fmt::format("line {}, column {}, at '{}': {}", line, column, token, message)),
      line_(line),
      column_(column),
      token_(std::move(token)),
      message_(message) {}

namespace {

enum class Tok { number, name, op, end };

struct Token {
    Tok kind = Tok::end;
    std::string text;  // operators and names as written
    real_t value = 0;
    int line = 1, column = 1;
};

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '&'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Splits text into tokens, keeping line and column for messages.
class Scanner {
public:
    explicit Scanner(std::string_view text) : s_(text) {}

    std::vector<Token> scan() {
        std::vector<Token> out;
        for (;;) {
            skip_space_and_comments();
            Token t;
            t.line = line_;
            t.column = static_cast<int>(pos_ - line_start_) + 1;
            if (pos_ >= s_.size()) {
                t.text = "end of text";
                out.push_back(t);
                return out;
            }
            const char c = s_[pos_];
            if (is_digit(c) || (c == '.' && pos_ + 1 < s_.size() && is_digit(s_[pos_ + 1]))) {
                scan_number(t);
            } else if (is_name_start(c) && !(c == '&' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '&')) {
                const std::size_t b = pos_++;
                while (pos_ < s_.size() && is_name_char(s_[pos_])) ++pos_;
                t.kind = Tok::name;
                t.text = std::string(s_.substr(b, pos_ - b));
                if (t.text == "&") throw ExpressionError(t.line, t.column, "&", "'&' must be followed by a name");
            } else {
                scan_operator(t);
            }
            out.push_back(t);
        }
    }

private:
    void skip_space_and_comments() {
        while (pos_ < s_.size()) {
            const char c = s_[pos_];
            if (c == '\n') {
                ++line_;
                line_start_ = ++pos_;
            } else if (std::isspace(static_cast<unsigned char>(c))) {
                ++pos_;
            } else if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '/') {
                while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
            } else if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '*') {  // C block comment
                const std::size_t end = s_.find("*/", pos_ + 2);
                if (end == std::string::npos)
                    throw ExpressionError(line_, static_cast<int>(pos_ - line_start_) + 1, "/*",
                                          "a '/*' comment is not closed");
                for (std::size_t k = pos_; k < end; ++k)
                    if (s_[k] == '\n') {
                        ++line_;
                        line_start_ = k + 1;
                    }
                pos_ = end + 2;
            } else {
                return;
            }
        }
    }
    void scan_number(Token& t) {
        const std::size_t b = pos_;
        while (pos_ < s_.size() && (is_digit(s_[pos_]) || s_[pos_] == '.')) ++pos_;
        if (pos_ < s_.size() && std::strchr("eEdD", s_[pos_]) != nullptr) {
            std::size_t e = pos_ + 1;
            if (e < s_.size() && (s_[e] == '+' || s_[e] == '-')) ++e;
            if (e < s_.size() && is_digit(s_[e])) {
                pos_ = e;
                while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
            }
        }
        t.kind = Tok::number;
        t.text = std::string(s_.substr(b, pos_ - b));
        const auto v = parse_real(t.text);
        if (!v) throw ExpressionError(t.line, t.column, t.text, "not a number");
        t.value = *v;
    }
    void scan_operator(Token& t) {
        static const char* two[] = {"**", "<=", ">=", "==", "!=", "&&", "||", "+=", "-=", "*=", "/="};
        for (const char* op : two)
            if (s_.substr(pos_, 2) == op) {
                t.kind = Tok::op;
                t.text = op;
                pos_ += 2;
                return;
            }
        const char c = s_[pos_];
        if (std::strchr("+-*/^()<>,!=;{}", c) == nullptr)
            throw ExpressionError(t.line, t.column, std::string(1, c), "unexpected character");
        t.kind = Tok::op;
        t.text = std::string(1, c);
        ++pos_;
    }

    std::string_view s_;
    std::size_t pos_ = 0, line_start_ = 0;
    int line_ = 1;
};

struct MathEntry {
    const char* name;
    MathFunction fn;
    int min_args, max_args;  // max_args -1: any number >= min_args
};

const MathEntry* find_math(const std::string& upper) {
    static const MathEntry table[] = {
        {"SIN", MathFunction::sin, 1, 1},     {"COS", MathFunction::cos, 1, 1},
        {"TAN", MathFunction::tan, 1, 1},     {"ASIN", MathFunction::asin, 1, 1},
        {"ACOS", MathFunction::acos, 1, 1},   {"ATAN", MathFunction::atan, 1, 1},
        {"ATAN2", MathFunction::atan2, 2, 2}, {"SINH", MathFunction::sinh, 1, 1},
        {"COSH", MathFunction::cosh, 1, 1},   {"TANH", MathFunction::tanh, 1, 1},
        {"EXP", MathFunction::exp, 1, 1},     {"LOG", MathFunction::log, 1, 1},
        {"LN", MathFunction::log, 1, 1},      {"LOG10", MathFunction::log10, 1, 1},
        {"SQRT", MathFunction::sqrt, 1, 1},   {"ABS", MathFunction::abs, 1, 1},
        {"FABS", MathFunction::abs, 1, 1},    {"MIN", MathFunction::min, 2, -1},
        {"MAX", MathFunction::max, 2, -1},    {"POW", MathFunction::pow, 2, 2},
        {"MOD", MathFunction::mod, 2, 2},     {"FMOD", MathFunction::mod, 2, 2},
        {"SIGN", MathFunction::sign, 2, 2},   {"FLOOR", MathFunction::floor, 1, 1},
        {"CEIL", MathFunction::ceil, 1, 1},   {"INT", MathFunction::trunc, 1, 1},
        {"AINT", MathFunction::trunc, 1, 1},  {"NINT", MathFunction::round, 1, 1},
    };
    for (const auto& e : table)
        if (upper == e.name) return &e;
    return nullptr;
}

bool is_curve_reference(const std::string& upper) {
    return upper.size() > 2 && upper.compare(0, 2, "LC") == 0 &&
           std::all_of(upper.begin() + 2, upper.end(), [](char c) { return is_digit(c); });
}

bool is_type_name(const std::string& upper) { return upper == "FLOAT" || upper == "INT" || upper == "DOUBLE"; }

class Compiler {
public:
    Compiler(std::string_view text, const ExpressionScope& scope) : toks_(Scanner(text).scan()), scope_(scope) {}

    Program expression_program() {
        for (const auto& a : scope_.arguments) declare(a, false, peek());
        p_.n_args = p_.n_slots();
        expression();
        expect_end();
        emit(OpCode::ret, 0, 0, -1);
        return std::move(p_);
    }

    Program function_program(std::string& name) {
        c_types_ = true;
        const std::string type =
            expect_type("a function definition starts with its return type, e.g. 'float f(float x)'");
        returns_int_ = to_upper(type) == "INT";
        name = expect_name("function name");
        expect_op("(");
        if (!accept_op(")")) {
            do {
                const bool is_int = to_upper(expect_type("an argument starts with its type (float or int)")) == "INT";
                const Token at = peek();
                declare(expect_name("argument name"), is_int, at);
            } while (accept_op(","));
            expect_op(")");
        }
        p_.n_args = p_.n_slots();
        // An int argument holds the truncated value of what it is passed (C's conversion at the call).
        for (int a = 0; a < p_.n_args; ++a)
            if (is_int_[static_cast<std::size_t>(a)]) {
                emit(OpCode::load, a, 0, +1);
                store(a);
            }
        expect_op("{");
        while (!accept_op("}")) {
            if (peek().kind == Tok::end) fail(peek(), "missing '}' at the end of the function body");
            statement();
        }
        expect_end();
        // Falling off the end returns 0.
        push_constant(0);
        emit(OpCode::ret, 0, 0, -1);
        return std::move(p_);
    }

private:
    // ---- tokens
    const Token& peek(std::size_t ahead = 0) const { return toks_[std::min(pos_ + ahead, toks_.size() - 1)]; }
    Token next() { return toks_[std::min(pos_++, toks_.size() - 1)]; }
    bool is_op(const char* op, std::size_t ahead = 0) const {
        return peek(ahead).kind == Tok::op && peek(ahead).text == op;
    }
    bool accept_op(const char* op) {
        if (!is_op(op)) return false;
        ++pos_;
        return true;
    }
    void expect_op(const char* op) {
        if (!accept_op(op)) fail(peek(), fmt::format("expected '{}'", op));
    }
    std::string expect_name(const char* what) {
        if (peek().kind != Tok::name) fail(peek(), fmt::format("expected a {}", what));
        return next().text;
    }
    std::string expect_type(const char* what) {
        if (peek().kind != Tok::name || !is_type_name(to_upper(peek().text))) fail(peek(), what);
        return next().text;
    }
    bool accept_word(const char* word) {
        if (peek().kind != Tok::name || to_upper(peek().text) != word) return false;
        ++pos_;
        return true;
    }
    void expect_end() {
        if (peek().kind != Tok::end) fail(peek(), "unexpected text after the end");
    }
    [[noreturn]] void fail(const Token& t, const std::string& message) const {
        throw ExpressionError(t.line, t.column, t.text, message);
    }

    // ---- code
    void emit(OpCode op, std::int32_t a, std::int32_t b, int stack_change) {
        p_.code.push_back(Instruction{op, a, b});
        depth_ += stack_change;
        p_.max_stack = std::max(p_.max_stack, depth_);
    }
    void push_constant(real_t v) {
        p_.constants.push_back(v);
        emit(OpCode::constant, static_cast<std::int32_t>(p_.constants.size() - 1), 0, +1);
    }
    int slot_of(const std::string& name) const {
        const std::string upper = to_upper(name);
        for (std::size_t i = 0; i < p_.slot_names.size(); ++i)
            if (to_upper(p_.slot_names[i]) == upper) return static_cast<int>(i);
        return -1;
    }
    int declare(const std::string& name, bool is_int, const Token& at) {
        if (slot_of(name) >= 0) fail(at, fmt::format("'{}' is declared twice", name));
        if (find_math(to_upper(name)) != nullptr || is_type_name(to_upper(name)))
            fail(at, fmt::format("'{}' is a reserved name", name));
        p_.slot_names.push_back(name);
        is_int_.push_back(is_int);
        return p_.n_slots() - 1;
    }
    int external(const std::string& name, int argc) {
        const std::string upper = to_upper(name);
        for (std::size_t i = 0; i < p_.externals.size(); ++i)
            if (to_upper(p_.externals[i]) == upper && p_.external_args[i] == argc) return static_cast<int>(i);
        p_.externals.push_back(name);
        p_.external_args.push_back(argc);
        return static_cast<int>(p_.externals.size() - 1);
    }

    // ---- statements (functions only)
    void statement() {
        const Token t = peek();
        if (accept_op(";")) return;
        if (accept_op("{")) {
            while (!accept_op("}")) {
                if (peek().kind == Tok::end) fail(t, "this '{' is never closed");
                statement();
            }
            return;
        }
        if (t.kind == Tok::name && is_type_name(to_upper(t.text))) return declaration();
        if (accept_word("IF")) return if_statement();
        if (accept_word("RETURN")) {
            const bool is_int = expression();
            if (returns_int_ && !is_int) emit(OpCode::call_math, static_cast<std::int32_t>(MathFunction::trunc), 1, 0);
            emit(OpCode::ret, 0, 0, -1);
            expect_op(";");
            return;
        }
        if (t.kind == Tok::name && to_upper(t.text) == "ELSE") fail(t, "'else' without 'if'");
        if (t.kind == Tok::name && (is_op("=", 1) || is_op("+=", 1) || is_op("-=", 1) || is_op("*=", 1) ||
                                    is_op("/=", 1)))
            return assignment();
        fail(t, "expected a statement (declaration, assignment, if, return)");
    }
    void declaration() {
        const bool is_int = to_upper(next().text) == "INT";
        do {
            const Token at = peek();
            const int slot = declare(expect_name("variable name"), is_int, at);
            if (accept_op("=")) {
                expression();
                store(slot);
            }
        } while (accept_op(","));
        expect_op(";");
    }
    void store(int slot) {
        emit(is_int_[static_cast<std::size_t>(slot)] ? OpCode::store_int : OpCode::store, slot, 0, -1);
    }
    void assignment() {
        const Token target = next();
        const int slot = slot_of(target.text);
        if (slot < 0) fail(target, fmt::format("'{}' is not declared", target.text));
        const std::string op = next().text;
        if (op != "=") emit(OpCode::load, slot, 0, +1);
        const bool is_int = expression();
        if (op == "+=") emit(OpCode::add, 0, 0, -1);
        if (op == "-=") emit(OpCode::sub, 0, 0, -1);
        if (op == "*=") emit(OpCode::mul, 0, 0, -1);
        if (op == "/=") divide(is_int_[static_cast<std::size_t>(slot)] && is_int);
        store(slot);
        expect_op(";");
    }
    void if_statement() {
        expect_op("(");
        expression();
        expect_op(")");
        const std::size_t jump_false = p_.code.size();
        emit(OpCode::jump_if_false, 0, 0, -1);
        statement();
        if (accept_word("ELSE")) {
            const std::size_t jump_end = p_.code.size();
            emit(OpCode::jump, 0, 0, 0);
            p_.code[jump_false].a = static_cast<std::int32_t>(p_.code.size());
            statement();
            p_.code[jump_end].a = static_cast<std::int32_t>(p_.code.size());
        } else {
            p_.code[jump_false].a = static_cast<std::int32_t>(p_.code.size());
        }
    }

    // ---- expressions, lowest precedence first. Each returns whether its value has C type int
    // (functions only; *PARAMETER_EXPRESSION and *DEFINE_CURVE_FUNCTION are all float): integer
    // literals, int variables, comparisons and logical operators are int, and + - * / of two ints
    // is int, / truncating toward zero as in C. Calls and powers are float.
    bool expression() { return logical_or(); }
    bool logical_or() {
        bool is_int = logical_and();
        while (accept_op("||")) {
            logical_and();
            emit(OpCode::logical_or, 0, 0, -1);
            is_int = c_types_;
        }
        return is_int;
    }
    bool logical_and() {
        bool is_int = equality();
        while (accept_op("&&")) {
            equality();
            emit(OpCode::logical_and, 0, 0, -1);
            is_int = c_types_;
        }
        return is_int;
    }
    bool equality() {
        bool is_int = comparison();
        for (;;) {
            if (accept_op("==")) {
                comparison();
                emit(OpCode::equal, 0, 0, -1);
            } else if (accept_op("!=")) {
                comparison();
                emit(OpCode::not_equal, 0, 0, -1);
            } else {
                return is_int;
            }
            is_int = c_types_;
        }
    }
    bool comparison() {
        bool is_int = additive();
        static const std::pair<const char*, OpCode> ops[] = {{"<=", OpCode::less_equal},
                                                             {">=", OpCode::greater_equal},
                                                             {"<", OpCode::less},
                                                             {">", OpCode::greater}};
        for (bool more = true; more;) {
            more = false;
            for (const auto& [text, op] : ops)
                if (accept_op(text)) {
                    additive();
                    emit(op, 0, 0, -1);
                    more = true;
                    is_int = c_types_;
                    break;
                }
        }
        return is_int;
    }
    bool additive() {
        bool is_int = multiplicative();
        for (;;) {
            if (accept_op("+")) {
                is_int = multiplicative() && is_int;
                emit(OpCode::add, 0, 0, -1);
            } else if (accept_op("-")) {
                is_int = multiplicative() && is_int;
                emit(OpCode::sub, 0, 0, -1);
            } else {
                return is_int;
            }
        }
    }
    void divide(bool both_int) { emit(both_int ? OpCode::div_int : OpCode::div, 0, 0, -1); }
    bool multiplicative() {
        bool is_int = unary();
        for (;;) {
            if (accept_op("*")) {
                is_int = unary() && is_int;
                emit(OpCode::mul, 0, 0, -1);
            } else if (accept_op("/")) {
                is_int = unary() && is_int;
                divide(is_int);
            } else {
                return is_int;
            }
        }
    }
    bool unary() {
        if (accept_op("-")) {
            const bool is_int = unary();
            emit(OpCode::neg, 0, 0, 0);
            return is_int;
        }
        if (accept_op("+")) return unary();
        if (accept_op("!")) {
            unary();
            emit(OpCode::logical_not, 0, 0, 0);
            return c_types_;
        }
        return power();
    }
    bool power() {
        const bool is_int = primary();
        if (accept_op("**") || accept_op("^")) {
            unary();  // right-associative; the exponent may carry a sign: 2**-1
            emit(OpCode::pow, 0, 0, -1);
            return false;
        }
        return is_int;
    }
    bool primary() {
        const Token t = next();
        if (t.kind == Tok::number) {
            push_constant(t.value);
            // An integer literal: digits only (1.0, 1e3, 1.d0 are floats).
            return c_types_ && std::all_of(t.text.begin(), t.text.end(), [](char c) { return is_digit(c); });
        }
        if (t.kind == Tok::op && t.text == "(") {
            const bool is_int = expression();
            expect_op(")");
            return is_int;
        }
        if (t.kind != Tok::name) fail(t, t.kind == Tok::end ? "expression ends too early" : "expected a value");
        if (is_op("(")) {
            call(t);
            return false;
        }
        return name_value(t);
    }
    // Whether the value is an int (an int variable); parameters and curves are float.
    bool name_value(const Token& t) {
        const bool ampersand = t.text[0] == '&';
        const std::string name = ampersand ? t.text.substr(1) : t.text;
        if (!ampersand)
            if (const int slot = slot_of(name); slot >= 0) {
                emit(OpCode::load, slot, 0, +1);
                return c_types_ && is_int_[static_cast<std::size_t>(slot)];
            }
        if (scope_.constant)
            if (const auto v = scope_.constant(name)) {
                push_constant(*v);
                return false;
            }
        if (ampersand) fail(t, fmt::format("parameter '{}' is not defined", name));
        if (scope_.curve_references && is_curve_reference(to_upper(name))) {
            emit(OpCode::call_external, external(name, 0), 0, +1);
            return false;
        }
        fail(t, fmt::format("unknown name '{}'", name));
    }
    void call(const Token& t) {
        expect_op("(");
        int argc = 0;
        if (!accept_op(")")) {
            do {
                expression();
                ++argc;
            } while (accept_op(","));
            expect_op(")");
        }
        const std::string upper = to_upper(t.text);
        if (const MathEntry* m = find_math(upper)) {
            if (argc < m->min_args || (m->max_args >= 0 && argc > m->max_args))
                fail(t, fmt::format("{} takes {} argument{}, got {}", t.text,
                                    m->max_args < 0 ? fmt::format("at least {}", m->min_args)
                                                    : std::to_string(m->min_args),
                                    m->min_args == 1 && m->max_args == 1 ? "" : "s", argc));
            return emit(OpCode::call_math, static_cast<std::int32_t>(m->fn), argc, 1 - argc);
        }
        if (!scope_.allow_external_calls) fail(t, fmt::format("unknown function '{}'", t.text));
        emit(OpCode::call_external, external(t.text, argc), argc, 1 - argc);
    }

    std::vector<Token> toks_;
    std::size_t pos_ = 0;
    const ExpressionScope& scope_;
    Program p_;
    std::vector<bool> is_int_;  // per slot
    int depth_ = 0;
    bool c_types_ = false;      // a *DEFINE_FUNCTION: C's int and float types (see expression())
    bool returns_int_ = false;  // its return type is int: the returned value is truncated
};

real_t apply_math(MathFunction f, const real_t* a, int n) {
    switch (f) {
        case MathFunction::sin: return std::sin(a[0]);
        case MathFunction::cos: return std::cos(a[0]);
        case MathFunction::tan: return std::tan(a[0]);
        case MathFunction::asin: return std::asin(a[0]);
        case MathFunction::acos: return std::acos(a[0]);
        case MathFunction::atan: return std::atan(a[0]);
        case MathFunction::atan2: return std::atan2(a[0], a[1]);
        case MathFunction::sinh: return std::sinh(a[0]);
        case MathFunction::cosh: return std::cosh(a[0]);
        case MathFunction::tanh: return std::tanh(a[0]);
        case MathFunction::exp: return std::exp(a[0]);
        case MathFunction::log: return std::log(a[0]);
        case MathFunction::log10: return std::log10(a[0]);
        case MathFunction::sqrt: return std::sqrt(a[0]);
        case MathFunction::abs: return std::fabs(a[0]);
        case MathFunction::min: return *std::min_element(a, a + n);
        case MathFunction::max: return *std::max_element(a, a + n);
        case MathFunction::pow: return std::pow(a[0], a[1]);
        case MathFunction::mod: return std::fmod(a[0], a[1]);
        case MathFunction::sign: return a[1] >= 0 ? std::fabs(a[0]) : -std::fabs(a[0]);  // Fortran SIGN
        case MathFunction::floor: return std::floor(a[0]);
        case MathFunction::ceil: return std::ceil(a[0]);
        case MathFunction::trunc: return std::trunc(a[0]);
        case MathFunction::round: return std::round(a[0]);
    }
    return 0;
}

}  // namespace

Program compile_expression(std::string_view text, const ExpressionScope& scope) {
    return Compiler(text, scope).expression_program();
}

Program compile_function(std::string_view text, const ExpressionScope& scope, std::string& name) {
    return Compiler(text, scope).function_program(name);
}

real_t run_program(const Program& p, real_t* slots, real_t* stack, ExternalCalls* externals) {
    int sp = 0;  // number of values on the stack
    std::size_t pc = 0;
    auto b2r = [](bool b) { return b ? 1.0 : 0.0; };
    for (;;) {
        const Instruction& in = p.code[pc++];
        switch (in.op) {
            case OpCode::constant: stack[sp++] = p.constants[static_cast<std::size_t>(in.a)]; break;
            case OpCode::load: stack[sp++] = slots[in.a]; break;
            case OpCode::store: slots[in.a] = stack[--sp]; break;
            case OpCode::store_int: slots[in.a] = std::trunc(stack[--sp]); break;
            case OpCode::add: --sp; stack[sp - 1] += stack[sp]; break;
            case OpCode::sub: --sp; stack[sp - 1] -= stack[sp]; break;
            case OpCode::mul: --sp; stack[sp - 1] *= stack[sp]; break;
            case OpCode::div: --sp; stack[sp - 1] /= stack[sp]; break;
            case OpCode::div_int: --sp; stack[sp - 1] = std::trunc(stack[sp - 1] / stack[sp]); break;
            case OpCode::pow: --sp; stack[sp - 1] = std::pow(stack[sp - 1], stack[sp]); break;
            case OpCode::neg: stack[sp - 1] = -stack[sp - 1]; break;
            case OpCode::less: --sp; stack[sp - 1] = b2r(stack[sp - 1] < stack[sp]); break;
            case OpCode::less_equal: --sp; stack[sp - 1] = b2r(stack[sp - 1] <= stack[sp]); break;
            case OpCode::greater: --sp; stack[sp - 1] = b2r(stack[sp - 1] > stack[sp]); break;
            case OpCode::greater_equal: --sp; stack[sp - 1] = b2r(stack[sp - 1] >= stack[sp]); break;
            case OpCode::equal: --sp; stack[sp - 1] = b2r(stack[sp - 1] == stack[sp]); break;
            case OpCode::not_equal: --sp; stack[sp - 1] = b2r(stack[sp - 1] != stack[sp]); break;
            case OpCode::logical_and: --sp; stack[sp - 1] = b2r(stack[sp - 1] != 0 && stack[sp] != 0); break;
            case OpCode::logical_or: --sp; stack[sp - 1] = b2r(stack[sp - 1] != 0 || stack[sp] != 0); break;
            case OpCode::logical_not: stack[sp - 1] = b2r(stack[sp - 1] == 0); break;
            case OpCode::call_math: {
                sp -= in.b;
                stack[sp] = apply_math(static_cast<MathFunction>(in.a), stack + sp, in.b);
                ++sp;
                break;
            }
            case OpCode::call_external: {
                sp -= in.b;
                if (externals == nullptr) throw InternalError("run_program: external call without a linker");
                stack[sp] = externals->call_external(in.a, stack + sp, in.b);
                ++sp;
                break;
            }
            case OpCode::jump: pc = static_cast<std::size_t>(in.a); break;
            case OpCode::jump_if_false:
                if (stack[--sp] == 0) pc = static_cast<std::size_t>(in.a);
                break;
            case OpCode::ret: return stack[sp - 1];
        }
    }
}

real_t evaluate_constant(const Program& p) {
    MYODYN_VERIFY(p.n_slots() == 0 && p.externals.empty(), "evaluate_constant: program has variables");
    std::vector<real_t> stack(static_cast<std::size_t>(std::max(1, p.max_stack)));
    return run_program(p, nullptr, stack.data(), nullptr);
}

}  // namespace myodyn::io
