#include "symbolic/eval.hpp"

#include <fmt/format.h>
#include <cmath>
#include <unordered_map>

namespace loong::sym {
namespace {

// Evaluates the nodes in `order` (topological) into `values` (indexed by position in order).
void run(const std::vector<std::uint32_t>& order,
         std::unordered_map<std::uint32_t, double>& value) {
  for (std::uint32_t id : order) {
    Expr e = Expr::from_id(id);
    switch (e.op()) {
      case Op::Const:
        value[id] = e.value();
        break;
      case Op::Symbol:
        if (!value.count(id))
          throw SymbolicError(fmt::format("evaluate: symbol '{}' has no value", e.name()));
        break;
      default: {
        double a = value.at(e.arg(0).id());
        double b = e.arity() >= 2 ? value.at(e.arg(1).id()) : 0.0;
        double c = e.arity() >= 3 ? value.at(e.arg(2).id()) : 0.0;
        int n = e.op() == Op::PowInt ? e.int_exponent() : 0;
        value[id] = apply_op(e.op(), a, b, c, n);
      }
    }
  }
}

}  // namespace

double apply_op(Op op, double a, double b, double c, int n) {
  switch (op) {
    case Op::Add:
      return a + b;
    case Op::Sub:
      return a - b;
    case Op::Mul:
      return a * b;
    case Op::Div:
      return a / b;
    case Op::Neg:
      return -a;
    case Op::Sqrt:
      return std::sqrt(a);
    case Op::Sin:
      return std::sin(a);
    case Op::Cos:
      return std::cos(a);
    case Op::Tan:
      return std::tan(a);
    case Op::Atan2:
      return std::atan2(a, b);
    case Op::Exp:
      return std::exp(a);
    case Op::Log:
      return std::log(a);
    case Op::Pow:
      return std::pow(a, b);
    case Op::PowInt:
      return powi(a, n);
    case Op::Abs:
      return std::fabs(a);
    case Op::Min:
      return std::fmin(a, b);
    case Op::Max:
      return std::fmax(a, b);
    case Op::Lt:
      return a < b ? 1.0 : 0.0;
    case Op::Le:
      return a <= b ? 1.0 : 0.0;
    case Op::Eq:
      return a == b ? 1.0 : 0.0;
    case Op::Select:
      return a != 0.0 ? b : c;
    case Op::Const:
    case Op::Symbol:
      break;
  }
  throw SymbolicError(fmt::format("apply_op: {} is not an operation", op_name(op)));
}

std::vector<double> evaluate(const std::vector<Expr>& exprs,
                             const std::vector<std::pair<Expr, double>>& bindings) {
  std::unordered_map<std::uint32_t, double> value;
  for (const auto& [s, v] : bindings) {
    if (!s.is_symbol()) throw SymbolicError("evaluate: a binding is not a symbol");
    value[s.id()] = v;
  }
  run(reachable(exprs), value);
  std::vector<double> out;
  out.reserve(exprs.size());
  for (const Expr& e : exprs) out.push_back(value.at(e.id()));
  return out;
}

double evaluate(const Expr& e, const std::vector<std::pair<Expr, double>>& bindings) {
  return evaluate(std::vector<Expr>{e}, bindings).front();
}

Interpreter::Interpreter(const Function& f) : f_(f) {
  std::vector<Expr> all;
  for (int i = 0; i < static_cast<int>(f.outputs().size()); ++i) {
    outputs_.push_back(f.output_nonzeros(i));
    all.insert(all.end(), outputs_.back().begin(), outputs_.back().end());
  }
  order_ = reachable(all);
}

std::vector<std::vector<double>> Interpreter::operator()(
    const std::vector<std::vector<double>>& inputs) const {
  if (inputs.size() != f_.inputs().size()) {
    throw SymbolicError(fmt::format("interpreter {}: {} inputs given, {} expected", f_.name(),
                                    inputs.size(), f_.inputs().size()));
  }
  std::unordered_map<std::uint32_t, double> value;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const Mat& s = f_.inputs()[i].symbols;
    if (static_cast<int>(inputs[i].size()) != s.size()) {
      throw SymbolicError(fmt::format("interpreter {}: input '{}' has {} values, {} expected",
                                      f_.name(), f_.inputs()[i].name, inputs[i].size(), s.size()));
    }
    for (int k = 0; k < s.size(); ++k) value[s[k].id()] = inputs[i][static_cast<std::size_t>(k)];
  }
  run(order_, value);
  std::vector<std::vector<double>> out;
  for (const auto& nz : outputs_) {
    out.emplace_back();
    for (const Expr& e : nz) out.back().push_back(value.at(e.id()));
  }
  return out;
}

}  // namespace loong::sym
