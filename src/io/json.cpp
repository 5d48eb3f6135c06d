#include "scole/io/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scole/core/error.hpp"

namespace scole::io {

Json::Json(const Vec3& v) : kind_(Kind::kArray) {
  for (int i = 0; i < 3; ++i) items_.emplace_back(v[i]);
}
Json::Json(const Vec& v) : kind_(Kind::kArray) {
  for (Eigen::Index i = 0; i < v.size(); ++i) items_.emplace_back(v[i]);
}
Json::Json(const Mat& m) : kind_(Kind::kArray) {
  for (Eigen::Index r = 0; r < m.rows(); ++r) items_.emplace_back(Vec(m.row(r).transpose()));
}
Json::Json(const std::vector<double>& v) : kind_(Kind::kArray) {
  for (double x : v) items_.emplace_back(x);
}
Json::Json(const std::vector<std::string>& v) : kind_(Kind::kArray) {
  for (const auto& x : v) items_.emplace_back(x);
}
Json Json::Object() {
  Json j;
  j.kind_ = Kind::kObject;
  return j;
}
Json Json::Array() {
  Json j;
  j.kind_ = Kind::kArray;
  return j;
}

Json& Json::operator[](const std::string& key) {
  if (kind_ == Kind::kNull) kind_ = Kind::kObject;
  for (auto& [k, v] : members_)
    if (k == key) return v;
  members_.emplace_back(key, Json());
  return members_.back().second;
}

void Json::Push(Json v) {
  if (kind_ == Kind::kNull) kind_ = Kind::kArray;
  items_.push_back(std::move(v));
}

namespace {
void Escape(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}
}  // namespace

void Json::DumpTo(std::string& out, int indent, int depth) const {
  const std::string pad(static_cast<std::size_t>(indent * (depth + 1)), ' ');
  const std::string end_pad(static_cast<std::size_t>(indent * depth), ' ');
  switch (kind_) {
    case Kind::kNull: out += "null"; break;
    case Kind::kBool: out += flag_ ? "true" : "false"; break;
    case Kind::kNumber:
      if (!std::isfinite(number_)) {
        out += "null";
      } else {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.10g", number_);
        out += buf;
      }
      break;
    case Kind::kString: Escape(out, text_); break;
    case Kind::kArray: {
      bool flat = true;
      for (const auto& i : items_) flat = flat && i.kind_ != Kind::kArray && i.kind_ != Kind::kObject;
      out += '[';
      for (std::size_t i = 0; i < items_.size(); ++i) {
        if (i) out += flat ? ", " : ",";
        if (!flat) out += "\n" + pad;
        items_[i].DumpTo(out, indent, depth + 1);
      }
      if (!flat && !items_.empty()) out += "\n" + end_pad;
      out += ']';
      break;
    }
    case Kind::kObject:
      out += '{';
      for (std::size_t i = 0; i < members_.size(); ++i) {
        out += i ? ",\n" : "\n";
        out += pad;
        Escape(out, members_[i].first);
        out += ": ";
        members_[i].second.DumpTo(out, indent, depth + 1);
      }
      if (!members_.empty()) out += "\n" + end_pad;
      out += '}';
      break;
  }
}

const Json* Json::Find(const std::string& path) const {
  const Json* node = this;
  std::size_t i = 0;
  while (i < path.size() && node) {
    if (path[i] == '.') ++i;
    if (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || node->kind_ != Kind::kArray) return nullptr;
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
        return nullptr;
      const std::size_t index = std::stoul(digits);
      if (index >= node->items_.size()) return nullptr;
      node = &node->items_[index];
      i = close + 1;
      continue;
    }
    const std::size_t end = path.find_first_of(".[", i);
    const std::string name = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (node->kind_ != Kind::kObject) return nullptr;
    const Json* next = nullptr;
    for (const auto& [k, v] : node->members_)
      if (k == name) next = &v;
    node = next;
    i = end == std::string::npos ? path.size() : end;
  }
  return node;
}

