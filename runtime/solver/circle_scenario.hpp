#pragma once
// A closed-loop RTI run on the solver's own discrete model: a horizontal circle flown from hover,
// the path linearised at each stage's predicted progress (theta_hat_k = x_k[theta] of the
// shifted plan, as DESIGN.md prescribes), and a tube corridor of `rows` half-spaces around the
// path point of each corridor stage. It is the workload of `loong bench --airframe` and of the
// closed-loop tests: the same code measures speed and checks tracking.
#include <vector>

#include "solver/mpcc_solver.hpp"

namespace loong::solver {

struct CircleScenario {
  double radius = 8.0;           // m
  double height = 1.5;           // m
  double tube_half_width = 0.6;  // m, corridor half-width around the path (active when cutting)
  int corridor_rows = -1;        // rows per corridor stage (-1: all the solver has)
  int steps = 300;               // control cycles (one RTI each, dt of the solver)
};

struct CircleRunLog {
  std::vector<double> prep_ms, feedback_ms, rti_ms;  // thread CPU time per cycle
  std::vector<int> qp_iterations, status;
  std::vector<double> progress_speed;     // x[v_theta] of the flown state
  std::vector<double> contour_error;      // distance of the flown position from the true circle
  std::vector<double> lag_error;          // |theta - arc length of the closest circle point|
  std::vector<double> speed;              // |v|
  std::vector<double> collective_thrust;  // sum of the rotor thrusts [N]
  double max_bound_violation = 0.0;       // flown states and inputs vs the airframe's boxes
  double max_corridor_violation = 0.0;    // flown positions vs the corridor rows of stage 1
  double max_slack = 0.0;
  int failures = 0;  // cycles with status nan-input / qp-failed
};

// Runs the scenario. bounds_lo/hi: box of every state (NaN-free; +-inf for unbounded) and of
// every input, used only to measure violations.
CircleRunLog run_circle(MpccSolver& solver, const CircleScenario& scenario,
                        const std::vector<double>& x_lo, const std::vector<double>& x_hi,
                        const std::vector<double>& u_lo, const std::vector<double>& u_hi);

// The point of a circle centred at the origin at arc length theta, and its unit tangent.
void circle_point(double radius, double height, double theta, double* p, double* t);

// Thread CPU time in seconds (the solver's phase clock).
double thread_cpu_seconds();

}  // namespace loong::solver
