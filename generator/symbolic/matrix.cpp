#include "symbolic/matrix.hpp"

#include <fmt/format.h>

namespace loong::sym {
namespace {

std::string dims(const Mat& m) {
  return fmt::format("({}x{})", m.rows(), m.cols());
}

void same_shape(const Mat& a, const Mat& b, const char* op) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    throw SymbolicError(fmt::format("matrix {}: shapes differ, {} vs {}", op, dims(a), dims(b)));
  }
}

void is3(const Mat& a, const char* op) {
  if (a.size() != 3 || !a.is_vector())
    throw SymbolicError(fmt::format("{}: needs a 3-vector, got {}", op, dims(a)));
}

void is4(const Mat& a, const char* op) {
  if (a.size() != 4 || !a.is_vector())
    throw SymbolicError(fmt::format("{}: needs a 4-vector, got {}", op, dims(a)));
}

}  // namespace

Mat::Mat(int rows, int cols) : rows_(rows), cols_(cols) {
  if (rows < 0 || cols < 0)
    throw SymbolicError(fmt::format("matrix: negative size {}x{}", rows, cols));
  data_.assign(static_cast<std::size_t>(rows) * cols, Expr(0.0));
}

Mat::Mat(std::initializer_list<Expr> column)
    : rows_(static_cast<int>(column.size())), cols_(1), data_(column) {}

Mat Mat::column(const std::vector<Expr>& v) {
  Mat m(static_cast<int>(v.size()), 1);
  m.data_ = v;
  return m;
}

Mat Mat::symbols(const std::string& name, int rows, int cols) {
  Mat m(rows, cols);
  for (int k = 0; k < m.size(); ++k) m.data_[k] = Expr::symbol(fmt::format("{}_{}", name, k));
  return m;
}

Mat Mat::identity(int n) {
  Mat m(n, n);
  for (int i = 0; i < n; ++i) m(i, i) = Expr(1.0);
  return m;
}

Mat Mat::diag(const Mat& v) {
  if (!v.is_vector()) throw SymbolicError(fmt::format("diag: needs a vector, got {}", dims(v)));
  Mat m(v.size(), v.size());
  for (int i = 0; i < v.size(); ++i) m(i, i) = v[i];
  return m;
}

void Mat::check(int i, int j, const char* what) const {
  if (i < 0 || j < 0 || i >= rows_ || j >= cols_) {
    throw SymbolicError(
        fmt::format("matrix {}: index ({}, {}) outside ({}x{})", what, i, j, rows_, cols_));
  }
}

Expr& Mat::operator()(int i, int j) {
  check(i, j, "element");
  return data_[static_cast<std::size_t>(j) * rows_ + i];
}
const Expr& Mat::operator()(int i, int j) const {
  check(i, j, "element");
  return data_[static_cast<std::size_t>(j) * rows_ + i];
}
Expr& Mat::operator[](int k) {
  if (k < 0 || k >= size())
    throw SymbolicError(fmt::format("matrix element: index {} outside size {}", k, size()));
  return data_[k];
}
const Expr& Mat::operator[](int k) const {
  if (k < 0 || k >= size())
    throw SymbolicError(fmt::format("matrix element: index {} outside size {}", k, size()));
  return data_[k];
}

Mat Mat::transpose() const {
  Mat t(cols_, rows_);
  for (int j = 0; j < cols_; ++j)
    for (int i = 0; i < rows_; ++i) t(j, i) = (*this)(i, j);
  return t;
}

Mat Mat::block(int i, int j, int rows, int cols) const {
  if (rows < 0 || cols < 0 || i < 0 || j < 0 || i + rows > rows_ || j + cols > cols_) {
    throw SymbolicError(fmt::format("matrix block: ({}, {}) of size {}x{} outside ({}x{})", i, j,
                                    rows, cols, rows_, cols_));
  }
  Mat b(rows, cols);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) b(r, c) = (*this)(i + r, j + c);
  return b;
}

void Mat::set_block(int i, int j, const Mat& m) {
  if (i < 0 || j < 0 || i + m.rows() > rows_ || j + m.cols() > cols_) {
    throw SymbolicError(fmt::format("matrix set_block: {} at ({}, {}) outside ({}x{})", dims(m), i,
                                    j, rows_, cols_));
  }
  for (int c = 0; c < m.cols(); ++c)
    for (int r = 0; r < m.rows(); ++r) (*this)(i + r, j + c) = m(r, c);
}

Mat operator+(const Mat& a, const Mat& b) {
  same_shape(a, b, "addition");
  Mat r(a.rows(), a.cols());
  for (int k = 0; k < a.size(); ++k) r[k] = a[k] + b[k];
  return r;
}

