// Readers: every native format and variant, assimp formats, files read by what they hold, and bad input.
#include <graspkit/common/error.h>
#include <graspkit/io/mesh_reader.h>
#include <graspkit/io/mesh_writer.h>

#include "support/invariants.h"
#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <random>

namespace graspkit::testing {
namespace {

using io::parse_mesh;
using io::read_mesh;

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

TEST(ObjReader, NegativeIndicesPolygonsAndAttributes) {
  const std::string text =
      "# comment\nmtllib missing.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "usemtl red\ns off\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -4//1 -2//1 -1//1\n";
  const auto m = parse_mesh(text, "obj", {io::Units::metres, false}).mesh;
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], (geometry::Triangle{0, 1, 2}));  // quad fanned from its first vertex
  EXPECT_EQ(m.triangles[1], (geometry::Triangle{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (geometry::Triangle{0, 2, 3}));
}

TEST(ObjReader, MissingMaterialFileDoesNotFailTheLoad) {
  const auto loaded = read_mesh(data_path("ycb_006_mustard_bottle.obj"));
  EXPECT_EQ(loaded.mesh.triangles.size(), 16384u);
  EXPECT_EQ(loaded.file_vertices, 8194u);
  EXPECT_EQ(loaded.welded_vertices, 1u);  // the coincident pair
  EXPECT_FALSE(loaded.single_precision);
}

TEST(OffReader, CommentsCountsOnTheHeaderLineAndColours) {
  const std::string text =
      "OFF 4 2 0 # counts here\n0 0 0\n1 0 0 # a comment\n\n1 1 0\n0 1 0\n"
      "3 0 1 2 255 0 0\n3 0 2 3\n";
  const auto m = parse_mesh(text, "off").mesh;
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 2u);
}

std::string binary_ply(bool big_endian) {
  std::string header = std::string("ply\nformat ") +
                       (big_endian ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                       "property uchar red\nelement face 1\nproperty list uchar int vertex_indices\n"
                       "element extra 1\nproperty list uchar float stuff\nend_header\n";
  auto put = [&](const void* p, std::size_t n) {
    std::string b(static_cast<const char*>(p), n);
    if (big_endian) std::reverse(b.begin(), b.end());
    header += b;
  };
  const double xyz[9] = {0.1, 0, 0, 1, 0.2, 0, 0, 1, 0.3};
  for (int v = 0; v < 3; ++v) {
    for (int k = 0; k < 3; ++k) put(&xyz[3 * v + k], 8);
    header += '\x07';
  }
  header += '\x03';
  for (std::int32_t i : {0, 1, 2}) put(&i, 4);
  header += '\x02';
  const float f = 1.5f;
  put(&f, 4);
  put(&f, 4);
  return header;
}

TEST(PlyReader, BinaryLittleAndBigEndianWithExtraProperties) {
  for (bool big : {false, true}) {
    const auto m = parse_mesh(binary_ply(big), "ply", {io::Units::metres, false}).mesh;
    ASSERT_EQ(m.vertices.size(), 3u) << big;
    ASSERT_EQ(m.triangles.size(), 1u);
    EXPECT_EQ(m.vertices[0], Vec3(0.1, 0, 0));
    EXPECT_EQ(m.vertices[2], Vec3(0, 1, 0.3));
  }
}

TEST(PlyReader, TruncatedBinaryIsAnError) {
  const std::string ply = binary_ply(false);
  EXPECT_THROW(parse_mesh(ply.substr(0, ply.size() - 20), "ply"), Error);
}

TEST(StlReader, BinaryIsWeldedToAClosedMesh) {
  const TriangleMesh cube = unit_cube();
  // A binary file whose header starts with "solid" must still be read as binary.
  const auto loaded = parse_mesh(binary_stl(cube, "solid but binary"), "stl");
  EXPECT_EQ(loaded.mesh.vertices.size(), 8u);
  EXPECT_EQ(loaded.welded_vertices, 28u);
  expect_same_corners(loaded.mesh, cube);
  EXPECT_TRUE(loaded.single_precision);
}

TEST(StlReader, TruncatedBinaryNamesTheSizes) {
  std::string bytes = binary_stl(unit_cube());
  bytes.resize(bytes.size() - 10);
  try {
    parse_mesh(bytes, "stl");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("12 triangles"), std::string::npos) << e.what();
  }
}

TEST(AssimpReader, ReadsGltfWithEmbeddedBuffer) {
  // A glTF 2.0 file with one triangle; the buffer is a base64 data URI.
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t indices[3] = {0, 1, 2};
  std::string buffer(reinterpret_cast<const char*>(positions), sizeof positions);
  buffer.append(reinterpret_cast<const char*>(indices), sizeof indices);
  buffer.append(6, '\0');  // to 48 bytes, a whole number of base64 groups
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (std::size_t i = 0; i < buffer.size(); i += 3) {
    const unsigned n =
        (unsigned char)buffer[i] << 16 | (unsigned char)buffer[i + 1] << 8 | (unsigned char)buffer[i + 2];
    for (int k = 3; k >= 0; --k) b64 += table[(n >> (6 * k)) & 63];
  }
  const std::string gltf =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      R"("buffers":[{"byteLength":48,"uri":"data:application/octet-stream;base64,)" +
      b64 +
      R"("}],)"
      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},)"
      R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
  const std::string path = temp_dir("gltf") + "/triangle.gltf";
  write_file(path, gltf);
  const auto loaded = read_mesh(path);
  EXPECT_EQ(loaded.format, "assimp:gltf");
  ASSERT_EQ(loaded.mesh.triangles.size(), 1u);
  EXPECT_EQ(loaded.mesh.vertices.size(), 3u);
}

