#include "scole/io/json.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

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

std::string Json::Dump(int indent) const {
  std::string s;
  DumpTo(s, indent, 0);
  s += '\n';
  return s;
}

void AtomicOutputs::Add(const std::string& name, std::string content) {
  files_.emplace_back(name, std::move(content));
}

namespace {
/// A fresh name for a staging directory (unique per process and commit: sweeps commit from
/// several threads at once).
std::string StagingName() {
  static std::atomic<unsigned> counter{0};
  return ".staging-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}
}  // namespace

void AtomicOutputs::Commit() const {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw InputError({dir_, 0, 0}, "-o", "cannot create the output directory: " + ec.message());
  // Every file is written into a staging directory inside DIR (same file system, so renames
  // are atomic), checked, then renamed into place; a failure removes the staging directory.
  const fs::path staging = fs::path(dir_) / StagingName();
  fs::create_directory(staging, ec);
  if (ec) throw InputError({dir_, 0, 0}, "-o", "cannot write in the output directory: " + ec.message());
  auto fail = [&](const fs::path& at, const std::string& message) {
    fs::remove_all(staging, ec);
    throw InputError({at.string(), 0, 0}, "-o", message);
  };
  for (const auto& [name, content] : files_) {
    std::ofstream out(staging / name, std::ios::binary);
    out << content;
    out.close();
    if (!out) fail(fs::path(dir_) / name, "cannot write the output file");
  }
  // Check every target before renaming any, so that a failure leaves nothing new behind.
  for (const auto& [name, content] : files_)
    if (fs::is_directory(fs::path(dir_) / name, ec)) fail(fs::path(dir_) / name, "the output name is taken by a directory");
  for (const auto& [name, content] : files_) {
    fs::rename(staging / name, fs::path(dir_) / name, ec);
    if (ec) fail(fs::path(dir_) / name, "cannot rename the output into place: " + ec.message());
  }
  fs::remove_all(staging, ec);
}

}  // namespace scole::io
