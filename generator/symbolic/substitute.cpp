#include "symbolic/substitute.hpp"

#include <string>
#include <unordered_map>

#include "symbolic/expr.hpp"

namespace loong::sym {
namespace {

using sym::Expr;
using sym::Op;

// The node `e` with its children replaced by a, b, c (as many as its arity).
Expr rebuild(const Expr& e, const Expr& a, const Expr& b, const Expr& c) {
  switch (e.op()) {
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
      return sym::sqrt(a);
    case Op::Sin:
      return sym::sin(a);
    case Op::Cos:
      return sym::cos(a);
    case Op::Tan:
      return sym::tan(a);
    case Op::Atan2:
      return sym::atan2(a, b);
    case Op::Exp:
      return sym::exp(a);
    case Op::Log:
      return sym::log(a);
    case Op::Pow:
      return sym::pow(a, b);
    case Op::PowInt:
      return sym::pow(a, e.int_exponent());
    case Op::Abs:
      return sym::abs(a);
    case Op::Min:
      return sym::min(a, b);
    case Op::Max:
      return sym::max(a, b);
    case Op::Lt:
      return sym::lt(a, b);
    case Op::Le:
      return sym::le(a, b);
    case Op::Eq:
      return sym::eq(a, b);
    case Op::Select:
      return sym::if_else(a, b, c);
    case Op::Const:
    case Op::Symbol:
      break;
  }
  throw sym::SymbolicError(std::string("substitute: cannot rebuild a node of kind ") +
                           sym::op_name(e.op()));
}

}  // namespace

sym::Mat substitute(const sym::Mat& exprs, const sym::Mat& symbols, const sym::Mat& replacements) {
  if (symbols.size() != replacements.size()) {
    throw sym::SymbolicError("substitute: " + std::to_string(symbols.size()) + " symbols but " +
                             std::to_string(replacements.size()) + " replacements");
  }
  std::unordered_map<std::uint32_t, Expr> memo;  // node id -> its substituted expression
  for (int k = 0; k < symbols.size(); ++k) {
    const Expr& s = symbols[k];
    if (!s.is_symbol()) {
      throw sym::SymbolicError("substitute: entry " + std::to_string(k) +
                               " of the symbols is not a symbol");
    }
    if (!memo.emplace(s.id(), replacements[k]).second) {
      throw sym::SymbolicError("substitute: symbol " + s.name() + " is listed twice");
    }
  }
  for (std::uint32_t id : sym::reachable(exprs.elements())) {
    if (memo.count(id)) continue;  // a replaced symbol
    Expr e = Expr::from_id(id);
    if (e.is_const() || e.is_symbol()) {
      memo.emplace(id, e);
      continue;
    }
    // Children have smaller ids, so they are already in the memo.
    Expr ch[3];
    bool changed = false;
    for (int i = 0; i < e.arity(); ++i) {
      ch[i] = memo.at(e.arg(i).id());
      changed = changed || ch[i] != e.arg(i);
    }
    memo.emplace(id, changed ? rebuild(e, ch[0], ch[1], ch[2]) : e);
  }
  sym::Mat out(exprs.rows(), exprs.cols());
  for (int k = 0; k < exprs.size(); ++k) out[k] = memo.at(exprs[k].id());
  return out;
}

}  // namespace loong::sym
