// PCD reader/writer: round trips, skipped fields, and every rejection path with its message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "sim/pcd.hpp"

namespace {

using loong::sim::load_pcd;
using loong::sim::PcdEncoding;
using loong::sim::PcdLoadReport;
using loong::sim::save_pcd;

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "loong_test_pcd";
  std::filesystem::create_directories(dir);
  return (dir /
          (name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".pcd"))
      .string();
}

void write(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string header(const std::string& fields, const std::string& size, const std::string& type,
                   const std::string& count, std::size_t n, const std::string& data) {
  const std::string ns = std::to_string(n);
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type +
         "\nCOUNT " + count + "\nWIDTH " + ns + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         ns + "\nDATA " + data + "\n";
}

// Expects load_pcd(path) to throw a runtime_error whose message contains every fragment.
void expect_error(const std::string& path, std::initializer_list<std::string> fragments) {
  try {
    load_pcd(path);
    FAIL() << "no exception for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    for (const auto& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  }
}

std::vector<Eigen::Vector3d> random_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  for (std::size_t i = 0; i < n; ++i) {
    // Spread the magnitudes so that the ASCII writer is tested on tiny and large exponents.
    const double scale = std::pow(10.0, std::floor(6.0 * u(rng)));
    pts.emplace_back(u(rng) * scale, u(rng), u(rng) * 1e3);
  }
  return pts;
}

class PcdRoundTrip : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(PcdRoundTrip, IsBitExact) {
  const auto pts = random_points(1000, 7);
  const std::string path = temp_path(GetParam() == PcdEncoding::ascii ? "rt_ascii" : "rt_binary");
  save_pcd(path, pts, GetParam());
  PcdLoadReport rep;
  const auto back = load_pcd(path, rep);
  ASSERT_EQ(back.size(), pts.size());
  EXPECT_EQ(rep.declared_points, pts.size());
  EXPECT_EQ(rep.dropped_non_finite, 0u);
  EXPECT_EQ(rep.encoding, GetParam());
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(back[i], pts[i]) << "point " << i;
  // No temporary file of this target left behind.
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    EXPECT_NE(entry.path().string().rfind(path + ".tmp", 0), 0u) << entry.path();
}

INSTANTIATE_TEST_SUITE_P(Encodings, PcdRoundTrip,
                         ::testing::Values(PcdEncoding::ascii, PcdEncoding::binary));

TEST(Pcd, EmptyCloudRoundTrips) {
  const std::string path = temp_path("empty");
  save_pcd(path, {}, PcdEncoding::binary);
  EXPECT_TRUE(load_pcd(path).empty());
}

TEST(Pcd, BinaryFloatWithExtraFieldsIsSkippedBySizeAndCount) {
  // Layout: intensity (F4), x (F4), normal (F4 x3), y (F4), rgb (U1 x4), z (F4), t (F8).
  const std::size_t n = 50;
  std::string bytes = header("intensity x normal y rgb z t", "4 4 4 4 1 4 8", "F F F F U F F",
                             "1 1 3 1 4 1 1", n, "binary");
  std::vector<Eigen::Vector3d> expect;
  for (std::size_t i = 0; i < n; ++i) {
    const float x = 0.1f * static_cast<float>(i), y = -2.5f + static_cast<float>(i),
                z = 1e-3f * static_cast<float>(i * i);
    const float intensity = 99.f, normal[3] = {7.f, 8.f, 9.f};
    const unsigned char rgb[4] = {1, 2, 3, 4};
    const double t = 1234.5;
    bytes.append(reinterpret_cast<const char*>(&intensity), 4);
    bytes.append(reinterpret_cast<const char*>(&x), 4);
    bytes.append(reinterpret_cast<const char*>(normal), 12);
    bytes.append(reinterpret_cast<const char*>(&y), 4);
    bytes.append(reinterpret_cast<const char*>(rgb), 4);
    bytes.append(reinterpret_cast<const char*>(&z), 4);
    bytes.append(reinterpret_cast<const char*>(&t), 8);
    expect.emplace_back(x, y, z);
  }
  const std::string path = temp_path("extra_binary");
  write(path, bytes);
  const auto pts = load_pcd(path);
  ASSERT_EQ(pts.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(pts[i], expect[i]);
}

TEST(Pcd, AsciiWithExtraFieldsAndCrLf) {
  const std::string body =
      header("rgb x y normal z", "4 8 8 4 8", "U F F F F", "1 1 1 3 1", 2, "ascii");
  std::string crlf;
  for (char c : body) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  crlf += "5 1.5 -2 9 9 9 3.25\r\n7 -0.5 4e2 1 2 3 -1e-3\r\n\r\n";
  const std::string path = temp_path("extra_ascii");
  write(path, crlf);
  const auto pts = load_pcd(path);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0], Eigen::Vector3d(1.5, -2, 3.25));
  EXPECT_EQ(pts[1], Eigen::Vector3d(-0.5, 400, -1e-3));
}

