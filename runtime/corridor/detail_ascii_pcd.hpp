#pragma once
// PRIVATE STOP-GAP: replaced by loong::sim::load_pcd (runtime/sim/pcd.hpp) at merge.
// Minimal reader for ASCII PCD files with x y z as the first three fields, used only by the
// `loong corridor` command and the corridor tests until the simulator's loader is on this branch.
// Throws std::runtime_error naming the file and the problem, like load_pcd. Points with a NaN
// coordinate (PCD's marker for "no return") are skipped.
#include <Eigen/Core>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace loong::corridor::detail {

inline std::vector<Eigen::Vector3d> load_ascii_pcd(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open PCD file '" + path + "'");
  std::string line;
  long declared = -1;
  bool data = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "FIELDS") {
      std::string x, y, z;
      ls >> x >> y >> z;
      if (x != "x" || y != "y" || z != "z")
        throw std::runtime_error("PCD file '" + path + "': fields must start with x y z");
    } else if (key == "POINTS") {
      ls >> declared;
    } else if (key == "DATA") {
      std::string kind;
      ls >> kind;
      if (kind != "ascii")
        throw std::runtime_error("PCD file '" + path + "': only DATA ascii is supported");
      data = true;
      break;
    }
  }
  if (!data) throw std::runtime_error("PCD file '" + path + "': no DATA line");
  std::vector<Eigen::Vector3d> points;
  if (declared > 0) points.reserve(static_cast<std::size_t>(declared));
  long rows = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    // strtod (unlike operator>>) parses "nan"; PCD marks invalid points with NaN and they are
    // dropped here, since an obstacle point must have a position.
    const char* cur = line.c_str();
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      p(k) = std::strtod(cur, &end);
      if (end == cur)
        throw std::runtime_error("PCD file '" + path + "': bad point line '" + line + "'");
      cur = end;
    }
    ++rows;
    if (p.allFinite()) points.push_back(p);
  }
  if (declared >= 0 && rows != declared)
    throw std::runtime_error("PCD file '" + path + "': POINTS says " + std::to_string(declared) +
                             " but " + std::to_string(rows) + " were read");
  return points;
}

}  // namespace loong::corridor::detail
