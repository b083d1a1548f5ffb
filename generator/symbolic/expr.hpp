#pragma once
// Scalar symbolic expressions: a hash-consed DAG.
//
// Every expression is a node in one process-wide pool. A node is created only if no equal node
// exists (same operation, same children, same constant), so equal sub-expressions are one node
// and common sub-expression elimination is structural. Children are always created before their
// parents, so node ids are a topological order: emitting or evaluating in id order is valid.
// Constructors apply constant folding and the cheap algebraic identities (x*0, x*1, x+0, x-x,
// --x, ...). Invalid constants (NaN, Inf) and folds that would produce them (division by a
// constant zero, log of a non-positive constant, ...) throw SymbolicError naming the operation.
//
// The pool is not thread-safe: the generator is single-threaded by design.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace loong::sym {

struct SymbolicError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class Op : std::uint8_t {
  Const,
  Symbol,
  Add,
  Sub,
  Mul,
  Div,
  Neg,
  Sqrt,
  Sin,
  Cos,
  Tan,
  Atan2,
  Exp,
  Log,
  Pow,     // real exponent: pow(a, b)
  PowInt,  // integer exponent stored in the node: a^n
  Abs,
  Min,
  Max,
  Lt,  // comparisons yield 1.0 or 0.0
  Le,
  Eq,
  Select,  // a != 0 ? b : c
};

const char* op_name(Op op);
int op_arity(Op op);

class Expr {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  Expr();              // the constant 0
  Expr(double value);  // NOLINT: implicit on purpose, so `2.0 * x` reads naturally
  Expr(int value) : Expr(static_cast<double>(value)) {}  // NOLINT

  // A new, unique symbol. The name is used in messages and in emitted comments only.
  static Expr symbol(const std::string& name);

  std::uint32_t id() const { return id_; }
  Op op() const;
  bool is_const() const { return op() == Op::Const; }
  bool is_const(double v) const;
  bool is_symbol() const { return op() == Op::Symbol; }
  double value() const;             // constant value (Const only)
  int int_exponent() const;         // PowInt only
  const std::string& name() const;  // Symbol only
  Expr arg(int i) const;            // i-th child
  int arity() const { return op_arity(op()); }

  bool operator==(const Expr& o) const { return id_ == o.id_; }
  bool operator!=(const Expr& o) const { return id_ != o.id_; }

  static Expr from_id(std::uint32_t id);

 private:
  explicit Expr(std::uint32_t id, int /*tag*/) : id_(id) {}
  std::uint32_t id_;
};

Expr operator+(const Expr& a, const Expr& b);
Expr operator-(const Expr& a, const Expr& b);
Expr operator*(const Expr& a, const Expr& b);
Expr operator/(const Expr& a, const Expr& b);
Expr operator-(const Expr& a);
Expr& operator+=(Expr& a, const Expr& b);
Expr& operator-=(Expr& a, const Expr& b);
Expr& operator*=(Expr& a, const Expr& b);
Expr& operator/=(Expr& a, const Expr& b);

Expr sqrt(const Expr& a);
Expr sin(const Expr& a);
Expr cos(const Expr& a);
Expr tan(const Expr& a);
Expr atan2(const Expr& y, const Expr& x);
Expr exp(const Expr& a);
Expr log(const Expr& a);
Expr pow(const Expr& a, const Expr& b);  // integer-valued constant b becomes PowInt
Expr pow(const Expr& a, int n);
Expr abs(const Expr& a);
Expr min(const Expr& a, const Expr& b);
Expr max(const Expr& a, const Expr& b);
Expr sq(const Expr& a);

// Comparisons (value 1 or 0) and the conditional built on them.
Expr lt(const Expr& a, const Expr& b);
Expr le(const Expr& a, const Expr& b);
Expr gt(const Expr& a, const Expr& b);
Expr ge(const Expr& a, const Expr& b);
Expr eq(const Expr& a, const Expr& b);
Expr if_else(const Expr& cond, const Expr& then_value, const Expr& else_value);

// Number of nodes ever created (for statistics and tests).
std::size_t pool_size();

// All nodes reachable from `roots`, in topological (id) order, leaves included.
std::vector<std::uint32_t> reachable(const std::vector<Expr>& roots);

// Integer power by repeated multiplication, exactly as the emitted C computes it, so the
// interpreter and the generated code agree to the last bit.
double powi(double x, int n);

}  // namespace loong::sym
