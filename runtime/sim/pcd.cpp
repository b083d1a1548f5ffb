#include "sim/pcd.hpp"

#include "plot/atomic_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace loong::sim {
namespace {

struct Field {
  std::string name;
  std::size_t size = 0;
  char type = 0;
  std::size_t count = 1;
};

struct Header {
  std::vector<Field> fields;
  std::size_t width = 0, height = 0, points = 0;
  bool has_width = false, has_height = false, has_points = false;
  std::string data;
  std::size_t data_offset = 0;  // byte offset of the first data byte
  std::size_t data_line = 0;    // 1-based line number of the first data line
};

[[noreturn]] void fail(const std::string& path, const std::string& where, const std::string& why) {
  throw std::runtime_error(path + ":" + where + ": " + why);
}

std::string line_tag(std::size_t line) {
  return "line " + std::to_string(line);
}

std::vector<std::string_view> split_ws(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::size_t parse_count(const std::string& path, std::size_t line, std::string_view key,
                        std::string_view tok) {
  std::size_t v = 0;
  auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (ec == std::errc::result_out_of_range)
    fail(path, line_tag(line),
         "value '" + std::string(tok) + "' for " + std::string(key) + " is too large");
  if (ec != std::errc() || p != tok.data() + tok.size())
    fail(path, line_tag(line),
         "bad value '" + std::string(tok) + "' for " + std::string(key) +
             " (expected a non-negative integer)");
  return v;
}

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  std::string buf;
  std::array<char, 1 << 16> chunk;
  std::size_t n;
  while ((n = std::fread(chunk.data(), 1, chunk.size(), f)) > 0) buf.append(chunk.data(), n);
  const bool err = std::ferror(f) != 0;
  std::fclose(f);
  if (err) throw std::runtime_error(path + ": read error");
  return buf;
}

// a * b and a + b, or nullopt when the result does not fit in size_t.
std::optional<std::size_t> checked_mul(std::size_t a, std::size_t b) {
  std::size_t r = 0;
  if (__builtin_mul_overflow(a, b, &r)) return std::nullopt;
  return r;
}
std::optional<std::size_t> checked_add(std::size_t a, std::size_t b) {
  std::size_t r = 0;
  if (__builtin_add_overflow(a, b, &r)) return std::nullopt;
  return r;
}

// Parses header lines up to and including DATA; validates their consistency.
Header parse_header(const std::string& path, std::string_view buf) {
  Header h;
  std::vector<std::string_view> sizes, types, counts;
  std::size_t pos = 0, line = 0;
  std::vector<std::string> seen;  // keywords already given (each may appear once)
  while (true) {
    if (pos >= buf.size())
      fail(path, line_tag(line), "header ended without a DATA line (truncated or not a PCD file)");
    ++line;
    std::size_t eol = buf.find('\n', pos);
    const std::size_t end = eol == std::string::npos ? buf.size() : eol;
    std::string_view text(buf.data() + pos, end - pos);
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    pos = eol == std::string::npos ? buf.size() : eol + 1;
    if (text.empty() || text.front() == '#') continue;
    auto tok = split_ws(text);
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    std::vector<std::string_view> args(tok.begin() + 1, tok.end());
    static constexpr std::array<std::string_view, 10> kKeywords = {
        "VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
        "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    if (std::find(kKeywords.begin(), kKeywords.end(), key) == kKeywords.end())
      fail(path, line_tag(line), "unknown header keyword '" + std::string(key) + "'");
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      fail(path, line_tag(line), "header keyword " + std::string(key) + " given twice");
    seen.emplace_back(key);
    if (key == "VERSION") {
      if (args.size() != 1 || (args[0] != "0.7" && args[0] != ".7"))
        fail(path, line_tag(line), "unsupported VERSION (only PCD v0.7 is supported)");
    } else if (key == "FIELDS") {
      if (args.empty()) fail(path, line_tag(line), "FIELDS lists no field");
      for (auto a : args) h.fields.push_back({std::string(a), 0, 0, 1});
    } else if (key == "SIZE") {
      sizes = args;
    } else if (key == "TYPE") {
      types = args;
    } else if (key == "COUNT") {
      counts = args;
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (args.size() != 1) fail(path, line_tag(line), std::string(key) + " needs one value");
      const std::size_t v = parse_count(path, line, key, args[0]);
      if (key == "WIDTH") h.width = v, h.has_width = true;
      if (key == "HEIGHT") h.height = v, h.has_height = true;
      if (key == "POINTS") h.points = v, h.has_points = true;
    } else if (key == "VIEWPOINT") {
      if (args.size() != 7) fail(path, line_tag(line), "VIEWPOINT needs 7 values");
      for (auto a : args) {
        double v = 0;
        auto [p, ec] = std::from_chars(a.data(), a.data() + a.size(), v);
        if (ec != std::errc() || p != a.data() + a.size() || !std::isfinite(v))
          fail(path, line_tag(line),
               "bad VIEWPOINT value '" + std::string(a) + "' (expected a finite number)");
      }
    } else {  // DATA
      if (args.size() != 1) fail(path, line_tag(line), "DATA needs one value");
      h.data = std::string(args[0]);
      if (h.data == "binary_compressed")
        fail(path, line_tag(line),
             "DATA binary_compressed is unsupported (convert the file to ascii or binary)");
      if (h.data != "ascii" && h.data != "binary")
        fail(path, line_tag(line), "unknown DATA '" + h.data + "' (expected ascii or binary)");
      h.data_offset = pos;
      h.data_line = line + 1;
      break;
    }
  }
  const std::string at = line_tag(line);
  const auto given = [&seen](std::string_view k) {
    return std::find(seen.begin(), seen.end(), k) != seen.end();
  };
  if (!given("FIELDS")) fail(path, at, "header has no FIELDS line");
  if (!given("SIZE") || !given("TYPE")) fail(path, at, "header needs SIZE and TYPE lines");
  const bool have_count = given("COUNT");
  const std::size_t nf = h.fields.size();
  if (sizes.size() != nf || types.size() != nf || (have_count && counts.size() != nf))
    fail(path, at,
         "FIELDS has " + std::to_string(nf) + " entries but SIZE/TYPE/COUNT have " +
             std::to_string(sizes.size()) + "/" + std::to_string(types.size()) + "/" +
             std::to_string(have_count ? counts.size() : nf));
  for (std::size_t i = 0; i < nf; ++i) {
    Field& f = h.fields[i];
    f.size = parse_count(path, line, "SIZE", sizes[i]);
    if (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8)
      fail(path, at,
           "field '" + f.name + "' has SIZE " + std::string(sizes[i]) + " (expected 1, 2, 4 or 8)");
    if (types[i].size() != 1 || std::string_view("IUF").find(types[i][0]) == std::string::npos)
      fail(path, at,
           "field '" + f.name + "' has TYPE " + std::string(types[i]) + " (expected I, U or F)");
    f.type = types[i][0];
    if (f.type == 'F' && f.size != 4 && f.size != 8)
      fail(path, at,
           "field '" + f.name + "' has TYPE F with SIZE " + std::to_string(f.size) +
               " (a float is 4 or 8 bytes)");
    if (have_count) {
      f.count = parse_count(path, line, "COUNT", counts[i]);
      if (f.count < 1) fail(path, at, "field '" + f.name + "' has COUNT 0");
    }
  }
  if (!h.has_width || !h.has_height) fail(path, at, "header needs WIDTH and HEIGHT");
  const std::optional<std::size_t> wh = checked_mul(h.width, h.height);
  if (!wh)
    fail(path, at,
         "WIDTH*HEIGHT = " + std::to_string(h.width) + "*" + std::to_string(h.height) +
             " overflows");
  if (!h.has_points) h.points = *wh;
  if (h.points != *wh)
    fail(path, at,
         "POINTS " + std::to_string(h.points) + " does not equal WIDTH*HEIGHT = " +
             std::to_string(h.width) + "*" + std::to_string(h.height));
  return h;
}

// Position of x, y, z: index in the flattened value list (ASCII) and byte offset (binary).
struct XyzLayout {
  std::array<std::size_t, 3> value_index{};
  std::array<std::size_t, 3> byte_offset{};
  std::array<std::size_t, 3> size{};
  std::size_t values_per_point = 0;
  std::size_t bytes_per_point = 0;
};

XyzLayout locate_xyz(const std::string& path, const Header& h) {
  XyzLayout L;
  std::array<bool, 3> found{};
  const char* names[3] = {"x", "y", "z"};
  for (const Field& f : h.fields) {
    for (int k = 0; k < 3; ++k) {
      if (f.name != names[k]) continue;
      if (found[k]) fail(path, "header", "field '" + f.name + "' appears twice");
      if (f.type != 'F' || (f.size != 4 && f.size != 8) || f.count != 1)
        fail(path, "header",
             "wrong field layout: '" + f.name +
                 "' must be TYPE F, SIZE 4 or 8, COUNT 1 (got TYPE " + std::string(1, f.type) +
                 " SIZE " + std::to_string(f.size) + " COUNT " + std::to_string(f.count) + ")");
      found[k] = true;
      L.value_index[k] = L.values_per_point;
      L.byte_offset[k] = L.bytes_per_point;
      L.size[k] = f.size;
    }
    const auto values = checked_add(L.values_per_point, f.count);
    const auto field_bytes = checked_mul(f.count, f.size);
    const auto bytes = field_bytes ? checked_add(L.bytes_per_point, *field_bytes) : std::nullopt;
    if (!values || !bytes)
      fail(path, "header",
           "field '" + f.name + "': COUNT " + std::to_string(f.count) +
               " makes the point size overflow");
    L.values_per_point = *values;
    L.bytes_per_point = *bytes;
  }
  for (int k = 0; k < 3; ++k)
    if (!found[k])
      fail(path, "header", std::string("wrong field layout: no field '") + names[k] + "'");
  return L;
}

// The field a flattened value index belongs to.
const Field& field_of_value(const Header& h, std::size_t value) {
  for (const Field& f : h.fields) {
    if (value < f.count) return f;
    value -= f.count;
  }
  return h.fields.back();
}

void load_ascii(const std::string& path, std::string_view buf, const Header& h, const XyzLayout& L,
                std::vector<Eigen::Vector3d>& out, PcdLoadReport& rep) {
  const char* p = buf.data() + h.data_offset;
  const char* const end = buf.data() + buf.size();
  std::size_t line = h.data_line, done = 0;
  // A point takes at least one character and one separator per value (the last value may end
  // the file): reserve no more than the data bytes can hold, whatever POINTS claims. A POINTS
  // larger than that ends below as "truncated", with the line.
  const std::size_t data_bytes = buf.size() - h.data_offset;
  const std::size_t fit = (data_bytes + 1) / 2 / L.values_per_point;
  out.reserve(std::min(h.points, fit));
  for (; p < end; ++line) {
    const char* eol =
        static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const char* le = eol ? eol : end;
    const char* q = p;
    std::size_t nvals = 0;
    double xyz[3] = {0, 0, 0};
    while (true) {
      while (q < le && (*q == ' ' || *q == '\t' || *q == '\r')) ++q;
      if (q >= le) break;
      const char* tok_end = q;
      while (tok_end < le && *tok_end != ' ' && *tok_end != '\t' && *tok_end != '\r') ++tok_end;
      if (done == h.points)
        fail(path, line_tag(line),
             "more data lines than the " + std::to_string(h.points) + " POINTS in the header");
      if (nvals < L.values_per_point) {
        // Every value must be a number (skipped fields too: a stray token is corruption).
        double v = 0;
        auto [r, ec] = std::from_chars(q, tok_end, v);
        if (ec == std::errc::result_out_of_range)
          fail(path, line_tag(line),
               "number '" + std::string(q, tok_end) + "' in field '" +
                   field_of_value(h, nvals).name + "' is out of range");
        if (ec != std::errc() || r != tok_end)
          fail(path, line_tag(line),
               "bad number '" + std::string(q, tok_end) + "' in field '" +
                   field_of_value(h, nvals).name + "'");
        for (int k = 0; k < 3; ++k)
          if (L.value_index[k] == nvals) xyz[k] = v;
      }
      ++nvals;
      q = tok_end;
    }
    p = eol ? eol + 1 : end;
    if (nvals == 0) continue;  // blank line
    if (nvals != L.values_per_point)
      fail(path, line_tag(line),
           "expected " + std::to_string(L.values_per_point) + " values, found " +
               std::to_string(nvals));
    ++done;
    if (std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]))
      out.emplace_back(xyz[0], xyz[1], xyz[2]);
    else
      ++rep.dropped_non_finite;
  }
  if (done != h.points)
    fail(path, line_tag(line - 1),
         "truncated: header declares POINTS " + std::to_string(h.points) + " but only " +
             std::to_string(done) + " data lines follow");
}

