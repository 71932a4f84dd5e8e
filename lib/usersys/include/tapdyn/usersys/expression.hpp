// SPDX-License-Identifier: MIT
#pragma once
/// Expressions of user equation files: a small abstract syntax tree, its parser (with line
/// and column in messages), the evaluation shared by the interpreter and the generated code,
/// and a C++ printer that emits only indices and numbers (never user text).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace tapdyn::usersys {

/// Position in a source file: 1-based line and column (0 = unknown).
struct SourcePos {
  int line = 0;
  int column = 0;
};

/// Node kinds. Comparisons and logic give 1 or 0; `if_` is if(c, a, b) = c != 0 ? a : b.
enum class Op : std::uint8_t {
  number, variable, parameter, aux, time, ident,  // leaves (ident: not yet resolved)
  neg, add, sub, mul, div, pow,
  lt, le, gt, ge, eq, ne, and_, or_, not_, if_,
  sin, cos, tan, asin, acos, atan, sinh, cosh, tanh, exp, log, log10, sqrt, abs, floor, ceil,
  sign, heav,  // sign(x) in {-1, 0, 1}; heav(x) = 1 for x >= 0, else 0 (XPPAUT's heav)
  atan2, mod, min, max  // mod(x, P) = x reduced to [0, P) exactly as tapdyn::wrap
};

struct Node;
using NodePtr = std::shared_ptr<const Node>;

/// One node: an operator with its arguments, or a leaf.
struct Node {
  Op op = Op::number;
  double value = 0.0;   ///< Op::number
  int index = -1;       ///< Op::variable, parameter, aux: slot
  std::string name;     ///< identifier as written (leaves), for messages only
  SourcePos pos;        ///< where it was written (0 for derived expressions)
  std::vector<NodePtr> args;
};

NodePtr make_number(double v);
NodePtr make_node(Op op, std::vector<NodePtr> args);

/// The function name of `op` if it is a callable function (sin, mod, if, ...), else "".
std::string_view function_name(Op op);
/// Number of arguments of a function op.
int arity(Op op);

/// Parses one expression of `text` (the whole text must be consumed). `origin` gives the
/// position of text[0] in its file, so messages say "FILE:LINE:COL: expected ..."; `file` is
/// used in messages only. Identifiers stay Op::ident (resolve them with `resolve`).
/// Throws InvalidArgument.
NodePtr parse_expression(std::string_view text, SourcePos origin, std::string_view file);

/// True if `s` is a valid identifier: [A-Za-z_][A-Za-z0-9_]*.
bool is_identifier(std::string_view s);

/// Names the resolver knows; anything else is an unknown symbol.
struct SymbolTable {
  std::vector<std::string> variables;
  std::vector<std::string> parameters;
  std::vector<std::string> aux;
  bool has_time = true;  ///< `t` is allowed (flows); maps have no time
};
/// Replaces identifiers by slots (variable, parameter, aux, time, pi). Throws InvalidArgument
/// "FILE:LINE:COL: unknown symbol 'q'; known: ..." for anything else.
NodePtr resolve(const NodePtr& e, const SymbolTable& symbols, std::string_view file);

/// Calls f(node) for every node of e (pre-order).
template <class F>
void for_each_node(const NodePtr& e, F&& f) {
  f(*e);
  for (const auto& a : e->args) for_each_node(a, f);
}

/// A compiled straight-line program: evaluates `aux` slots in order, then the outputs.
struct Program {
  struct Instr {
    Op op;
    int index;     ///< slot of a leaf
    double value;  ///< constant of Op::number
  };
  std::vector<std::vector<Instr>> aux;      ///< one postfix program per aux slot
  std::vector<std::vector<Instr>> outputs;  ///< one postfix program per output
  int max_depth = 0;                        ///< stack depth needed
};
/// Postfix form of resolved expressions (aux first, in dependency order, then outputs).
Program compile_program(const std::vector<NodePtr>& aux, const std::vector<NodePtr>& outputs);
/// Maximum stack depth supported by `run`.
inline constexpr int max_stack_depth = 512;
/// Evaluates `prog` at state x, parameters p, time t: out[k] = outputs[k]. `aux_work` holds
/// at least prog.aux.size() doubles. Allocation-free.
void run(const Program& prog, const double* x, const double* p, double t, double* aux_work, double* out);

/// C++ expression for a resolved node, with x[i], p[i], a[i], t and numbers only (numbers in
/// shortest round-trip form, non-finite ones as std::numeric_limits). Fully parenthesised.
std::string to_cpp(const NodePtr& e);
/// Human-readable form with the user's names (for docs and messages).
std::string to_text(const NodePtr& e);

/// The scalar semantics shared by the interpreter and the generated code (whose prelude
/// repeats these definitions textually: see codegen.cpp).
double apply(Op op, double a);
double apply(Op op, double a, double b);

}  // namespace tapdyn::usersys
