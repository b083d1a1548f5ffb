// PCD (Point Cloud Data, v0.7) reading and writing of x y z points.
//
// Supported: DATA ascii and DATA binary, fields x y z of TYPE F with SIZE 4 or 8 and COUNT 1;
// any other fields (intensity, rgb, normal_x, ...) may be present and are skipped using their
// SIZE and COUNT. DATA binary_compressed is rejected as unsupported. Points with a non-finite
// coordinate (NaN / inf, as stored by PCL for non-dense clouds) are dropped and counted.
// Every error is a std::runtime_error whose message starts with the file name and names the
// line number (header and ASCII data) or the byte offset (binary data) and the reason.
//
// Strict: each header keyword at most once; SIZE/TYPE/COUNT one entry per field (TYPE F only
// with SIZE 4 or 8); WIDTH*HEIGHT and the point size checked for overflow, POINTS = WIDTH*HEIGHT;
// every ASCII value (skipped fields too) a number in range (nan/inf allowed, dropped); a line
// with too few or too many values, fewer or more data lines than POINTS, or binary data shorter
// or longer than POINTS records is an error. Nothing is reserved beyond what the file's own
// data bytes can hold, so a header claiming 10^18 points costs no memory.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace loong::sim {

enum class PcdEncoding { ascii, binary };

// What load_pcd saw besides the points it returns.
struct PcdLoadReport {
  std::size_t declared_points = 0;  // POINTS in the header
  std::size_t dropped_non_finite = 0;
  PcdEncoding encoding = PcdEncoding::ascii;
};

std::vector<Eigen::Vector3d> load_pcd(const std::string& path);
std::vector<Eigen::Vector3d> load_pcd(const std::string& path, PcdLoadReport& report);
// The same from the bytes of a file in memory; `origin` names it in error messages.
std::vector<Eigen::Vector3d> parse_pcd(std::string_view bytes, const std::string& origin,
                                       PcdLoadReport& report);

// Writes fields x y z as doubles (SIZE 8) so that a save/load round trip is exact (ASCII uses
// the shortest round-trip decimal form). Non-finite points are written as they are; load_pcd
// drops them. The file is written to a temporary next to `path` and renamed into place.
void save_pcd(const std::string& path, const std::vector<Eigen::Vector3d>& points,
              PcdEncoding encoding);

}  // namespace loong::sim
