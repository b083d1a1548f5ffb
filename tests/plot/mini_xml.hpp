// A deliberately small XML reader for the plot tests: elements with attributes, text, comments,
// the XML declaration and entity references. Throws std::runtime_error on anything malformed
// (unbalanced tags, bad attribute syntax, unknown entities), which is the well-formedness check.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace loong::plot::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;                    // concatenated character data directly inside
  std::vector<std::string> ancestors;  // names from the root down to the parent
};

inline std::string xml_unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const std::size_t semi = s.find(';', i);
    if (semi == std::string::npos) throw std::runtime_error("unterminated entity");
    const std::string e = s.substr(i + 1, semi - i - 1);
    if (e == "amp")
      out += '&';
    else if (e == "lt")
      out += '<';
    else if (e == "gt")
      out += '>';
    else if (e == "quot")
      out += '"';
    else if (e == "apos")
      out += '\'';
    else
      throw std::runtime_error("unknown entity &" + e + ";");
    i = semi;
  }
  return out;
}

// All elements in document order; checks there is exactly one root element.
inline std::vector<XmlElement> parse_xml(const std::string& doc) {
  std::vector<XmlElement> out;
  std::vector<std::size_t> open;  // indices into out
  std::vector<std::string> names;
  std::size_t i = 0, roots = 0;
  auto is_name = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':';
  };
  while (i < doc.size()) {
    if (doc[i] != '<') {
      const std::size_t lt = doc.find('<', i);
      const std::string text = doc.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
      if (text.find('>') != std::string::npos) throw std::runtime_error("stray '>' in text");
      if (!open.empty())
        out[open.back()].text += xml_unescape(text);
      else if (text.find_first_not_of(" \n\r\t") != std::string::npos)
        throw std::runtime_error("text outside root");
      if (lt == std::string::npos) break;
      i = lt;
      continue;
    }
    if (doc.compare(i, 5, "<?xml") == 0) {
      if (i != 0) throw std::runtime_error("XML declaration not at start");
      i = doc.find("?>", i);
      if (i == std::string::npos) throw std::runtime_error("unterminated declaration");
      i += 2;
      continue;
    }
    if (doc.compare(i, 4, "<!--") == 0) {
      i = doc.find("-->", i);
      if (i == std::string::npos) throw std::runtime_error("unterminated comment");
      i += 3;
      continue;
    }
    if (doc.compare(i, 2, "</") == 0) {
      const std::size_t gt = doc.find('>', i);
      if (gt == std::string::npos) throw std::runtime_error("unterminated end tag");
      const std::string name = doc.substr(i + 2, gt - i - 2);
      if (names.empty() || names.back() != name)
        throw std::runtime_error("mismatched </" + name + ">");
      names.pop_back();
      open.pop_back();
      i = gt + 1;
      continue;
    }
    // Start tag.
    std::size_t j = i + 1;
    while (j < doc.size() && is_name(doc[j])) ++j;
    XmlElement e;
    e.name = doc.substr(i + 1, j - i - 1);
    if (e.name.empty()) throw std::runtime_error("empty tag name");
    e.ancestors = names;
    bool self_closing = false;
    while (true) {
      while (j < doc.size() && std::isspace(static_cast<unsigned char>(doc[j]))) ++j;
      if (j >= doc.size()) throw std::runtime_error("unterminated start tag <" + e.name);
      if (doc[j] == '>') {
        ++j;
        break;
      }
      if (doc.compare(j, 2, "/>") == 0) {
        j += 2;
        self_closing = true;
        break;
      }
      std::size_t k = j;
      while (k < doc.size() && is_name(doc[k])) ++k;
      const std::string key = doc.substr(j, k - j);
      if (key.empty() || k + 1 >= doc.size() || doc[k] != '=' || doc[k + 1] != '"')
        throw std::runtime_error("bad attribute syntax in <" + e.name);
      const std::size_t close = doc.find('"', k + 2);
      if (close == std::string::npos) throw std::runtime_error("unterminated attribute value");
      const std::string raw = doc.substr(k + 2, close - k - 2);
      if (raw.find('<') != std::string::npos) throw std::runtime_error("'<' in attribute value");
      if (!e.attributes.emplace(key, xml_unescape(raw)).second)
        throw std::runtime_error("duplicate attribute " + key);
      j = close + 1;
    }
    if (names.empty()) ++roots;
    out.push_back(std::move(e));
    if (!self_closing) {
      open.push_back(out.size() - 1);
      names.push_back(out.back().name);
    }
    i = j;
  }
  if (!names.empty()) throw std::runtime_error("unclosed <" + names.back() + ">");
  if (roots != 1) throw std::runtime_error("expected exactly one root element");
  return out;
}

inline std::vector<XmlElement> elements_named(const std::vector<XmlElement>& all,
                                              const std::string& name) {
  std::vector<XmlElement> out;
  for (const auto& e : all)
    if (e.name == name) out.push_back(e);
  return out;
}

// "x1,y1 x2,y2 ..." -> pairs.
inline std::vector<std::pair<double, double>> parse_points(const std::string& s) {
  std::vector<std::pair<double, double>> out;
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t used = 0;
    const double x = std::stod(s.substr(i), &used);
    i += used;
    if (i >= s.size() || s[i] != ',') throw std::runtime_error("bad points list");
    ++i;
    const double y = std::stod(s.substr(i), &used);
    i += used;
    out.emplace_back(x, y);
    while (i < s.size() && s[i] == ' ') ++i;
  }
  return out;
}

}  // namespace loong::plot::testing
