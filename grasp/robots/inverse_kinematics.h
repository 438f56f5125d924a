// Inverse kinematics of a chain's tip pose within the joint limits. Numerically: damped Newton steps on the
// chain's Jacobian from the rest posture and then from seeded random ones, a redundant arm (more than six
// joints) sliding along its self-motion towards the rest posture (from the first start) or towards its start
// (from the others); where none converges, NLopt's SLSQP (analytic gradients, the limits as bounds) from the
// closest end point. In closed form for a Universal Robots arm (all eight solutions). The solutions nearest
// the rest posture first, so that an arm that must avoid something can take the first that does.
#pragma once

#include "../kinematics/kinematic_tree.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace graspkit::grasp {

struct RobotModel;

struct IkOptions {
  int starts = 6;     // the rest posture, then seeded random postures within the limits
  int solutions = 4;  // distinct solutions to find at most (numerically: the starts stop there)
  std::uint64_t seed = 1;
  double tolerance = 1e-9;    // a solution's tip is this close to the target: metres, and radians of turn
  int max_evaluations = 120;  // per start
  bool fallback = true;       // SLSQP from the closest end point when no Newton start converges
};

class InverseKinematics {
 public:
  /// Solves for `variables` (joints of the chain from the root to `tip` that move and follow no other joint;
  /// the tree's other joints stay 0, its mimic joints follow); `rest` holds their preferred values. Keeps
  /// `tree`.
  InverseKinematics(const KinematicTree& tree, int tip, std::vector<int> variables, std::vector<double> rest,
                    const IkOptions& options = {});
  /// The robot's arm, its flange as the tip.
  explicit InverseKinematics(const RobotModel& robot, const IkOptions& options = {});

  /// Distinct values of the variables that put the tip at `target` (world; the root at `root`) within the
  /// limits, the nearest to the rest posture first; none when no start converges. Deterministic, and safe to
  /// call from several threads at once.
  std::vector<std::vector<double>> solve_all(const Pose& root, const Pose& target) const;
  /// The first of them.
  std::optional<std::vector<double>> solve(const Pose& root, const Pose& target) const;

  const IkOptions& options() const { return options_; }

 private:
  const KinematicTree& tree_;
  int tip_;
  std::vector<int> chain_, variables_;
  std::vector<double> rest_, lower_, upper_;
  Eigen::MatrixXd rates_;  // chain × variables: how fast each chain joint moves per unit of each variable
  std::vector<std::vector<double>> starts_;
  IkOptions options_;
  std::vector<double> ur_lengths_;  // closed form for a Universal Robots chain (RobotModel::ur_lengths)
};

}  // namespace graspkit::grasp
