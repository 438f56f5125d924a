// assimp's importers, as Debian packages them, are not hardened against crafted files: some abort or corrupt
// their heap (SPEC §13). So each import runs in a child process that sends the triangles back through a pipe;
// its death or a hang is an error about the file, never a crash of graspkit.
#include "native_readers.h"

#include "../../common/error.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>

namespace graspkit::io::detail {
namespace {

static_assert(sizeof(geometry::Vec3) == 3 * sizeof(double), "vertices go through the pipe as three doubles");

// What the child writes: this header, then the vertices (3 doubles each) and the triangles (3 int64 each), or
// `message_bytes` of an error message.
struct Header {
  std::uint64_t vertices = 0, triangles = 0, message_bytes = 0;
  std::uint8_t single_precision = 0;
};

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= std::size_t(k);
  }
  return true;
}

// The import itself, checked: assimp's validation step first, then every index against its own part.
RawMesh import(const std::string& path) {
  Assimp::Importer importer;
  // Points and lines are not surfaces: let assimp drop them rather than hand back two-index faces.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // COLLADA's <up_axis> is not turned into assimp's y-up: graspkit's world is z-up, and a URDF's meshes mean
  // their coordinates as written (with their node transforms and <unit>, which are applied).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Node transforms are applied so that multi-part scenes (glTF, DAE) come out assembled; no vertex joining
  // here, graspkit welds by exact position itself.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                                     aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene) throw Error(importer.GetErrorString());
  if (scene->mNumMeshes > 0 && !scene->mMeshes) throw Error("assimp returned a scene without its meshes");
  RawMesh mesh;
  mesh.single_precision = sizeof(ai_real) == sizeof(float);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!part || (part->mNumVertices > 0 && !part->mVertices) || (part->mNumFaces > 0 && !part->mFaces))
      throw Error("assimp returned an incomplete mesh " + std::to_string(m));
    const long long base = (long long)mesh.vertices.size();
    for (unsigned v = 0; v < part->mNumVertices; ++v)
      mesh.vertices.emplace_back(part->mVertices[v].x, part->mVertices[v].y, part->mVertices[v].z);
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices > 0 && !face.mIndices) throw Error("assimp returned a face without indices");
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= part->mNumVertices)
          throw Error("mesh " + std::to_string(m) + ", face " + std::to_string(f) + " refers to vertex " +
                      std::to_string(face.mIndices[k]) + " of " + std::to_string(part->mNumVertices));
      for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
        mesh.triangles.push_back(
            {base + face.mIndices[0], base + face.mIndices[k], base + face.mIndices[k + 1]});
    }
  }
  return mesh;
}

[[noreturn]] void child(const std::string& path, int fd) {
  // What assimp or the C library print while they fail (glibc's "free(): invalid pointer" on a bad 3MF) is
  // not the user's to read: the parent says what went wrong, in one line naming the file.
  // glibc writes its fatal messages to the terminal, not to stderr, unless told otherwise.
  ::setenv("LIBC_FATAL_STDERR_", "1", 1);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null >= 0) ::dup2(null, STDOUT_FILENO), ::dup2(null, STDERR_FILENO);
  Header header;
  RawMesh mesh;
  std::string message;
  try {
    mesh = import(path);
  } catch (const std::exception& e) {  // Error, bad_alloc, and whatever assimp throws
    message = e.what();
    if (message.empty()) message = "assimp failed";
  }
  header.vertices = mesh.vertices.size();
  header.triangles = mesh.triangles.size();
  header.message_bytes = message.size();
  header.single_precision = mesh.single_precision;
  const bool ok = write_all(fd, &header, sizeof header) && write_all(fd, message.data(), message.size()) &&
                  write_all(fd, mesh.vertices.data(), mesh.vertices.size() * sizeof(geometry::Vec3)) &&
                  write_all(fd, mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]));
  ::_exit(ok ? 0 : 1);  // no destructors, no atexit handlers, no flushing of the parent's buffers
}

// Seconds an import may take: GRASPKIT_IMPORT_SECONDS, 20 by default.
int import_seconds() {
  const char* text = std::getenv("GRASPKIT_IMPORT_SECONDS");
  const int seconds = text ? std::atoi(text) : 0;
  return seconds > 0 ? seconds : 20;
}

}  // namespace

RawMesh read_with_assimp(const std::string& path) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw Error("cannot create a pipe for the import");
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error("cannot start the import");
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(path, fds[1]);
  }
  ::close(fds[1]);
  std::string bytes;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(import_seconds());
  bool timed_out = false;
  for (char buffer[1 << 16];;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fds[0], POLLIN, 0};
    const int ready = left.count() > 0 ? ::poll(&p, 1, int(left.count())) : 0;
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      timed_out = true;
      break;
    }
    const ssize_t k = ::read(fds[0], buffer, sizeof buffer);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) break;
    bytes.append(buffer, std::size_t(k));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out)
    throw Error("assimp's importer did not finish within " + std::to_string(import_seconds()) + " s");
  if (WIFSIGNALED(status))
    throw Error(std::string("assimp's importer crashed on it (") + ::strsignal(WTERMSIG(status)) + ")");
  Header header;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes.size() < sizeof header)
    throw Error("assimp's importer failed on it");
  std::memcpy(&header, bytes.data(), sizeof header);
  const std::size_t expected = sizeof header + header.message_bytes +
                               header.vertices * sizeof(geometry::Vec3) +
                               header.triangles * sizeof(std::array<long long, 3>);
  if (bytes.size() != expected) throw Error("assimp's importer sent an incomplete mesh");
  const char* p = bytes.data() + sizeof header;
  if (header.message_bytes > 0) throw Error(std::string(p, header.message_bytes));
  RawMesh mesh;
  mesh.single_precision = header.single_precision != 0;
  mesh.vertices.reserve(header.vertices);
  for (std::uint64_t i = 0; i < header.vertices; ++i, p += sizeof(geometry::Vec3)) {
    double xyz[3];
    std::memcpy(xyz, p, sizeof xyz);
    mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  mesh.triangles.resize(header.triangles);
  std::memcpy(mesh.triangles.data(), p, header.triangles * sizeof(std::array<long long, 3>));
  return mesh;
}

}  // namespace graspkit::io::detail