TEST(Pcd, NonFinitePointsAreDroppedAndCounted) {
  const std::string path = temp_path("nan_ascii");
  write(path, header("x y z", "4 4 4", "F F F", "1 1 1", 4, "ascii") +
                  "1 2 3\nnan nan nan\n4 nan 6\n7 8 9\n");
  PcdLoadReport rep;
  const auto pts = load_pcd(path, rep);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(rep.dropped_non_finite, 2u);
  EXPECT_EQ(rep.declared_points, 4u);
  EXPECT_EQ(pts[1], Eigen::Vector3d(7, 8, 9));

  std::vector<Eigen::Vector3d> with_nan = {{1, 2, 3},
                                           {std::numeric_limits<double>::quiet_NaN(), 0, 0}};
  const std::string bpath = temp_path("nan_binary");
  save_pcd(bpath, with_nan, PcdEncoding::binary);
  const auto b = load_pcd(bpath, rep);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(rep.dropped_non_finite, 1u);
}

TEST(PcdErrors, MissingFile) {
  expect_error(temp_path("does_not_exist_xyz"), {"cannot open"});
}

TEST(PcdErrors, TruncatedAsciiNamesTheLastLine) {
  const std::string path = temp_path("trunc_ascii");
  // Header is 11 lines; 3 of 5 data lines follow (lines 12-14).
  write(path, header("x y z", "4 4 4", "F F F", "1 1 1", 5, "ascii") + "1 2 3\n4 5 6\n7 8 9\n");
  expect_error(path, {"line 14", "truncated", "POINTS 5", "only 3"});
}

TEST(PcdErrors, TruncatedBinaryNamesTheByteOffset) {
  const std::vector<Eigen::Vector3d> pts = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  const std::string path = temp_path("trunc_binary");
  save_pcd(path, pts, PcdEncoding::binary);
  const auto full = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, full - 30);  // cuts into point 1 (24 bytes per point)
  const std::size_t data_start = full - 72;
  expect_error(path,
               {"byte " + std::to_string(data_start + 24), "truncated binary", "point 1 of 3"});
}

TEST(PcdErrors, BadNumberNamesLineAndToken) {
  const std::string path = temp_path("bad_number");
  write(path, header("x y z", "4 4 4", "F F F", "1 1 1", 3, "ascii") + "1 2 3\n4 abc 6\n7 8 9\n");
  expect_error(path, {"line 13", "bad number 'abc'", "field 'y'"});
}

TEST(PcdErrors, WrongValueCountOnALine) {
  const std::string path = temp_path("value_count");
  write(path, header("x y z", "4 4 4", "F F F", "1 1 1", 2, "ascii") + "1 2 3\n4 5\n");
  expect_error(path, {"line 13", "expected 3 values, found 2"});
}

TEST(PcdErrors, ExtraDataLines) {
  const std::string path = temp_path("extra_lines");
  write(path, header("x y z", "4 4 4", "F F F", "1 1 1", 1, "ascii") + "1 2 3\n4 5 6\n");
  expect_error(path, {"line 13", "more data lines"});
}

TEST(PcdErrors, BadHeaderKeyword) {
  const std::string path = temp_path("bad_keyword");
  write(path, "VERSION 0.7\nFIELDS x y z\nSIZ 4 4 4\n");
  expect_error(path, {"line 3", "unknown header keyword 'SIZ'"});
}

TEST(PcdErrors, HeaderWithoutData) {
  const std::string path = temp_path("no_data");
  write(path, "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n");
  expect_error(path, {"without a DATA line"});
}

