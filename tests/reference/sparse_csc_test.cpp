// CSC helpers: triplet assembly against a dense accumulation, validation messages.

#include <gtest/gtest.h>

#include <stdexcept>

#include "reference/sparse_csc.hpp"

namespace loong::reference {
namespace {

TEST(SparseCsc, TripletsSumDuplicatesAndSortRows) {
  // Entries given out of order, (2,1) twice.
  const SparseMatrixCsc m =
      SparseMatrixCsc::fromTriplets(3, 2, {2, 0, 2, 1}, {1, 0, 1, 0}, {1.5, 2.0, -0.5, 4.0});
  EXPECT_EQ(m.pattern.col_ptr, (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(m.pattern.row_idx, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(m.values, (std::vector<double>{2.0, 4.0, 1.0}));
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(3, 2);
  expected(0, 0) = 2.0;
  expected(1, 0) = 4.0;
  expected(2, 1) = 1.0;
  EXPECT_EQ(m.toDense(), expected);
  EXPECT_EQ(m.multiply(Eigen::Vector2d(1.0, -2.0)), expected * Eigen::Vector2d(1.0, -2.0));
  EXPECT_NO_THROW(m.validate("m"));
}

TEST(SparseCsc, FromDenseRoundTrips) {
  Eigen::Matrix3d d;
  d << 1, 0, 2, 0, 0, 3, 4, 5, 0;
  const SparseMatrixCsc m = SparseMatrixCsc::fromDense(d);
  EXPECT_EQ(m.pattern.nonZeros(), 5);
  EXPECT_EQ(m.toDense(), Eigen::MatrixXd(d));
}

TEST(SparseCsc, ValidationNamesTheDefect) {
  auto message = [](const SparsityCsc& p) {
    try {
      p.validate("J");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({2, 2, {0, 1}, {0}}).find("col_ptr has 2 entries"), std::string::npos);
  EXPECT_NE(message({2, 2, {0, 2, 1}, {0, 1}}).find("decreases"), std::string::npos);
  EXPECT_NE(message({2, 2, {0, 1, 2}, {0, 5}}).find("out of range"), std::string::npos);
  EXPECT_NE(message({2, 2, {0, 2, 2}, {1, 0}}).find("not strictly increasing"), std::string::npos);
  EXPECT_EQ(message({2, 2, {0, 2, 3}, {0, 1, 1}}), "no error");
  EXPECT_THROW(SparseMatrixCsc::fromTriplets(2, 2, {0, 2}, {0, 0}, {1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace loong::reference
