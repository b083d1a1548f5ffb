#pragma once
// The pictures of a merged campaign: success.svg and speed.svg (per row, ours beside the
// paper's) and top_<row>.svg, one top view per row overlaying every trial's flown path coloured
// by speed, zoomed to the missions, the corridors flown through (height slices at the vehicle's
// height, one per few metres flown: drawn_corridor_spacing), each failure's end marked with its
// trial and cause, and the obstacles as the slice of the configuration's flight band
// (frontend.flight_band: what the planner avoids; not the ground) (a row whose trials fly
// different worlds draws none: no single slice is true for all of them).
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "campaign/corridor_slice.hpp"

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
  int trial = 0;      // index in its row
  std::string world;  // its world spec
  bool success = false;
  std::string cause;  // of a failure ("obstacle", "time_limit", ...)
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), goal = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector4d> points;   // x, y, z, speed
  std::vector<CorridorSlice> corridors;  // the record's "corridors" (corridor_slice.hpp)
  double corridor_spacing = 0.0;         // m, the record's trace spacing
};

// The picture draws one corridor per this many metres flown in each trial: the records' trace
// spacing, widened so that the row draws at most about kMaxDrawnCorridors (rounded up to whole
// metres).
constexpr double kMaxDrawnCorridors = 120;
constexpr double kOwnWorldRadius = 3.0;  // m
double drawn_corridor_spacing(const std::vector<TrialTrack>& tracks);

struct RowPicture {
  std::string id, title;
  std::vector<std::string> worlds;  // distinct world specs of its trials, in job order
  std::vector<TrialTrack> tracks;   // the results present, in job order
  double z_lo = 1.0, z_hi = 3.5;    // the flight band: the obstacles drawn are its slice
};

// <out>/top_<id>.svg.
void write_row_picture(const std::filesystem::path& out, const RowPicture& picture);

}  // namespace loong::campaign
