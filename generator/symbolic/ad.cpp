#include "symbolic/ad.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <unordered_map>

namespace loong::sym {
namespace {

struct Partial {
  int arg;
  Expr d;
};

// Partials of node n w.r.t. its arguments. Select is handled by the callers (it routes
// derivatives through the conditional instead of multiplying by 0/1, so a NaN in the branch
// not taken never leaks into the derivative).
std::vector<Partial> partials(const Expr& n) {
  auto a = [&] { return n.arg(0); };
  auto b = [&] { return n.arg(1); };
  switch (n.op()) {
    case Op::Add:
      return {{0, 1.0}, {1, 1.0}};
    case Op::Sub:
      return {{0, 1.0}, {1, -1.0}};
    case Op::Mul:
      return {{0, b()}, {1, a()}};
    case Op::Div:
      return {{0, 1.0 / b()}, {1, -n / b()}};
    case Op::Neg:
      return {{0, -1.0}};
    case Op::Sqrt:
      return {{0, 0.5 / n}};
    case Op::Sin:
      return {{0, cos(a())}};
    case Op::Cos:
      return {{0, -sin(a())}};
    case Op::Tan:
      return {{0, 1.0 + n * n}};
    case Op::Atan2: {
      Expr r2 = a() * a() + b() * b();
      return {{0, b() / r2}, {1, -a() / r2}};
    }
    case Op::Exp:
      return {{0, n}};
    case Op::Log:
      return {{0, 1.0 / a()}};
    case Op::Pow:
      if (b().is_const()) return {{0, b() * pow(a(), b() - 1.0)}};
      return {{0, b() * pow(a(), b() - 1.0)}, {1, log(a()) * n}};
    case Op::PowInt: {
      int k = n.int_exponent();
      return {{0, Expr(static_cast<double>(k)) * pow(a(), k - 1)}};
    }
    case Op::Abs:
      return {{0, if_else(lt(a(), 0.0), -1.0, 1.0)}};
    case Op::Min: {
      Expr c = le(a(), b());
      return {{0, if_else(c, 1.0, 0.0)}, {1, if_else(c, 0.0, 1.0)}};
    }
    case Op::Max: {
      Expr c = ge(a(), b());
      return {{0, if_else(c, 1.0, 0.0)}, {1, if_else(c, 0.0, 1.0)}};
    }
    case Op::Lt:
    case Op::Le:
    case Op::Eq:
      return {};  // piecewise constant
    default:
      break;
  }
  throw SymbolicError(fmt::format("differentiation: no rule for {}", op_name(n.op())));
}

std::unordered_map<std::uint32_t, int> index_of_symbols(const Mat& x, const char* who) {
  std::unordered_map<std::uint32_t, int> idx;
  for (int k = 0; k < x.size(); ++k) {
    if (!x[k].is_symbol())
      throw SymbolicError(fmt::format("{}: element {} of the variables is not a symbol", who, k));
    if (!idx.emplace(x[k].id(), k).second)
      throw SymbolicError(fmt::format("{}: variable {} appears twice", who, x[k].name()));
  }
  return idx;
}

using SparseTangent = std::vector<std::pair<int, Expr>>;  // (variable index, derivative), sorted

// s * a + t * b for sparse tangents (t may be absent).
SparseTangent axpy(const SparseTangent& into, const Expr& s, const SparseTangent& a) {
  SparseTangent out;
  out.reserve(into.size() + a.size());
  std::size_t i = 0, j = 0;
  while (i < into.size() || j < a.size()) {
    if (j == a.size() || (i < into.size() && into[i].first < a[j].first)) {
      out.push_back(into[i++]);
    } else if (i == into.size() || a[j].first < into[i].first) {
      Expr d = s * a[j].second;
      if (!d.is_const(0.0)) out.emplace_back(a[j].first, d);
      ++j;
    } else {
      Expr d = into[i].second + s * a[j].second;
      if (!d.is_const(0.0)) out.emplace_back(into[i].first, d);
      ++i;
      ++j;
    }
  }
  return out;
}

SparseTangent select_tangent(const Expr& c, const SparseTangent& t, const SparseTangent& f) {
  SparseTangent out;
  std::size_t i = 0, j = 0;
  while (i < t.size() || j < f.size()) {
    if (j == f.size() || (i < t.size() && t[i].first < f[j].first)) {
      out.emplace_back(t[i].first, if_else(c, t[i].second, 0.0));
      ++i;
    } else if (i == t.size() || f[j].first < t[i].first) {
      out.emplace_back(f[j].first, if_else(c, 0.0, f[j].second));
      ++j;
    } else {
      out.emplace_back(t[i].first, if_else(c, t[i].second, f[j].second));
      ++i;
      ++j;
    }
  }
  return out;
}

}  // namespace

Mat forward(const Mat& y, const Mat& x, const Mat& v) {
  if (v.size() != x.size())
    throw SymbolicError(
        fmt::format("forward: direction has {} entries, variables {}", v.size(), x.size()));
  auto idx = index_of_symbols(x, "forward");
  std::unordered_map<std::uint32_t, Expr> tan;
  for (std::uint32_t id : reachable(y.elements())) {
    Expr n = Expr::from_id(id);
    Expr t(0.0);
    if (n.is_symbol()) {
      auto it = idx.find(id);
      if (it != idx.end()) t = v[it->second];
    } else if (n.op() == Op::Select) {
      t = if_else(n.arg(0), tan.at(n.arg(1).id()), tan.at(n.arg(2).id()));
    } else if (!n.is_const()) {
      for (const Partial& p : partials(n)) t += p.d * tan.at(n.arg(p.arg).id());
    }
    tan.emplace(id, t);
  }
  Mat out(y.rows(), y.cols());
  for (int k = 0; k < y.size(); ++k) out[k] = tan.at(y[k].id());
  return out;
}

Mat reverse(const Mat& y, const Mat& x, const Mat& w) {
  if (w.size() != y.size())
    throw SymbolicError(
        fmt::format("reverse: adjoint seed has {} entries, outputs {}", w.size(), y.size()));
  auto idx = index_of_symbols(x, "reverse");
  std::unordered_map<std::uint32_t, Expr> adj;
  for (int k = 0; k < y.size(); ++k) adj[y[k].id()] += w[k];
  std::vector<std::uint32_t> order = reachable(y.elements());
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    Expr n = Expr::from_id(*it);
    auto found = adj.find(*it);
    if (found == adj.end() || found->second.is_const(0.0) || n.arity() == 0) continue;
    Expr a = found->second;
    if (n.op() == Op::Select) {
      adj[n.arg(1).id()] += if_else(n.arg(0), a, 0.0);
      adj[n.arg(2).id()] += if_else(n.arg(0), 0.0, a);
      continue;
    }
    for (const Partial& p : partials(n)) adj[n.arg(p.arg).id()] += a * p.d;
  }
  Mat g(x.size(), 1);
  for (int k = 0; k < x.size(); ++k) {
    auto f = adj.find(x[k].id());
    if (f != adj.end()) g[k] = f->second;
  }
  return g;
}

