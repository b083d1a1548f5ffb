#pragma once
// Strict reading of a YAML tree: every error names the file, the line, the key path and the
// reason (RuntimeConfigError). A mapping may hold each allowed key at most once; quoted scalars
// are strings, never numbers or booleans, so `window: "90"` is a type error rather than a guess.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace loong::config {

class YamlReader {
 public:
  explicit YamlReader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& why) const;

  // The entries of mapping `m` (key path `path`, "" for the top level) by key, after checking
  // that every key is allowed and appears once.
  std::map<std::string, YAML::Node> entries(const YAML::Node& m, const std::string& path,
                                            std::initializer_list<const char*> allowed) const;

  // A finite number in [lo, hi] (lo excluded when lo_open).
  double number(const YAML::Node& n, const std::string& path, double lo, double hi,
                bool lo_open) const;
  bool boolean(const YAML::Node& n, const std::string& path) const;
  // The index of the scalar's text in `names`.
  int choice(const YAML::Node& n, const std::string& path,
             const std::vector<const char*>& names) const;

 private:
  std::string origin_;
  bool is_quoted(const YAML::Node& n) const { return n.Tag() == "!"; }
};

}  // namespace loong::config
