#include "config/yaml_reader.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "config/runtime_config.hpp"

namespace loong::config {

void YamlReader::fail(const YAML::Node& at, const std::string& key, const std::string& why) const {
  std::string where = origin_;
  if (at && at.Mark().line >= 0) where += fmt::format(":{}", at.Mark().line + 1);
  throw RuntimeConfigError(fmt::format("{}: key '{}': {}", where, key, why));
}

std::map<std::string, YAML::Node> YamlReader::entries(
    const YAML::Node& m, const std::string& path,
    std::initializer_list<const char*> allowed) const {
  const std::string self = path.empty() ? "<top level>" : path;
  if (!m.IsMap()) fail(m, self, "expected a mapping");
  std::map<std::string, YAML::Node> out;
  for (const auto& kv : m) {
    if (!kv.first.IsScalar()) fail(kv.first, self, "keys must be plain names");
    const std::string k = kv.first.Scalar();
    const std::string full = path.empty() ? k : path + "." + k;
    bool known = false;
    for (const char* a : allowed) known = known || k == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(kv.first, full, fmt::format("unknown key (allowed here: {})", list));
    }
    // yaml-cpp keeps both entries of a repeated key and lookups return the first: the second
    // would be ignored without a word.
    if (out.count(k)) fail(kv.first, full, "duplicate key");
    out.emplace(k, kv.second);
  }
  return out;
}

double YamlReader::number(const YAML::Node& n, const std::string& path, double lo, double hi,
                          bool lo_open) const {
  if (!n.IsScalar() || is_quoted(n)) fail(n, path, "expected a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    // A decimal number beyond the double range (1e400) fails the conversion: say so.
    const std::string& t = n.Scalar();
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(t.c_str(), &end);
    if (errno == ERANGE && std::isinf(d) && !t.empty() && end == t.c_str() + t.size())
      fail(n, path, fmt::format("number '{}' is out of range", t));
    fail(n, path, fmt::format("expected a number, got '{}'", t));
  }
  if (!std::isfinite(v)) fail(n, path, fmt::format("must be finite, got '{}'", n.Scalar()));
  if (v < lo || v > hi || (lo_open && v == lo))
    fail(n, path, fmt::format("must be in {}{}, {}], got {}", lo_open ? "(" : "[", lo, hi, v));
  return v;
}

bool YamlReader::boolean(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar() || is_quoted(n) || (n.Scalar() != "true" && n.Scalar() != "false"))
    fail(n, path, fmt::format("expected true or false, got '{}'", n.IsScalar() ? n.Scalar() : ""));
  return n.Scalar() == "true";
}

int YamlReader::choice(const YAML::Node& n, const std::string& path,
                       const std::vector<const char*>& names) const {
  std::string list;
  for (const char* a : names) list += (list.empty() ? "" : ", ") + std::string(a);
  if (!n.IsScalar()) fail(n, path, fmt::format("expected one of {}", list));
  for (std::size_t i = 0; i < names.size(); ++i)
    if (n.Scalar() == names[i]) return static_cast<int>(i);
  fail(n, path, fmt::format("expected one of {}, got '{}'", list, n.Scalar()));
}

}  // namespace loong::config
