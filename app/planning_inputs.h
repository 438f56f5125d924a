// What a plan and a hand-over share as inputs: the environment, the descriptions' folders, the search (seed,
// count, patience, threads) and the wrench space (μ, cone edges), with the planner's settings from them.
#pragma once

#include "mesh_report.h"

#include <graspkit/common/parallel_for.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/planning/grasp_planner.h>
#include <graspkit/io/scene_writer.h>

#include <optional>
#include <string>
#include <vector>

namespace graspkit::app {

struct EnvironmentInput {
  std::vector<std::string> paths;
  std::string units = "m";
  /// Each mesh read and cleaned into a solid.
  std::vector<geometry::TriangleMesh> load() const;
};

/// The environment's queries, built with the planning (inside its time).
struct Environment {
  std::vector<geometry::SurfaceQueries> surfaces;
  grasp::Obstacles obstacles;
  explicit Environment(const std::vector<geometry::TriangleMesh>& meshes);
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;
};

/// Scene groups `object` and `env<k>`.
std::vector<io::SceneGroup> object_and_environment(const geometry::TriangleMesh& object,
                                                   const std::vector<geometry::TriangleMesh>& environment);

/// Where URDF descriptions find what they refer to: --package-path (package://NAME/...) and --hand-config (a
/// URDF hand's sidecar).
struct DescriptionInput {
  std::vector<std::string> package_paths;
  std::string hand_config;
  grasp::HandOptions hand(double scale = 1.0) const;
};

struct SearchInput {
  std::uint64_t seed = 1;
  int count = 10;
  std::size_t max_candidates = 0;
  int threads = 0;
  std::optional<std::size_t> patience;
  bool exhaustive = false;
  double mu = 0.5;
  int cone_edges = 8;
  std::string contact = "auto";
  double torsion = grasp::kDefaultTorsion;
  /// `defaults` with what was given: the whole object's SPEC §4 wrench defaults with μ and the cone edges,
  /// the pool.
  grasp::PlannerOptions planner(const geometry::TriangleMesh& object, ParallelFor& pool,
                                grasp::PlannerOptions defaults = {}) const;
};

}  // namespace graspkit::app
