#include "trajectory/time_allocation_dataset_io.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace loong::trajectory {
namespace {

[[noreturn]] void fail(const std::string& origin, std::size_t line, const std::string& why) {
  throw std::runtime_error("data set '" + origin + "': line " + std::to_string(line) + ": " + why);
}

// The whitespace-separated tokens of one line, read one at a time.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : s_(line) {}
  bool next(std::string_view& tok) {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
    if (i_ >= s_.size()) return false;
    const std::size_t b = i_;
    while (i_ < s_.size() && s_[i_] != ' ' && s_[i_] != '\t' && s_[i_] != '\r') ++i_;
    tok = s_.substr(b, i_ - b);
    return true;
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

double number(const std::string& origin, std::size_t line, std::string_view tok, const char* what) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (ec != std::errc() || end != tok.data() + tok.size() || !std::isfinite(v))
    fail(origin, line,
         std::string("bad ") + what + " '" + std::string(tok.substr(0, 40)) +
             "' (expected a finite number)");
  return v;
}

}  // namespace

void write_dataset_sample(std::ostream& out, const TimeAllocationSample& s) {
  char buf[32];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, " %.17g", v);
    out << buf;
  };
  out << s.problem.num_segments();
  for (Eigen::Index i = 0; i < s.problem.waypoints.size(); ++i) put(s.problem.waypoints.data()[i]);
  for (int i = 0; i < 3; ++i) put(s.problem.v0[i]);
  for (int i = 0; i < 3; ++i) put(s.problem.a0[i]);
  for (Eigen::Index i = 0; i < s.durations.size(); ++i) put(s.durations[i]);
  out << "\n";
  out.flush();
}

std::vector<TimeAllocationSample> parse_time_allocation_dataset(std::string_view text,
                                                                const std::string& origin,
                                                                std::size_t limit) {
  std::size_t pos = 0, line = 0;
  auto next_line = [&](std::string_view& out) {
    if (pos >= text.size()) return false;
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    out = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line;
    return true;
  };
  std::string_view l;
  if (!next_line(l) || (l != kDatasetHeader && l != std::string(kDatasetHeader) + "\r"))
    throw std::runtime_error("data set '" + origin + "': not a loong time-allocation data set (" +
                             "the first line must be " + kDatasetHeader + ")");
  std::vector<TimeAllocationSample> out;
  while (out.size() < limit && next_line(l)) {
    Tokens t(l);
    std::string_view tok;
    if (!t.next(tok)) continue;  // blank line
    int k = 0;
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), k);
    if (ec != std::errc() || end != tok.data() + tok.size() || k < 1 || k > kMaxDatasetSegments)
      fail(origin, line,
           "bad segment count '" + std::string(tok.substr(0, 40)) + "' (expected 1.." +
               std::to_string(kMaxDatasetSegments) + ")");
    TimeAllocationSample s;
    s.problem.waypoints.resize(3, k + 1);
    s.durations.resize(k);
    const std::size_t expected = 3 * static_cast<std::size_t>(k + 1) + 6 + k;
    std::size_t got = 0;
    auto value = [&](const char* what) {
      if (!t.next(tok))
        fail(origin, line,
             "truncated sample: " + std::to_string(got) + " of " + std::to_string(expected) +
                 " values after the segment count " + std::to_string(k));
      ++got;
      return number(origin, line, tok, what);
    };
    for (Eigen::Index i = 0; i < s.problem.waypoints.size(); ++i)
      s.problem.waypoints.data()[i] = value("waypoint coordinate");
    for (int i = 0; i < 3; ++i) s.problem.v0[i] = value("start velocity");
    for (int i = 0; i < 3; ++i) s.problem.a0[i] = value("start acceleration");
    for (int i = 0; i < k; ++i) {
      s.durations[i] = value("duration");
      if (!(s.durations[i] > 0.0))
        fail(origin, line, "duration " + std::to_string(i) + " must be > 0");
    }
    if (t.next(tok))
      fail(origin, line,
           "more than the " + std::to_string(expected) + " values of a " + std::to_string(k) +
               "-segment sample");
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace loong::trajectory
