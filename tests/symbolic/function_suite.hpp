#pragma once
// A suite of test functions y = F(x) for the AD and emitter tests: smooth scalar and vector
// functions covering every operation, kept away from kinks at their evaluation points, some with
// closed-form Jacobians.
#include <cmath>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "models/quadrotor.hpp"
#include "symbolic/matrix.hpp"

namespace loong::test {

using sym::Expr;
using sym::Mat;

struct SuiteCase {
  std::string name;
  int n;                                 // number of inputs
  std::function<Mat(const Mat&)> build;  // y(x), a column
  std::vector<double> point;             // evaluation point
  // Closed-form Jacobian at a point, row-major (rows = outputs); empty if none is given.
  std::function<std::vector<double>(const std::vector<double>&)> closed_form;
};

// Test names and failure messages show the case name, not a byte dump.
inline void PrintTo(const SuiteCase& c, std::ostream* os) {
  *os << c.name;
}

inline Expr chain(Expr x) {
  for (int i = 0; i < 30; ++i) x = sym::sin(x) + 0.5 * x;  // deep: exercises inlining limits
  return x;
}

inline std::vector<SuiteCase> function_suite() {
  using namespace sym;
  std::vector<SuiteCase> s;
  s.push_back({"bilinear_sin",
               3,
               [](const Mat& x) { return Mat{x[0] * x[1] + sin(x[2])}; },
               {0.7, -1.3, 0.4},
               [](const std::vector<double>& p) {
                 return std::vector<double>{p[1], p[0], std::cos(p[2])};
               }});
  s.push_back({"exp_cos",
               2,
               [](const Mat& x) { return Mat{exp(x[0]) * cos(x[1])}; },
               {0.3, 1.1},
               [](const std::vector<double>& p) {
                 return std::vector<double>{std::exp(p[0]) * std::cos(p[1]),
                                            -std::exp(p[0]) * std::sin(p[1])};
               }});
  s.push_back({"log_ratio",
               2,
               [](const Mat& x) { return Mat{log(1.0 + x[0] * x[0]) / (1.0 + x[1] * x[1])}; },
               {0.8, -0.6},
               {}});
  s.push_back({"norm3",
               3,
               [](const Mat& x) { return Mat{norm(x)}; },
               {1.0, -2.0, 0.5},
               [](const std::vector<double>& p) {
                 double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
                 return std::vector<double>{p[0] / r, p[1] / r, p[2] / r};
               }});
  s.push_back({"atan2",
               2,
               [](const Mat& x) { return Mat{atan2(x[1], x[0])}; },
               {-0.4, 0.9},
               [](const std::vector<double>& p) {
                 double r2 = p[0] * p[0] + p[1] * p[1];
                 return std::vector<double>{-p[1] / r2, p[0] / r2};
               }});
  s.push_back({"tan_product",
               2,
               [](const Mat& x) { return Mat{tan(x[0]) * x[1]}; },
               {0.5, 2.0},
               [](const std::vector<double>& p) {
                 double c = std::cos(p[0]);
                 return std::vector<double>{p[1] / (c * c), std::tan(p[0])};
               }});
  s.push_back({"int_powers",
               2,
               [](const Mat& x) { return Mat{pow(x[0], 3) - pow(x[1], -2)}; },
               {1.2, 0.7},
               [](const std::vector<double>& p) {
                 return std::vector<double>{3 * p[0] * p[0], 2 / (p[1] * p[1] * p[1])};
               }});
  s.push_back({"real_power",
               2,
               [](const Mat& x) { return Mat{pow(x[0], x[1])}; },
               {1.7, 0.6},
               [](const std::vector<double>& p) {
                 double v = std::pow(p[0], p[1]);
                 return std::vector<double>{p[1] * v / p[0], std::log(p[0]) * v};
               }});
  s.push_back({"const_real_power",
               1,
               [](const Mat& x) { return Mat{pow(x[0], Expr(2.5))}; },
               {1.3},
               [](const std::vector<double>& p) {
                 return std::vector<double>{2.5 * std::pow(p[0], 1.5)};
               }});
  s.push_back(
      {"large_int_power",
       1,
       [](const Mat& x) { return Mat{pow(x[0], 7)}; },
       {1.1},
       [](const std::vector<double>& p) { return std::vector<double>{7 * std::pow(p[0], 6)}; }});
  s.push_back({"abs",
               3,
               [](const Mat& x) { return Mat{abs(x[0] - x[1]) * x[2]}; },
               {0.2, 0.9, 1.5},
               [](const std::vector<double>& p) {
                 double sg = p[0] - p[1] < 0 ? -1.0 : 1.0;
                 return std::vector<double>{sg * p[2], -sg * p[2], std::fabs(p[0] - p[1])};
               }});
  s.push_back({"min_max",
               3,
               [](const Mat& x) { return Mat{min(x[0], x[1]) + 2.0 * max(x[1], x[2])}; },
               {0.1, 0.5, -0.3},
               [](const std::vector<double>&) {
                 return std::vector<double>{1.0, 2.0, 0.0};
               }});
  s.push_back({"if_else",
               3,
               [](const Mat& x) { return Mat{if_else(gt(x[0], x[1]), x[0] * x[0], x[1] * x[2])}; },
               {1.5, 0.5, 2.0},
               [](const std::vector<double>& p) {
                 return std::vector<double>{2 * p[0], 0.0, 0.0};
               }});
  s.push_back({"if_else_other_branch",
               3,
               [](const Mat& x) { return Mat{if_else(le(x[0], x[1]), sqrt(x[1] - x[0]), x[2])}; },
               {0.5, 1.5, 2.0},
               [](const std::vector<double>& p) {
                 double r = std::sqrt(p[1] - p[0]);
                 return std::vector<double>{-0.5 / r, 0.5 / r, 0.0};
               }});
  s.push_back({"quotients",
               3,
               [](const Mat& x) { return Mat{x[0] / x[1] - x[1] / x[2]}; },
               {0.9, 1.4, -2.1},
               {}});
  s.push_back({"negated_product",
               3,
               [](const Mat& x) { return Mat{-(x[0] * x[1] * x[2])}; },
               {0.4, -1.5, 2.5},
               {}});
  s.push_back({"rosenbrock",
               2,
               [](const Mat& x) { return Mat{sq(1.0 - x[0]) + 100.0 * sq(x[1] - x[0] * x[0])}; },
               {-1.2, 1.0},
               [](const std::vector<double>& p) {
                 return std::vector<double>{-2 * (1 - p[0]) - 400 * p[0] * (p[1] - p[0] * p[0]),
                                            200 * (p[1] - p[0] * p[0])};
               }});
  s.push_back({"quaternion_product",
               8,
               [](const Mat& x) { return quat_mul(x.segment(0, 4), x.segment(4, 4)); },
               {0.9, 0.1, -0.3, 0.2, 0.5, -0.5, 0.4, 0.6},
               [](const std::vector<double>& p) {
                 // d(p ⊗ q)/d[p, q] = [Q_right(q), Q_left(p)], both linear maps.
                 double pw = p[0], px = p[1], py = p[2], pz = p[3], qw = p[4], qx = p[5], qy = p[6],
                        qz = p[7];
                 return std::vector<double>{qw, -qx, -qy, -qz, pw, -px, -py, -pz,  //
                                            qx, qw,  qz,  -qy, px, pw,  -pz, py,   //
                                            qy, -qz, qw,  qx,  py, pz,  pw,  -px,  //
                                            qz, qy,  -qx, qw,  pz, -py, px,  pw};
               }});
  s.push_back({"rotate_vector",
               7,
               [](const Mat& x) { return quat_to_rotation(x.segment(0, 4)) * x.segment(4, 3); },
               {0.8, 0.2, -0.4, 0.4, 1.0, 2.0, -3.0},
               {}});
  s.push_back({"cross",
               6,
               [](const Mat& x) { return cross(x.segment(0, 3), x.segment(3, 3)); },
               {1.0, 2.0, 3.0, -1.0, 0.5, 2.0},
               [](const std::vector<double>& p) {
                 double a0 = p[0], a1 = p[1], a2 = p[2], b0 = p[3], b1 = p[4], b2 = p[5];
                 return std::vector<double>{0,   b2,  -b1, 0,   -a2, a1,   //
                                            -b2, 0,   b0,  a2,  0,   -a0,  //
                                            b1,  -b0, 0,   -a1, a0,  0};
               }});
  s.push_back({"softplus",
               1,
               [](const Mat& x) { return Mat{log(1.0 + exp(x[0]))}; },
               {0.3},
               [](const std::vector<double>& p) {
                 return std::vector<double>{1.0 / (1.0 + std::exp(-p[0]))};
               }});
  s.push_back({"nested_transcendental",
               1,
               [](const Mat& x) { return Mat{sin(cos(exp(x[0])))}; },
               {0.2},
               [](const std::vector<double>& p) {
                 double e = std::exp(p[0]);
                 return std::vector<double>{std::cos(std::cos(e)) * -std::sin(e) * e};
               }});
  s.push_back({"deep_chain", 1, [](const Mat& x) { return Mat{chain(x[0])}; }, {0.7}, {}});
  s.push_back({"vector_mix",
               4,
               [](const Mat& x) {
                 return Mat{x[0] * exp(-x[1] * x[1]), sqrt(1.0 + x[2] * x[2]) * x[3],
                            atan2(x[0] + 2.0, x[3] + 3.0), x[1] / (2.0 + cos(x[2]))};
               },
               {0.3, -0.8, 1.1, 0.4},
               {}});
  s.push_back({"quadrotor_dynamics",
               24,
               [](const Mat& xu) {
                 return models::build_quadrotor(models::QuadrotorParams::paper_default(),
                                                xu.segment(0, 19), xu.segment(19, 5))
                     .xdot;
               },
               {0.5, -1.0, 2.0, 0.8, 0.2, -0.4, 0.4,  12.0, -3.0, 1.5, 2.0, -1.0,
                0.2, 4.0,  3.5, 4.2, 3.9, 1.0,  10.0, 5.0,  -5.0, 2.0, 1.0, 3.0},
               {}});
  return s;
}

}  // namespace loong::test
