#pragma once
// A small strict XML reader for the tests: well-formedness (one root, matching tags, quoted
// attributes, no duplicate attribute, '<' and '&' only as markup or entities) and a tree to
// query. Throws std::runtime_error with the offset of the first fault.
#include <cctype>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace scole::render::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<XmlElement> children;
  std::string text;  // character data directly inside, concatenated

  std::vector<const XmlElement*> All(const std::string& child_name) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& c : children)
      if (c.name == child_name) out.push_back(&c);
    return out;
  }
  const XmlElement& One(const std::string& child_name) const {
    const auto all = All(child_name);
    if (all.size() != 1) throw std::runtime_error("expected one <" + child_name + "> in <" + name + ">");
    return *all[0];
  }
};

class XmlReader {
 public:
  static XmlElement Parse(const std::string& text) {
    XmlReader r(text);
    r.SkipMisc();
    if (r.s_.compare(r.i_, 5, "<?xml") == 0) {
      r.i_ = r.s_.find("?>", r.i_);
      if (r.i_ == std::string::npos) r.Fail("unterminated XML declaration");
      r.i_ += 2;
    }
    r.SkipMisc();
    XmlElement root = r.Element();
    r.SkipMisc();
    if (r.i_ != r.s_.size()) r.Fail("content after the root element");
    return root;
  }

 private:
  explicit XmlReader(const std::string& s) : s_(s) {}
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error("XML offset " + std::to_string(i_) + ": " + what);
  }
  void SkipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void SkipMisc() {  // whitespace and comments
    for (;;) {
      SkipSpace();
      if (s_.compare(i_, 4, "<!--") != 0) return;
      i_ = s_.find("-->", i_);
      if (i_ == std::string::npos) Fail("unterminated comment");
      i_ += 3;
    }
  }
  std::string Name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' ||
                              s_[i_] == '-' || s_[i_] == '.' || s_[i_] == ':'))
      ++i_;
    if (i_ == start) Fail("name expected");
    return s_.substr(start, i_ - start);
  }
  void CheckText(const std::string& t) {
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] == '<') Fail("'<' in text or attribute");
      if (t[k] != '&') continue;
      const std::size_t end = t.find(';', k);
      const std::string ent = end == std::string::npos ? "" : t.substr(k + 1, end - k - 1);
      if (!(ent == "amp" || ent == "lt" || ent == "gt" || ent == "quot" || ent == "apos" ||
            (!ent.empty() && ent[0] == '#')))
        Fail("bare '&'");
    }
  }
  XmlElement Element() {
    if (i_ >= s_.size() || s_[i_] != '<') Fail("'<' expected");
    ++i_;
    XmlElement e;
    e.name = Name();
    for (;;) {
      SkipSpace();
      if (i_ >= s_.size()) Fail("unterminated start tag");
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return e;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      const std::string key = Name();
      SkipSpace();
      if (i_ >= s_.size() || s_[i_] != '=') Fail("'=' expected after attribute " + key);
      ++i_;
      SkipSpace();
      const char q = i_ < s_.size() ? s_[i_] : 0;
      if (q != '"' && q != '\'') Fail("quoted attribute value expected");
      const std::size_t end = s_.find(q, i_ + 1);
      if (end == std::string::npos) Fail("unterminated attribute value");
      const std::string value = s_.substr(i_ + 1, end - i_ - 1);
      CheckText(value);
      if (!e.attributes.emplace(key, value).second) Fail("duplicate attribute " + key);
      i_ = end + 1;
    }
    for (;;) {  // content
      const std::size_t lt = s_.find('<', i_);
      if (lt == std::string::npos) Fail("missing </" + e.name + ">");
      const std::string text = s_.substr(i_, lt - i_);
      CheckText(text);
      e.text += text;
      i_ = lt;
      if (s_.compare(i_, 4, "<!--") == 0) {
        SkipMisc();
      } else if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        if (Name() != e.name) Fail("mismatched end tag for <" + e.name + ">");
        SkipSpace();
        if (i_ >= s_.size() || s_[i_] != '>') Fail("'>' expected");
        ++i_;
        return e;
      } else {
        e.children.push_back(Element());
      }
    }
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace scole::render::test
