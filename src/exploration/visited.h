#pragma once

// The paper's visited-pose database: poses used are stored rounded to whole degrees, per base
// location, and a candidate whose rounded pose is stored is discarded. This is what keeps the
// greedy search from returning to the same pose forever.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace sfnn::exploration {

class VisitedSet {
 public:
  using Key = std::vector<long>;  // whole degrees, one per joint

  static Key key_of(const robot::JointVector& q);

  void add(const std::string& base, const robot::JointVector& q);
  bool contains(const std::string& base, const robot::JointVector& q) const;
  std::size_t size(const std::string& base) const;

 private:
  std::map<std::string, std::set<Key>> poses_;
};

}  // namespace sfnn::exploration
