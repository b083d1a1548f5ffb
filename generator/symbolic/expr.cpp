#include "symbolic/expr.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>

namespace loong::sym {
namespace {

struct Node {
  Op op;
  std::uint32_t a = Expr::kNone, b = Expr::kNone, c = Expr::kNone;
  double value = 0.0;  // Const: the value; Symbol: its serial number; PowInt: the exponent
};

struct NodeKey {
  Op op;
  std::uint32_t a, b, c;
  std::uint64_t bits;
  bool operator==(const NodeKey&) const = default;
};

struct NodeKeyHash {
  std::size_t operator()(const NodeKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.op) * 0x9E3779B97F4A7C15ull;
    auto mix = [&h](std::uint64_t v) { h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2); };
    mix(k.a);
    mix(k.b);
    mix(k.c);
    mix(k.bits);
    return static_cast<std::size_t>(h);
  }
};

class Pool {
 public:
  Pool() {
    nodes_.reserve(1 << 16);
    zero_ = make_const(0.0);
  }
  std::uint32_t intern(const Node& n) {
    // -0.0 and 0.0 are one constant: the identities below compare with 0 by value.
    double v = (n.op == Op::Const && n.value == 0.0) ? 0.0 : n.value;
    NodeKey key{n.op, n.a, n.b, n.c, std::bit_cast<std::uint64_t>(v)};
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    auto id = static_cast<std::uint32_t>(nodes_.size());
    Node stored = n;
    stored.value = v;
    nodes_.push_back(stored);
    index_.emplace(key, id);
    return id;
  }
  std::uint32_t make_const(double v) {
    Node n{Op::Const};
    n.value = v;
    return intern(n);
  }
  std::uint32_t make_symbol(const std::string& name) {
    Node n{Op::Symbol};
    n.value = static_cast<double>(names_.size());
    names_.push_back(name);
    return intern(n);
  }
  const Node& at(std::uint32_t id) const { return nodes_[id]; }
  const std::string& name(std::uint32_t id) const {
    return names_[static_cast<std::size_t>(nodes_[id].value)];
  }
  std::size_t size() const { return nodes_.size(); }
  std::uint32_t zero() const { return zero_; }

 private:
  std::vector<Node> nodes_;
  std::vector<std::string> names_;
  std::unordered_map<NodeKey, std::uint32_t, NodeKeyHash> index_;
  std::uint32_t zero_ = 0;
};

Pool& pool() {
  static Pool p;
  return p;
}

Expr make(Op op, const Expr& a, const Expr& b = Expr(), const Expr& c = Expr(),
          double value = 0.0) {
  Node n{op};
  int ar = op_arity(op);
  n.a = a.id();
  if (ar >= 2) n.b = b.id();
  if (ar >= 3) n.c = c.id();
  n.value = value;
  return Expr::from_id(pool().intern(n));
}

// Folds an operation on constants; a non-finite result is an error of that operation.
Expr fold(double v, const char* op, double x, double y = 0.0) {
  if (!std::isfinite(v)) {
    throw SymbolicError(
        fmt::format("{}: folding constant arguments ({}, {}) gives {}", op, x, y, v));
  }
  return Expr(v);
}

// Orders commutative arguments so a*b and b*a are one node.
void canonical(Expr& a, Expr& b) {
  if (b.id() < a.id()) std::swap(a, b);
}

}  // namespace

const char* op_name(Op op) {
  switch (op) {
    case Op::Const:
      return "constant";
    case Op::Symbol:
      return "symbol";
    case Op::Add:
      return "addition";
    case Op::Sub:
      return "subtraction";
    case Op::Mul:
      return "multiplication";
    case Op::Div:
      return "division";
    case Op::Neg:
      return "negation";
    case Op::Sqrt:
      return "sqrt";
    case Op::Sin:
      return "sin";
    case Op::Cos:
      return "cos";
    case Op::Tan:
      return "tan";
    case Op::Atan2:
      return "atan2";
    case Op::Exp:
      return "exp";
    case Op::Log:
      return "log";
    case Op::Pow:
      return "pow";
    case Op::PowInt:
      return "integer power";
    case Op::Abs:
      return "abs";
    case Op::Min:
      return "min";
    case Op::Max:
      return "max";
    case Op::Lt:
      return "less-than";
    case Op::Le:
      return "less-or-equal";
    case Op::Eq:
      return "equality";
    case Op::Select:
      return "if-else";
  }
  return "?";
}

int op_arity(Op op) {
  switch (op) {
    case Op::Const:
    case Op::Symbol:
      return 0;
    case Op::Neg:
    case Op::Sqrt:
    case Op::Sin:
    case Op::Cos:
    case Op::Tan:
    case Op::Exp:
    case Op::Log:
    case Op::PowInt:
    case Op::Abs:
      return 1;
    case Op::Select:
      return 3;
    default:
      return 2;
  }
}

Expr::Expr() : id_(pool().zero()) {}

