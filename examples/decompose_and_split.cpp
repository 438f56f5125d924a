// Cuts a mesh through its centre of mass normal to each principal axis (paper Fig. 6), then decomposes it two
// levels deep (Algorithm 2), and prints that the parts' volumes add up to the whole.
//   decompose_and_split [MESH [UNITS]]   (without a mesh: a 4 by 6 by 10 cm box)
#include <graspkit/graspkit.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  try {
    namespace gk = graspkit;
    gk::geometry::TriangleMesh mesh;
    if (argc > 1) {
      gk::io::ReadOptions read;
      if (argc > 2) read.units = gk::io::parse_units(argv[2]);
      mesh = gk::io::read_mesh(argv[1], read).mesh;
    } else {
      const double x = 0.04, y = 0.06, z = 0.10;
      mesh.vertices = {{0, 0, 0}, {x, 0, 0}, {x, y, 0}, {0, y, 0},
                       {0, 0, z}, {x, 0, z}, {x, y, z}, {0, y, z}};
      mesh.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    }
    const gk::decomposition::Component whole = gk::decomposition::whole_object(mesh);
    std::printf("volume %.9g m^3, centre of mass (%.4f, %.4f, %.4f)\n", whole.mass.volume,
                whole.mass.center_of_mass.x(), whole.mass.center_of_mass.y(), whole.mass.center_of_mass.z());
    for (int axis = 0; axis < 3; ++axis) {
      const auto [below, above] = gk::decomposition::cut_in_two(whole, axis);
      std::printf("cut normal to axis %d: %.9g + %.9g = %.9g m^3\n", axis, below.mass.volume,
                  above.mass.volume, below.mass.volume + above.mass.volume);
    }
    gk::decomposition::DecompositionOptions options;
    options.depth = 2;
    const gk::decomposition::Decomposition tree = gk::decomposition::decompose(mesh, options);
    double sum = 0;
    for (const gk::decomposition::Component* leaf : tree.leaves()) {
      sum += leaf->mass.volume;
      std::printf("  leaf %s: %zu triangles, %.9g m^3, %zu cuts bound it\n", leaf->path.c_str(),
                  leaf->mesh.triangles.size(), leaf->mass.volume, leaf->region.size());
    }
    std::printf("leaves add up to %.9g m^3 (the whole: %.9g)\n", sum, whole.mass.volume);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "decompose_and_split: %s\n", e.what());
    return 2;
  }
}
