// One plan or one hand-over as the commands run it: what `plan`, `handover`, `batch` and the Python package
// share, so that each answers with the same JSON, the same numbers, for the same inputs and seed.
#pragma once

#include "mesh_report.h"
#include "physics_report.h"
#include "planning_inputs.h"

#include <optional>
#include <string>
#include <vector>

namespace graspkit::app {

struct PlanJob {
  MeshInput input;                             // read from input.path unless `mesh` is given
  std::optional<geometry::TriangleMesh> mesh;  // in memory (Python), in metres
  std::string hand;                            // empty: barrett (or the robot's)
  double hand_scale = 1.0;
  std::string robot;
  std::string base;
  double height = 0;
  EnvironmentInput environment;
  std::vector<geometry::TriangleMesh> environment_meshes;  // in memory, besides environment.paths
  DescriptionInput descriptions;
  SearchInput search;
  bool volumes = false;
  std::string scene;
  PhysicsInput physics;
  int robust = 0;  // samples of the robust quality of each returned grasp (0: none)
};

struct HandoverJob {
  MeshInput input;
  std::optional<geometry::TriangleMesh> mesh;
  std::string robots;  // A[:HAND],B[:HAND]
  std::string bases;
  double height = 0;
  EnvironmentInput environment;
  std::vector<geometry::TriangleMesh> environment_meshes;
  DescriptionInput descriptions;
  SearchInput search;
  std::string strategy = "stepwise";
  int max_tries = 24;
  int depth = 2;
  double clearance = 0.01;
  std::string scene;
  PhysicsInput physics;
  HandoverJob() { search.count = 3; }
};

/// `plan --json`'s answer; `text` gets what `plan` prints for people.
json run_plan(const PlanJob& job, std::string* text = nullptr);
/// `handover --json`'s answer.
json run_handover(const HandoverJob& job, std::string* text = nullptr);

}  // namespace graspkit::app