Expr::Expr(double value) {
  if (!std::isfinite(value)) {
    throw SymbolicError(
        fmt::format("constant: {} is not a valid constant (must be finite)", value));
  }
  id_ = pool().make_const(value);
}

Expr Expr::symbol(const std::string& name) {
  return Expr(pool().make_symbol(name), 0);
}
Expr Expr::from_id(std::uint32_t id) {
  return Expr(id, 0);
}
Op Expr::op() const {
  return pool().at(id_).op;
}
bool Expr::is_const(double v) const {
  return is_const() && value() == v;
}
double Expr::value() const {
  return pool().at(id_).value;
}
int Expr::int_exponent() const {
  return static_cast<int>(pool().at(id_).value);
}
const std::string& Expr::name() const {
  if (op() != Op::Symbol) throw SymbolicError("name(): expression is not a symbol");
  return pool().name(id_);
}
Expr Expr::arg(int i) const {
  const Node& n = pool().at(id_);
  std::uint32_t c = i == 0 ? n.a : (i == 1 ? n.b : n.c);
  if (i < 0 || i >= op_arity(n.op) || c == kNone) {
    throw SymbolicError(
        fmt::format("arg({}): {} has {} arguments", i, op_name(n.op), op_arity(n.op)));
  }
  return Expr(c, 0);
}

Expr operator+(const Expr& x, const Expr& y) {
  Expr a = x, b = y;
  if (a.is_const() && b.is_const())
    return fold(a.value() + b.value(), "addition", a.value(), b.value());
  if (a.is_const(0.0)) return b;
  if (b.is_const(0.0)) return a;
  if (b.op() == Op::Neg) return a - b.arg(0);
  if (a.op() == Op::Neg) return b - a.arg(0);
  if (a == b) return Expr(2.0) * a;
  canonical(a, b);
  return make(Op::Add, a, b);
}

Expr operator-(const Expr& a, const Expr& b) {
  if (a.is_const() && b.is_const())
    return fold(a.value() - b.value(), "subtraction", a.value(), b.value());
  if (b.is_const(0.0)) return a;
  if (a.is_const(0.0)) return -b;
  if (a == b) return Expr(0.0);
  if (b.op() == Op::Neg) return a + b.arg(0);
  return make(Op::Sub, a, b);
}

Expr operator*(const Expr& x, const Expr& y) {
  Expr a = x, b = y;
  if (a.is_const() && b.is_const())
    return fold(a.value() * b.value(), "multiplication", a.value(), b.value());
  if (a.is_const(0.0) || b.is_const(0.0)) return Expr(0.0);
  if (a.is_const(1.0)) return b;
  if (b.is_const(1.0)) return a;
  if (a.is_const(-1.0)) return -b;
  if (b.is_const(-1.0)) return -a;
  if (a.op() == Op::Neg && b.op() == Op::Neg) return a.arg(0) * b.arg(0);
  canonical(a, b);
  return make(Op::Mul, a, b);
}

Expr operator/(const Expr& a, const Expr& b) {
  if (b.is_const(0.0)) throw SymbolicError("division: the divisor is the constant 0");
  if (a.is_const() && b.is_const())
    return fold(a.value() / b.value(), "division", a.value(), b.value());
  if (a.is_const(0.0)) return Expr(0.0);
  if (b.is_const(1.0)) return a;
  if (b.is_const(-1.0)) return -a;
  if (a == b) return Expr(1.0);
  return make(Op::Div, a, b);
}

Expr operator-(const Expr& a) {
  if (a.is_const()) return Expr(-a.value());
  if (a.op() == Op::Neg) return a.arg(0);
  if (a.op() == Op::Sub) return make(Op::Sub, a.arg(1), a.arg(0));
  return make(Op::Neg, a);
}

Expr& operator+=(Expr& a, const Expr& b) {
  return a = a + b;
}
Expr& operator-=(Expr& a, const Expr& b) {
  return a = a - b;
}
Expr& operator*=(Expr& a, const Expr& b) {
  return a = a * b;
}
Expr& operator/=(Expr& a, const Expr& b) {
  return a = a / b;
}

Expr sqrt(const Expr& a) {
  if (a.is_const()) return fold(std::sqrt(a.value()), "sqrt", a.value());
  return make(Op::Sqrt, a);
}
Expr sin(const Expr& a) {
  if (a.is_const()) return fold(std::sin(a.value()), "sin", a.value());
  return make(Op::Sin, a);
}
Expr cos(const Expr& a) {
  if (a.is_const()) return fold(std::cos(a.value()), "cos", a.value());
  return make(Op::Cos, a);
}
Expr tan(const Expr& a) {
  if (a.is_const()) return fold(std::tan(a.value()), "tan", a.value());
  return make(Op::Tan, a);
}
Expr atan2(const Expr& y, const Expr& x) {
  if (y.is_const() && x.is_const())
    return fold(std::atan2(y.value(), x.value()), "atan2", y.value(), x.value());
  return make(Op::Atan2, y, x);
}
Expr exp(const Expr& a) {
  if (a.is_const()) return fold(std::exp(a.value()), "exp", a.value());
  return make(Op::Exp, a);
}
Expr log(const Expr& a) {
  if (a.is_const()) {
    if (a.value() <= 0.0)
      throw SymbolicError(
          fmt::format("log: the argument is the constant {} (must be > 0)", a.value()));
    return fold(std::log(a.value()), "log", a.value());
  }
  if (a.op() == Op::Exp) return a.arg(0);
  return make(Op::Log, a);
}

