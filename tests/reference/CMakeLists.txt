# Reference tools: CVODE against closed-form ODE solutions, Ipopt against known optima and KKT
# solutions, UMFPACK against Eigen's dense LU.
loong_add_test(reference_cvode_test
  SOURCES cvode_analytic_test.cpp cvode_trajectory_test.cpp cvode_failure_test.cpp
          c_model_adapter_test.cpp
  LIBS loong_reference
  LABELS reference)
loong_add_test(reference_ipopt_test
  SOURCES ipopt_nlp_test.cpp ipopt_failure_test.cpp
  LIBS loong_reference
  LABELS reference)
loong_add_test(reference_umfpack_test
  SOURCES umfpack_solver_test.cpp sparse_csc_test.cpp
  LIBS loong_reference
  LABELS reference)