Mat operator-(const Mat& a, const Mat& b) {
  same_shape(a, b, "subtraction");
  Mat r(a.rows(), a.cols());
  for (int k = 0; k < a.size(); ++k) r[k] = a[k] - b[k];
  return r;
}

Mat operator-(const Mat& a) {
  Mat r(a.rows(), a.cols());
  for (int k = 0; k < a.size(); ++k) r[k] = -a[k];
  return r;
}

Mat operator*(const Mat& a, const Mat& b) {
  if (a.cols() != b.rows()) {
    throw SymbolicError(
        fmt::format("matrix product: {} * {}, inner dimensions differ", dims(a), dims(b)));
  }
  Mat r(a.rows(), b.cols());
  for (int j = 0; j < b.cols(); ++j)
    for (int i = 0; i < a.rows(); ++i) {
      Expr s(0.0);
      for (int k = 0; k < a.cols(); ++k) s += a(i, k) * b(k, j);
      r(i, j) = s;
    }
  return r;
}

Mat operator*(const Expr& s, const Mat& a) {
  Mat r(a.rows(), a.cols());
  for (int k = 0; k < a.size(); ++k) r[k] = s * a[k];
  return r;
}
Mat operator*(const Mat& a, const Expr& s) {
  return s * a;
}
Mat operator/(const Mat& a, const Expr& s) {
  Mat r(a.rows(), a.cols());
  for (int k = 0; k < a.size(); ++k) r[k] = a[k] / s;
  return r;
}

Mat vcat(const std::vector<Mat>& parts) {
  int rows = 0, cols = parts.empty() ? 0 : parts.front().cols();
  for (const Mat& p : parts) {
    if (p.cols() != cols)
      throw SymbolicError(fmt::format("vcat: column counts differ, {} vs {}", cols, p.cols()));
    rows += p.rows();
  }
  Mat r(rows, cols);
  int at = 0;
  for (const Mat& p : parts) {
    r.set_block(at, 0, p);
    at += p.rows();
  }
  return r;
}

Mat hcat(const std::vector<Mat>& parts) {
  int cols = 0, rows = parts.empty() ? 0 : parts.front().rows();
  for (const Mat& p : parts) {
    if (p.rows() != rows)
      throw SymbolicError(fmt::format("hcat: row counts differ, {} vs {}", rows, p.rows()));
    cols += p.cols();
  }
  Mat r(rows, cols);
  int at = 0;
  for (const Mat& p : parts) {
    r.set_block(0, at, p);
    at += p.cols();
  }
  return r;
}

Expr dot(const Mat& a, const Mat& b) {
  if (!a.is_vector() || !b.is_vector() || a.size() != b.size()) {
    throw SymbolicError(
        fmt::format("dot: needs two vectors of one length, got {} and {}", dims(a), dims(b)));
  }
  Expr s(0.0);
  for (int k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

Mat cross(const Mat& a, const Mat& b) {
  is3(a, "cross");
  is3(b, "cross");
  return Mat{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Expr squared_norm(const Mat& a) {
  Expr s(0.0);
  for (int k = 0; k < a.size(); ++k) s += a[k] * a[k];
  return s;
}
Expr norm(const Mat& a) {
  return sqrt(squared_norm(a));
}
Expr sum(const Mat& a) {
  Expr s(0.0);
  for (int k = 0; k < a.size(); ++k) s += a[k];
  return s;
}

Mat quat_mul(const Mat& p, const Mat& q) {
  is4(p, "quat_mul");
  is4(q, "quat_mul");
  const Expr &pw = p[0], &px = p[1], &py = p[2], &pz = p[3];
  const Expr &qw = q[0], &qx = q[1], &qy = q[2], &qz = q[3];
  return Mat{pw * qw - px * qx - py * qy - pz * qz, pw * qx + px * qw + py * qz - pz * qy,
             pw * qy - px * qz + py * qw + pz * qx, pw * qz + px * qy - py * qx + pz * qw};
}

Mat quat_to_rotation(const Mat& q) {
  is4(q, "quat_to_rotation");
  const Expr &w = q[0], &x = q[1], &y = q[2], &z = q[3];
  Mat r(3, 3);
  r(0, 0) = 1.0 - 2.0 * (y * y + z * z);
  r(0, 1) = 2.0 * (x * y - w * z);
  r(0, 2) = 2.0 * (x * z + w * y);
  r(1, 0) = 2.0 * (x * y + w * z);
  r(1, 1) = 1.0 - 2.0 * (x * x + z * z);
  r(1, 2) = 2.0 * (y * z - w * x);
  r(2, 0) = 2.0 * (x * z - w * y);
  r(2, 1) = 2.0 * (y * z + w * x);
  r(2, 2) = 1.0 - 2.0 * (x * x + y * y);
  return r;
}

}  // namespace loong::sym
