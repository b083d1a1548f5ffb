#pragma once
// One instance of the discretised MPCC NLP: initial state, stage parameters and corridor rows.
// Both solvers of the comparison (the generated SQP and the Ipopt reference) get exactly this.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "airframe/airframe.hpp"
#include "ocp/ocp_problem.hpp"

namespace loong::validation {

struct MpccCase {
  std::string name, description;
  Eigen::VectorXd x0;
  Eigen::MatrixXd params;  // np x (N + 1): [theta_hat, path point (3), unit tangent (3)]
  // Corridor of stage soft_rows.first_stage + i: rows x cols matrix D and d (D p <= d); a stage
  // with 0 rows has no corridor.
  std::vector<Eigen::MatrixXd> D;
  std::vector<Eigen::VectorXd> d;
};

// The validation set of the issue: hover start, straight and curved references, an active
// corridor and one the dynamics cannot meet (forces slack; its start drifts sideways so that
// the optimum is unique, see mpcc_case.cpp). Parameters follow the path at the
// case's nominal speed; corridors are skipped when the airframe has no corridor rows.
// extra_slack_drifts: further copies of corridor_slack with these sideways drifts (m/s) instead
// of 1 m/s, named corridor_slack_drift_<v> (tests: the closer to 0, the closer the case is to
// the mirror-symmetric one with a saddle between its two optima).
std::vector<MpccCase> mpcc_cases(const airframe::Airframe& airframe, const ocp::OcpProblem& problem,
                                 const std::vector<double>& extra_slack_drifts = {});

}  // namespace loong::validation
