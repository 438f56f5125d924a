// The physics test of a grasp (SPEC §15) in MuJoCo: the scene of physics_scene.h squeezed, then loaded by m·g
// along ±x, ±y, ±z of the world, one trial each from the squeezed state; a trial holds when the object ends
// within 2 cm and 15° of its planned pose, a grasp when all six do. A hand-over's transfer test has the giver
// open first. GraspPhysics is the test of one hand on one object, and the planner's filter (`plan --physics
// filter`).
#pragma once

#include "physics_scene.h"

#include "../grasp/planning/grasp_evaluator.h"
#include "../grasp/planning/planner_options.h"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace graspkit {
class ParallelFor;
}  // namespace graspkit

namespace graspkit::physics {

struct Trial {
  geometry::Vec3 direction = geometry::Vec3::Zero();  // of the load, world
  bool held = false;
  double displacement = 0;  // m, of the object's centre from its planned position
  double rotation = 0;      // degrees, from its planned orientation
};

struct PhysicsVerdict {
  bool held = false;               // every trial held
  std::vector<Trial> trials;       // +x, −x, +y, −y, +z, −z
  int contacts_after_squeeze = 0;  // between the object and a hand
  bool stable = true;              // false: the simulation diverged (MuJoCo reset it); no trial then holds
};

/// "mujoco 2.2.2": the engine's version as the JSON reports it.
std::string engine_version();

/// Runs the protocol on `scene` (its keyframe `grasp`; with `release`, keyframe `release` after the squeeze
/// and 0.5 s of pull along −z). The six trials run on `pool` when given. Throws graspkit::Error when MuJoCo
/// refuses the scene.
PhysicsVerdict run_protocol(const Scene& scene, const PhysicsOptions& options, bool release = false,
                            ParallelFor* pool = nullptr);

/// The physics test of one hand's grasps on one object; the planner asks accept() as a filter (a verdict is
/// kept, so report() of a grasp the filter let through does not simulate it again).
class GraspPhysics : public grasp::GraspFilter {
 public:
  GraspPhysics(const grasp::HandModel& hand, ObjectBody object, PhysicsOptions options, bool soft_contacts);
  ~GraspPhysics() override;

  /// The scene of `grasp` (what `--mjcf` writes).
  Scene scene(const grasp::PlannedGrasp& grasp) const;
  /// The verdict of `grasp`; trials on `pool` when given.
  PhysicsVerdict test(const grasp::PlannedGrasp& grasp, ParallelFor* pool = nullptr) const;
  bool accept(const grasp::PlannedGrasp& grasp) const override { return test(grasp).held; }

  const ObjectBody& object() const { return object_; }
  const PhysicsOptions& options() const { return options_; }

 private:
  const grasp::HandModel& hand_;
  ObjectBody object_;
  PhysicsOptions options_;
  bool soft_;
  struct Cache;
  std::unique_ptr<Cache> cache_;
};

}  // namespace graspkit::physics
