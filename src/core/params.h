#pragma once

// One list of fields for each parameters struct. A struct's namespace declares, beside it,
//
//   template <typename Fields>
//   void fields(Planes& p, Fields& f) {
//     f.integer("min_inliers", p.min_inliers, NumberRule::positive_integer("pixels"));
//     f.number("angle_threshold_deg", p.angle_threshold_deg, NumberRule::between(0.1, 45,
//     "degrees")); f.section("area", p.area);  // a nested struct with its own fields()
//     f.require(p.a <= p.b, "b", "a b of at least a");  // a rule across fields
//   }
//
// and that one list reads the struct from YAML (read_params), writes it back (write_params),
// checks one built in code (params_problem) and compares two (same_params). The struct's member
// initialisers stay its defaults; a key absent from the YAML keeps the default.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/config.h"
#include "core/format.h"
#include "core/name_table.h"
#include "core/yaml_writer.h"

namespace sfnn {

// Reads fields from one YAML map; unknown keys are refused when the map is finished.
class ParamsReader {
 public:
  explicit ParamsReader(const ConfigNode& node) : map_(node) {}

  void number(const std::string& key, double& value, const NumberRule& rule) {
    value = map_.number_or(key, rule, value);
  }
  void integer(const std::string& key, int& value, const NumberRule& rule) {
    value = map_.int_value_or(key, rule, value);
  }
  void boolean(const std::string& key, bool& value) { value = map_.boolean_or(key, value); }
  template <typename Enum>
  void choice(const std::string& key, Enum& value, const NameTable<Enum>& names) {
    const auto chosen =
        value_of(names, map_.choice_or(key, names_of(names), name_of(names, value)));
    if (chosen) value = *chosen;
  }
  // One of `names`; a key left out keeps the default, which must be one of them too.
  void name(const std::string& key, std::string& value, const std::vector<std::string>& names) {
    if (!map_.has(key) && std::find(names.begin(), names.end(), value) == names.end()) {
      map_.get(key, "one of " + join(names));  // fails: the key is missing
    }
    value = map_.choice_or(key, names, value);
  }
  void vec3(const std::string& key, Vec3& value, const NumberRule& rule) {
    value = map_.vec3_or(key, rule, value);
  }
  // [lo, hi] with lo <= hi, each obeying `rule`.
  void interval(const std::string& key, double& lo, double& hi, const NumberRule& rule) {
    const auto node = map_.find(key);
    if (!node) return;
    const std::vector<double> values = read_numbers(*node, rule, 2);
    if (values[1] < values[0]) node->fail_expected("[min, max] with min <= max");
    lo = values[0];
    hi = values[1];
  }
  template <typename Section>
  void section(const std::string& key, Section& sub) {
    const auto node = map_.find(key);
    if (!node) return;
    ParamsReader reader(*node);
    fields(sub, reader);
    reader.finish();
  }
  // A list given replaces the default list whole.
  template <typename Element>
  void list(const std::string& key, std::vector<Element>& items, const std::string& expected) {
    const auto node = map_.find(key);
    if (!node) return;
    if (node->kind() != ConfigNode::Kind::kSequence) node->fail_expected(expected);
    items.clear();
    for (const ConfigNode& element : node->elements()) {
      Element item;
      ParamsReader reader(element);
      fields(item, reader);
      reader.finish();
      items.push_back(std::move(item));
    }
  }
  // Fails at `key` (or at this map, when the key was left at its default) unless `holds`.
  void require(bool holds, const std::string& key, const std::string& expected) {
    if (holds) return;
    if (map_.has(key)) map_.get(key).fail_expected(expected);
    map_.node().fail("'" + key + "' at its default: expected " + expected);
  }
  void finish() const { map_.finish(); }

 private:
  MapReader map_;
};

// Writes fields as a YAML map, in list order, numbers in their shortest round-trip form.
class ParamsWriter {
 public:
  explicit ParamsWriter(YamlWriter& out) : out_(out) {}

  void number(const std::string& key, double value, const NumberRule&) {
    out_.key(key).value(value);
  }
  void integer(const std::string& key, int value, const NumberRule&) { out_.key(key).value(value); }
  void boolean(const std::string& key, bool value) { out_.key(key).value(value); }
  template <typename Enum>
  void choice(const std::string& key, Enum value, const NameTable<Enum>& names) {
    out_.key(key).value(name_of(names, value));
  }
  void name(const std::string& key, const std::string& value, const std::vector<std::string>&) {
    out_.key(key).value(value);
  }
  void vec3(const std::string& key, const Vec3& value, const NumberRule&) {
    out_.key(key).numbers({value.x(), value.y(), value.z()});
  }
  void interval(const std::string& key, double lo, double hi, const NumberRule&) {
    out_.key(key).numbers({lo, hi});
  }
  template <typename Element>
  void list(const std::string& key, const std::vector<Element>& items, const std::string&) {
    out_.key(key).begin_list();
    for (Element copy : items) {
      out_.begin_map();
      fields(copy, *this);
      out_.end_map();
    }
    out_.end_list();
  }
  template <typename Section>
  void section(const std::string& key, const Section& sub) {
    out_.key(key).begin_map();
    Section copy = sub;  // fields() takes a mutable struct; writing leaves it as it was
    fields(copy, *this);
    out_.end_map();
  }
  void require(bool, const std::string&, const std::string&) {}

