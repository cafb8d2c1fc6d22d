#include "world/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/yaml_writer.h"

namespace sfnn::world {
namespace {

struct KindName {
  PartKind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {
    {PartKind::kWallPlate, "wall_plate"},   {PartKind::kLBeam, "l_beam"},
    {PartKind::kRivets, "rivets"},          {PartKind::kManholePlate, "manhole_plate"},
    {PartKind::kManholeRim, "manhole_rim"}, {PartKind::kOther, "other"},
};

std::vector<double> to_list(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

const char* to_string(PartKind kind) {
  for (const auto& entry : kKindNames) {
    if (entry.kind == kind) return entry.name;
  }
  return "other";
}

PartKind part_kind_from_string(const std::string& name) {
  for (const auto& entry : kKindNames) {
    if (name == entry.name) return entry.kind;
  }
  throw std::invalid_argument("unknown part kind '" + name + "'");
}

std::vector<std::string> part_kind_names() {
  std::vector<std::string> names;
  for (const auto& entry : kKindNames) names.emplace_back(entry.name);
  return names;
}

bool GtPlane::contains(const Vec3& p, double tolerance) const {
  if (std::abs(signed_distance(p)) > tolerance) return false;
  const Vec3 d = p - centre;
  return std::abs(d.dot(u_axis)) <= half_size.x() + tolerance &&
         std::abs(d.dot(v_axis)) <= half_size.y() + tolerance;
}

bool is_face_of(const GtPlane& plane, const GtManhole& manhole) {
  return std::abs(plane.normal.dot(manhole.normal)) > 0.99 &&
         std::abs(plane.signed_distance(manhole.centre)) < 0.1;
}

const Part* GroundTruth::part(int id) const {
  if (id < 1 || id > static_cast<int>(parts.size())) return nullptr;
  return &parts[static_cast<std::size_t>(id - 1)];
}

const GtPlane* GroundTruth::plane(int id) const {
  for (const auto& p : planes) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

int GroundTruth::add_part(const std::string& name, PartKind kind, std::optional<GtPlane> plane) {
  const int id = static_cast<int>(parts.size()) + 1;
  if (id > 65535) throw std::length_error("more than 65535 parts in one scene");
  Part part;
  part.id = id;
  part.name = name;
  part.kind = kind;
  if (plane) {
    plane->id = id;
    part.plane_id = id;
    planes.push_back(*plane);
  }
  parts.push_back(part);
  return id;
}

std::string ground_truth_to_yaml(const GroundTruth& truth) {
  YamlWriter out;
  out.begin_map().key("ground_truth").begin_map();
  out.key("parts").begin_list();
  for (const auto& part : truth.parts) {
    out.begin_map().key("id").value(part.id).key("name").value(part.name);
    out.key("kind").value(to_string(part.kind));
    if (const GtPlane* plane = truth.plane(part.plane_id)) {
      out.key("plane").begin_map();
      out.key("normal").numbers(to_list(plane->normal));
      out.key("offset").value(plane->offset);
      out.key("centre").numbers(to_list(plane->centre));
      out.key("u_axis").numbers(to_list(plane->u_axis));
      out.key("half_size").numbers({plane->half_size.x(), plane->half_size.y()});
      out.key("area").value(plane->area);
      out.end_map();
    }
    out.end_map();
  }
  out.end_list();
  if (truth.tunnel) {
    const GtTunnel& t = *truth.tunnel;
    out.key("tunnel").begin_map();
    out.key("axis").numbers(to_list(t.axis));
    out.key("centre").numbers(to_list(t.centre));
    out.key("width_axis").numbers(to_list(t.width_axis));
    out.key("width").value(t.width).key("height").value(t.height).key("length").value(t.length);
    out.end_map();
  }
  if (!truth.manholes.empty()) {
    out.key("manholes").begin_list();
    for (const auto& m : truth.manholes) {
      out.begin_map();
      out.key("plate").value(m.plate_plane_id);
      out.key("centre").numbers(to_list(m.centre));
      out.key("normal").numbers(to_list(m.normal));
      out.key("major_axis").numbers(to_list(m.major_axis));
      out.key("semi_axes").numbers({m.semi_major, m.semi_minor});
      out.end_map();
    }
    out.end_list();
  }
  out.end_map().end_map();
  return out.str();
}

namespace {

GtPlane read_gt_plane(const ConfigNode& node) {
  const MapReader p(node);
  GtPlane gt;
  gt.normal = p.unit_vec3("normal");
  gt.offset = p.number("offset", NumberRule::any("metres"));
  gt.centre = p.vec3("centre", NumberRule::any("metres"));
  gt.u_axis = p.unit_vec3("u_axis");
  if (std::abs(gt.u_axis.dot(gt.normal)) > 1e-3) {
    p.get("u_axis").fail("expected a unit vector in the plane (perpendicular to 'normal')");
  }
  gt.v_axis = gt.normal.cross(gt.u_axis).normalized();
  const auto half = p.numbers("half_size", NumberRule::positive("metres"), 2);
  gt.half_size = Vec2(half[0], half[1]);
  gt.area = p.number_or("area", NumberRule::positive("square metres"), 4.0 * half[0] * half[1]);
  if (std::abs(gt.signed_distance(gt.centre)) > 1e-3) {
    p.get("centre").fail("expected a point on the plane (normal . centre = offset)");
  }
  p.finish();
  return gt;
}

// One entry of `parts`, added to `truth`; ids run 1, 2, 3, ... in order.
void read_gt_part(const ConfigNode& node, GroundTruth& truth) {
  const MapReader part(node);
  const std::int64_t id = part.integer("id", NumberRule::positive_integer("part id"));
  if (id != static_cast<std::int64_t>(truth.parts.size()) + 1) {
    part.get("id").fail("expected part ids 1, 2, 3, ... in order, got " + std::to_string(id));
  }
  const std::string name = part.string("name");
  const PartKind kind = part_kind_from_string(part.choice("kind", part_kind_names()));
  std::optional<GtPlane> plane;
  if (const auto plane_node = part.find("plane")) plane = read_gt_plane(*plane_node);
  part.finish();
  truth.add_part(name, kind, plane);
}

GtTunnel read_gt_tunnel(const ConfigNode& node) {
  const MapReader t(node);
  GtTunnel tunnel;
  tunnel.axis = t.unit_vec3("axis");
  tunnel.centre = t.vec3("centre", NumberRule::any("metres"));
  tunnel.width_axis = t.unit_vec3("width_axis");
  tunnel.width = t.number("width", NumberRule::positive("metres"));
  tunnel.height = t.number("height", NumberRule::positive("metres"));
  tunnel.length = t.number("length", NumberRule::positive("metres"));
  t.finish();
  return tunnel;
}

GtManhole read_gt_manhole(const ConfigNode& node, const GroundTruth& truth) {
  const MapReader m(node);
  GtManhole manhole;
  manhole.plate_plane_id = m.int_value("plate", NumberRule::positive_integer("plane id"));
  if (!truth.plane(manhole.plate_plane_id)) {
    m.get("plate").fail("expected the id of a part with a plane");
  }
  manhole.centre = m.vec3("centre", NumberRule::any("metres"));
  manhole.normal = m.unit_vec3("normal");
  manhole.major_axis = m.unit_vec3("major_axis");
  const auto axes = m.numbers("semi_axes", NumberRule::positive("metres"), 2);
  manhole.semi_major = axes[0];
  manhole.semi_minor = axes[1];
  if (axes[1] > axes[0]) m.get("semi_axes").fail("expected [semi_major, semi_minor], major first");
  m.finish();
  return manhole;
}

}  // namespace

GroundTruth read_ground_truth(const ConfigNode& root) {
  const MapReader map(read_section(root, "ground_truth"));
  GroundTruth truth;
  for (const ConfigNode& node : map.get("parts", "a list of parts").elements()) {
    read_gt_part(node, truth);
  }
  if (const auto tunnel_node = map.find("tunnel")) truth.tunnel = read_gt_tunnel(*tunnel_node);
  if (const auto manholes = map.find("manholes")) {
    for (const ConfigNode& node : manholes->elements()) {
      truth.manholes.push_back(read_gt_manhole(node, truth));
    }
  }
  map.finish();
  return truth;
}

void label_mesh_by_planes(TriangleMesh& mesh, GroundTruth& truth, double tolerance) {
  int other_id = -1;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    // The plane that holds all three vertices, the closest one where planes nearly coincide.
    int label = -1;
    double best = tolerance;
    for (const GtPlane& plane : truth.planes) {
      double worst_vertex = 0.0;
      for (const std::uint32_t v : mesh.triangles[t]) {
        const Vec3 p = mesh.vertices[v].cast<double>();
        worst_vertex = plane.contains(p, tolerance)
                           ? std::max(worst_vertex, std::abs(plane.signed_distance(p)))
                           : std::numeric_limits<double>::infinity();
      }
      if (worst_vertex <= best) {
        best = worst_vertex;
        label = plane.id;
      }
    }
    if (label < 0) {
      if (other_id < 0) other_id = truth.add_part("unlabelled", PartKind::kOther);
      label = other_id;
    }
    mesh.triangle_part[t] = static_cast<std::uint16_t>(label);
  }
}

}  // namespace sfnn::world