void load_binary(const std::string& path, std::string_view buf, const Header& h, const XyzLayout& L,
                 std::vector<Eigen::Vector3d>& out, PcdLoadReport& rep) {
  const std::size_t have = buf.size() - h.data_offset;
  const auto need = checked_mul(h.points, L.bytes_per_point);
  if (!need || have < *need) {
    const std::size_t full = have / L.bytes_per_point;
    fail(path, "byte " + std::to_string(h.data_offset + full * L.bytes_per_point),
         "truncated binary data: point " + std::to_string(full) + " of " +
             std::to_string(h.points) + " is incomplete (need " +
             (need ? std::to_string(*need) : std::string("more than 2^64")) +
             " data bytes from offset " + std::to_string(h.data_offset) + ", file has " +
             std::to_string(have) + ")");
  }
  if (have > *need)
    fail(path, "byte " + std::to_string(h.data_offset + *need),
         "trailing data: " + std::to_string(have - *need) + " bytes after the " +
             std::to_string(h.points) + " POINTS of " + std::to_string(L.bytes_per_point) +
             " bytes each");
  out.reserve(h.points);  // bounded by the file size (checked above)
  const char* base = buf.data() + h.data_offset;
  for (std::size_t i = 0; i < h.points; ++i) {
    const char* rec = base + i * L.bytes_per_point;
    double xyz[3];
    for (int k = 0; k < 3; ++k) {
      if (L.size[k] == 4) {
        float f;
        std::memcpy(&f, rec + L.byte_offset[k], 4);
        xyz[k] = f;
      } else {
        std::memcpy(&xyz[k], rec + L.byte_offset[k], 8);
      }
    }
    if (std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]))
      out.emplace_back(xyz[0], xyz[1], xyz[2]);
    else
      ++rep.dropped_non_finite;
  }
}

}  // namespace

