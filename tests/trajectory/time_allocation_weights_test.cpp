// Weights file of the time-allocation MLP: save/load round trip (float32 rounding only), and a
// clear error for every kind of bad file (missing, bad magic, wrong version, inconsistent sizes,
// truncated, trailing bytes, non-finite values).
#include "trajectory/time_allocation_weights.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace loong::trajectory {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("loong_weights_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<char>& b) {
  std::ofstream out(path, std::ios::binary);
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
}

// A small trained-looking network: random parameters and normalisation.
TimeAllocationMlp random_net() {
  TimeAllocationMlp net(3, 16, 4);
  std::mt19937 rng(8);
  std::normal_distribution<double> n(0.0, 0.3);
  Eigen::VectorXd theta = net.parameters();
  for (Eigen::Index i = 0; i < theta.size(); ++i) theta[i] += n(rng);
  net.set_parameters(theta);
  Eigen::VectorXd mean(net.num_inputs()), inv(net.num_inputs());
  for (Eigen::Index i = 0; i < mean.size(); ++i) {
    mean[i] = n(rng);
    inv[i] = 0.5 + std::abs(n(rng));
  }
  net.set_normalisation(mean, inv);
  return net;
}

// Expects load to throw a runtime_error whose message contains `what` and the path.
void expect_load_error(const std::string& path, const std::string& what) {
  try {
    load_time_allocation_weights(path);
    FAIL() << "no error for " << what;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
  }
}

TEST(TimeAllocationWeights, RoundTripKeepsPredictionsToFloatPrecision) {
  TimeAllocationMlp net = random_net();
  const std::string path = temp_path("roundtrip.bin");
  save_time_allocation_weights(net, path);
  // Header 32 bytes + float32 normalisation and parameters.
  EXPECT_EQ(std::filesystem::file_size(path),
            32u + 4u * (2u * net.num_inputs() + static_cast<unsigned>(net.num_parameters())));
  TimeAllocationMlp loaded = load_time_allocation_weights(path);
  ASSERT_EQ(loaded.max_segments(), 3);
  ASSERT_EQ(loaded.hidden(), 16);
  const Eigen::VectorXd a = net.parameters(), b = loaded.parameters();
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-7 * (1.0 + a.cwiseAbs().maxCoeff()));
  EXPECT_GT((a - b).cwiseAbs().maxCoeff(), 0.0);  // really stored as float32
  Eigen::VectorXd x(net.num_inputs());
  Eigen::Matrix3Xd rel(3, 2);
  rel << 3, 5, 1, -1, 0, 0.5;
  ASSERT_EQ(net.features(Eigen::Vector3d(1, 2, 0), Eigen::Vector3d(0, 0, 1), rel, x), Status::kOk);
  Eigen::VectorXd d1(2), d2(2);
  ASSERT_EQ(net.predict(x, 2, d1), Status::kOk);
  ASSERT_EQ(loaded.predict(x, 2, d2), Status::kOk);
  EXPECT_NEAR(d1[0], d2[0], 1e-5 * d1[0]);
  EXPECT_NEAR(d1[1], d2[1], 1e-5 * d1[1]);
  std::filesystem::remove(path);
}

TEST(TimeAllocationWeights, BadFilesGiveClearErrors) {
  TimeAllocationMlp net = random_net();
  const std::string good = temp_path("good.bin");
  save_time_allocation_weights(net, good);
  const std::vector<char> bytes = read_bytes(good);

  expect_load_error(temp_path("does_not_exist.bin"), "cannot open");

  const std::string bad = temp_path("bad.bin");
  std::vector<char> b = bytes;
  b[0] = 'X';
  write_bytes(bad, b);
  expect_load_error(bad, "bad magic");

  b = bytes;
  b[8] = 7;  // version
  write_bytes(bad, b);
  expect_load_error(bad, "format version 7");

  b = bytes;
  b[20] = 99;  // num_inputs inconsistent with max_segments
  write_bytes(bad, b);
  expect_load_error(bad, "does not match max_segments");

  b = bytes;
  std::uint64_t wrong_count = static_cast<std::uint64_t>(net.num_parameters()) + 1;
  std::memcpy(b.data() + 24, &wrong_count, 8);
  write_bytes(bad, b);
  expect_load_error(bad, "wrong size");

  b = bytes;
  b.assign(bytes.begin(), bytes.end() - 4);
  write_bytes(bad, b);
  expect_load_error(bad, "truncated");

  b.assign(bytes.begin(), bytes.begin() + 10);
  write_bytes(bad, b);
  expect_load_error(bad, "truncated header");

  b = bytes;
  b.push_back(0);
  write_bytes(bad, b);
  expect_load_error(bad, "trailing data");

  b = bytes;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(b.data() + b.size() - 4, &nan, 4);
  write_bytes(bad, b);
  expect_load_error(bad, "non-finite");

  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace loong::trajectory
