#include "mesh_reader.h"

#include "../common/error.h"
#include "detail/file_names.h"
#include "detail/native_readers.h"

#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace graspkit::io {
namespace {

bool is_native(const std::string& format) {
  return format == "obj" || format == "off" || format == "ply" || format == "stl";
}

// The native format the bytes announce, or "" (OBJ has no signature; nor have the formats left to assimp
// here): a PLY or OFF header, a binary STL whose size matches its triangle count, an ASCII STL's "solid ...
// facet". Files are read by what they hold, whatever their name says (SPEC §13: a PLY without its extension
// went to assimp, which crashed on it).
std::string sniff_native_format(std::string_view bytes) {
  if (bytes.substr(0, 4) == "ply\n" || bytes.substr(0, 5) == "ply\r\n") return "ply";
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, sizeof n);
    if (bytes.size() == 84 + 50 * std::uint64_t(n)) return "stl";
  }
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos) return "";
  const std::string_view head = bytes.substr(start, 4096);
  if (head.substr(0, 6) == "solid " && head.find("facet") != std::string_view::npos) return "stl";
  const std::string_view first = head.substr(0, head.find_first_of(" \t\r\n"));
  if (first.size() >= 3 && first.size() <= 7 && first.substr(first.size() - 3) == "OFF" &&
      first.find_first_not_of("CNST4nOF") == std::string_view::npos)
    return "off";
  return "";
}

detail::RawMesh parse_native(std::string_view bytes, const std::string& format) {
  if (format == "obj") return detail::read_obj(bytes);
  if (format == "off") return detail::read_off(bytes);
  if (format == "ply") return detail::read_ply(bytes);
  return detail::read_stl(bytes);
}

// Checks the raw data and turns it into the toolkit's mesh: indices in range, coordinates finite, units
// applied, vertices welded.
LoadedMesh finish(detail::RawMesh raw, const std::string& format, const ReadOptions& options) {
  if (raw.vertices.empty()) throw Error("no vertices");
  if (raw.triangles.empty())
    throw Error("no faces (" + std::to_string(raw.vertices.size()) + " vertices without faces)");
  if (raw.vertices.size() > std::size_t(INT32_MAX)) throw Error("more vertices than graspkit indexes");
  for (std::size_t i = 0; i < raw.vertices.size(); ++i)
    if (!raw.vertices[i].allFinite())
      throw Error("vertex " + std::to_string(i + 1) + " has a non-finite coordinate");
  LoadedMesh out;
  out.format = format;
  out.single_precision = raw.single_precision;
  out.file_vertices = raw.welded ? raw.file_vertices : raw.vertices.size();
  geometry::TriangleMesh& mesh = out.mesh;
  mesh.triangles.reserve(raw.triangles.size());
  const long long n = (long long)raw.vertices.size();
  for (std::size_t f = 0; f < raw.triangles.size(); ++f) {
    geometry::Triangle t;
    for (int k = 0; k < 3; ++k) {
      const long long i = raw.triangles[f][k];
      if (i < 0 || i >= n)
        throw Error("face " + std::to_string(f + 1) + " refers to vertex " + std::to_string(i + 1) + " of " +
                    std::to_string(n));
      t[k] = std::int32_t(i);
    }
    mesh.triangles.push_back(t);
  }
  mesh.vertices = std::move(raw.vertices);
  const double scale = metres_per_unit(options.units);
  if (scale != 1.0)
    for (geometry::Vec3& v : mesh.vertices) v *= scale;
  out.welded_vertices = out.file_vertices - mesh.vertices.size();
  if (options.weld && !raw.welded) out.welded_vertices += geometry::weld_by_position(mesh);
  return out;
}

// The file's bytes mapped read-only: no copy, and the pages come straight from the page cache.
class MappedFile {
 public:
  MappedFile(const std::string& path, std::size_t size) : size_(size) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) throw Error("cannot open for reading");
    data_ = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    ::close(fd);
    if (data_ == MAP_FAILED) throw Error("cannot map for reading");
  }
  ~MappedFile() { ::munmap(data_, size_); }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  std::size_t size_;
};

}  // namespace

LoadedMesh parse_mesh(std::string_view bytes, const std::string& format, const ReadOptions& options) {
  if (!is_native(format)) throw Error("no in-memory reader for format '" + format + "'");
  return finish(parse_native(bytes, format), format, options);
}

LoadedMesh read_mesh(const std::string& path, const ReadOptions& options) {
  try {
    struct stat info;
    if (stat(path.c_str(), &info) != 0) throw Error("no such file");
    if (S_ISDIR(info.st_mode)) throw Error("is a directory");
    if (!S_ISREG(info.st_mode)) throw Error("not a regular file");
    if (info.st_size == 0) throw Error("empty file");
    const std::string extension = detail::lower_extension(path);
    const MappedFile file(path, std::size_t(info.st_size));
    const std::string sniffed = sniff_native_format(file.bytes());
    const std::string format = sniffed.empty() ? extension : sniffed;
    if (!is_native(format)) return finish(detail::read_with_assimp(path), "assimp:" + format, options);
    return finish(parse_native(file.bytes(), format), format, options);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  } catch (const std::bad_alloc&) {
    throw Error(path + ": out of memory while reading");
  }
}

}  // namespace graspkit::io