TEST(PcdErrors, SizeTypeCountMismatch) {
  const std::string path = temp_path("mismatch");
  write(path, header("x y z", "4 4", "F F F", "1 1 1", 1, "ascii") + "1 2 3\n");
  expect_error(path, {"line 11", "FIELDS has 3 entries"});
}

TEST(PcdErrors, WrongFieldLayout) {
  const std::string p1 = temp_path("layout_type");
  write(p1, header("x y z", "4 4 4", "F U F", "1 1 1", 1, "ascii") + "1 2 3\n");
  expect_error(p1, {"wrong field layout", "'y'", "TYPE U"});
  const std::string p2 = temp_path("layout_count");
  write(p2, header("x y z", "4 4 4", "F F F", "1 2 1", 1, "ascii") + "1 2 3 4\n");
  expect_error(p2, {"wrong field layout", "COUNT 2"});
  const std::string p3 = temp_path("layout_missing");
  write(p3, header("x y intensity", "4 4 4", "F F F", "1 1 1", 1, "ascii") + "1 2 3\n");
  expect_error(p3, {"no field 'z'"});
}

TEST(PcdErrors, PointsDisagreesWithWidthTimesHeight) {
  const std::string path = temp_path("points_mismatch");
  write(path,
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4\nHEIGHT 2\nPOINTS 7\nDATA "
        "ascii\n");
  expect_error(path, {"POINTS 7", "WIDTH*HEIGHT = 4*2"});
}

TEST(PcdErrors, BinaryCompressedIsUnsupported) {
  const std::string path = temp_path("compressed");
  write(path, header("x y z", "4 4 4", "F F F", "1 1 1", 1, "binary_compressed") + "\x01\x02");
  expect_error(path, {"line 11", "binary_compressed is unsupported"});
}

// --- Hardening (issue 16): counts, sizes and trailing bytes that once slipped through ---------

// A header claiming 10^15 points over one data line: nothing is reserved for the claim (it used
// to reserve 24 PB before reading a byte); the error is the truncation, at the last line.
TEST(PcdLimits, HugeAsciiPointCountIsTruncationNotAllocation) {
  const std::string path = temp_path("huge_ascii_points");
  write(path, header("x y z", "4 4 4", "F F F", "1 1 1", 1000000000000000ull, "ascii") + "1 2 3\n");
  expect_error(path, {"line 12", "truncated", "POINTS 1000000000000000", "only 1"});
}

// POINTS * 24 bytes wraps to 8 (mod 2^64): the size check must not pass on the wrapped value.
TEST(PcdLimits, BinaryPointsTimesPointSizeOverflowIsTruncation) {
  const std::string path = temp_path("binary_overflow");
  const std::size_t n = 768614336404564651ull;  // 24 * n = 2^64 + 8
  write(path, header("x y z", "8 8 8", "F F F", "1 1 1", n, "binary") + std::string(8, '\0'));
  expect_error(path, {"truncated binary data", "point 0 of 768614336404564651"});
}

TEST(PcdLimits, WidthTimesHeightOverflowIsAnError) {
  const std::string path = temp_path("wh_overflow");
  // 2^32 * 2^32 wraps to 0 = POINTS.
  write(path,
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4294967296\nHEIGHT "
        "4294967296\nPOINTS 0\nDATA ascii\n");
  expect_error(path, {"line 8", "WIDTH*HEIGHT = 4294967296*4294967296 overflows"});
}

TEST(PcdLimits, BinaryTrailingBytesAreAnError) {
  const std::vector<Eigen::Vector3d> pts = {{1, 2, 3}, {4, 5, 6}};
  const std::string path = temp_path("binary_trailing");
  save_pcd(path, pts, PcdEncoding::binary);
  const auto full = std::filesystem::file_size(path);
  {
    std::ofstream f(path, std::ios::binary | std::ios::app);
    f.write("\x01\x02\x03\x04\x05", 5);
  }
  expect_error(path, {"byte " + std::to_string(full), "trailing data: 5 bytes"});
}

