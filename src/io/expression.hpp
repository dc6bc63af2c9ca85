// Expression and function compiler shared by *PARAMETER_EXPRESSION, *DEFINE_CURVE_FUNCTION and
// *DEFINE_FUNCTION. Text is compiled once into a Program (core/model.hpp: stack bytecode);
// run_program evaluates it without allocating.
//
// Expressions: numbers (1, 2.5, 1.e-3), names, + - * / ** ^ (power, right-associative, binds
// tighter than unary minus as in Fortran), unary - + !, comparisons < <= > >= == != (1 or 0),
// && ||, parentheses, and the functions sin cos tan asin acos atan atan2 sinh cosh tanh exp log
// log10 sqrt abs min max (2 or more arguments) pow mod sign floor ceil int nint. A name may carry
// a leading '&' (LS-DYNA parameter reference). Names are case-insensitive.
//
// Functions (*DEFINE_FUNCTION), a C subset:
//   float name(float a, int b) { float x, y = 1; if (a < b) x = a; else { x = b; } return x + y; }
// Declarations (float, int, double), assignments (= += -= *= /=), if / else, return, nested
// blocks, calls to math functions and to external functions (other *DEFINE_FUNCTIONs, tabulated
// functions, curves). Locals without an initialiser keep their value between calls (they start
// at 0); arithmetic is in double precision with C's int type on top: an int variable, argument or
// return value truncates what is stored in it, and an int divided by an int truncates toward zero
// (7/2 = 3, -7/2 = -3, 7/2.0 = 3.5; integer literals are int, as in C). A division of ints by zero
// gives what the float division gives truncated (inf, nan): C leaves it undefined.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/model.hpp"

namespace myodyn::io {

// A compile error at `line` (1-based, inside the text) and `column` (1-based), at `token`.
class ExpressionError : public std::runtime_error {
public:
    ExpressionError(int line, int column, std::string token, const std::string& message);
    int line() const { return line_; }
    int column() const { return column_; }
    const std::string& token() const { return token_; }
    const std::string& message() const { return message_; }

private:
    int line_, column_;
    std::string token_, message_;
};

struct ExpressionScope {
    std::vector<std::string> arguments;  // names of the argument slots, in order
    // Value of a constant name (parameters), or nullopt. May be empty.
    std::function<std::optional<real_t>(const std::string& name)> constant;
    // Names "LCn" (n digits) are curve references: externals with no argument list.
    bool curve_references = false;
    // Calls to names that are not math functions become externals (else: an error).
    bool allow_external_calls = false;
};

// A single expression, e.g. "&pathLenN0*&lceOptAT+&ltSlk" or "MIN(MAX(LC10,0.0),1.0)".
Program compile_expression(std::string_view text, const ExpressionScope& scope);

// A C-like function definition; `name` receives its name. The arguments of the definition
// become the program's argument slots (scope.arguments is ignored).
Program compile_function(std::string_view text, const ExpressionScope& scope, std::string& name);

// What run_program calls for OpCode::call_external.
class ExternalCalls {
public:
    virtual ~ExternalCalls() = default;
    virtual real_t call_external(int external, const real_t* args, int n_args) = 0;
};

// Runs `program`. `slots` holds program.n_slots() values (arguments already set in the first
// n_args, locals as left by the previous call); `stack` holds at least program.max_stack values.
real_t run_program(const Program& program, real_t* slots, real_t* stack, ExternalCalls* externals);

// Value of a program without slots or externals (a constant expression).
real_t evaluate_constant(const Program& program);

}  // namespace myodyn::io
