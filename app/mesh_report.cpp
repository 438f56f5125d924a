#include "mesh_report.h"

#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/mesh_repair.h>

#include <cstdio>
#include <sstream>

namespace graspkit::app {
namespace {

json json_rows(const Eigen::Matrix3d& m) {
  return json::array({json_vector(m.row(0).transpose()), json_vector(m.row(1).transpose()),
                      json_vector(m.row(2).transpose())});
}

}  // namespace

json json_vector(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json mesh_report(const geometry::TriangleMesh& mesh) {
  const geometry::ValidityReport v = geometry::check_validity(mesh);
  const geometry::BoundingBox box = geometry::bounding_box(mesh);
  json j;
  j["triangles"] = mesh.triangles.size();
  j["vertices"] = mesh.vertices.size();
  j["closed"] = v.closed;
  j["manifold"] = v.manifold();
  j["outward"] = v.outward;
  j["edge_manifold"] = v.edge_manifold;
  j["vertex_manifold"] = v.vertex_manifold;
  j["oriented"] = v.oriented;
  j["boundary_edges"] = v.boundary_edges;
  j["non_manifold_edges"] = v.non_manifold_edges;
  j["non_manifold_vertices"] = v.non_manifold_vertices;
  j["degenerate_faces"] = v.degenerate_faces;
  j["self_intersections"] = v.self_intersections;
  j["components"] = v.components;
  j["euler_characteristic"] = v.euler_characteristic;
  j["genus"] = v.genus ? json(*v.genus) : json(nullptr);
  j["area"] = geometry::surface_area(mesh);
  j["bbox"] = {{"min", json_vector(box.min)}, {"max", json_vector(box.max)}};

  json warnings = json::array();
  for (const char* key : {"volume", "center_of_mass", "inertia", "principal_moments", "principal_axes"})
    j[key] = nullptr;
  if (!v.closed) {
    warnings.push_back(
        "open surface (" + std::to_string(v.boundary_edges) +
        " boundary edges): it bounds no volume, so no mass properties are given; try `repair`");
  } else {
    geometry::MassProperties mp = geometry::mass_properties(mesh);
    if (mp.volume < 0) {
      warnings.push_back("inward-oriented surface: mass properties computed with the orientation reversed");
      mp.volume = -mp.volume;
      mp.inertia = -mp.inertia;
    }
    if (!v.is_solid())
      warnings.push_back(
          "closed but not a clean solid (non-manifold, misoriented or self-intersecting): the volume "
          "integrals count "
          "overlapping regions by their winding number; try `repair`");
    if (mp.volume > 0) {
      const geometry::PrincipalFrame frame = geometry::principal_frame(mp.inertia);
      j["volume"] = mp.volume;
      j["center_of_mass"] = json_vector(mp.center_of_mass);
      j["inertia"] = json_rows(mp.inertia);
      j["principal_moments"] = json_vector(frame.moments);
      j["principal_axes"] = json_rows(frame.axes.transpose());
    } else {
      warnings.push_back("the enclosed volume is zero");
    }
  }
  if (v.degenerate_faces > 0)
    warnings.push_back(std::to_string(v.degenerate_faces) + " degenerate (zero-area) triangles");
  j["warnings"] = warnings;
  return j;
}

std::string format_mesh_report(const json& r) {
  std::ostringstream out;
  auto number = [](const json& x) {
    if (x.is_null()) return std::string("-");
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", x.get<double>());
    return std::string(buf);
  };
  auto vec = [&](const json& x) {
    if (x.is_null()) return std::string("-");
    return number(x[0]) + "  " + number(x[1]) + "  " + number(x[2]);
  };
  auto yes = [](const json& x) { return x.get<bool>() ? "yes" : "no"; };
  out << "triangles          " << r["triangles"] << "\n"
      << "vertices           " << r["vertices"] << "\n"
      << "closed             " << yes(r["closed"]) << " (" << r["boundary_edges"] << " boundary edges)\n"
      << "manifold           " << yes(r["manifold"]) << " (" << r["non_manifold_edges"]
      << " non-manifold edges, " << r["non_manifold_vertices"] << " non-manifold vertices)\n"
      << "outward            " << yes(r["outward"]) << "\n"
      << "degenerate faces   " << r["degenerate_faces"] << "\n"
      << "self-intersections " << r["self_intersections"] << "\n"
      << "components         " << r["components"] << "\n"
      << "genus              " << (r["genus"].is_null() ? std::string("-") : r["genus"].dump()) << "\n"
      << "area               " << number(r["area"]) << " m^2\n"
      << "volume             " << number(r["volume"]) << " m^3\n"
      << "centre of mass     " << vec(r["center_of_mass"]) << " m\n"
      << "principal moments  " << vec(r["principal_moments"]) << " m^5 (density 1)\n";
  if (!r["principal_axes"].is_null())
    for (int i = 0; i < 3; ++i) out << "  axis " << i << "           " << vec(r["principal_axes"][i]) << "\n";
  out << "bbox               " << vec(r["bbox"]["min"]) << "  ..  " << vec(r["bbox"]["max"]) << " m\n";
  for (const auto& w : r["warnings"]) out << "warning: " << w.get<std::string>() << "\n";
  return out.str();
}

io::LoadedMesh MeshInput::load() const {
  io::ReadOptions options;
  options.units = io::parse_units(units);
  return io::read_mesh(path, options);
}

geometry::TriangleMesh cleaned_solid(geometry::TriangleMesh mesh, json& report) {
  geometry::ValidityOptions fast;
  fast.check_self_intersections = false;
  const geometry::ValidityReport v = geometry::check_validity(mesh, fast);
  report = nullptr;
  if (v.closed && v.manifold() && v.outward && v.degenerate_faces == 0) return mesh;
  geometry::RepairReport changes;
  mesh = geometry::repair_mesh(std::move(mesh), {}, changes);
  report = {{"collapsed_faces_removed", changes.collapsed_faces_removed},
            {"duplicate_faces_removed", changes.duplicate_faces_removed},
            {"degenerate_faces_removed", changes.degenerate_faces_removed},
            {"non_manifold_vertices_split", changes.non_manifold_vertices_split},
            {"holes_filled", changes.holes_filled},
            {"reoriented", changes.reoriented}};
  return mesh;
}

}  // namespace graspkit::app
