// io::ConfigNode: the yaml-cpp-free face of the strict reader (yaml_reader.hpp).
#include "scole/io/config_node.hpp"

#include "yaml_reader.hpp"

namespace scole::io {

using detail::YamlReader;

ConfigNode::ConfigNode(std::shared_ptr<const YamlReader> reader) : reader_(std::move(reader)) {}

ConfigNode ConfigNode::Load(const std::string& path, const std::vector<ConfigOverride>& overrides) {
  return ConfigNode(std::make_shared<const YamlReader>(YamlReader::Load(path, overrides)));
}

const std::string& ConfigNode::file() const { return reader_->file(); }
const std::string& ConfigNode::path() const { return reader_->path(); }
SourceLocation ConfigNode::where() const { return reader_->where(); }
void ConfigNode::Fail(const std::string& message, const std::string& value, const std::string& allowed) const {
  reader_->Fail(message, value, allowed);
}

bool ConfigNode::IsMap() const { return reader_->IsMap(); }
bool ConfigNode::IsSequence() const { return reader_->IsSequence(); }
bool ConfigNode::IsScalar() const { return reader_->node().IsScalar(); }
bool ConfigNode::IsNull() const { return reader_->node().IsNull(); }
bool ConfigNode::Has(const std::string& key) const { return reader_->Has(key); }
void ConfigNode::ExpectMap(const std::vector<std::string>& allowed) const { reader_->ExpectMap(allowed); }
void ConfigNode::ExpectMap(std::initializer_list<const char*> allowed) const { reader_->ExpectMap(allowed); }
void ConfigNode::ExpectMap() const { reader_->ExpectMap(); }
void ConfigNode::ExpectSequence() const { reader_->ExpectSequence(); }

ConfigNode ConfigNode::operator[](const std::string& key) const {
  return ConfigNode(std::make_shared<const YamlReader>((*reader_)[key]));
}
ConfigNode ConfigNode::At(std::size_t i) const { return ConfigNode(std::make_shared<const YamlReader>(reader_->At(i))); }
std::size_t ConfigNode::size() const { return reader_->size(); }

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::Items() const {
  std::vector<std::pair<std::string, ConfigNode>> out;
  for (auto& [k, r] : reader_->Items()) out.emplace_back(k, ConfigNode(std::make_shared<const YamlReader>(r)));
  return out;
}

std::optional<ConfigNode> ConfigNode::Find(const std::string& relative_path) const {
  std::optional<YamlReader> r = reader_->Find(relative_path);
  if (!r) return std::nullopt;
  return ConfigNode(std::make_shared<const YamlReader>(*r));
}

std::string ConfigNode::Scalar() const { return reader_->node().IsScalar() ? reader_->node().Scalar() : ""; }
std::string ConfigNode::AsString() const { return reader_->AsString(); }
double ConfigNode::AsDouble() const { return reader_->AsDouble(); }
int ConfigNode::AsInt() const { return reader_->AsInt(); }
bool ConfigNode::AsBool() const { return reader_->AsBool(); }
Vec3 ConfigNode::AsVec3() const { return reader_->AsVec3(); }
std::vector<std::string> ConfigNode::AsStrings() const { return reader_->AsStrings(); }
std::string ConfigNode::AsChoice(std::initializer_list<const char*> choices) const {
  return reader_->AsChoice(choices);
}
double ConfigNode::Positive(bool allow_zero) const { return reader_->Positive(allow_zero); }

namespace {

// Emits `n` keeping what quoting meant: a quoted scalar ("20", tag "!") stays quoted, so that a
// sweep value reads as the same text in the file would (yaml-cpp's own emitter drops the "!").
// Aliases are written out: `budget` nodes at most, then the value is refused.
void EmitAsWritten(YAML::Emitter& e, const YAML::Node& n, std::size_t& budget, const YamlReader& at) {
  if (budget-- == 0)
    at.Fail("the value is too large (aliases expanded)", "", "at most 100000 nodes in one value");
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      if (n.Tag() == "!") e << YAML::DoubleQuoted;
      e << n.Scalar();
      return;
    case YAML::NodeType::Sequence:
      e << YAML::BeginSeq;
      for (const YAML::Node& x : n) EmitAsWritten(e, x, budget, at);
      e << YAML::EndSeq;
      return;
    case YAML::NodeType::Map:
      e << YAML::BeginMap;
      for (auto it = n.begin(); it != n.end(); ++it) {
        e << YAML::Key;
        EmitAsWritten(e, it->first, budget, at);
        e << YAML::Value;
        EmitAsWritten(e, it->second, budget, at);
      }
      e << YAML::EndMap;
      return;
    default:
      e << YAML::Null;
  }
}

}  // namespace

std::string ConfigNode::FlowText() const {
  YAML::Emitter e;
  std::size_t budget = 100000;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  EmitAsWritten(e, reader_->node(), budget, *reader_);
  return e.c_str();
}

InputError ConfigNode::Locate(const InputError& e) const {
  if (!e.where().file.empty() || e.where().line > 0) return e;
  if (!e.key().empty())
    if (std::optional<YamlReader> at = reader_->Find(e.key()))
      return InputError(at->where(), at->path(), e.message(), e.value(), e.allowed());
  return InputError(where(), path(), e.message(), e.value(), e.allowed());
}

void FailAt(const ConfigNode& node, const std::string& key, const std::string& message, const std::string& value,
            const std::string& allowed) {
  throw node.Locate(InputError({}, key, message, value, allowed));
}

bool IsAtOrBelow(const std::string& path, const std::string& key) { return detail::IsAtOrBelow(path, key); }

std::string ResolvePath(const std::string& base_file, const std::string& relative) {
  return detail::Resolve(base_file, relative);
}

std::string OverriddenYamlText(const std::string& path, const std::vector<ConfigOverride>& overrides) {
  YAML::Node tree = detail::LoadYamlFile(path);
  detail::ApplyOverrides(tree, overrides);
  YAML::Emitter e;
  e << tree;
  return e.c_str();
}

}  // namespace scole::io
