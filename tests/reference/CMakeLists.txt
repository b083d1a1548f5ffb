# Reference tools: CVODE against closed-form ODE solutions, Ipopt against known optima and KKT
# solutions, UMFPACK against Eigen's dense LU.
loong_add_test(reference_cvode_test
  SOURCES cvode_analytic_test.cpp cvode_trajectory_test.cpp cvode_failure_test.cpp
          c_model_adapter_test.cpp
  LIBS loong_reference
  LABELS reference)
