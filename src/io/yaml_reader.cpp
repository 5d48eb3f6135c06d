#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <unordered_set>

#include <yaml-cpp/eventhandler.h>

#include "scole/core/input_file.hpp"

namespace scole::io::detail {

std::string ReadYamlText(const std::string& path) { return ReadInputFile(path); }

namespace {
// Records where each document starts (its '---' or first token) and where its content starts
// (the first node: what an error about the document points at).
struct DocumentStarts : YAML::EventHandler {
  std::vector<YAML::Mark> starts, contents;
  void Node(const YAML::Mark& m) {
    if (contents.size() < starts.size()) contents.push_back(m);
  }
  void OnDocumentStart(const YAML::Mark& m) override { starts.push_back(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { Node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { Node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { Node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Node(m);
  }
  void OnMapEnd() override {}
};
}  // namespace

FirstYamlDocument ParseFirstYamlDocument(const std::string& text) {
  FirstYamlDocument d;
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts h;
  if (!parser.HandleNextDocument(h)) return d;  // no document at all
  if (parser.HandleNextDocument(h)) {
    // Two documents starting at one place: nothing was read in between (the parser is stuck).
    if (h.starts.size() == 2 && h.starts[1].pos == h.starts[0].pos) d.stuck_at = h.starts[0];
    else d.second = h.contents.size() == 2 ? h.contents[1] : h.starts.back();
  }
  if (!d.stuck_at) d.node = YAML::Load(text);  // the first document, now known to end
  return d;
}

YAML::Node ParseYamlText(const std::string& path, const std::string& text) {
  try {
    const FirstYamlDocument d = ParseFirstYamlDocument(text);
    if (d.stuck_at) {
      const YAML::Mark& m = *d.stuck_at;
      const std::size_t pos = static_cast<std::size_t>(std::max(m.pos, 0));
      throw InputError({path, m.line + 1, m.column + 1}, "",
                       "YAML syntax error: cannot be read from here on" +
                           (pos < text.size() ? " ('" + std::string(1, text[pos]) + "')" : std::string()));
    }
    if (d.second)
      throw InputError({path, d.second->line + 1, d.second->column + 1}, "",
                       "a second YAML document (after '---') in the file", "",
                       "one document: remove the second, or put its keys into the first");
    if (!d.node || d.node.IsNull()) throw InputError({path, 1, 1}, "", "the file is empty", "", "a YAML map");
    return d.node;
  } catch (const YAML::Exception& e) {
    throw InputError({path, e.mark.line + 1, e.mark.column + 1}, "", "YAML syntax error: " + e.msg);
  }
}

YAML::Node LoadYamlFile(const std::string& path) { return ParseYamlText(path, ReadYamlText(path)); }

YamlReader YamlReader::FromText(const std::string& path, const std::string& text,
                                const std::vector<ConfigOverride>& overrides) {
  YAML::Node n = ParseYamlText(path, text);
  return YamlReader(n, path, "", std::make_shared<const std::vector<ConfigOverride>>(ApplyOverrides(n, overrides)));
}

YamlReader YamlReader::Load(const std::string& path, const std::vector<ConfigOverride>& overrides) {
  YAML::Node n = LoadYamlFile(path);
  return YamlReader(n, path, "", std::make_shared<const std::vector<ConfigOverride>>(ApplyOverrides(n, overrides)));
}

bool IsAtOrBelow(const std::string& path, const std::string& key) {
  if (path.compare(0, key.size(), key) != 0) return false;
  return path.size() == key.size() || path[key.size()] == '.' || path[key.size()] == '[';
}

SourceLocation YamlReader::Locate(const std::string& path, const YAML::Mark& m) const {
  if (overrides_)  // the last override of a key is the one that counts
    for (auto it = overrides_->rbegin(); it != overrides_->rend(); ++it)
      if (IsAtOrBelow(path, it->key)) return it->origin;
  if (m.is_null() && overrides_)  // a map an override created on its way to its key
    for (auto it = overrides_->rbegin(); it != overrides_->rend(); ++it)
      if (IsAtOrBelow(it->key, path)) return it->origin;
  if (m.is_null()) return {file_, 0, 0};
  return {file_, m.line + 1, m.column + 1};
}

SourceLocation YamlReader::where() const { return Locate(path_, node_.Mark()); }

void YamlReader::Fail(const std::string& message, const std::string& value,
                      const std::string& allowed) const {
  throw InputError(where(), path_, message, value, allowed);
}

namespace {
std::string Join(std::initializer_list<const char*> xs) {
  std::string s;
  for (const char* x : xs) s += (s.empty() ? "" : ", ") + std::string(x);
  return s;
}
std::string Scalar(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}
}  // namespace

void YamlReader::ExpectMap() const {
  if (!node_.IsMap()) Fail("expected a map", Scalar(node_), "key: value pairs");
  // yaml-cpp accepts non-scalar and repeated keys; a strict reader does not.
  std::unordered_set<std::string> seen;  // O(1) per key: a model may have 10^5 points
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Mark m = it->first.Mark();
    if (!it->first.IsScalar())
      throw InputError(Locate(path_, m), path_, "a key must be a plain name", Scalar(it->first), "a name");
    const std::string k = it->first.Scalar();
    const std::string p = path_.empty() ? k : path_ + "." + k.substr(0, 100);
    if (k.size() > kMaxScalarChars)
      throw InputError(Locate(p, m), p, "the key is too long", k, "at most " + std::to_string(kMaxScalarChars) + " characters");
    if (!seen.insert(k).second) throw InputError(Locate(p, m), p, "duplicate key", k, "each key once");
  }
}

void YamlReader::ExpectMap(std::initializer_list<const char*> allowed) const {
  ExpectMap(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlReader::ExpectMap(const std::vector<std::string>& allowed) const {
  ExpectMap();
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || k == a;
    if (!ok) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const std::string p = path_.empty() ? k : path_ + "." + k;
      throw InputError(Locate(p, it->first.Mark()), p, "unknown key", k, list);
    }
  }
}

void YamlReader::ExpectSequence() const {
  if (!node_.IsSequence()) Fail("expected a list", Scalar(node_), "a YAML list");
}

YamlReader YamlReader::operator[](const std::string& key) const {
  ExpectMap();
  const std::string p = path_.empty() ? key : path_ + "." + key;
  if (!node_[key]) throw InputError(where(), p, "missing required key");
  return Child(node_[key], p);
}

YamlReader YamlReader::At(std::size_t i) const {
  return Child(node_[i], path_ + "[" + std::to_string(i) + "]");
}

std::vector<std::pair<std::string, YamlReader>> YamlReader::Items() const {
  ExpectMap();
  std::vector<std::pair<std::string, YamlReader>> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    out.emplace_back(k, Child(it->second, path_.empty() ? k : path_ + "." + k));
  }
  return out;
}

std::optional<YamlReader> YamlReader::Find(const std::string& rel) const {
  // Recursive, one step per call: a YamlReader is never assigned (assigning a YAML::Node
  // writes into the tree it refers to).
  std::size_t i = rel.empty() || rel[0] != '.' ? 0 : 1;
  if (i >= rel.size()) return *this;
  if (rel[i] == '[') {
    const std::size_t close = rel.find(']', i);
    if (close == std::string::npos) return std::nullopt;
    const std::size_t index = std::stoul(rel.substr(i + 1, close - i - 1));
    if (!IsSequence() || index >= size()) return std::nullopt;
    return At(index).Find(rel.substr(close + 1));
  }
  const std::size_t end = std::min(rel.find_first_of(".[", i), rel.size());
  const std::string key = rel.substr(i, end - i);
  if (!Has(key)) return std::nullopt;
  return (*this)[key].Find(rel.substr(end));
}

std::string YamlReader::AsString() const {
  if (!node_.IsScalar()) Fail("expected a string", Scalar(node_), "a string");
  if (node_.Scalar().size() > kMaxScalarChars)
    Fail("the value is too long", node_.Scalar(), "at most " + std::to_string(kMaxScalarChars) + " characters");
  return node_.Scalar();
}

bool IsDecimalNumber(const std::string& s) {
  // [+-]?(D+.?D*|.D+)([eE][+-]?D+)? with D = [0-9], in one pass (a std::regex recursed once
  // per character and overflowed the stack on a 27 000-digit number).
  std::size_t i = 0;
  const std::size_t n = s.size();
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i;
    return i - from;
  };
  const auto sign = [&] {
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  };
  sign();
  const std::size_t whole = digits();
  std::size_t fraction = 0;
  if (i < n && s[i] == '.') {
    ++i;
    fraction = digits();
  }
  if (whole == 0 && fraction == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    sign();
    if (digits() == 0) return false;
  }
  return i == n;
}

double YamlReader::AsDouble() const {
  if (!node_.IsScalar()) Fail("expected a number", Scalar(node_), "a number");
  const std::string s = node_.Scalar();
  if (s.size() > kMaxNumberChars)
    Fail("the number is too long", s, "a decimal number of at most " + std::to_string(kMaxNumberChars) + " characters");
  // Plain decimal numbers only: no quotes ("7"), no hexadecimal (0x10), no inf/nan.
  if (node_.Tag() == "!" || !IsDecimalNumber(s)) Fail("expected a number", s, "a decimal number");
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    Fail("expected a number", s, "a finite number");
  }
}

int YamlReader::AsInt() const {
  const double v = AsDouble();
  if (v != std::floor(v) || std::abs(v) > 1e9) Fail("expected an integer", node_.Scalar(), "an integer");
  return static_cast<int>(v);
}

bool YamlReader::AsBool() const {
  const std::string s = AsString();
  if (s == "true") return true;
  if (s == "false") return false;
  Fail("expected a boolean", s, "true, false");
}

Vec3 YamlReader::AsVec3() const {
  if (!node_.IsSequence() || node_.size() != 3) Fail("expected three numbers", Scalar(node_), "[x, y, z]");
  return Vec3(At(0).AsDouble(), At(1).AsDouble(), At(2).AsDouble());
}

std::vector<std::string> YamlReader::AsStrings() const {
  ExpectSequence();
  std::vector<std::string> v;
  for (std::size_t i = 0; i < size(); ++i) v.push_back(At(i).AsString());
  return v;
}

std::string YamlReader::AsChoice(std::initializer_list<const char*> choices) const {
  const std::string s = AsString();
  for (const char* c : choices)
    if (s == c) return s;
  Fail("not an allowed value", s, Join(choices));
}

std::string YamlReader::Get(const std::string& key, const std::string& def) const {
  return Has(key) ? (*this)[key].AsString() : def;
}
double YamlReader::Get(const std::string& key, double def) const {
  return Has(key) ? (*this)[key].AsDouble() : def;
}
int YamlReader::Get(const std::string& key, int def) const {
  return Has(key) ? (*this)[key].AsInt() : def;
}
bool YamlReader::Get(const std::string& key, bool def) const {
  return Has(key) ? (*this)[key].AsBool() : def;
}

double YamlReader::Positive(bool allow_zero) const {
  const double v = AsDouble();
  if (allow_zero ? v < 0 : v <= 0) Fail(allow_zero ? "must not be negative" : "must be positive",
                                        node_.Scalar(), allow_zero ? "a number >= 0" : "a number > 0");
  return v;
}

std::string Resolve(const std::string& base_file, const std::string& relative) {
  namespace fs = std::filesystem;
  const fs::path r(relative);
  if (r.is_absolute()) return relative;
  return (fs::path(base_file).parent_path() / r).lexically_normal().string();
}

}  // namespace scole::io::detail
