#include <graspkit/graspkit.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const auto loaded = graspkit::io::read_mesh(argv[1]);
  const auto mass = graspkit::geometry::mass_properties(loaded.mesh);
  std::printf("%.17g\n", mass.volume);
  return mass.volume > 0 ? 0 : 1;
}
