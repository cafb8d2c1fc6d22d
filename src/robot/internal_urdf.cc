#include "robot/internal_urdf.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/name_table.h"

namespace sfnn::robot::internal {
namespace {

const NameTable<UrdfJoint::Type>& joint_types() {
  static const NameTable<UrdfJoint::Type> kTypes = {
      {"revolute", UrdfJoint::Type::kRevolute},   {"continuous", UrdfJoint::Type::kContinuous},
      {"prismatic", UrdfJoint::Type::kPrismatic}, {"fixed", UrdfJoint::Type::kFixed},
      {"floating", UrdfJoint::Type::kFloating},   {"planar", UrdfJoint::Type::kPlanar}};
  return kTypes;
}

std::string at_line(const std::string& source, int line) {
  return line > 0 ? source + ":" + std::to_string(line) + ": " : source + ": ";
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " and " : ", ";
    text += "'" + names[i] + "'";
  }
  return text;
}

// What the XML says about one joint, before urdfdom reads it.
struct XmlJoint {
  std::string name;
  std::string type;
  std::string parent;
  std::string child;
  int line = 0;
};

// TinyXML parses recursively: a file nested 100,000 elements deep overflows the stack. So the
// depth is measured first, by a scan that knows comments, CDATA, declarations and quoted
// attribute values (where '>' may appear).
void check_nesting(const std::string& xml, const std::string& source) {
  int depth = 0, line = 1;
  std::size_t i = 0;
  auto skip_past = [&](const char* end) {
    const std::size_t stop = xml.find(end, i);
    const std::size_t next = stop == std::string::npos ? xml.size() : stop + std::strlen(end);
    line += static_cast<int>(std::count(xml.begin() + i, xml.begin() + next, '\n'));
    i = next;
  };
  while (i < xml.size()) {
    const char c = xml[i];
    if (c == '\n') ++line;
    if (c != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0)
      skip_past("-->");
    else if (xml.compare(i, 9, "<![CDATA[") == 0)
      skip_past("]]>");
    else if (xml.compare(i, 2, "<?") == 0)
      skip_past("?>");
    else if (xml.compare(i, 2, "<!") == 0)
      skip_past(">");
    else if (xml.compare(i, 2, "</") == 0) {
      --depth;
      skip_past(">");
    } else {
      char quote = 0;
      std::size_t k = i + 1;
      for (; k < xml.size(); ++k) {
        if (xml[k] == '\n') ++line;
        if (quote) {
          if (xml[k] == quote) quote = 0;
        } else if (xml[k] == '"' || xml[k] == '\'') {
          quote = xml[k];
        } else if (xml[k] == '>') {
          break;
        }
      }
      if (k >= xml.size() || xml[k - 1] != '/') ++depth;
      i = k + 1;
      if (depth > kMaxUrdfDepth) {
        throw DataError(source + ":" + std::to_string(line) + ": elements nested more than " +
                        std::to_string(kMaxUrdfDepth) + " deep; a URDF needs 5");
      }
    }
  }
}

DataError content_after_root(const std::string& source, int line) {
  return DataError(at_line(source, line) +
                   "content after the <robot> element; a URDF holds one <robot> and nothing "
                   "after it");
}

// Parses the XML into `doc`: malformed XML, not XML at all, or content after the root element.
// After the root TinyXML keeps markup as more nodes but stops, with no error, at the first text;
// what Parse returns is where it stopped.
void parse_document(const std::string& xml, const std::string& source, TiXmlDocument* out) {
  TiXmlDocument& doc = *out;
  const char* stop = doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error()) {
    if (doc.ErrorId() == TiXmlBase::TIXML_ERROR_DOCUMENT_EMPTY) {
      throw DataError(source +
                      ": not XML: expected a URDF, an XML file whose first element is "
                      "<robot name=\"...\">");
    }
    throw DataError(source + ":" + std::to_string(doc.ErrorRow()) + ":" +
                    std::to_string(doc.ErrorCol()) + ": malformed XML: " + doc.ErrorDesc());
  }
  bool after_root = false;
  for (const TiXmlNode* node = doc.FirstChild(); node; node = node->NextSibling()) {
    const bool element = node->Type() == TiXmlNode::TINYXML_ELEMENT;
    const bool content = element || node->Type() == TiXmlNode::TINYXML_TEXT ||
                         node->Type() == TiXmlNode::TINYXML_UNKNOWN;
    if (after_root && content) throw content_after_root(source, node->Row());
    after_root = after_root || element;
  }
  const std::size_t rest =
      stop == nullptr ? xml.size() : static_cast<std::size_t>(stop - xml.c_str());
  const std::size_t text = xml.find_first_not_of(" \t\r\n", rest);
  if (text != std::string::npos) {
    const auto newlines =
        std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(text), '\n');
    throw content_after_root(source, 1 + static_cast<int>(newlines));
  }
}