std::vector<Eigen::Vector3d> parse_pcd(std::string_view bytes, const std::string& origin,
                                       PcdLoadReport& report) {
  const Header h = parse_header(origin, bytes);
  const XyzLayout L = locate_xyz(origin, h);
  report = PcdLoadReport{};
  report.declared_points = h.points;
  std::vector<Eigen::Vector3d> out;
  if (h.data == "ascii") {
    report.encoding = PcdEncoding::ascii;
    load_ascii(origin, bytes, h, L, out, report);
  } else {
    report.encoding = PcdEncoding::binary;
    load_binary(origin, bytes, h, L, out, report);
  }
  return out;
}

std::vector<Eigen::Vector3d> load_pcd(const std::string& path, PcdLoadReport& report) {
  const std::string buf = read_file(path);
  return parse_pcd(buf, path, report);
}

std::vector<Eigen::Vector3d> load_pcd(const std::string& path) {
  PcdLoadReport report;
  return load_pcd(path, report);
}

void save_pcd(const std::string& path, const std::vector<Eigen::Vector3d>& points,
              PcdEncoding encoding) {
  std::string out;
  out.reserve(128 + points.size() * (encoding == PcdEncoding::ascii ? 64 : 24));
  const std::string n = std::to_string(points.size());
  out += "# .PCD v0.7 - Point Cloud Data file format (written by loong)\nVERSION 0.7\n";
  out += "FIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\n";
  out += "WIDTH " + n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\n";
  if (encoding == PcdEncoding::ascii) {
    out += "DATA ascii\n";
    char tmp[32];
    for (const auto& p : points) {
      for (int k = 0; k < 3; ++k) {
        auto [e, ec] = std::to_chars(tmp, tmp + sizeof tmp, p[k]);
        (void)ec;  // 32 chars always hold a shortest-form double
        out.append(tmp, e);
        out += k < 2 ? ' ' : '\n';
      }
    }
  } else {
    out += "DATA binary\n";
    for (const auto& p : points) {
      const double xyz[3] = {p.x(), p.y(), p.z()};
      out.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
    }
  }
  // Temporary + rename so that a reader never sees a half-written map.
  plot::write_file_atomically(path, out);
}

}  // namespace loong::sim
