// The data-set cache of `loong train-timealloc`: exact round trip, and every malformed line
// rejected with its line number and reason (memory bounded by the text).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "trajectory/time_allocation_dataset_io.hpp"

namespace loong::trajectory {
namespace {

TimeAllocationSample sample(int k, double scale) {
  TimeAllocationSample s;
  s.problem.waypoints.resize(3, k + 1);
  for (Eigen::Index i = 0; i < s.problem.waypoints.size(); ++i)
    s.problem.waypoints.data()[i] = scale * (0.1 + i) / 3.0;
  s.problem.v0 = {1.0 / 3.0, -2.5, 0.0};
  s.problem.a0 = {0.0, 1e-7, -4.25};
  s.durations.resize(k);
  for (int i = 0; i < k; ++i) s.durations[i] = 0.3 + i / 7.0;
  return s;
}

std::string file_of(const std::vector<TimeAllocationSample>& v) {
  std::ostringstream out;
  out << kDatasetHeader << "\n";
  for (const auto& s : v) write_dataset_sample(out, s);
  return out.str();
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    (void)parse_time_allocation_dataset(text, "d.txt", 100);
    ADD_FAILURE() << "accepted: " << text.substr(0, 80);
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("data set 'd.txt'"), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << msg;
  }
}

TEST(DatasetIo, RoundTripIsExactAndLimitHolds) {
  const std::vector<TimeAllocationSample> v = {sample(1, 1.0), sample(4, -3e5), sample(2, 1e-9)};
  const auto back = parse_time_allocation_dataset(file_of(v), "d.txt", 100);
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t n = 0; n < v.size(); ++n) {
    EXPECT_EQ(back[n].problem.waypoints, v[n].problem.waypoints);
    EXPECT_EQ(back[n].problem.v0, v[n].problem.v0);
    EXPECT_EQ(back[n].problem.a0, v[n].problem.a0);
    EXPECT_EQ(back[n].durations, v[n].durations);
  }
  EXPECT_EQ(parse_time_allocation_dataset(file_of(v), "d.txt", 2).size(), 2u);
  EXPECT_EQ(parse_time_allocation_dataset(file_of(v) + "\n\n", "d.txt", 100).size(), 3u);
}

TEST(DatasetIo, RejectsWithLineAndReason) {
  const std::string h = std::string(kDatasetHeader) + "\n";
  const std::string one = "1 0 0 0 1 0 0 0 0 0 0 0 0 0.5\n";  // k, 6 coordinates, v0, a0, T
  ASSERT_EQ(parse_time_allocation_dataset(h + one, "d.txt", 10).size(), 1u);
  expect_error("loong-other\n" + one, "not a loong time-allocation data set");
  expect_error(h + one + "0 1 2\n", "line 3: bad segment count '0' (expected 1..1000)");
  expect_error(h + "1000000000 1 2\n", "line 2: bad segment count '1000000000'");
  expect_error(h + "1 0 0 0 1 0 0 0 0 0 0 0 0\n", "line 2: truncated sample: 12 of 13 values");
  expect_error(h + "1 0 0 0 1 0 0 0 0 0 0 0 0 0.5 7\n", "more than the 13 values");
  expect_error(h + "1 0 0 0 1 nan 0 0 0 0 0 0 0 0.5\n", "bad waypoint coordinate 'nan'");
  expect_error(h + "1 0 0 0 1 0 0 1e400 0 0 0 0 0 0.5\n", "bad start velocity '1e400'");
  expect_error(h + "1 0 0 0 1 0 0 0 0 0 0 0 0 -0.5\n", "duration 0 must be > 0");
  expect_error(h + "1 0 0 0 1 0 0 0 0 0 0 x 0 0.5\n", "bad start acceleration 'x'");
}

}  // namespace
}  // namespace loong::trajectory
