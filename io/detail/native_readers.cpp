#include "native_readers.h"

#include "../../common/error.h"
#include "text_scan.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace graspkit::io::detail {
namespace {

using geometry::Vec3;

[[noreturn]] void fail_at_line(std::size_t line, const std::string& what) {
  throw Error("line " + std::to_string(line) + ": " + what);
}

void add_fan(RawMesh& mesh, const std::vector<long long>& polygon) {
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
}

bool read_vec3(Tokens& tokens, Vec3& v) {
  return parse_number(tokens.next(), v.x()) && parse_number(tokens.next(), v.y()) &&
         parse_number(tokens.next(), v.z());
}

// ---------------------------------------------------------------------------------------------------- OBJ
// ----

// "7", "7/1", "7//3", "-2/1/1": the position index, resolved against the vertices read so far (1-based,
// negative counting back from the last).
bool parse_obj_index(std::string_view token, std::size_t vertex_count, long long& index) {
  token = token.substr(0, token.find('/'));
  long long i = 0;
  if (!parse_number(token, i) || i == 0) return false;
  index = i > 0 ? i - 1 : (long long)vertex_count + i;
  return true;
}

}  // namespace

RawMesh read_obj(std::string_view text) {
  RawMesh mesh;
  Lines lines(text);
  std::string_view line;
  std::vector<long long> polygon;
  while (lines.next(line)) {
    Tokens tokens(line);
    const std::string_view keyword = tokens.next();
    if (keyword == "v") {
      Vec3 v;
      if (!read_vec3(tokens, v)) fail_at_line(lines.number(), "a vertex needs three numbers");
      mesh.vertices.push_back(v);
    } else if (keyword == "f") {
      polygon.clear();
      for (std::string_view t = tokens.next(); !t.empty(); t = tokens.next()) {
        long long index;
        if (!parse_obj_index(t, mesh.vertices.size(), index))
          fail_at_line(lines.number(), "bad face index '" + std::string(t) + "'");
        polygon.push_back(index);
      }
      if (polygon.size() < 3) fail_at_line(lines.number(), "a face needs at least three vertices");
      add_fan(mesh, polygon);
    }
    // Everything else (vt, vn, o, g, s, usemtl, mtllib, l, p, comments) carries nothing graspkit uses.
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------------------- OFF
// ----

RawMesh read_off(std::string_view text) {
  RawMesh mesh;
  Lines lines(text);
  std::string_view line;
  // The next line with content, comments removed.
  auto content = [&]() -> std::string_view {
    while (lines.next(line)) {
      line = line.substr(0, line.find('#'));
      if (!Tokens(line).at_end()) return line;
    }
    throw Error("unexpected end of file after line " + std::to_string(lines.number()));
  };
  Tokens header(content());
  const std::string_view magic = header.next();
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF")
    throw Error("not an OFF file (no OFF header)");
  if (header.at_end()) header = Tokens(content());  // the counts may share the OFF line
  long long nv = 0, nf = 0;
  if (!parse_number(header.next(), nv) || !parse_number(header.next(), nf) || nv < 0 || nf < 0)
    fail_at_line(lines.number(), "bad vertex and face counts");
  if (nv > (long long)text.size() / 6 + 1 || nf > (long long)text.size() / 6 + 1)
    fail_at_line(lines.number(), "counts larger than the file can hold");
  mesh.vertices.reserve(nv);
  for (long long i = 0; i < nv; ++i) {
    Tokens tokens(content());
    Vec3 v;
    if (!read_vec3(tokens, v)) fail_at_line(lines.number(), "a vertex needs three numbers");
    mesh.vertices.push_back(v);
  }
  std::vector<long long> polygon;
  for (long long i = 0; i < nf; ++i) {
    Tokens tokens(content());
    long long n = 0;
    if (!parse_number(tokens.next(), n) || n < 3)
      fail_at_line(lines.number(), "a face needs at least three vertices");
    if (n > (long long)line.size())
      fail_at_line(lines.number(), "a face of more vertices than its line holds");
    polygon.resize(n);
    for (long long& index : polygon)
      if (!parse_number(tokens.next(), index)) fail_at_line(lines.number(), "bad face index");
    add_fan(mesh, polygon);
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------------------- PLY
// ----
namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

PlyType ply_type(std::string_view name, std::size_t line) {
  if (name == "char" || name == "int8") return PlyType::int8;
  if (name == "uchar" || name == "uint8") return PlyType::uint8;
  if (name == "short" || name == "int16") return PlyType::int16;
  if (name == "ushort" || name == "uint16") return PlyType::uint16;
  if (name == "int" || name == "int32") return PlyType::int32;
  if (name == "uint" || name == "uint32") return PlyType::uint32;
  if (name == "float" || name == "float32") return PlyType::float32;
  if (name == "double" || name == "float64") return PlyType::float64;
  fail_at_line(line, "unknown PLY type '" + std::string(name) + "'");
}

std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    default:
      return 8;
  }
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;
  bool is_list = false;
  PlyType count_type = PlyType::uint8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

// Reads values in the body, ascii or binary, with bounds checks.
class PlyBody {
 public:
  PlyBody(std::string_view body, int format) : body_(body), tokens_(body, true), format_(format) {}

  double read(PlyType type) {
    if (format_ == 0) {
      double value;
      if (!parse_number(tokens_.next(), value)) throw Error("PLY body: bad or missing number");
      return value;
    }
    const std::size_t n = ply_size(type);
    if (pos_ + n > body_.size()) throw Error("PLY body truncated at byte " + std::to_string(pos_));
    unsigned char b[8];
    std::memcpy(b, body_.data() + pos_, n);
    pos_ += n;
    if (format_ == 2)  // big endian
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (type) {
      case PlyType::int8: {
        std::int8_t v;
        std::memcpy(&v, b, 1);
        return v;
      }
      case PlyType::uint8:
        return b[0];
      case PlyType::int16: {
        std::int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::uint16: {
        std::uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::int32: {
        std::int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::uint32: {
        std::uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::float32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      default: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
  }

 private:
  std::string_view body_;
  Tokens tokens_;
  int format_;  // 0 ascii, 1 little endian, 2 big endian
  std::size_t pos_ = 0;
};

bool is_whole_count(double x) { return x >= 0 && x <= 1e6 && x == (long long)x; }

// The header's elements and their properties; `format` 0 ascii, 1 little-endian, 2 big-endian binary.
std::vector<PlyElement> read_ply_header(std::string_view header, int& format) {
  format = -1;
  std::vector<PlyElement> elements;
  Lines lines(header);
  std::string_view line;
  while (lines.next(line)) {
    Tokens tokens(line);
    const std::string_view keyword = tokens.next();
    if (keyword == "format") {
      const std::string_view f = tokens.next();
      format = f == "ascii" ? 0 : f == "binary_little_endian" ? 1 : f == "binary_big_endian" ? 2 : -1;
      if (format < 0) fail_at_line(lines.number(), "unknown PLY format '" + std::string(f) + "'");
    } else if (keyword == "element") {
      PlyElement e;
      e.name = std::string(tokens.next());
      if (!parse_number(tokens.next(), e.count) || e.count < 0)
        fail_at_line(lines.number(), "bad element count");
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) fail_at_line(lines.number(), "property before any element");
      PlyProperty p;
      std::string_view type = tokens.next();
      if (type == "list") {
        p.is_list = true;
        p.count_type = ply_type(tokens.next(), lines.number());
        type = tokens.next();
      }
      p.type = ply_type(type, lines.number());
      p.name = std::string(tokens.next());
      elements.back().properties.push_back(p);
    }
  }
  if (format < 0) throw Error("PLY header has no format line");
  return elements;
}

// One element's records from `body` into `mesh`: vertices' x, y, z and faces' vertex indices; the rest is
// read past.
void read_ply_element(const PlyElement& e, PlyBody& body, RawMesh& mesh) {
  const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
  int xyz[3] = {-1, -1, -1};
  for (std::size_t k = 0; k < e.properties.size(); ++k) {
    const std::string& n = e.properties[k].name;
    if (n == "x" || n == "y" || n == "z") {
      xyz[n[0] - 'x'] = int(k);
      if (e.properties[k].type == PlyType::float32) mesh.single_precision = true;
    }
  }
  if (is_vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
    throw Error("PLY vertex element lacks x, y or z");
  std::vector<long long> polygon;
  for (long long i = 0; i < e.count; ++i) {
    Vec3 v = Vec3::Zero();
    bool face_read = false;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      if (!p.is_list) {
        const double value = body.read(p.type);
        for (int d = 0; d < 3; ++d)
          if (xyz[d] == int(k)) v[d] = value;
        continue;
      }
      const double n = body.read(p.count_type);
      if (!is_whole_count(n)) throw Error("PLY list with a bad length in element '" + e.name + "'");
      const bool indices = is_face && !face_read && (p.name == "vertex_indices" || p.name == "vertex_index");
      polygon.clear();
      for (long long j = 0; j < (long long)n; ++j) {
        const double value = body.read(p.type);
        if (indices) {
          // The range test first: casting a NaN or a number beyond long long is undefined.
          if (!(std::abs(value) < 9e15) || value != std::floor(value))
            throw Error("PLY face index is not an integer");
          polygon.push_back((long long)value);
        }
      }
      if (indices) {
        if (polygon.size() < 3) throw Error("PLY face with fewer than three vertices");
        add_fan(mesh, polygon);
        face_read = true;
      }
    }
    if (is_vertex) mesh.vertices.push_back(v);
  }
}

}  // namespace

RawMesh read_ply(std::string_view bytes) {
  const std::size_t header_end = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply" || header_end == std::string_view::npos) throw Error("not a PLY file");
  std::size_t body_start = bytes.find('\n', header_end);
  body_start = body_start == std::string_view::npos ? bytes.size() : body_start + 1;
  int format = -1;
  const std::vector<PlyElement> elements = read_ply_header(bytes.substr(0, header_end), format);
  RawMesh mesh;
  PlyBody body(bytes.substr(body_start), format);
  const long long max_count =
      (long long)(bytes.size() - body_start) + 1;  // every element takes a byte at least
  for (const PlyElement& e : elements) {
    if (e.count > max_count) throw Error("PLY element '" + e.name + "' count larger than the file can hold");
    read_ply_element(e, body, mesh);
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------------------- STL
// ----
namespace {

// A binary STL stores the three corners of every triangle apart: they are welded here, on the floats as read
// (float to double is exact, so this is welding by exact position), with an open-addressing table that grows
// with the vertices found rather than with the corners read. A million triangles load in a third of the time
// that storing 3M corners and welding them afterwards takes.
class FloatPointIndex {
 public:
  explicit FloatPointIndex(std::size_t expected) {
    std::size_t capacity = 64;
    while (capacity < 2 * expected) capacity <<= 1;
    table_.assign(capacity, -1);
  }
  long long index_of(const float p[3], std::vector<Vec3>& vertices) {
    std::uint32_t key[3];
    for (int k = 0; k < 3; ++k) {
      const float x = p[k] + 0.0f;  // -0 and +0 are one position
      std::memcpy(&key[k], &x, 4);
    }
    std::size_t slot = hash(key) & (table_.size() - 1);
    for (; table_[slot] >= 0; slot = (slot + 1) & (table_.size() - 1))
      if (std::memcmp(keys_[table_[slot]].data(), key, sizeof key) == 0) return table_[slot];
    table_[slot] = std::int32_t(keys_.size());
    keys_.push_back({key[0], key[1], key[2]});
    vertices.emplace_back(p[0] + 0.0f, p[1] + 0.0f, p[2] + 0.0f);
    if (2 * keys_.size() > table_.size()) grow();
    return (long long)keys_.size() - 1;
  }

 private:
  static std::size_t hash(const std::uint32_t k[3]) {
    std::uint64_t h = (std::uint64_t(k[0]) << 32 | k[1]) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ k[2]) * 0xBF58476D1CE4E5B9ull;
    return std::size_t(h ^ (h >> 32));
  }
  void grow() {
    table_.assign(2 * table_.size(), -1);
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      std::size_t slot = hash(keys_[i].data()) & (table_.size() - 1);
      while (table_[slot] >= 0) slot = (slot + 1) & (table_.size() - 1);
      table_[slot] = std::int32_t(i);
    }
  }
  std::vector<std::int32_t> table_;
  std::vector<std::array<std::uint32_t, 3>> keys_;
};

RawMesh read_binary_stl(std::string_view bytes, std::uint32_t count) {
  RawMesh mesh;
  mesh.single_precision = true;
  mesh.welded = true;
  mesh.file_vertices = 3 * std::size_t(count);
  mesh.triangles.reserve(count);
  FloatPointIndex index(count / 2 + 3);  // a closed mesh has about half as many vertices as triangles
  const char* record = bytes.data() + 84;
  for (std::uint32_t i = 0; i < count; ++i, record += 50) {
    float xyz[9];
    std::memcpy(xyz, record + 12, sizeof xyz);  // skip the facet normal: the vertex order defines it
    mesh.triangles.push_back({index.index_of(xyz, mesh.vertices), index.index_of(xyz + 3, mesh.vertices),
                              index.index_of(xyz + 6, mesh.vertices)});
  }
  return mesh;
}

RawMesh read_ascii_stl(std::string_view text) {
  RawMesh mesh;
  Lines lines(text);
  std::string_view line;
  std::vector<long long> loop;
  bool in_loop = false;
  while (lines.next(line)) {
    Tokens tokens(line);
    const std::string_view keyword = tokens.next();
    if (keyword == "outer") {
      in_loop = true;
      loop.clear();
    } else if (keyword == "vertex") {
      Vec3 v;
      if (!in_loop || !read_vec3(tokens, v)) fail_at_line(lines.number(), "bad vertex");
      loop.push_back((long long)mesh.vertices.size());
      mesh.vertices.push_back(v);
    } else if (keyword == "endloop") {
      if (!in_loop || loop.size() < 3) fail_at_line(lines.number(), "a facet needs at least three vertices");
      add_fan(mesh, loop);
      in_loop = false;
    }
  }
  if (in_loop) throw Error("ascii STL ends inside a facet");
  return mesh;
}

}  // namespace

RawMesh read_stl(std::string_view bytes) {
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);
  const bool binary_size_matches = bytes.size() >= 84 && bytes.size() == 84 + 50 * std::uint64_t(count);
  if (binary_size_matches) return read_binary_stl(bytes, count);
  Tokens first(bytes.substr(0, 256), true);
  if (first.next() == "solid") return read_ascii_stl(bytes);
  if (bytes.size() < 84) throw Error("too short for a binary STL and not an ascii one");
  throw Error("truncated or corrupt binary STL: the header announces " + std::to_string(count) +
              " triangles (" + std::to_string(84 + 50 * std::uint64_t(count)) + " bytes), the file has " +
              std::to_string(bytes.size()) + " bytes");
}

}  // namespace graspkit::io::detail