// SIZE and COUNT are read as integers and compared in full: 4294967300 is not SIZE 4, 2^32+1
// is not COUNT 1 (an int cast once made them so).
TEST(PcdLimits, SizeAndCountAreNotTruncated) {
  const std::string p1 = temp_path("size_wrap");
  write(p1, header("x y z", "4294967300 4 4", "F F F", "1 1 1", 1, "ascii") + "1 2 3\n");
  expect_error(p1, {"line 11", "field 'x' has SIZE 4294967300"});
  const std::string p2 = temp_path("count_wrap");
  write(p2, header("x y z i", "4 4 4 4", "F F F F", "1 1 1 4294967297", 1, "ascii") + "1 2 3 4\n");
  expect_error(p2, {"line 12", "expected 4294967300 values, found 4"});
  const std::string p3 = temp_path("count_overflow");
  write(p3, header("x y z i", "4 4 4 8", "F F F F", "1 1 1 2305843009213693952", 1, "binary"));
  expect_error(p3, {"field 'i'", "COUNT 2305843009213693952 makes the point size overflow"});
}

TEST(PcdLimits, RepeatedHeaderKeywordIsAnError) {
  const std::string path = temp_path("repeated_width");
  write(path,
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nWIDTH 2\nHEIGHT 1\nPOINTS "
        "1\nDATA ascii\n1 2 3\n");
  expect_error(path, {"line 6", "header keyword WIDTH given twice"});
}

TEST(PcdLimits, EverySkippedValueMustBeANumber) {
  const std::string path = temp_path("skipped_garbage");
  write(path, header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 2, "ascii") +
                  "1 2 3 0.5\n4 5 6 abc\n");
  expect_error(path, {"line 13", "bad number 'abc' in field 'intensity'"});
}

// An overflowing coordinate is corruption, not a NaN placeholder: it is not silently dropped.
TEST(PcdLimits, OutOfRangeCoordinateIsAnError) {
  const std::string path = temp_path("coordinate_range");
  write(path, header("x y z", "8 8 8", "F F F", "1 1 1", 2, "ascii") + "1 2 3\n1e400 5 6\n");
  expect_error(path, {"line 13", "number '1e400' in field 'x' is out of range"});
}

TEST(PcdLimits, FloatFieldsAreFourOrEightBytes) {
  const std::string path = temp_path("half_float");
  write(path, header("x y z rgb", "4 4 4 2", "F F F F", "1 1 1 1", 1, "ascii") + "1 2 3 4\n");
  expect_error(path, {"line 11", "field 'rgb' has TYPE F with SIZE 2"});
}

TEST(PcdLimits, ViewpointValuesAreNumbers) {
  const std::string path = temp_path("viewpoint");
  write(path,
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 "
        "1 0 zero 0\nPOINTS 1\nDATA ascii\n1 2 3\n");
  expect_error(path, {"line 7", "bad VIEWPOINT value 'zero'"});
}

// The SUPER benchmark map (see ../shared/data/maps/README.md). The file holds 187,015 records of
// which some are "nan nan nan" (a non-dense cloud); the loader must drop exactly those.
TEST(PcdSuperMap, LoadsAllRecordsWithTheReadmeExtent) {
  const std::string path =
      std::string(LOONG_SOURCE_DIR) + "/../shared/data/maps/super_random_map_24_6635.pcd";
  // The shared data is part of the checkout CI gets: a missing map is a failure, not a skip.
  ASSERT_TRUE(std::filesystem::exists(path)) << "shared data file missing: " << path;
  // Independent count of NaN records by plain line scanning.
  std::ifstream f(path);
  std::string line;
  std::size_t nan_lines = 0;
  while (std::getline(f, line))
    if (line.find("nan") != std::string::npos) ++nan_lines;
  PcdLoadReport rep;
  const auto pts = load_pcd(path, rep);
  EXPECT_EQ(rep.declared_points, 187015u);
  EXPECT_EQ(pts.size() + rep.dropped_non_finite, 187015u);
  EXPECT_EQ(rep.dropped_non_finite, nan_lines);
  Eigen::Vector3d lo = pts.front(), hi = pts.front();
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // README: "about x -7.5..7.5, y -55..55, z 0..4".
  EXPECT_NEAR(lo.x(), -7.5, 0.15);
  EXPECT_NEAR(hi.x(), 7.5, 0.15);
  EXPECT_NEAR(lo.y(), -55.0, 0.15);
  EXPECT_NEAR(hi.y(), 55.0, 0.15);
  EXPECT_NEAR(lo.z(), 0.0, 0.15);
  EXPECT_NEAR(hi.z(), 4.0, 0.15);
}

}  // namespace
