#pragma once
// Dense matrices of expressions (column-major). A small class of our own rather than Eigen with
// a custom scalar: dimension errors must be exceptions that name the operation, not asserts.
#include <initializer_list>
#include <string>
#include <vector>

#include "symbolic/expr.hpp"

namespace loong::sym {

class Mat {
 public:
  Mat() = default;
  Mat(int rows, int cols);                  // zeros
  Mat(std::initializer_list<Expr> column);  // a column vector
  static Mat column(const std::vector<Expr>& v);
  static Mat symbols(const std::string& name, int rows, int cols = 1);  // name_0, name_1, ...
  static Mat identity(int n);
  static Mat diag(const Mat& v);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int size() const { return rows_ * cols_; }
  bool is_vector() const { return cols_ == 1 || rows_ == 1; }

  Expr& operator()(int i, int j);
  const Expr& operator()(int i, int j) const;
  Expr& operator[](int k);  // linear, column-major
  const Expr& operator[](int k) const;
  const std::vector<Expr>& elements() const { return data_; }

  Mat transpose() const;
  Mat block(int i, int j, int rows, int cols) const;
  Mat segment(int i, int n) const { return block(i, 0, n, 1); }
  void set_block(int i, int j, const Mat& m);

 private:
  void check(int i, int j, const char* what) const;
  int rows_ = 0, cols_ = 0;
  std::vector<Expr> data_;
};

Mat operator+(const Mat& a, const Mat& b);
Mat operator-(const Mat& a, const Mat& b);
Mat operator-(const Mat& a);
Mat operator*(const Mat& a, const Mat& b);  // matrix product
Mat operator*(const Expr& s, const Mat& a);
Mat operator*(const Mat& a, const Expr& s);
Mat operator/(const Mat& a, const Expr& s);

Mat vcat(const std::vector<Mat>& parts);
Mat hcat(const std::vector<Mat>& parts);
Expr dot(const Mat& a, const Mat& b);
Mat cross(const Mat& a, const Mat& b);
Expr squared_norm(const Mat& a);
Expr norm(const Mat& a);
Expr sum(const Mat& a);

// Quaternions as 4-vectors [w, x, y, z] (Hamilton convention).
Mat quat_mul(const Mat& p, const Mat& q);
Mat quat_to_rotation(const Mat& q);  // R(q) for a unit quaternion: body -> world

}  // namespace loong::sym
