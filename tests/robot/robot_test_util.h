#pragma once

// Shared by the robot suites: the climber's files and small helpers.

#include <gtest/gtest.h>

#include <string>

#include "robot/robot_model.h"
#include "support/error_matchers.h"
#include "support/test_support.h"
#include "world/mesh.h"

namespace sfnn::robot::test {

// Tests run from the source tree, so these relative paths are also what messages show.
inline const char* kClimberUrdf = "robots/climber.urdf";
inline const char* kClimberYaml = "robots/climber.yaml";

inline std::string climber_xml() { return sfnn::test::read_file(kClimberUrdf); }
inline RobotConfig climber_config() { return load_robot_config(kClimberYaml); }
inline RobotModel climber() { return RobotModel::load(kClimberUrdf, climber_config()); }

using sfnn::test::error_of;

// `text` with the one occurrence of `from` replaced; fails the test if `from` is not there once.
inline std::string replace_once(const std::string& text, const std::string& from,
                                const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' found twice";
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// A closed box between `lo` and `hi`, its faces wound outwards.
inline void add_box(world::MeshBuilder& build, const Vec3& lo, const Vec3& hi, std::uint16_t part) {
  const auto corner = [&](int i) {
    return Vec3((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  };
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces)
    build.add_quad(corner(f[0]), corner(f[1]), corner(f[2]), corner(f[3]), part);
}

// 1-based line of the first occurrence of `needle` in `text`.
inline int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << "'" << needle << "' not found";
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

}  // namespace sfnn::robot::test