std::string Json::Text() const {
  std::string s;
  switch (kind_) {
    case Kind::kNull: return "";
    case Kind::kString: return text_;
    case Kind::kNumber:
    case Kind::kBool: DumpTo(s, 0, 0); return s;
    case Kind::kArray:
      for (std::size_t i = 0; i < items_.size(); ++i) s += (i ? ", " : "") + items_[i].Text();
      return "[" + s + "]";
    case Kind::kObject:
      for (std::size_t i = 0; i < members_.size(); ++i)
        s += (i ? ", " : "") + members_[i].first + ": " + members_[i].second.Text();
      return "{" + s + "}";
  }
  return s;
}

namespace {

// A recursive-descent reader of the JSON that Dump writes.
class JsonParser {
 public:
  JsonParser(const std::string& text, const std::string& what) : t_(text), what_(what) {}
  Json Document() {
    Json v = Value(0);
    Space();
    if (i_ != t_.size()) Fail("text after the value");
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& why) const {
    throw InputError({what_, 0, 0}, "", "not a JSON document: " + why + " at offset " + std::to_string(i_));
  }
  void Space() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\r' || t_[i_] == '\t')) ++i_;
  }
  bool Eat(char c) {
    Space();
    if (i_ < t_.size() && t_[i_] == c) return ++i_, true;
    return false;
  }
  bool Word(const char* w) {
    const std::size_t n = std::char_traits<char>::length(w);
    if (t_.compare(i_, n, w) != 0) return false;
    i_ += n;
    return true;
  }
  Json Value(int depth) {
    if (depth > 64) Fail("nested deeper than 64 levels");
    Space();
    if (i_ >= t_.size()) Fail("end of text");
    const char c = t_[i_];
    if (c == '{') return Object(depth);
    if (c == '[') return Array(depth);
    if (c == '"') return Json(String());
    if (Word("true")) return Json(true);
    if (Word("false")) return Json(false);
    if (Word("null")) return Json();
    return Number();
  }
  Json Object(int depth) {
    ++i_;
    Json o = Json::Object();
    if (Eat('}')) return o;
    do {
      Space();
      if (i_ >= t_.size() || t_[i_] != '"') Fail("a key expected");
      const std::string key = String();
      if (!Eat(':')) Fail("':' expected");
      o[key] = Value(depth + 1);
    } while (Eat(','));
    if (!Eat('}')) Fail("'}' expected");
    return o;
  }
  Json Array(int depth) {
    ++i_;
    Json a = Json::Array();
    if (Eat(']')) return a;
    do a.Push(Value(depth + 1));
    while (Eat(','));
    if (!Eat(']')) Fail("']' expected");
    return a;
  }
  std::string String() {
    std::string s;
    for (++i_; i_ < t_.size() && t_[i_] != '"'; ++i_) {
      if (t_[i_] != '\\') {
        s += t_[i_];
        continue;
      }
      if (++i_ >= t_.size()) break;
      switch (t_[i_]) {
        case 'n': s += '\n'; break;
        case 't': s += '\t'; break;
        case 'u':
          if (i_ + 4 >= t_.size()) Fail("a short \\u escape");
          s += static_cast<char>(std::stoi(t_.substr(i_ + 1, 4), nullptr, 16));  // Dump writes only < 0x20
          i_ += 4;
          break;
        default: s += t_[i_];
      }
    }
    if (i_ >= t_.size()) Fail("an unterminated string");
    ++i_;
    return s;
  }
  Json Number() {
    const char* begin = t_.c_str() + i_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) Fail("a value expected");
    i_ += static_cast<std::size_t>(end - begin);
    return Json(v);
  }
  const std::string& t_;
  const std::string& what_;
  std::size_t i_ = 0;
};

}  // namespace

Json Json::Parse(const std::string& text, const std::string& what) { return JsonParser(text, what).Document(); }

std::string Json::Dump(int indent) const {
  std::string s;
  DumpTo(s, indent, 0);
  s += '\n';
  return s;
}

}  // namespace scole::io
