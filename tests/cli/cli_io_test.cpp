// The CLI's point parsers: what they accept, and every rejection named with its reason.
#include <gtest/gtest.h>

#include <string>

#include "cli_io.hpp"

namespace {

using loong::cli::kMaxPointListSize;
using loong::cli::parse_point;
using loong::cli::parse_point_list;

void expect_point_error(const std::string& text, const std::string& fragment) {
  try {
    parse_point(text, "--from");
    ADD_FAILURE() << "accepted '" << text << "'";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("--from must be X,Y,Z"), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << msg;
  }
}

void expect_list_error(const std::string& text, const std::string& fragment) {
  try {
    parse_point_list(text, "--waypoints");
    ADD_FAILURE() << "accepted '" << text << "'";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << msg;
  }
}

TEST(CliPoint, Accepts) {
  EXPECT_EQ(parse_point("1,2,3", "p"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(parse_point(" -0.5 , +2e1,\t3 ", "p"), Eigen::Vector3d(-0.5, 20, 3));
  EXPECT_EQ(parse_point("0,-50,1.5", "p"), Eigen::Vector3d(0, -50, 1.5));
}

TEST(CliPoint, RejectsWithTheCoordinateAndReason) {
  expect_point_error("1,2", "1 comma missing");
  expect_point_error("1", "2 commas missing");
  expect_point_error("1,2,3,4", "Z '3,4' is not a finite number");
  expect_point_error("1,,3", "Y is empty");
  expect_point_error("abc,2,3", "X 'abc' is not a finite number");
  expect_point_error("1,nan,3", "Y 'nan' is not a finite number");
  expect_point_error("1,2,inf", "Z 'inf' is not a finite number");
  expect_point_error("1e400,2,3", "X '1e400' is out of range");
  expect_point_error("1,2e10,3", "Y = 20000000000 exceeds 1e+09 m");
  expect_point_error("0x10,2,3", "X '0x10' is not a finite number");
  expect_point_error("++1,2,3", "X '++1' is not a finite number");
  expect_point_error("1 2,2,3", "X '1 2' is not a finite number");
  expect_point_error(std::string("1,2,3\0", 6), "Z '3\\x00' is not a finite number");
  // A long argument is shortened in the message.
  const std::string long_text = "1,2," + std::string(1000, '9') + "x";
  try {
    parse_point(long_text, "--from");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_LT(std::string(e.what()).size(), 300u) << e.what();
  }
}

TEST(CliPointList, AcceptsAndRejects) {
  EXPECT_TRUE(parse_point_list("", "--waypoints").empty());
  const auto pts = parse_point_list("0,0,1;1,0,1; 2,0,1", "--waypoints");
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[2], Eigen::Vector3d(2, 0, 1));
  expect_list_error("0,0,1;", "--waypoints: point 1 is empty");
  expect_list_error(";0,0,1", "--waypoints: point 0 is empty");
  expect_list_error("0,0,1;;1,1,1", "point 1 is empty");
  expect_list_error("0,0,1;1,x,1", "--waypoints point 1 must be X,Y,Z");
  std::string many;
  for (std::size_t i = 0; i <= kMaxPointListSize; ++i) {
    if (i > 0) many += ';';  // (appending "" + string made GCC 12 -O2 warn -Wrestrict)
    many += "1,2,3";
  }
  expect_list_error(many, "more than 10000 points");
}

}  // namespace