Expr pow(const Expr& a, int n) {
  if (n == 0) return Expr(1.0);
  if (n == 1) return a;
  if (a.is_const()) {
    if (a.value() == 0.0 && n < 0)
      throw SymbolicError("integer power: 0 raised to a negative power");
    return fold(powi(a.value(), n), "integer power", a.value(), n);
  }
  if (a.op() == Op::PowInt) {
    long long m = static_cast<long long>(a.int_exponent()) * n;
    if (m == static_cast<int>(m)) return pow(a.arg(0), static_cast<int>(m));
  }
  return make(Op::PowInt, a, Expr(), Expr(), static_cast<double>(n));
}

Expr pow(const Expr& a, const Expr& b) {
  if (b.is_const()) {
    double e = b.value();
    if (e == std::trunc(e) && std::fabs(e) <= 1 << 20) return pow(a, static_cast<int>(e));
    if (e == 0.5) return sqrt(a);
  }
  if (a.is_const() && b.is_const())
    return fold(std::pow(a.value(), b.value()), "pow", a.value(), b.value());
  return make(Op::Pow, a, b);
}

Expr sq(const Expr& a) {
  return pow(a, 2);
}

Expr abs(const Expr& a) {
  if (a.is_const()) return Expr(std::fabs(a.value()));
  if (a.op() == Op::Abs) return a;
  return make(Op::Abs, a);
}

Expr min(const Expr& x, const Expr& y) {
  Expr a = x, b = y;
  if (a.is_const() && b.is_const()) return Expr(std::min(a.value(), b.value()));
  if (a == b) return a;
  canonical(a, b);
  return make(Op::Min, a, b);
}

Expr max(const Expr& x, const Expr& y) {
  Expr a = x, b = y;
  if (a.is_const() && b.is_const()) return Expr(std::max(a.value(), b.value()));
  if (a == b) return a;
  canonical(a, b);
  return make(Op::Max, a, b);
}

Expr lt(const Expr& a, const Expr& b) {
  if (a.is_const() && b.is_const()) return Expr(a.value() < b.value() ? 1.0 : 0.0);
  if (a == b) return Expr(0.0);
  return make(Op::Lt, a, b);
}
Expr le(const Expr& a, const Expr& b) {
  if (a.is_const() && b.is_const()) return Expr(a.value() <= b.value() ? 1.0 : 0.0);
  if (a == b) return Expr(1.0);
  return make(Op::Le, a, b);
}
Expr gt(const Expr& a, const Expr& b) {
  return lt(b, a);
}
Expr ge(const Expr& a, const Expr& b) {
  return le(b, a);
}
Expr eq(const Expr& x, const Expr& y) {
  Expr a = x, b = y;
  if (a.is_const() && b.is_const()) return Expr(a.value() == b.value() ? 1.0 : 0.0);
  if (a == b) return Expr(1.0);
  canonical(a, b);
  return make(Op::Eq, a, b);
}

Expr if_else(const Expr& cond, const Expr& then_value, const Expr& else_value) {
  if (cond.is_const()) return cond.value() != 0.0 ? then_value : else_value;
  if (then_value == else_value) return then_value;
  return make(Op::Select, cond, then_value, else_value);
}

std::size_t pool_size() {
  return pool().size();
}

std::vector<std::uint32_t> reachable(const std::vector<Expr>& roots) {
  std::vector<std::uint32_t> stack, out;
  std::vector<bool> seen;  // indexed by id; grows to the largest id visited
  auto visit = [&](std::uint32_t id) {
    if (id >= seen.size()) seen.resize(id + 1, false);
    if (!seen[id]) {
      seen[id] = true;
      stack.push_back(id);
    }
  };
  for (const Expr& r : roots) visit(r.id());
  while (!stack.empty()) {  // iterative: deep expressions never overflow the call stack
    std::uint32_t id = stack.back();
    stack.pop_back();
    out.push_back(id);
    Expr e = Expr::from_id(id);
    for (int i = 0; i < e.arity(); ++i) visit(e.arg(i).id());
  }
  std::sort(out.begin(), out.end());
  return out;
}

double powi(double x, int n) {
  // Small exponents by repeated multiplication (exact and fast), larger ones through pow():
  // the C emitter makes the same choice.
  if (n > 4 || n < -4) return std::pow(x, static_cast<double>(n));
  int m = n < 0 ? -n : n;
  double r = 1.0;
  if (m >= 1) r = x;
  for (int i = 1; i < m; ++i) r = r * x;
  return n < 0 ? 1.0 / r : r;
}

}  // namespace loong::sym
