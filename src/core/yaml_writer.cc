#include "core/yaml_writer.h"

#include <yaml-cpp/yaml.h>

namespace sfnn {

struct YamlWriter::Impl {
  YAML::Emitter out;
};

YamlWriter::YamlWriter() : impl_(std::make_unique<Impl>()) {}
YamlWriter::~YamlWriter() = default;

YamlWriter& YamlWriter::comment(const std::string& text) {
  impl_->out << YAML::Comment(text);
  return *this;
}
YamlWriter& YamlWriter::begin_map() {
  impl_->out << YAML::BeginMap;
  return *this;
}
YamlWriter& YamlWriter::end_map() {
  impl_->out << YAML::EndMap;
  return *this;
}
YamlWriter& YamlWriter::begin_list() {
  impl_->out << YAML::BeginSeq;
  return *this;
}
YamlWriter& YamlWriter::end_list() {
  impl_->out << YAML::EndSeq;
  return *this;
}
YamlWriter& YamlWriter::key(const std::string& name) {
  impl_->out << YAML::Key << name << YAML::Value;
  return *this;
}
YamlWriter& YamlWriter::value(double number) {
  impl_->out << format_double(number);
  return *this;
}
YamlWriter& YamlWriter::value(std::int64_t number) {
  impl_->out << number;
  return *this;
}
YamlWriter& YamlWriter::value(const std::string& text) {
  impl_->out << text;
  return *this;
}
YamlWriter& YamlWriter::literal(const std::string& text) {
  impl_->out << YAML::Literal << text;
  return *this;
}
YamlWriter& YamlWriter::value(bool flag) {
  impl_->out << YAML::TrueFalseBool << flag;
  return *this;
}
YamlWriter& YamlWriter::numbers(const std::vector<double>& values) {
  impl_->out << YAML::Flow << YAML::BeginSeq;
  for (const double v : values) impl_->out << format_double(v);
  impl_->out << YAML::EndSeq;
  return *this;
}

std::string YamlWriter::str() const { return std::string(impl_->out.c_str()) + "\n"; }

}  // namespace sfnn