// The <robot> element, named, with at most kMaxUrdfJoints joints.
const TiXmlElement* robot_element(const TiXmlDocument& doc, const std::string& source) {
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") {
    throw DataError(source + ": expected a <robot> element at the top" +
                    (robot ? ", got <" + std::string(robot->Value()) + ">" : std::string()));
  }
  if (robot->Attribute("name") == nullptr) {
    throw DataError(at_line(source, robot->Row()) + "<robot> has no 'name'");
  }
  int joint_count = 0;
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    if (++joint_count > kMaxUrdfJoints) {
      throw DataError(at_line(source, e->Row()) + "more than " + std::to_string(kMaxUrdfJoints) +
                      " joints (the limit; the climber has 7)");
    }
  }

  return robot;
}

// Each link's line, refusing unnamed and repeated links.
std::map<std::string, int> link_lines_of(const TiXmlElement* robot, const std::string& source) {
  std::map<std::string, int> link_lines;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (name == nullptr) throw DataError(at_line(source, e->Row()) + "a <link> has no 'name'");
    const auto [it, inserted] = link_lines.emplace(name, e->Row());
    if (!inserted) {
      throw DataError(at_line(source, e->Row()) + "link '" + name +
                      "' is defined twice (first on line " + std::to_string(it->second) + ")");
    }
  }

  return link_lines;
}

// One <joint>: named once, of a known type, between defined links, with full limits if revolute.
XmlJoint read_joint(const TiXmlElement* e, const std::string& source,
                    const std::map<std::string, int>& link_lines,
                    std::map<std::string, int>* joint_lines_out) {
  std::map<std::string, int>& joint_lines = *joint_lines_out;
  XmlJoint joint;
  joint.line = e->Row();
  const std::string where = at_line(source, joint.line);
  const char* name = e->Attribute("name");
  if (name == nullptr) throw DataError(where + "a <joint> has no 'name'");
  joint.name = name;
  const auto [it, inserted] = joint_lines.emplace(joint.name, joint.line);
  if (!inserted) {
    throw DataError(where + "joint '" + joint.name + "' is defined twice (first on line " +
                    std::to_string(it->second) + ")");
  }
  const char* type = e->Attribute("type");
  if (type == nullptr) throw DataError(where + "joint '" + joint.name + "' has no 'type'");
  joint.type = type;
  if (!value_of(joint_types(), joint.type)) {
    throw DataError(where + "joint '" + joint.name + "' has an unknown type '" + joint.type +
                    "' (expected one of " + joined_names(joint_types()) + ")");
  }
  for (const char* role : {"parent", "child"}) {
    const TiXmlElement* link = e->FirstChildElement(role);
    const char* link_name = link ? link->Attribute("link") : nullptr;
    if (link_name == nullptr) {
      throw DataError(where + "joint '" + joint.name + "' has no <" + role + " link=\"...\"/>");
    }
    if (link_lines.count(link_name) == 0) {
      throw DataError(where + "joint '" + joint.name + "': " + role + " link '" + link_name +
                      "' is not defined");
    }
    (std::string(role) == "parent" ? joint.parent : joint.child) = link_name;
  }
  if (joint.type == "revolute") {
    const TiXmlElement* limit = e->FirstChildElement("limit");
    if (limit == nullptr) {
      throw DataError(where + "joint '" + joint.name +
                      "' is revolute but has no <limit>; give lower and upper in radians");
    }
    for (const char* attribute : {"lower", "upper", "effort", "velocity"}) {
      if (limit->Attribute(attribute) != nullptr) continue;
      const bool defaults = std::string(attribute) == "lower" || std::string(attribute) == "upper";
      throw DataError(where + "joint '" + joint.name + "': <limit> has no '" + attribute + "'" +
                      (defaults ? " (urdfdom would read it as 0)" : " (urdfdom requires it)"));
    }
  }
  return joint;
}

