// A strict little XML reader for tests (shared by the pictures and the report tests): enough of
// XML 1.0 to reject what a browser would not draw, sharing nothing with the SVG writers.
#pragma once

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace holdfast::test::xml {

// --- A strict XML reader: enough of XML 1.0 to reject what a browser would not draw ----------

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<XmlElement> children;
  std::string text;  // character data directly inside, entities decoded
};

class XmlParser {
 public:
  explicit XmlParser(const std::string& text) : s_(text) {}

  XmlElement document() {
    if (s_.compare(0, 5, "<?xml") == 0) {
      const auto end = s_.find("?>");
      if (end == std::string::npos) fail("unterminated XML declaration");
      i_ = end + 2;
    }
    skip_misc();
    XmlElement root = element();
    skip_misc();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("XML: " + what + " at offset " + std::to_string(i_));
  }
  bool at(const char* token) const { return s_.compare(i_, std::char_traits<char>::length(token), token) == 0; }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skip_misc() {  // white space and comments around the root
    for (;;) {
      skip_space();
      if (!at("<!--")) return;
      comment();
    }
  }
  void comment() {
    const auto end = s_.find("-->", i_ + 4);
    if (end == std::string::npos) fail("unterminated comment");
    if (s_.find("--", i_ + 4) < end) fail("'--' inside a comment");
    i_ = end + 3;
  }
  std::string name() {
    const std::size_t start = i_;
    auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.'; };
    if (i_ >= s_.size() || !(std::isalpha(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) fail("a name expected");
    while (i_ < s_.size() && name_char(s_[i_])) ++i_;
    return s_.substr(start, i_ - start);
  }
  std::string decoded(const std::string& raw) const {
    std::string out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '<') fail("'<' in character data");
      if (raw[k] != '&') {
        out += raw[k];
        continue;
      }
      const auto end = raw.find(';', k);
      if (end == std::string::npos) fail("'&' without ';'");
      const std::string entity = raw.substr(k + 1, end - k - 1);
      static const std::map<std::string, std::string> named{
          {"amp", "&"}, {"lt", "<"}, {"gt", ">"}, {"quot", "\""}, {"apos", "'"}};
      if (named.count(entity)) {
        out += named.at(entity);
      } else if (entity.size() > 1 && entity[0] == '#' &&
                 std::all_of(entity.begin() + 1, entity.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
        out += static_cast<char>(std::stoi(entity.substr(1)));  // ASCII is all these pictures use
      } else {
        fail("unknown entity &" + entity + ";");
      }
      k = end;
    }
    return out;
  }
  XmlElement element() {
    if (!at("<")) fail("'<' expected");
    ++i_;
    XmlElement e;
    e.name = name();
    for (;;) {
      const std::size_t before = i_;
      skip_space();
      if (at("/>")) {
        i_ += 2;
        return e;
      }
      if (at(">")) {
        ++i_;
        break;
      }
      if (i_ == before) fail("space expected between attributes");
      const std::string key = name();
      skip_space();
      if (!at("=")) fail("'=' expected after attribute " + key);
      ++i_;
      skip_space();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) fail("quoted value expected for " + key);
      const char quote = s_[i_++];
      const auto end = s_.find(quote, i_);
      if (end == std::string::npos) fail("unterminated attribute value");
      if (e.attributes.count(key)) fail("attribute " + key + " repeated");
      e.attributes[key] = decoded(s_.substr(i_, end - i_));
      i_ = end + 1;
    }
    for (;;) {
      const auto next = s_.find('<', i_);
      if (next == std::string::npos) fail("element " + e.name + " not closed");
      e.text += decoded(s_.substr(i_, next - i_));
      i_ = next;
      if (at("<!--")) {
        comment();
      } else if (at("</")) {
        i_ += 2;
        if (name() != e.name) fail("closing tag does not match <" + e.name + ">");
        skip_space();
        if (!at(">")) fail("'>' expected");
        ++i_;
        return e;
      } else if (at("<!") || at("<?")) {
        fail("unexpected markup");
      } else {
        e.children.push_back(element());
      }
    }
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

inline XmlElement parse_xml(const std::string& text) { return XmlParser(text).document(); }

inline void collect(const XmlElement& e, const std::function<bool(const XmlElement&)>& keep, std::vector<const XmlElement*>& out) {
  if (keep(e)) out.push_back(&e);
  for (const auto& child : e.children) collect(child, keep, out);
}
inline std::vector<const XmlElement*> find_all(const XmlElement& root, const std::function<bool(const XmlElement&)>& keep) {
  std::vector<const XmlElement*> found;
  collect(root, keep, found);
  return found;
}
inline const XmlElement* find_id(const XmlElement& root, const std::string& id) {
  const auto found = find_all(root, [&](const XmlElement& e) {
    const auto it = e.attributes.find("id");
    return it != e.attributes.end() && it->second == id;
  });
  return found.empty() ? nullptr : found.front();
}
inline std::string all_text(const XmlElement& e) {
  std::string text = e.text;
  for (const auto& child : e.children) text += " " + all_text(child);
  return text;
}
inline bool has_class(const XmlElement& e, const std::string& name) {
  const auto it = e.attributes.find("class");
  return it != e.attributes.end() && it->second == name;
}

}  // namespace holdfast::test::xml
