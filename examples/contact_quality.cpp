// Force closure and the Ferrari-Canny epsilon of a contact set (paper §III.A): three fingertips on a 6 cm
// cube, then the same with the third contact moved so that the grasp is no longer force closure.
#include <graspkit/graspkit.h>

#include <cstdio>

int main() {
  namespace gk = graspkit;
  // Outward surface normals, as the contacts touch the cube [-0.03, 0.03]^3.
  std::vector<gk::grasp::Contact> contacts = {
      {{0.03, 0.01, 0.0}, {1, 0, 0}}, {{0.03, -0.01, 0.0}, {1, 0, 0}}, {{-0.03, 0.0, 0.0}, {-1, 0, 0}}};
  gk::grasp::WrenchSpaceOptions options;  // mu 0.5, 8 cone edges, about the origin
  options.torque_scale = 0.052;           // the largest distance from the centre to a vertex of the cube
  gk::grasp::GraspQuality q = gk::grasp::grasp_quality(contacts, options);
  std::printf("three fingertips: %s, epsilon %.6f, hull volume %.3g\n",
              gk::grasp::to_string(q.status).c_str(), q.epsilon, q.volume);
  contacts[2] = {{0.0, 0.0, 0.03}, {0, 0, 1}};  // the opposing finger on the top face instead
  q = gk::grasp::grasp_quality(contacts, options);
  std::printf("third finger on top: %s, epsilon %.6f\n", gk::grasp::to_string(q.status).c_str(), q.epsilon);
  return 0;
}
