#pragma once
// The pictures of a merged campaign: success.svg and speed.svg (per row, ours beside the
// paper's) and top_<row>.svg, one top view per row overlaying every trial's flown path coloured
// by speed, zoomed to the missions, with the obstacles as the slice of the configuration's flight
// band (frontend.flight_band: what the planner avoids; not the ground) (a row
// whose trials fly different worlds draws none: no single slice is true for all of them).
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace loong::campaign {

struct ChartRow {
  std::string label;
  std::optional<double> success_rate, paper_success_rate;  // %
  std::optional<double> avg_speed, paper_avg_speed, avg_peak_speed, paper_avg_peak_speed;
};

// <out>/success.svg and <out>/speed.svg.
void write_charts(const std::filesystem::path& out, const std::string& title,
                  const std::vector<ChartRow>& rows);

struct TrialTrack {
  bool success = false;
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), goal = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector4d> points;  // x, y, z, speed
};

struct RowPicture {
  std::string id, title;
  std::vector<std::string> worlds;  // distinct world specs of its trials, in job order
  std::vector<TrialTrack> tracks;   // the results present, in job order
  double z_lo = 1.0, z_hi = 3.5;    // the flight band: the obstacles drawn are its slice
};

// <out>/top_<id>.svg.
void write_row_picture(const std::filesystem::path& out, const RowPicture& picture);

}  // namespace loong::campaign
