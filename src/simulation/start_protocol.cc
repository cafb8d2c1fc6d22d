#include "simulation/start_protocol.h"

#include <algorithm>

#include "core/csv_row.h"
#include "core/error.h"
#include "core/format.h"
#include "robot/kinematics.h"

namespace sfnn::experiment {

const NameTable<StartProtocolKind>& start_protocols() {
  static const NameTable<StartProtocolKind> kNames = {
      {"uniform", StartProtocolKind::kUniform},
      {"near_feature", StartProtocolKind::kNearFeature},
      {"listed", StartProtocolKind::kListed}};
  return kNames;
}

const char* to_string(StartProtocolKind kind) { return name_of(start_protocols(), kind).c_str(); }

std::string StartPose::difficulty_text() const {
  if (difficulty == kNotMeasured) return "";
  if (difficulty > difficulty_depth) return ">" + std::to_string(difficulty_depth);
  return std::to_string(difficulty);
}

namespace {

// Shortest round-trip text: whole degrees stay whole, listed ones exact.
std::string degrees_text(const std::vector<double>& degrees, const char* separator) {
  std::string text;
  for (std::size_t i = 0; i < degrees.size(); ++i) {
    text += (i ? separator : "") + format_double(degrees[i]);
  }
  return text;
}

}  // namespace

std::string starts_csv(const std::vector<StartPose>& starts, int dof) {
  std::string csv = "start,protocol,steps";
  for (int j = 1; j <= dof; ++j) csv += ",q" + std::to_string(j) + "_deg";
  csv += ",source_q_deg,difficulty_depth,difficulty,draws,walks,difficulty_views\n";
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const StartPose& s = starts[k];
    csv += std::to_string(k) + ',' + to_string(s.protocol) + ',' + std::to_string(s.steps) + ',' +
           degrees_text(s.q_deg, ",") + ',' +
           (s.source_deg ? degrees_text(*s.source_deg, ";") : "") + ',' +
           std::to_string(s.difficulty_depth) + ',' + s.difficulty_text() + ',' +
           std::to_string(s.draws) + ',' + std::to_string(s.walks) + ',' +
           std::to_string(s.difficulty_views) + '\n';
  }
  return csv;
}

std::vector<StartPose> read_starts_csv(const std::string& text, const std::string& file, int dof) {
  std::vector<StartPose> starts;
  const std::vector<std::string> lines = split(text, '\n');
  if (lines.empty()) return starts;  // an empty file holds no start: they are drawn again
  const std::vector<std::string> columns = split(lines.front(), ',');
  const std::size_t n = static_cast<std::size_t>(dof);
  for (std::size_t line = 1; line < lines.size(); ++line) {
    const std::string& row = lines[line];
    if (row.empty()) continue;
    const std::string where = file + ":" + std::to_string(line + 1);
    std::vector<std::string> fields = split(row, ',');
    if (fields.size() != n + 9) {
      throw DataError(where + ": expected " + std::to_string(n + 9) + " fields, got " +
                      std::to_string(fields.size()));
    }
    const CsvRow c(std::move(fields), columns, where);
    StartPose s;
    const auto kind = value_of(start_protocols(), c.text(1));
    if (!kind) c.fail(1, "one of " + joined_names(start_protocols()));
    s.protocol = *kind;
    s.steps = c.integer(2);
    for (std::size_t j = 0; j < n; ++j) s.q_deg.push_back(c.number(3 + j));
    s.q = robot::q_from_degrees(s.q_deg);
    if (!c.text(3 + n).empty()) s.source_deg = c.numbers(3 + n, ';');
    s.difficulty_depth = c.integer(4 + n);
    const std::string& d = c.text(5 + n);
    s.difficulty = d.empty()                                       ? StartPose::kNotMeasured
                   : d == ">" + std::to_string(s.difficulty_depth) ? s.difficulty_depth + 1
                                                                   : c.integer(5 + n);
    s.draws = c.integer(6 + n);
    s.walks = c.integer(7 + n);
    s.difficulty_views = c.integer(8 + n);
    starts.push_back(std::move(s));
  }
  return starts;
}

namespace {

void read_near_feature(const ConfigNode& node, StartProtocol::NearFeature& p) {
  const MapReader m(node);
  p.steps = m.int_value_or("steps", NumberRule::whole_between(1, 100, "moves"), p.steps);
  p.max_draws =
      m.int_value_or("max_draws", NumberRule::whole_between(1, 10000000, "draws"), p.max_draws);
  p.max_walks =
      m.int_value_or("max_walks", NumberRule::whole_between(1, 100000, "walks"), p.max_walks);
  m.finish();
}

}  // namespace

StartProtocol read_start_protocol(const ConfigNode& node) {
  const MapReader m(node);
  StartProtocol p;
  p.kind = *value_of(start_protocols(), m.choice("protocol", names_of(start_protocols())));
  const bool listed = p.kind == StartProtocolKind::kListed;
  if (listed) {
    if (m.has("count")) m.get("count").fail("a listed protocol counts its poses: give no count");
    for (const ConfigNode& pose : m.get("poses", "a list of start poses (degrees)").elements()) {
      p.poses_deg.push_back(read_numbers(pose, NumberRule::any("degrees"), 0));
    }
    if (p.poses_deg.empty()) m.get("poses").fail_expected("at least one pose");
  } else {
    p.count = m.int_value("count", NumberRule::whole_between(1, 10000, "poses"));
    if (m.has("poses")) {
      m.get("poses").fail("poses are given with protocol 'listed' only (this one is '" +
                          std::string(to_string(p.kind)) + "')");
    }
  }
  p.clearance = m.number_or("clearance", NumberRule::between(0, 0.5, "metres"), p.clearance);
  p.camera_inside =
      m.number_or("camera_inside", NumberRule::between(0, 2, "metres"), p.camera_inside);
  p.max_draws =
      m.int_value_or("max_draws", NumberRule::whole_between(1, 10000000, "draws"), p.max_draws);
  if (const auto near = m.find("near_feature")) read_near_feature(*near, p.near_feature);
  if (p.kind == StartProtocolKind::kNearFeature && p.near_feature.steps == 0) {
    m.get("near_feature", "a map with steps: k (the moves from a detecting pose)")
        .fail("protocol 'near_feature' needs near_feature: {steps: k}, k from 1 to 100");
  }
  p.difficulty_depth = m.int_value_or(
      "difficulty_depth",
      NumberRule::whole_between(0, kMaxDifficultyDepth, "moves (0: not measured)"), 0);
  m.finish();
  return p;
}

}  // namespace sfnn::experiment
