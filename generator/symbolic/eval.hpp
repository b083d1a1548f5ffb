#pragma once
// Numerical interpreter of expressions: the reference the emitted C is tested against. It
// applies each operation exactly as the emitted C does (same order, same library functions).
#include <utility>
#include <vector>

#include "symbolic/function.hpp"

namespace loong::sym {

// One operation on numbers; `n` is the exponent of PowInt.
double apply_op(Op op, double a, double b, double c, int n);

// Values of `exprs` with each symbol of `bindings` set; an unbound symbol throws.
std::vector<double> evaluate(const std::vector<Expr>& exprs,
                             const std::vector<std::pair<Expr, double>>& bindings);
double evaluate(const Expr& e, const std::vector<std::pair<Expr, double>>& bindings);

// Evaluates a Function: inputs[i] holds input i (column-major, its full size); the result holds,
// per output, its nonzeros in CSC order (what the emitted C writes).
class Interpreter {
 public:
  explicit Interpreter(const Function& f);
  std::vector<std::vector<double>> operator()(const std::vector<std::vector<double>>& inputs) const;

 private:
  Function f_;                        // a copy: cheap (handles only), and no dangling reference
  std::vector<std::uint32_t> order_;  // reachable nodes, topological
  std::vector<std::vector<Expr>> outputs_;  // nonzeros per output
};

}  // namespace loong::sym
