#include "symbolic/function.hpp"

#include <fmt/format.h>

#include <unordered_set>

namespace loong::sym {

bool Sparsity::has(int i, int j) const {
  return find(i, j) >= 0;
}

int Sparsity::find(int i, int j) const {
  if (i < 0 || j < 0 || i >= rows || j >= cols) return -1;
  for (int k = colptr[j]; k < colptr[j + 1]; ++k)
    if (rowind[k] == i) return k;
  return -1;
}

Sparsity Sparsity::dense(int rows, int cols) {
  Sparsity s{rows, cols, {0}, {}};
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) s.rowind.push_back(i);
    s.colptr.push_back(static_cast<int>(s.rowind.size()));
  }
  return s;
}

Sparsity Sparsity::lower(int n) {
  Sparsity s{n, n, {0}, {}};
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) s.rowind.push_back(i);
    s.colptr.push_back(static_cast<int>(s.rowind.size()));
  }
  return s;
}

Sparsity Sparsity::of(const Mat& m) {
  Sparsity s{m.rows(), m.cols(), {0}, {}};
  for (int j = 0; j < m.cols(); ++j) {
    for (int i = 0; i < m.rows(); ++i)
      if (!m(i, j).is_const(0.0)) s.rowind.push_back(i);
    s.colptr.push_back(static_cast<int>(s.rowind.size()));
  }
  return s;
}

Sparsity Sparsity::of_lower(const Mat& m) {
  if (m.rows() != m.cols())
    throw SymbolicError(
        fmt::format("lower-triangle sparsity: matrix is {}x{}, not square", m.rows(), m.cols()));
  Sparsity s{m.rows(), m.cols(), {0}, {}};
  for (int j = 0; j < m.cols(); ++j) {
    for (int i = j; i < m.rows(); ++i)
      if (!m(i, j).is_const(0.0)) s.rowind.push_back(i);
    s.colptr.push_back(static_cast<int>(s.rowind.size()));
  }
  return s;
}

std::string Sparsity::to_string() const {
  return fmt::format("{}x{}, {} nonzeros", rows, cols, nnz());
}

Function::Function(std::string name) : name_(std::move(name)) {
  if (name_.empty()) throw SymbolicError("function: empty name");
}

void Function::check_name(const std::string& name, const char* what) const {
  if (name.empty())
    throw SymbolicError(fmt::format("function {}: {} with an empty name", name_, what));
  for (const auto& i : inputs_)
    if (i.name == name)
      throw SymbolicError(fmt::format("function {}: {} '{}' repeats a name", name_, what, name));
  for (const auto& o : outputs_)
    if (o.name == name)
      throw SymbolicError(fmt::format("function {}: {} '{}' repeats a name", name_, what, name));
}

Function& Function::input(const std::string& name, const Mat& symbols) {
  check_name(name, "input");
  std::unordered_set<std::uint32_t> used;
  for (const auto& in : inputs_)
    for (const Expr& e : in.symbols.elements()) used.insert(e.id());
  for (int k = 0; k < symbols.size(); ++k) {
    const Expr& e = symbols[k];
    if (!e.is_symbol())
      throw SymbolicError(
          fmt::format("function {}: input '{}' element {} is not a symbol", name_, name, k));
    if (!used.insert(e.id()).second)
      throw SymbolicError(fmt::format("function {}: input '{}' element {} ({}) is used twice",
                                      name_, name, k, e.name()));
  }
  inputs_.push_back({name, symbols});
  return *this;
}

Function& Function::output(const std::string& name, const Mat& value) {
  check_name(name, "output");
  outputs_.push_back({name, value, Sparsity::of(value)});
  return *this;
}

Function& Function::output_dense(const std::string& name, const Mat& value) {
  check_name(name, "output");
  outputs_.push_back({name, value, Sparsity::dense(value.rows(), value.cols())});
  return *this;
}

Function& Function::output_lower(const std::string& name, const Mat& value) {
  check_name(name, "output");
  outputs_.push_back({name, value, Sparsity::of_lower(value)});
  return *this;
}

std::vector<Expr> Function::output_nonzeros(int i) const {
  const Output& o = outputs_.at(static_cast<std::size_t>(i));
  std::vector<Expr> nz;
  nz.reserve(static_cast<std::size_t>(o.sparsity.nnz()));
  for (int j = 0; j < o.sparsity.cols; ++j)
    for (int k = o.sparsity.colptr[j]; k < o.sparsity.colptr[j + 1]; ++k)
      nz.push_back(o.value(o.sparsity.rowind[k], j));
  return nz;
}

}  // namespace loong::sym
