// The self-contained page of a plan (SPEC §12): the scene as JSON inside the page (meshes as base64 float32
// positions and uint32 indices: compact, and exact enough for a picture), and the viewer script (three.js
// bundled, io/viewer/) inline, so the file opens from disk with nothing fetched.
#include "scene_writer.h"

#include "../common/error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <strings.h>

#ifndef GRASPKIT_VIEWER_SOURCE_DIR
#define GRASPKIT_VIEWER_SOURCE_DIR ""
#endif
#ifndef GRASPKIT_VIEWER_INSTALL_DIR
#define GRASPKIT_VIEWER_INSTALL_DIR ""
#endif

namespace graspkit::io {
namespace {

namespace fs = std::filesystem;

std::string base64(const void* data, std::size_t size) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const unsigned a = bytes[i], b = i + 1 < size ? bytes[i + 1] : 0, c = i + 2 < size ? bytes[i + 2] : 0;
    out += digits[a >> 2];
    out += digits[((a & 3) << 4) | (b >> 4)];
    out += i + 1 < size ? digits[((b & 15) << 2) | (c >> 6)] : '=';
    out += i + 2 < size ? digits[c & 63] : '=';
  }
  return out;
}

// The viewer script: $GRASPKIT_VIEWER, then the source tree's io/viewer, then the installed
// share/graspkit/viewer.
std::string viewer_script() {
  std::vector<fs::path> candidates;
  if (const char* given = std::getenv("GRASPKIT_VIEWER")) candidates.emplace_back(given);
  for (const char* dir : {GRASPKIT_VIEWER_SOURCE_DIR, GRASPKIT_VIEWER_INSTALL_DIR})
    if (*dir) candidates.push_back(fs::path(dir) / "graspkit_viewer.js");
  for (const fs::path& file : candidates) {
    std::ifstream in(file, std::ios::binary);
    if (!in) continue;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  throw Error("cannot find the viewer script graspkit_viewer.js (set GRASPKIT_VIEWER)");
}

// A distinct, saturated colour for grasp k (golden-angle hues), none near the object's tan or the table's
// grey.
std::array<float, 3> grasp_color(std::size_t k) {
  const double hue = std::fmod(0.58 + 0.381966 * double(k), 1.0), s = 0.75, v = 0.85;
  const double h6 = hue * 6, f = h6 - std::floor(h6), p = v * (1 - s), q = v * (1 - s * f),
               t = v * (1 - s * (1 - f));
  switch (int(h6) % 6) {
    case 0:
      return {float(v), float(t), float(p)};
    case 1:
      return {float(q), float(v), float(p)};
    case 2:
      return {float(p), float(v), float(t)};
    case 3:
      return {float(p), float(q), float(v)};
    case 4:
      return {float(t), float(p), float(v)};
    default:
      return {float(v), float(p), float(q)};
  }
}

// Inside a script element only "</script" ends it: written "<\/script" (the same string in JS and in JSON).
std::string escaped_for_script(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 7 < text.size() && text[i + 1] == '/' &&
        strncasecmp(text.c_str() + i + 2, "script", 6) == 0)
      out += '\\';
  }
  return out;
}

std::string escaped_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

// A mesh as the page stores it: base64 of float32 positions and uint32 indices.
nlohmann::json mesh_json(const geometry::TriangleMesh& mesh) {
  std::vector<float> positions;
  positions.reserve(3 * mesh.vertices.size());
  for (const geometry::Vec3& v : mesh.vertices)
    for (int i = 0; i < 3; ++i) positions.push_back(float(v[i]));
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) indices.push_back(std::uint32_t(t[i]));
  return {{"positions", base64(positions.data(), positions.size() * sizeof(float))},
          {"indices", base64(indices.data(), indices.size() * sizeof(std::uint32_t))}};
}

}  // namespace

