// The thrust calibration file: a good file gives the table's values; every malformed line is
// reported with file, line and reason.
#include "fcu/thrust_table_file.hpp"

#include <gtest/gtest.h>

namespace loong::fcu {
namespace {

TEST(ThrustTableFile, ReadsPointsCommentsAndSeparators) {
  const std::string text =
      "# test stand, 4 rotors, 16.8 V\n"
      "0, 0.4\n"
      "\n"
      "0.5\t8.0   # half throttle\n"
      "1 30\r\n";
  std::string err;
  const auto c = parse_thrust_table(text, "calib.txt", &err);
  ASSERT_TRUE(c) << err;
  EXPECT_DOUBLE_EQ(c->thrust(0.25), 4.2);
  EXPECT_DOUBLE_EQ(c->throttle(19.0), 0.75);
  EXPECT_DOUBLE_EQ(c->max_thrust(), 30.0);
}

TEST(ThrustTableFile, ErrorsNameLineAndReason) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0 0\n0.5 1 2\n1 3\n", "calib.txt:2: expected 2 values (throttle, thrust), got 3"},
      {"0 0\n0.5 x\n1 3\n", "calib.txt:2: thrust 'x' is not a number"},
      {"0 0\n0.5abc 1\n1 3\n", "calib.txt:2: throttle '0.5abc' is not a number"},
      {"0 0\n0.5 nan\n1 3\n", "calib.txt:2: values must be finite"},
      {"0.1 0\n1 3\n", "calib.txt:1: the first point must be throttle 0"},
      {"0 0\n0.5 2\n0.4 3\n1 4\n", "calib.txt:3: throttle must increase (got 0.4 after 0.5)"},
      {"0 0\n0.5 2\n0.7 1.5\n1 4\n", "calib.txt:3: thrust must increase (got 1.5 after 2)"},
      {"0 0\n1.5 2\n", "calib.txt:2: throttle must be in [0, 1], got 1.5"},
      {"0 -1\n1 2\n", "calib.txt:1: thrust must be >= 0, got -1"},
      {"0 0\n0.9 2\n", "calib.txt:2: the last point must be throttle 1"},
      {"# nothing\n", "calib.txt:1: need at least 2 points"},
  };
  for (const auto& [text, expected] : cases) {
    std::string err;
    EXPECT_FALSE(parse_thrust_table(text, "calib.txt", &err)) << text;
    EXPECT_EQ(err, expected);
  }
  std::string err;
  EXPECT_FALSE(load_thrust_table("/nonexistent/calib.txt", &err));
  EXPECT_EQ(err, "/nonexistent/calib.txt: cannot open");
}

}  // namespace
}  // namespace loong::fcu