Mat jacobian(const Mat& y, const Mat& x) {
  auto idx = index_of_symbols(x, "jacobian");
  std::unordered_map<std::uint32_t, SparseTangent> tan;
  for (std::uint32_t id : reachable(y.elements())) {
    Expr n = Expr::from_id(id);
    SparseTangent t;
    if (n.is_symbol()) {
      auto it = idx.find(id);
      if (it != idx.end()) t.emplace_back(it->second, Expr(1.0));
    } else if (n.op() == Op::Select) {
      t = select_tangent(n.arg(0), tan.at(n.arg(1).id()), tan.at(n.arg(2).id()));
    } else if (!n.is_const()) {
      for (const Partial& p : partials(n)) t = axpy(t, p.d, tan.at(n.arg(p.arg).id()));
    }
    tan.emplace(id, std::move(t));
  }
  Mat J(y.size(), x.size());
  for (int i = 0; i < y.size(); ++i)
    for (const auto& [j, d] : tan.at(y[i].id())) J(i, j) = d;
  return J;
}

Mat gradient(const Expr& f, const Mat& x) {
  return reverse(Mat{f}, x, Mat{Expr(1.0)});
}

Mat hessian(const Expr& f, const Mat& x) {
  return jacobian(gradient(f, x), x);
}

Mat hessian_lagrangian(const Expr& f, const Mat& g, const Mat& x, const Expr& sigma,
                       const Mat& lambda) {
  if (lambda.size() != g.size())
    throw SymbolicError(fmt::format("hessian_lagrangian: {} multipliers for {} constraints",
                                    lambda.size(), g.size()));
  Mat y = vcat({Mat{f}, Mat::column(g.elements())});
  Mat w = vcat({Mat{sigma}, Mat::column(lambda.elements())});
  return jacobian(reverse(y, x, w), x);
}

Mat gauss_newton(const Mat& r, const Mat& x) {
  Mat J = jacobian(r, x);
  int n = x.size();
  Mat H(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) {
      Expr s(0.0);
      for (int k = 0; k < r.size(); ++k) s += J(k, i) * J(k, j);
      H(i, j) = s;
      H(j, i) = s;
    }
  return H;
}

}  // namespace loong::sym
