#include "trajectory/time_allocation_weights.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace loong::trajectory {

namespace {

static_assert(std::endian::native == std::endian::little,
              "the weights file is little-endian; add byte swapping for this platform");

constexpr char kMagic[8] = {'L', 'O', 'O', 'N', 'G', 'T', 'A', '1'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 32;

std::runtime_error error(const std::string& path, const std::string& what) {
  return std::runtime_error("time-allocation weights '" + path + "': " + what);
}

template <typename T>
void put(std::vector<char>& out, T value) {
  const char* p = reinterpret_cast<const char*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

void put_floats(std::vector<char>& out, const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) put(out, static_cast<float>(v[i]));
}

template <typename T>
T get(std::string_view in, std::size_t offset) {
  T value;
  std::memcpy(&value, in.data() + offset, sizeof(T));
  return value;
}

Eigen::VectorXd get_floats(std::string_view in, std::size_t* offset, Eigen::Index n) {
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    v[i] = get<float>(in, *offset);
    *offset += sizeof(float);
  }
  return v;
}

}  // namespace

void save_time_allocation_weights(const TimeAllocationMlp& net, const std::string& path) {
  std::vector<char> bytes(kMagic, kMagic + 8);
  put(bytes, kVersion);
  put(bytes, static_cast<std::uint32_t>(net.max_segments()));
  put(bytes, static_cast<std::uint32_t>(net.hidden()));
  put(bytes, static_cast<std::uint32_t>(net.num_inputs()));
  put(bytes, static_cast<std::uint64_t>(net.num_parameters()));
  put_floats(bytes, net.normalisation_mean());
  put_floats(bytes, net.normalisation_inv_std());
  put_floats(bytes, net.parameters());
  std::ofstream out(path, std::ios::binary);
  if (!out) throw error(path, "cannot open for writing");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw error(path, "write failed");
}

TimeAllocationMlp load_time_allocation_weights(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw error(path, "cannot open (missing file?)");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw error(path, "read error");
  return parse_time_allocation_weights(bytes, path);
}

TimeAllocationMlp parse_time_allocation_weights(std::string_view bytes, const std::string& path) {
  if (bytes.size() < kHeaderBytes) {
    throw error(path, "truncated header (" + std::to_string(bytes.size()) + " of " +
                          std::to_string(kHeaderBytes) + " bytes)");
  }
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) {
    throw error(path, "bad magic (not a loong time-allocation weights file)");
  }
  const auto version = get<std::uint32_t>(bytes, 8);
  if (version != kVersion) {
    throw error(path, "format version " + std::to_string(version) + ", this build reads " +
                          std::to_string(kVersion));
  }
  const auto m = get<std::uint32_t>(bytes, 12);
  const auto hidden = get<std::uint32_t>(bytes, 16);
  const auto n_in = get<std::uint32_t>(bytes, 20);
  const auto n_par = get<std::uint64_t>(bytes, 24);
  // Sizes bounded before they reach the constructor (a corrupt header must not allocate GBs).
  if (m < 1 || m > 1000 || hidden < 1 || hidden > 8192) {
    throw error(path, "implausible sizes max_segments=" + std::to_string(m) +
                          " hidden=" + std::to_string(hidden));
  }
  if (n_in != 6 + 3 * m) {
    throw error(path, "num_inputs " + std::to_string(n_in) + " does not match max_segments " +
                          std::to_string(m) + " (need " + std::to_string(6 + 3 * m) + ")");
  }
  const std::uint64_t h = hidden;
  const std::uint64_t expected_par = h * (n_in + 1) + h * (h + 1) + m * (h + 1);
  if (n_par != expected_par) {
    throw error(path, "wrong size: " + std::to_string(n_par) + " parameters in the header, a " +
                          std::to_string(m) + "-output network with " + std::to_string(hidden) +
                          " hidden units has " + std::to_string(expected_par));
  }
  const std::uint64_t expected_bytes = kHeaderBytes + sizeof(float) * (2 * n_in + n_par);
  if (bytes.size() != expected_bytes) {
    throw error(path, std::string(bytes.size() < expected_bytes ? "truncated" : "trailing data") +
                          ": " + std::to_string(bytes.size()) + " bytes, expected " +
                          std::to_string(expected_bytes));
  }
  TimeAllocationMlp net(static_cast<int>(m), static_cast<int>(hidden));
  std::size_t offset = kHeaderBytes;
  const Eigen::VectorXd mean = get_floats(bytes, &offset, n_in);
  const Eigen::VectorXd inv_std = get_floats(bytes, &offset, n_in);
  const Eigen::VectorXd theta = get_floats(bytes, &offset, static_cast<Eigen::Index>(n_par));
  if (!mean.allFinite() || !inv_std.allFinite() || !theta.allFinite()) {
    throw error(path, "non-finite values in the weights");
  }
  if ((inv_std.array() <= 0.0).any()) throw error(path, "non-positive normalisation scale");
  net.set_normalisation(mean, inv_std);
  net.set_parameters(theta);
  return net;
}

}  // namespace loong::trajectory