// One tree: every link has at most one parent, exactly one has none, all hang off that one.
void check_tree(const std::vector<XmlJoint>& joints, const std::map<std::string, int>& link_lines,
                const std::string& source) {
  std::map<std::string, const XmlJoint*> parent_of;
  for (const XmlJoint& joint : joints) {
    const auto [it, inserted] = parent_of.emplace(joint.child, &joint);
    if (!inserted) {
      throw DataError(at_line(source, joint.line) + "link '" + joint.child +
                      "' is the child of two joints, '" + it->second->name + "' (line " +
                      std::to_string(it->second->line) + ") and '" + joint.name + "'");
    }
  }
  std::vector<std::string> roots;
  for (const auto& [name, line] : link_lines) {
    if (parent_of.count(name) == 0) roots.push_back(name);
  }
  if (roots.empty()) {
    throw DataError(source +
                    ": not a tree: every link has a parent joint (the joints form a loop)");
  }
  if (roots.size() > 1) {
    throw DataError(source + ": not a tree: links " + quoted_list(roots) +
                    " have no parent joint (one root link expected)");
  }
  for (const auto& [name, line] : link_lines) {
    std::set<std::string> seen;
    std::string link = name;
    while (parent_of.count(link)) {
      if (!seen.insert(link).second) {
        throw DataError(at_line(source, line) + "link '" + name +
                        "' is not connected to the root link '" + roots.front() +
                        "' (its joints form a loop)");
      }
      link = parent_of.at(link)->parent;
    }
  }
}

// Structural checks on the XML: the things urdfdom refuses only on stderr, or accepts wrongly.
void check_xml(const std::string& xml, const std::string& source) {
  check_nesting(xml, source);
  TiXmlDocument doc;
  parse_document(xml, source, &doc);
  const TiXmlElement* robot = robot_element(doc, source);
  const std::map<std::string, int> link_lines = link_lines_of(robot, source);
  std::vector<XmlJoint> joints;
  std::map<std::string, int> joint_lines;
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    joints.push_back(read_joint(e, source, link_lines, &joint_lines));
  }
  check_tree(joints, link_lines, source);
}

// Collects what urdfdom reports through console_bridge instead of letting it reach stderr.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      messages_ += (messages_.empty() ? "" : "; ") + text;
    }
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

Pose to_pose(const urdf::Pose& p) {
  Pose X = Pose::Identity();
  X.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

UrdfJoint::Type to_type(int urdf_type) {
  switch (urdf_type) {
    case urdf::Joint::REVOLUTE: return UrdfJoint::Type::kRevolute;
    case urdf::Joint::CONTINUOUS: return UrdfJoint::Type::kContinuous;
    case urdf::Joint::PRISMATIC: return UrdfJoint::Type::kPrismatic;
    case urdf::Joint::FIXED: return UrdfJoint::Type::kFixed;
    case urdf::Joint::FLOATING: return UrdfJoint::Type::kFloating;
    case urdf::Joint::PLANAR: return UrdfJoint::Type::kPlanar;
    default: return UrdfJoint::Type::kUnknown;
  }
}

// A pose urdfdom read: finite, and no farther than kMaxUrdfOffset (1e308 passed urdfdom and
// made Embree abort later).
void check_origin(const Pose& X, const std::string& what) {
  if (!X.matrix().allFinite() || X.translation().norm() > kMaxUrdfOffset) {
    throw DataError(what + ": expected finite xyz within " + std::to_string(int(kMaxUrdfOffset)) +
                    " m and finite rpy");
  }
}

// Element lines by name, for messages about what urdfdom parsed.
std::map<std::string, int> element_lines(const std::string& xml, const char* element) {
  std::map<std::string, int> lines;
  TiXmlDocument doc;
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  const TiXmlElement* robot = doc.RootElement();
  for (const TiXmlElement* e = robot ? robot->FirstChildElement(element) : nullptr; e;
       e = e->NextSiblingElement(element)) {
    if (const char* name = e->Attribute("name")) lines.emplace(name, e->Row());
  }
  return lines;
}

}  // namespace

const char* to_string(UrdfJoint::Type type) {
  return type == UrdfJoint::Type::kUnknown ? "unknown" : name_of(joint_types(), type).c_str();
}

std::string UrdfRobot::where_joint(const std::string& joint_name) const {
  const auto it = joints.find(joint_name);
  return at_line(source, it == joints.end() ? 0 : it->second.line);
}

std::string UrdfRobot::where_link(const std::string& link_name) const {
  const auto it = links.find(link_name);
  return at_line(source, it == links.end() ? 0 : it->second.line);
}

