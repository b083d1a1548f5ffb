// Hot-path functions must not allocate: Eigen's EIGEN_RUNTIME_NO_MALLOC guard (compiled into this
// executable's copy of the sources) aborts on any Eigen heap allocation while disallowed. The
// results are also compared with a second, allocation-allowed run so the guarded calls did work.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "trajectory/arc_length_table.hpp"
#include "trajectory/flatness_map.hpp"
#include "trajectory/heuristic_time_allocation.hpp"
#include "trajectory/minco_s3.hpp"
#include "trajectory/time_allocation_mlp.hpp"

namespace loong::trajectory {
namespace {

TEST(HotPath, NoHeapAllocation) {
#ifdef NDEBUG
  GTEST_SKIP() << "Eigen's malloc guard is an eigen_assert, disabled with NDEBUG";
#endif
  const int m = 6;
  Eigen::Matrix3Xd wp(3, m + 1);
  for (int i = 0; i <= m; ++i) wp.col(i) = Eigen::Vector3d(3.0 * i, (i % 2) * 1.5, 1.0 + 0.1 * i);
  Eigen::VectorXd d(m);
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  MincoS3 minco(16);
  ArcLengthTable table(16, 16);
  FlatnessMap map;
  TimeAllocationMlp net(8, 64);
  Eigen::VectorXd x(net.num_inputs()), mlp_d(m);
  double thetas[21];
  PathSample samples[21];
  FlatState flat_state;
  Eigen::Vector3d pos_sum = Eigen::Vector3d::Zero();
  const Eigen::Matrix3Xd rel = wp.rightCols(m).colwise() - wp.col(0);

  auto hot_path = [&]() {
    EXPECT_EQ(heuristic_durations(wp, {5.0, 10.0, 0.1}, d), Status::kOk);
    EXPECT_EQ(minco.solve(wp, d, z, z, z, z), Status::kOk);
    const PiecewiseQuintic& c = minco.trajectory();
    pos_sum.setZero();
    for (int k = 0; k < 50; ++k) pos_sum += c.position(c.total_duration() * k / 49.0);
    EXPECT_EQ(table.build(c), Status::kOk);
    for (int k = 0; k < 21; ++k) thetas[k] = table.total_length() * k / 20.0;
    EXPECT_EQ(table.sample_stages(thetas, 21, samples), Status::kOk);
    FlatOutput f;
    f.velocity = c.velocity(1.0);
    f.acceleration = c.acceleration(1.0);
    f.jerk = c.jerk(1.0);
    EXPECT_EQ(map.compute(f, &flat_state), Status::kOk);
    EXPECT_EQ(net.features(z, z, rel, x), Status::kOk);
    EXPECT_EQ(net.predict(x, m, mlp_d), Status::kOk);
  };

  hot_path();  // reference run, allocations allowed
  const Eigen::Vector3d ref_sum = pos_sum;
  const Eigen::Vector3d ref_sample = samples[10].position;
  const double ref_thrust = flat_state.thrust;
  const Eigen::VectorXd ref_mlp = mlp_d;

  Eigen::internal::set_is_malloc_allowed(false);
  hot_path();
  Eigen::internal::set_is_malloc_allowed(true);

  EXPECT_EQ(pos_sum, ref_sum);
  EXPECT_EQ(samples[10].position, ref_sample);
  EXPECT_EQ(flat_state.thrust, ref_thrust);
  EXPECT_EQ(mlp_d, ref_mlp);
  EXPECT_GT(table.total_length(), 15.0);
}

}  // namespace
}  // namespace loong::trajectory
