#include "exploration/visited.h"

#include <cmath>

#include "core/types.h"

namespace sfnn::exploration {

VisitedSet::Key VisitedSet::key_of(const robot::JointVector& q) {
  Key key;
  for (Eigen::Index i = 0; i < q.size(); ++i) key.push_back(std::lround(rad_to_deg(q[i])));
  return key;
}

void VisitedSet::add(const std::string& base, const robot::JointVector& q) {
  poses_[base].insert(key_of(q));
}

bool VisitedSet::contains(const std::string& base, const robot::JointVector& q) const {
  const auto it = poses_.find(base);
  return it != poses_.end() && it->second.count(key_of(q)) > 0;
}

std::size_t VisitedSet::size(const std::string& base) const {
  const auto it = poses_.find(base);
  return it == poses_.end() ? 0 : it->second.size();
}

}  // namespace sfnn::exploration