namespace {

// urdfdom's model of the file, or DataError with the reason urdfdom printed.
urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml,
                                                 const std::string& source) {
  urdf::ModelInterfaceSharedPtr model;
  CapturingOutput output;
  {
    // console_bridge's handler is process-wide.
    static std::mutex mutex;
    const std::lock_guard<std::mutex> lock(mutex);
    console_bridge::useOutputHandler(&output);
    model = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
  }
  if (!model) {
    throw DataError(
        source + ": urdfdom refused the file: " +
        (output.messages().empty() ? std::string("no reason given") : output.messages()));
  }
  return model;
}

// A box, cylinder or sphere as a CollisionSolid; none for a mesh (or any other geometry).
std::optional<CollisionSolid> primitive_solid(const urdf::Geometry& geometry) {
  CollisionSolid solid;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      solid.kind = CollisionSolid::Kind::kBox;
      solid.size = Vec3(box.dim.x, box.dim.y, box.dim.z);
      return solid;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      solid.kind = CollisionSolid::Kind::kCylinder;
      solid.size = Vec3(cylinder.radius, cylinder.radius, cylinder.length);
      return solid;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      solid.kind = CollisionSolid::Kind::kSphere;
      solid.size = Vec3::Constant(sphere.radius);
      return solid;
    }
    default: return std::nullopt;
  }
}

UrdfLink link_of(const std::string& name, const urdf::Link& link, int line,
                 const std::string& source) {
  UrdfLink out;
  out.name = name;
  out.line = line;
  std::vector<urdf::CollisionSharedPtr> collisions = link.collision_array;
  if (collisions.empty() && link.collision) collisions.push_back(link.collision);
  for (const auto& collision : collisions) {
    if (!collision || !collision->geometry) continue;
    std::optional<CollisionSolid> solid = primitive_solid(*collision->geometry);
    if (!solid) {
      out.has_mesh_collision = true;
      continue;
    }
    solid->X_LS = to_pose(collision->origin);
    const std::string where = at_line(source, out.line) + "link '" + name + "': collision ";
    if (!(solid->size.minCoeff() > 0) || !solid->size.allFinite()) {
      throw DataError(where +
                      "geometry needs positive finite sizes (box size, cylinder radius "
                      "and length, sphere radius)");
    }
    check_origin(solid->X_LS, where + "origin");
    out.collision.push_back(*solid);
  }
  return out;
}

UrdfJoint joint_of(const std::string& name, const urdf::Joint& joint, int line,
                   const std::string& source) {
  UrdfJoint out;
  out.name = name;
  out.type = to_type(joint.type);
  out.parent = joint.parent_link_name;
  out.child = joint.child_link_name;
  out.origin = to_pose(joint.parent_to_joint_origin_transform);
  out.axis = Vec3(joint.axis.x, joint.axis.y, joint.axis.z);
  if (joint.limits) {
    out.lower = joint.limits->lower;
    out.upper = joint.limits->upper;
  }
  out.line = line;
  const std::string where = at_line(source, out.line) + "joint '" + name + "': ";
  check_origin(out.origin, where + "origin");
  const bool moves = out.type == UrdfJoint::Type::kRevolute ||
                     out.type == UrdfJoint::Type::kContinuous ||
                     out.type == UrdfJoint::Type::kPrismatic;
  if (moves && !out.axis.allFinite()) {  // a zero axis is refused by the model, by name
    throw DataError(where + "expected an axis of three finite numbers");
  }
  if (!std::isfinite(out.lower) || !std::isfinite(out.upper)) {
    throw DataError(where + "<limit> lower and upper must be finite numbers of radians");
  }
  return out;
}

}  // namespace

UrdfRobot parse_urdf(const std::string& xml, const std::string& source) {
  check_xml(xml, source);
  const urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(xml, source);
  UrdfRobot robot;
  robot.source = source;
  robot.name = model->getName();
  robot.root = model->getRoot() ? model->getRoot()->name : "";
  const auto link_lines = element_lines(xml, "link");
  const auto joint_lines = element_lines(xml, "joint");
  const auto line_of = [](const auto& lines, const std::string& name) {
    const auto it = lines.find(name);
    return it == lines.end() ? 0 : it->second;
  };
  for (const auto& [name, link] : model->links_) {
    robot.links.emplace(name, link_of(name, *link, line_of(link_lines, name), source));
  }
  for (const auto& [name, joint] : model->joints_) {
    UrdfJoint out = joint_of(name, *joint, line_of(joint_lines, name), source);
    robot.parent_joint[out.child] = name;
    robot.joints.emplace(name, std::move(out));
  }
  return robot;
}

}  // namespace sfnn::robot::internal