std::string random_bytes(std::size_t n) {
  std::mt19937 rng(1);
  std::string s(n, '\0');
  for (char& c : s) c = char(rng());
  return s;
}

TEST(ReadMesh, FilesAreReadByWhatTheyHoldWhateverTheirName) {
  // Regression (assimp's security test PLY/payload_JVN42386607): a PLY without its extension went to assimp,
  // whose post-processing crashed on it.
  const std::string dir = temp_dir("sniff");
  const TriangleMesh cube = unit_cube();
  for (const char* format : {"ply", "off", "stl"}) {
    io::write_mesh(dir + "/cube." + format, cube);
    std::ifstream in(dir + "/cube." + format, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const std::string name : {"payload", "cube.dae", "cube.obj"}) {
      write_file(dir + "/" + name, bytes);
      const auto loaded = read_mesh(dir + "/" + name);
      EXPECT_EQ(loaded.format, format) << name;
      EXPECT_EQ(loaded.mesh.triangles.size(), cube.triangles.size()) << name;
    }
  }
}

TEST(AssimpReader, WhatItCannotReadIsAnErrorNamingTheFile) {
  // The import runs in a child process; its refusals come back as errors of the file.
  const std::string dir = temp_dir("assimp-bad");
  for (const std::string name : {"noise.dae", "noise.3ds", "noise.fbx", "noise.glb", "noise"}) {
    write_file(dir + "/" + name, random_bytes(2048));
    try {
      read_mesh(dir + "/" + name);
      FAIL() << "no error for " << name;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(dir + "/" + name), std::string::npos) << e.what();
    }
  }
}

// Every bad input gives graspkit::Error whose message names the file and the problem.
struct BadInput {
  const char* name;
  std::string bytes;
  const char* problem;
};

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, ThrowAnErrorNamingFileAndProblem) {
  const BadInput& bad = GetParam();
  const std::string path = temp_dir("bad") + "/" + bad.name;
  write_file(path, bad.bytes);
  try {
    read_mesh(path);
    FAIL() << "no error for " << bad.name;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(bad.problem), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadInputs,
    ::testing::Values(
        BadInput{"empty.obj", "", "empty"}, BadInput{"garbage.stl", random_bytes(4096), "STL"},
        BadInput{"garbage.ply", random_bytes(4096), "PLY"},
        BadInput{"garbage.off", random_bytes(4096), "OFF"},
        BadInput{"garbage.obj", random_bytes(4096), "vert"},
        BadInput{"truncated.stl", std::string(80, '\0') + "\xe8\x03" + std::string(502, '\0'),
                 "1000 triangles"},
        BadInput{"nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "non-finite"},
        BadInput{"inf.off", "OFF\n3 1 0\ninf 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "non-finite"},
        BadInput{"vertices_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces"},
        BadInput{"bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "vertex 7 of 3"},
        BadInput{"zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "bad face index"},
        BadInput{"huge_counts.off", "OFF\n999999999 999999999 0\n", "counts"},
        BadInput{"short_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "face index"},
        // Found by fuzz_off: a face count that once reserved 4 GB.
        BadInput{"huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n500500000 0.5\n",
                 "more vertices than its line"},
        // Found by fuzz_ply: an index beyond long long was cast before it was tested.
        BadInput{"huge_index.ply",
                 "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                 "property float z\nelement face 1\nproperty list uchar double vertex_indices\nend_header\n"
                 "0 0 0\n1 0 0\n0 1 0\n3 0 1 1e300\n",
                 "not an integer"},
        BadInput{"garbage.gltf", "{ not json", ""}),
    [](const auto& test) {
      std::string n = test.param.name;
      for (char& c : n)
        if (!std::isalnum((unsigned char)c)) c = '_';
      return n;
    });

TEST(BadInput, MissingFileAndDirectory) {
  EXPECT_THROW(read_mesh("/nonexistent/mesh.obj"), Error);
  EXPECT_THROW(read_mesh(temp_dir("dir")), Error);
}

}  // namespace
}  // namespace graspkit::testing

namespace graspkit::testing {
namespace {

// Mutated valid files and random bytes in every native format: an error or a mesh, never a crash or a hang
// (run under the sanitizers in CI).
TEST(ReaderRobustness, MutatedFilesGiveAnErrorOrAMesh) {
  std::mt19937 rng(11);
  const TriangleMesh cube = unit_cube();
  for (const std::string format : {"obj", "off", "ply", "stl"}) {
    const std::string valid = io::format_mesh(cube, format);
    for (int trial = 0; trial < 300; ++trial) {
      std::string bytes = valid;
      const int edits = 1 + int(rng() % 8);
      for (int e = 0; e < edits && !bytes.empty(); ++e) {
        const std::size_t at = rng() % bytes.size();
        switch (rng() % 4) {
          case 0:
            bytes[at] = char(rng());
            break;  // flip a byte
          case 1:
            bytes.erase(at, 1 + rng() % 16);
            break;  // drop a run
          case 2:
            bytes.insert(at, std::string(1 + rng() % 4, "0123456789-e.nan \n"[rng() % 18]));
            break;
          default:
            bytes.resize(at);
            break;  // truncate
        }
      }
      try {
        const auto loaded = parse_mesh(bytes, format);
        for (const auto& t : loaded.mesh.triangles)
          for (std::int32_t v : t) ASSERT_LT(std::size_t(v), loaded.mesh.vertices.size());
        for (const auto& v : loaded.mesh.vertices) ASSERT_TRUE(v.allFinite());
      } catch (const Error&) {
      }
    }
  }
}

}  // namespace
}  // namespace graspkit::testing
