// The per-cycle CSV of `loong sim --profile`: one header, one row per cycle with as many fields,
// and the flight values of the cycle's sample in their named columns.
#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/cycle_profile_csv.hpp"

namespace loong::scenario {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

TEST(CycleProfileCsv, RowsCarryTheFlightBesideTheCompute) {
  CampaignResult c;
  c.trials.resize(1);
  std::vector<TrialSample>& s = c.trials[0].log.samples;
  s.resize(3);  // sample 0 has no cycle: two rows
  s[1].time = 0.01;
  s[1].position = {1.5, -2.25, 1.125};
  s[1].velocity = {3.0, 4.0, 0.0};
  s[1].remaining = 12.5;
  s[1].braking = true;
  s[2].time = 0.02;  // remaining +inf: written as 999
  s[2].clearance = std::numeric_limits<double>::infinity();
  std::stringstream csv(cycle_profile_csv(c));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> head = split(line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) rows.push_back(split(line));
  ASSERT_EQ(rows.size(), 2u);
  const auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  for (const auto& r : rows) EXPECT_EQ(r.size(), head.size());
  EXPECT_DOUBLE_EQ(std::stod(rows[0][col("speed")]), 5.0);
  EXPECT_DOUBLE_EQ(std::stod(rows[0][col("x")]), 1.5);
  EXPECT_DOUBLE_EQ(std::stod(rows[0][col("y")]), -2.25);
  EXPECT_DOUBLE_EQ(std::stod(rows[0][col("z")]), 1.125);
  EXPECT_DOUBLE_EQ(std::stod(rows[0][col("remaining")]), 12.5);
  EXPECT_EQ(rows[0][col("braking")], "1");
  EXPECT_DOUBLE_EQ(std::stod(rows[1][col("remaining")]), 999.0);
  EXPECT_DOUBLE_EQ(std::stod(rows[1][col("clearance")]), 99.0);
  EXPECT_EQ(rows[1][col("braking")], "0");
}

}  // namespace
}  // namespace loong::scenario
