#include "mesh_writer.h"

#include "../common/error.h"
#include "detail/file_names.h"

#include <charconv>
#include <fstream>

namespace graspkit::io {
namespace {

using geometry::Triangle;
using geometry::Vec3;

class TextBuffer {
 public:
  TextBuffer& operator<<(double x) {
    char buf[32];
    const auto result = std::to_chars(buf, buf + sizeof buf, x);  // shortest round-trip form
    text_.append(buf, result.ptr);
    return *this;
  }
  TextBuffer& operator<<(long long x) {
    char buf[24];
    const auto result = std::to_chars(buf, buf + sizeof buf, x);
    text_.append(buf, result.ptr);
    return *this;
  }
  TextBuffer& operator<<(std::int32_t x) { return *this << (long long)x; }
  TextBuffer& operator<<(std::size_t x) { return *this << (long long)x; }
  TextBuffer& operator<<(const char* s) {
    text_ += s;
    return *this;
  }
  TextBuffer& operator<<(const Vec3& v) { return *this << v.x() << " " << v.y() << " " << v.z(); }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

void write_stl(TextBuffer& out, const geometry::TriangleMesh& mesh) {
  out << "solid graspkit\n";
  for (const Triangle& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    Vec3 n = (b - a).cross(c - a);
    if (n.norm() > 0) n.normalize();
    out << "facet normal " << n << "\n outer loop\n";
    for (const Vec3* p : {&a, &b, &c}) out << "  vertex " << *p << "\n";
    out << " endloop\nendfacet\n";
  }
  out << "endsolid graspkit\n";
}

}  // namespace

std::string format_mesh(const geometry::TriangleMesh& mesh, const std::string& format) {
  TextBuffer out;
  if (format == "off") {
    out << "OFF\n" << mesh.vertices.size() << " " << mesh.triangles.size() << " 0\n";
    for (const Vec3& v : mesh.vertices) out << v << "\n";
    for (const Triangle& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  } else if (format == "obj") {
    for (const Vec3& v : mesh.vertices) out << "v " << v << "\n";
    for (const Triangle& t : mesh.triangles)
      out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  } else if (format == "ply") {
    out << "ply\nformat ascii 1.0\ncomment written by graspkit\nelement vertex " << mesh.vertices.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh.triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& v : mesh.vertices) out << v << "\n";
    for (const Triangle& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  } else if (format == "stl") {
    write_stl(out, mesh);
  } else {
    throw Error("cannot write format '" + format + "' (use .off, .obj, .ply or .stl)");
  }
  return out.take();
}

void write_mesh(const std::string& path, const geometry::TriangleMesh& mesh) {
  try {
    const std::string text = format_mesh(mesh, detail::lower_extension(path));
    std::ofstream file(path, std::ios::binary);
    if (!file) throw Error("cannot open for writing");
    file.write(text.data(), std::streamsize(text.size()));
    if (!file) throw Error("write failed");
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

}  // namespace graspkit::io
