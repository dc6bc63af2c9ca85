#include "io/expression.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

namespace myodyn::io {
namespace {

real_t eval(const std::string& text, const std::map<std::string, real_t>& constants = {}) {
    ExpressionScope scope;
    scope.constant = [&](const std::string& name) -> std::optional<real_t> {
        const auto it = constants.find(name);
        if (it == constants.end()) return std::nullopt;
        return it->second;
    };
    return evaluate_constant(compile_expression(text, scope));
}

std::string compile_error(const std::string& text) {
    try {
        compile_expression(text, {});
    } catch (const ExpressionError& e) {
        return e.what();
    }
    return "(no error)";
}

// Calls a compiled function program with the given arguments, keeping its locals.
struct Call {
    Program p;
    std::vector<real_t> slots, stack;
    explicit Call(Program prog)
        : p(std::move(prog)), slots(static_cast<std::size_t>(p.n_slots()), 0.0),
          stack(static_cast<std::size_t>(p.max_stack), 0.0) {}
    real_t operator()(std::initializer_list<real_t> args) {
        std::size_t i = 0;
        for (real_t a : args) slots[i++] = a;
        return run_program(p, slots.data(), stack.data(), nullptr);
    }
};

Call function(const std::string& text, std::string* name = nullptr) {
    std::string n;
    Program p = compile_function(text, {}, n);
    if (name != nullptr) *name = n;
    return Call(std::move(p));
}

}  // namespace

TEST(Expression, FollowsArithmeticPrecedence) {
    EXPECT_DOUBLE_EQ(eval("1+2*3"), 7.0);
    EXPECT_DOUBLE_EQ(eval("(1+2)*3"), 9.0);
    EXPECT_DOUBLE_EQ(eval("10-4-3"), 3.0);      // left-associative
    EXPECT_DOUBLE_EQ(eval("8/4/2"), 1.0);
    EXPECT_DOUBLE_EQ(eval("2**3**2"), 512.0);   // right-associative power
    EXPECT_DOUBLE_EQ(eval("2^3"), 8.0);
    EXPECT_DOUBLE_EQ(eval("-2**2"), -4.0);      // power binds tighter than unary minus
    EXPECT_DOUBLE_EQ(eval("2**-1"), 0.5);
    EXPECT_DOUBLE_EQ(eval("--3"), 3.0);
    EXPECT_DOUBLE_EQ(eval("1.e-3*1e3 + .5"), 1.5);
}

TEST(Expression, ComparesAndCombinesLogically) {
    EXPECT_DOUBLE_EQ(eval("1 < 2"), 1.0);
    EXPECT_DOUBLE_EQ(eval("2 <= 1"), 0.0);
    EXPECT_DOUBLE_EQ(eval("3 == 3"), 1.0);
    EXPECT_DOUBLE_EQ(eval("3 != 3"), 0.0);
    EXPECT_DOUBLE_EQ(eval("1 < 2 && 2 > 3"), 0.0);
    EXPECT_DOUBLE_EQ(eval("1 < 2 || 2 > 3"), 1.0);
    EXPECT_DOUBLE_EQ(eval("!0"), 1.0);
    EXPECT_DOUBLE_EQ(eval("1 + (2 > 1)"), 2.0);
}

TEST(Expression, CallsMathFunctions) {
    EXPECT_DOUBLE_EQ(eval("sqrt(16)"), 4.0);
    EXPECT_DOUBLE_EQ(eval("ABS(-3)"), 3.0);
    EXPECT_DOUBLE_EQ(eval("min(3, 1, 2)"), 1.0);
    EXPECT_DOUBLE_EQ(eval("MAX(MIN(1.5, 1.0), 0.0)"), 1.0);
    EXPECT_DOUBLE_EQ(eval("atan2(1, 1)"), std::atan(1.0));
    EXPECT_DOUBLE_EQ(eval("exp(log(2))"), 2.0);
    EXPECT_DOUBLE_EQ(eval("log10(1000)"), 3.0);
    EXPECT_NEAR(eval("sin(0.5)**2 + cos(0.5)**2"), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(eval("tan(0) + asin(0) + acos(1) + atan(0)"), 0.0);
    EXPECT_DOUBLE_EQ(eval("sign(3, -1)"), -3.0);
    EXPECT_DOUBLE_EQ(eval("mod(7, 4)"), 3.0);
}

TEST(Expression, ReadsNamesWithOrWithoutAmpersand) {
    const std::map<std::string, real_t> c = {{"lceOptAT", 0.05}, {"ltSlk", 0.01}, {"N0", 0.4}};
    EXPECT_DOUBLE_EQ(eval("&N0*&lceOptAT+&ltSlk", c), 0.4 * 0.05 + 0.01);
    EXPECT_DOUBLE_EQ(eval("N0*2", c), 0.8);
}

TEST(Expression, ReportsPositionAndTokenOfErrors) {
    std::string e = compile_error("1 + * 2");
    EXPECT_NE(e.find("column 5"), std::string::npos) << e;
    EXPECT_NE(e.find("'*'"), std::string::npos) << e;
    e = compile_error("(1 + 2");
    EXPECT_NE(e.find("expected ')'"), std::string::npos) << e;
    e = compile_error("foo(1)");
    EXPECT_NE(e.find("unknown function 'foo'"), std::string::npos) << e;
    e = compile_error("x + 1");
    EXPECT_NE(e.find("unknown name 'x'"), std::string::npos) << e;
    e = compile_error("&x + 1");
    EXPECT_NE(e.find("parameter 'x' is not defined"), std::string::npos) << e;
    e = compile_error("sqrt(1, 2)");
    EXPECT_NE(e.find("sqrt takes 1 argument, got 2"), std::string::npos) << e;
    e = compile_error("1 2");
    EXPECT_NE(e.find("unexpected text"), std::string::npos) << e;
    e = compile_error("2 # 3");
    EXPECT_NE(e.find("unexpected character"), std::string::npos) << e;
}

TEST(Expression, CurveReferencesAndExternalCallsBecomeExternals) {
    ExpressionScope scope;
    scope.arguments = {"TIME"};
    scope.curve_references = true;
    scope.allow_external_calls = true;
    const Program p = compile_expression("MIN(MAX(LC28990310,0.0),1.0) + f(TIME, 2) + LC5", scope);
    ASSERT_EQ(p.externals.size(), 3u);
    EXPECT_EQ(p.externals[0], "LC28990310");
    EXPECT_EQ(p.external_args[1], 2);
    EXPECT_EQ(p.n_args, 1);

    struct Fake : ExternalCalls {
        real_t call_external(int e, const real_t* a, int n) override {
            if (e == 0) return 3.0;                  // LC28990310 -> clipped to 1
            if (e == 1) return a[0] * 10 + a[1] + n;  // f(TIME, 2)
            return 0.25;                             // LC5
        }
    } fake;
    std::vector<real_t> slots = {0.5}, stack(static_cast<std::size_t>(p.max_stack));
    EXPECT_DOUBLE_EQ(run_program(p, slots.data(), stack.data(), &fake), 1.0 + (5.0 + 2.0 + 2.0) + 0.25);
}

TEST(Function, RunsDeclarationsAssignmentsAndIfElse) {
    std::string name;
    Call f = function(R"(float clampsum(float a, float b)
{
  float s = a + b;
  if (s > 10) s = 10;
  else if (s < 0) { s = 0; }
  else s *= 2;
  return s;
})",
                      &name);
    EXPECT_EQ(name, "clampsum");
    EXPECT_DOUBLE_EQ(f({6, 5}), 10.0);
    EXPECT_DOUBLE_EQ(f({-3, 1}), 0.0);
    EXPECT_DOUBLE_EQ(f({1, 2}), 6.0);
}

TEST(Function, IntVariablesTruncate) {
    Call f = function("int half(int n) { int h; h = n / 2; return h; }");
    EXPECT_DOUBLE_EQ(f({7}), 3.0);
    EXPECT_DOUBLE_EQ(f({-7}), -3.0);
}

// C's int type: int / int truncates toward zero (C99 6.5.5), also for literals and compound /=;
// a float on either side, a float literal or a call makes the division a float one.
TEST(Function, IntDividedByIntTruncatesTowardZeroAsInC) {
    Call f = function(R"(float q(int a, int b, float x)
{
  float r;
  r = a / b;
  return r;
})");
    EXPECT_EQ(f({7, 2, 0}), 3.0);
    EXPECT_EQ(f({-7, 2, 0}), -3.0);  // toward zero, not floor
    EXPECT_EQ(f({7, -2, 0}), -3.0);
    EXPECT_EQ(f({1, 3, 0}), 0.0);
    EXPECT_EQ(f({6, 3, 0}), 2.0);
    // Literals: 7/2 is 3, 7/2.0, 7.0/2 and 7/2e0 are 3.5; 1/2*x is 0 (C reads it as (1/2)*x).
    EXPECT_EQ(function("float g(float x) { return 7/2; }")({0}), 3.0);
    EXPECT_EQ(function("float g(float x) { return 7/2.0 + 7.0/2 + 7/2e0; }")({0}), 10.5);
    EXPECT_EQ(function("float g(float x) { return 1/2*x; }")({4}), 0.0);
    EXPECT_EQ(function("float g(float x) { return x/2; }")({7}), 3.5);  // float / int
    // int variables on both sides, through + - * and unary minus; a parenthesised int stays int.
    EXPECT_EQ(function("float g(int a, int b) { return (a + 1) * 2 / -b; }")({4, 3}), -3.0);
    // A call (even sqrt of an int) and a power are float.
    EXPECT_EQ(function("float g(int a) { return sqrt(a) / 2; }")({16}), 2.0);
    EXPECT_EQ(function("float g(int a) { return abs(a) / 2; }")({-7}), 3.5);
    EXPECT_EQ(function("float g(int a) { return a**1 / 2; }")({7}), 3.5);
    // Comparisons are int: (a > 0) / 2 is 0.
    EXPECT_EQ(function("float g(int a) { return (a > 0) / 2 + 1; }")({5}), 1.0);
    // Compound assignment: int /= int truncates, float /= int does not.
    EXPECT_EQ(function("float g(int a) { int n = a; n /= 2; return n; }")({-9}), -4.0);
    EXPECT_EQ(function("float g(int a) { float y = a; y /= 2; return y; }")({-9}), -4.5);
    // *PARAMETER_EXPRESSION and *DEFINE_CURVE_FUNCTION expressions stay float: 7/2 is 3.5.
    EXPECT_EQ(eval("7/2"), 3.5);
    EXPECT_EQ(eval("(1 < 2)/2"), 0.5);
}

TEST(Function, IntArgumentsAndReturnValuesAreTruncated) {
    // An int parameter holds the truncated value passed in (C converts at the call); an int
    // function returns its value truncated; an int local truncates on store.
    Call f = function("int g(int a, float x) { return a + x; }");
    EXPECT_EQ(f({2.7, 0.9}), 2.0);  // a = 2; 2 + 0.9 = 2.9 returned as int 2
    EXPECT_EQ(f({-2.7, 0.0}), -2.0);
    EXPECT_EQ(function("float g(int a) { return a / 2; }")({5.9}), 2.0);  // a = 5, 5/2 = 2
    EXPECT_EQ(function("int g(float x) { return x; }")({-3.99}), -3.0);
}

TEST(Function, LocalsKeepTheirValueBetweenCalls) {
    Call counter = function("float count(float step) { float n; n = n + step; return n; }");
    EXPECT_DOUBLE_EQ(counter({1}), 1.0);
    EXPECT_DOUBLE_EQ(counter({1}), 2.0);
    EXPECT_DOUBLE_EQ(counter({0.5}), 2.5);
}

// The activation filter of the cat-soleus MAT_156 deck (Putra et al. 2019, as written in
// catsoleusHL1997Mat156.k): explicit Euler on dne/dt = (u - ne)/tne, dna/dt = (ne - na)/t with
// t = tna1 rising, tna2 falling. For a unit step and tna1 = tne the exact solution is
// na(t) = 1 - (1 + t/tau) exp(-t/tau); small steps must approach it.
TEST(Function, CatSoleusFilterFollowsTheAnalyticStepResponse) {
    Call ode = function(R"(float ode28990210(float u,float tne,float tna1,float tna2, float tt)
{
float na,ne,t,tts,dt;
dt=tt-tts;
tts=tt;
ne=ne+dt*(u-ne)/tne;
t=tna1;
if(ne<na) t=tna2;
na=na+dt*(ne-na)/t;
return na;
})");
    const real_t tau = 0.04, h = 1e-5;
    real_t na = 0;
    for (int i = 1; i <= 10000; ++i) {
        const real_t t = i * h;
        na = ode({1.0, tau, tau, 0.08, t});
        if (i % 2000 == 0) {
            const real_t exact = 1 - (1 + t / tau) * std::exp(-t / tau);
            EXPECT_NEAR(na, exact, 2e-4) << "t = " << t;
        }
    }
    // Input off: once ne falls below na the slower deactivation constant tna2 applies. Compare
    // the whole on/off history with the same Euler scheme written directly in C++.
    real_t ne_ref = 0, na_ref = 0, t_prev = 0;
    Call fresh = ode;
    std::fill(fresh.slots.begin(), fresh.slots.end(), 0.0);
    for (int i = 1; i <= 30000; ++i) {
        const real_t t = i * h, u = t < 0.1 ? 1.0 : 0.0;
        const real_t dt = t - t_prev;
        t_prev = t;
        ne_ref += dt * (u - ne_ref) / tau;
        na_ref += dt * (ne_ref - na_ref) / (ne_ref < na_ref ? 0.08 : tau);
        const real_t got = fresh({u, tau, tau, 0.08, t});
        if (i % 5000 == 0) {
            EXPECT_NEAR(got, na_ref, 1e-12) << "t = " << t;
        }
    }
    EXPECT_LT(na_ref, 0.2);
}

TEST(Function, ReportsBodyLineAndToken) {
    auto error_of = [](const std::string& text) {
        try {
            std::string n;
            compile_function(text, {}, n);
        } catch (const ExpressionError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    std::string e = error_of("float f(float x)\n{\n  y = x;\n  return y;\n}");
    EXPECT_NE(e.find("line 3"), std::string::npos) << e;
    EXPECT_NE(e.find("'y' is not declared"), std::string::npos) << e;
    e = error_of("float f(float x) { float x; return x; }");
    EXPECT_NE(e.find("'x' is declared twice"), std::string::npos) << e;
    e = error_of("float f(float x) { return x }");
    EXPECT_NE(e.find("expected ';'"), std::string::npos) << e;
    e = error_of("float f(float x) { return x;");
    EXPECT_NE(e.find("missing '}'"), std::string::npos) << e;
    e = error_of("f(x) { return x; }");
    EXPECT_NE(e.find("return type"), std::string::npos) << e;
    e = error_of("float f(float x) { else return x; }");
    EXPECT_NE(e.find("'else' without 'if'"), std::string::npos) << e;
}

}  // namespace myodyn::io
