#pragma once
// Automatic differentiation on the expression DAG, producing new expressions (so derivatives are
// simplified, shared and emitted like any other expression).
//
// forward():  J v   by tangent propagation in topological order,
// reverse():  J^T w by adjoint accumulation in reverse topological order,
// jacobian(): vector forward mode with sparse tangents (each node carries only the partials of
//             the inputs it depends on), so structural zeros are never formed.
#include "symbolic/matrix.hpp"

namespace loong::sym {

// Directional derivative of y (any shape, read column-major) w.r.t. the symbols x along v.
Mat forward(const Mat& y, const Mat& x, const Mat& v);
// Adjoint: w^T dy/dx as a column vector of x's size.
Mat reverse(const Mat& y, const Mat& x, const Mat& w);
// dy/dx, y.size() x x.size().
Mat jacobian(const Mat& y, const Mat& x);
// Gradient of a scalar (column vector), by reverse mode.
Mat gradient(const Expr& f, const Mat& x);
// Hessian of a scalar (full symmetric matrix; emit its lower triangle). Forward over reverse.
Mat hessian(const Expr& f, const Mat& x);
// Hessian of sigma * f + lambda^T g w.r.t. x.
Mat hessian_lagrangian(const Expr& f, const Mat& g, const Mat& x, const Expr& sigma,
                       const Mat& lambda);
// Gauss-Newton Hessian J^T J of least-squares residuals r(x) (full symmetric matrix).
Mat gauss_newton(const Mat& r, const Mat& x);

}  // namespace loong::sym