namespace {

// The page's data: the grasps with their contacts, the groups (posed shapes, a shared shape once) and shapes.
nlohmann::json scene_json(const std::vector<SceneGroup>& groups, const SceneNotes& notes) {
  using json = nlohmann::json;
  json scene = {
      {"title", notes.title}, {"mu", notes.mu}, {"groups", json::array()}, {"grasps", json::array()}};
  for (std::size_t k = 0; k < notes.grasps.size(); ++k) {
    const SceneGrasp& g = notes.grasps[k];
    json contacts = json::array();
    for (const auto& c : g.contacts)
      contacts.push_back(
          {{"position", {c[0].x(), c[0].y(), c[0].z()}}, {"normal", {c[1].x(), c[1].y(), c[1].z()}}});
    const auto color = grasp_color(k);
    scene["grasps"].push_back({{"label", g.label},
                               {"epsilon", g.epsilon},
                               {"contacts", contacts},
                               {"color", {color[0], color[1], color[2]}}});
  }
  json shapes = json::array();
  std::map<const geometry::TriangleMesh*, std::size_t> shape_index;
  for (const SceneGroup& group : groups) {
    int grasp = -1;
    for (std::size_t k = 0; k < notes.grasps.size() && grasp < 0; ++k)
      if (!notes.grasps[k].prefix.empty() && group.name.rfind(notes.grasps[k].prefix, 0) == 0) grasp = int(k);
    if (group.mesh.triangles.empty()) continue;
    // A shared shape goes into the page once; its groups give their pose (4x4, column-major as three.js reads
    // it).
    const geometry::TriangleMesh& mesh = group.shape ? *group.shape : group.mesh;
    json entry = {{"name", group.name},
                  {"kind", group.name == "object"            ? "object"
                           : group.name.rfind("env", 0) == 0 ? "env"
                                                             : "hand"},
                  {"grasp", grasp}};
    const std::array<float, 3> color =
        grasp >= 0 ? grasp_color(std::size_t(grasp)) : group.color;  // hand and arm
    entry["color"] = {color[0], color[1], color[2]};
    if (group.shape) {
      auto [it, added] = shape_index.emplace(group.shape, shapes.size());
      if (added) shapes.push_back(mesh_json(mesh));
      entry["shape"] = it->second;
      json matrix = json::array();
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) matrix.push_back(group.pose.matrix()(r, c));
      entry["matrix"] = matrix;
    } else {
      entry["shape"] = shapes.size();
      shapes.push_back(mesh_json(mesh));
    }
    scene["groups"].push_back(entry);
  }
  scene["shapes"] = shapes;
  return scene;
}

}  // namespace

std::string html_scene(const std::vector<SceneGroup>& groups, const SceneNotes& notes) {
  const nlohmann::json scene = scene_json(groups, notes);
  const std::string title = notes.title.empty() ? "graspkit" : notes.title;
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
       << escaped_html(title)
       << "</title>\n<style>\n"
          "html, body { margin: 0; height: 100%; font: 14px/1.4 system-ui, sans-serif; background: #f4f4f0; "
          "}\n"
          "#view { position: absolute; left: 0; top: 0; right: 300px; bottom: 0; }\n"
          "#panel { position: absolute; top: 0; right: 0; width: 300px; bottom: 0; overflow: auto; padding: "
          "12px;\n"
          "  box-sizing: border-box; background: #fff; border-left: 1px solid #ddd; }\n"
          "#panel h1 { font-size: 15px; margin: 0 0 8px; overflow-wrap: anywhere; } #panel p { color: #555; "
          "margin: 6px 0; }\n"
          "#grasps { list-style: none; padding: 0; margin: 8px 0; }\n"
          ".graspkit-grasp { padding: 4px 6px; cursor: pointer; border-radius: 4px; }\n"
          ".graspkit-grasp:hover { background: #eef; } .graspkit-grasp.selected { background: #dde; }\n"
          ".swatch { display: inline-block; width: 10px; height: 10px; margin-right: 6px; border-radius: "
          "2px; }\n"
          "</style>\n</head>\n<body>\n<div id=\"view\"></div>\n<div id=\"panel\">\n<h1>"
       << escaped_html(title)
       << "</h1>\n<p>Click a grasp to show it alone, again to show all. Drag to orbit, right-drag to pan, "
          "wheel to zoom.</p>\n<ol id=\"grasps\"></ol>\n<p>Units: metres. ε: Ferrari–Canny quality (torques "
          "over the largest distance from the centre of mass to the surface). Cones: friction cones at the "
          "contacts (half-angle atan μ, μ = "
       << notes.mu << ").</p>\n</div>\n<script id=\"graspkit-scene\" type=\"application/json\">"
       << escaped_for_script(scene.dump()) << "</script>\n<script>" << escaped_for_script(viewer_script())
       << "</script>\n</body>\n</html>\n";
  return page.str();
}

}  // namespace graspkit::io
