loong_add_test(trajectory_tests
  SOURCES
    banded_lu_test.cpp
    minco_s3_test.cpp
    flatness_map_test.cpp
    arc_length_table_test.cpp
    time_allocation_test.cpp
    yaw_free_limits_test.cpp
    time_allocation_mlp_test.cpp
    packed_dense_layer_test.cpp
    time_allocation_weights_test.cpp
    time_allocation_dataset_io_test.cpp
  LIBS loong_trajectory
  LABELS trajectory)

# The shipped MLP against Ipopt on a held-out set (the issue's acceptance criterion).
loong_add_test(shipped_time_allocation_mlp_tests
  SOURCES shipped_time_allocation_mlp_test.cpp
  LIBS loong_trajectory
  LABELS trajectory)

# The hot-path sources compiled again with Eigen's run-time malloc guard, so the test can assert
# that MINCO, evaluation, arc-length table, stage sampling, flatness map, heuristic allocation and
# MLP inference never touch the heap (the guard is an eigen_assert: active in Debug/CI builds).
set(_traj_src ${PROJECT_SOURCE_DIR}/runtime/trajectory)
loong_add_test(trajectory_no_allocation_tests
  SOURCES
    no_allocation_test.cpp
    ${_traj_src}/status.cpp
    ${_traj_src}/piecewise_quintic.cpp
    ${_traj_src}/banded_lu.cpp
    ${_traj_src}/minco_s3.cpp
    ${_traj_src}/flatness_map.cpp
    ${_traj_src}/arc_length_table.cpp
    ${_traj_src}/heuristic_time_allocation.cpp
    ${_traj_src}/packed_dense_layer.cpp
    ${_traj_src}/time_allocation_mlp.cpp
  LIBS Eigen3::Eigen
  LABELS trajectory)
target_include_directories(trajectory_no_allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_compile_definitions(trajectory_no_allocation_tests PRIVATE EIGEN_RUNTIME_NO_MALLOC)