 private:
  YamlWriter& out_;
};

// Checks a struct built in code against the same rules the reader applies; keeps the first
// problem, naming the field by its key path ("planes.min_inliers").
class ParamsChecker {
 public:
  explicit ParamsChecker(std::string prefix = "") : prefix_(std::move(prefix)) {}

  void number(const std::string& key, double value, const NumberRule& rule) {
    if (!rule.accepts(value)) fail(key, rule.expected, format_double(value));
  }
  void integer(const std::string& key, int value, const NumberRule& rule) {
    if (!rule.accepts(value)) fail(key, rule.expected, std::to_string(value));
  }
  void boolean(const std::string&, bool) {}
  template <typename Enum>
  void choice(const std::string& key, Enum value, const NameTable<Enum>& names) {
    if (name_of(names, value) == "?") fail(key, "one of the named values", "another");
  }
  void name(const std::string& key, const std::string& value,
            const std::vector<std::string>& names) {
    if (std::find(names.begin(), names.end(), value) == names.end()) {
      fail(key, "one of " + join(names), "\"" + value + "\"");
    }
  }
  void vec3(const std::string& key, const Vec3& value, const NumberRule& rule) {
    for (int k = 0; k < 3; ++k) {
      if (!rule.accepts(value[k])) fail(key, "three of " + rule.expected, format_double(value[k]));
    }
  }
  template <typename Element>
  void list(const std::string& key, const std::vector<Element>& items, const std::string&) {
    for (std::size_t i = 0; i < items.size() && problem_.empty(); ++i) {
      ParamsChecker inner(prefix_ + key + "[" + std::to_string(i) + "].");
      Element copy = items[i];
      fields(copy, inner);
      problem_ = inner.problem_;
    }
  }
  void interval(const std::string& key, double lo, double hi, const NumberRule& rule) {
    if (!rule.accepts(lo) || !rule.accepts(hi)) {
      fail(key, "[min, max] of " + rule.expected, format_double(lo) + ", " + format_double(hi));
    } else if (hi < lo) {
      fail(key, "[min, max] with min <= max", format_double(lo) + ", " + format_double(hi));
    }
  }
  template <typename Section>
  void section(const std::string& key, const Section& sub) {
    ParamsChecker inner(prefix_ + key + ".");
    Section copy = sub;
    fields(copy, inner);
    if (problem_.empty()) problem_ = inner.problem_;
  }
  void require(bool holds, const std::string& key, const std::string& expected) {
    if (!holds) fail(key, expected, "otherwise");
  }
  const std::string& problem() const { return problem_; }

 private:
  void fail(const std::string& key, const std::string& expected, const std::string& got) {
    if (problem_.empty()) problem_ = prefix_ + key + ": expected " + expected + ", got " + got;
  }
  std::string prefix_;
  std::string problem_;
};

// Every field's value as a number, in list order, for comparing two structs.
class ParamsValues {
 public:
  void number(const std::string&, double value, const NumberRule&) { values.push_back(value); }
  void integer(const std::string&, int value, const NumberRule&) { values.push_back(value); }
  void boolean(const std::string&, bool value) { values.push_back(value ? 1 : 0); }
  template <typename Enum>
  void choice(const std::string&, Enum value, const NameTable<Enum>&) {
    values.push_back(static_cast<double>(value));
  }
  void name(const std::string&, const std::string& value, const std::vector<std::string>&) {
    names.push_back(value);
  }
  void vec3(const std::string&, const Vec3& value, const NumberRule&) {
    values.insert(values.end(), {value.x(), value.y(), value.z()});
  }
  void interval(const std::string&, double lo, double hi, const NumberRule&) {
    values.push_back(lo);
    values.push_back(hi);
  }
  template <typename Element>
  void list(const std::string&, const std::vector<Element>& items, const std::string&) {
    values.push_back(static_cast<double>(items.size()));
    for (Element copy : items) fields(copy, *this);
  }
  template <typename Section>
  void section(const std::string&, const Section& sub) {
    Section copy = sub;
    fields(copy, *this);
  }
  void require(bool, const std::string&, const std::string&) {}

  std::vector<double> values;
  std::vector<std::string> names;
};

template <typename Params>
Params read_params(const ConfigNode& node) {
  Params p;
  ParamsReader reader(node);
  fields(p, reader);
  reader.finish();
  return p;
}

// The fields as a YAML map under `key`, in a document of its own.
template <typename Params>
std::string params_yaml(const std::string& key, const Params& p) {
  YamlWriter out;
  out.begin_map();
  ParamsWriter writer(out);
  writer.section(key, p);
  out.end_map();
  return out.str();
}

// "" when every field obeys its rule; else the first field at fault and what was expected.
template <typename Params>
std::string params_problem(const Params& p) {
  ParamsChecker checker;
  Params copy = p;
  fields(copy, checker);
  return checker.problem();
}

// For constructors and entry points: parameters built in code that break a rule are a
// programming error (the reader refuses them in a file with the file, line and key).
template <typename Params>
void require_valid_params(const Params& p, const std::string& what) {
  const std::string problem = params_problem(p);
  if (!problem.empty()) throw std::invalid_argument(what + ": " + problem);
}

template <typename Params>
bool same_params(const Params& a, const Params& b) {
  ParamsValues va;
  ParamsValues vb;
  Params ca = a;
  Params cb = b;
  fields(ca, va);
  fields(cb, vb);
  return va.values == vb.values && va.names == vb.names;
}

}  // namespace sfnn
