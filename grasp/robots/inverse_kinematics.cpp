#include "inverse_kinematics.h"

#include "../../common/error.h"
#include "detail/ur_kinematics.h"
#include "robot_model.h"

#include <nlopt.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace graspkit::grasp {
namespace {

constexpr double kLength =
    0.1;  // metres per radian: how an orientation error weighs against a position error
constexpr int kNewtonIterations = 40;
constexpr double kSameSolution = 1e-6;  // radians: solutions closer than this in every joint are one

// The tip's pose as a function of the variables, its error and the chain's Jacobian.
struct Problem {
  const KinematicTree& tree;
  const std::vector<int>& chain;
  const std::vector<int>& variables;
  const Eigen::MatrixXd& rates;
  int tip;
  Pose root, target;
  std::vector<double> values;
  std::vector<Pose> poses;

  void set(const double* x) {
    for (std::size_t v = 0; v < variables.size(); ++v) values[variables[v]] = x[v];
    tree.apply_mimics(values);
    tree.chain_poses(root, values, chain, poses);
  }
  const Pose& tip_pose() const { return poses[tip]; }
  // 6 × variables: the tip's linear and angular velocity per unit of each variable.
  Eigen::MatrixXd jacobian() const { return tree.jacobian(poses, chain, tip_pose().translation()) * rates; }
  // What the tip must still move: [p* − p; the rotation vector of R* Rᵀ] (world frame), whose derivative is
  // minus the Jacobian's at the target.
  Eigen::Matrix<double, 6, 1> error() const {
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = target.translation() - tip_pose().translation();
    const Eigen::AngleAxisd turn(target.linear() * tip_pose().linear().transpose());
    e.tail<3>() = turn.angle() * turn.axis();
    return e;
  }
  bool within(double tolerance) const {
    const Eigen::Matrix<double, 6, 1> e = error();
    return e.head<3>().norm() <= tolerance && e.tail<3>().norm() <= tolerance;
  }
};

double weighted_norm(const Eigen::Matrix<double, 6, 1>& e) {
  return std::sqrt(e.head<3>().squaredNorm() + kLength * kLength * e.tail<3>().squaredNorm());
}

// |Δp|² + L² ‖R − R*‖²: smooth everywhere, its gradient 2 Δp·v − 2 L² ω·Σ_k r_k × r*_k for a joint moving the
// tip at v and turning it at ω.
double pose_objective(unsigned n, const double* x, double* gradient, void* data) {
  Problem& p = *static_cast<Problem*>(data);
  p.set(x);
  const Pose& tip = p.tip_pose();
  const Vec3 dp = tip.translation() - p.target.translation();
  const Eigen::Matrix3d& r = tip.linear();
  const Eigen::Matrix3d& goal = p.target.linear();
  if (gradient) {
    const Eigen::MatrixXd j = p.jacobian();
    const Vec3 s = r.col(0).cross(goal.col(0)) + r.col(1).cross(goal.col(1)) + r.col(2).cross(goal.col(2));
    for (unsigned v = 0; v < n; ++v)
      gradient[v] = 2 * dp.dot(j.block<3, 1>(0, v)) - 2 * kLength * kLength * j.block<3, 1>(3, v).dot(s);
  }
  return dp.squaredNorm() + kLength * kLength * (r - goal).squaredNorm();
}

// NLopt's SLSQP on the pose objective within the limits: slower than damped Newton steps, but it slides along
// the limits that stop them.
void slsqp(Problem& p, std::vector<double>& x, const std::vector<double>& lower,
           const std::vector<double>& upper, int evaluations) {
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, unsigned(x.size()));
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_min_objective(opt, pose_objective, &p);
  nlopt_set_stopval(opt, 1e-22);
  nlopt_set_ftol_abs(opt, 1e-26);
  nlopt_set_xtol_abs1(opt, 1e-13);
  nlopt_set_maxeval(opt, evaluations);
  double f = 0;
  const std::vector<double> start = x;
  if (nlopt_optimize(opt, x.data(), &f) < 0) x = start;  // a failed run may leave any point; keep ours
  nlopt_destroy(opt);
}

// Levenberg–Marquardt on the weighted pose error (damped least squares, steps kept within the limits), then,
// for a redundant chain, steps in the Jacobian's null space towards the rest posture that keep the pose. True
// when the pose is within the tolerance.
bool damped_newton(Problem& p, std::vector<double>& x, const std::vector<double>& lower,
                   const std::vector<double>& upper, const std::vector<double>& rest, double tolerance,
                   int iterations) {
  const Eigen::Index n = Eigen::Index(x.size());
  const Eigen::Matrix<double, 6, 1> weight =
      (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, kLength, kLength, kLength).finished();
  const bool redundant = n > 6;
  std::vector<double> trial(x.size());
  double damping = 1e-4;
  p.set(x.data());
  Eigen::Matrix<double, 6, 1> e = p.error();
  double norm = weighted_norm(e);
  int sliding = 0;
  const double aim =
      1e-3 * tolerance;  // Newton's last step costs little and leaves the pose far inside the tolerance
  for (int it = 0; it < iterations; ++it) {
    const bool converged = e.head<3>().norm() <= aim && e.tail<3>().norm() <= aim;
    if (converged && (!redundant || sliding >= 8)) return true;
    Eigen::MatrixXd j = weight.asDiagonal() * p.jacobian();
    Eigen::VectorXd step;
    // A joint at a limit that the step would push beyond is held there and the step recomputed without it.
    for (int pass = 0; pass < 3; ++pass) {
      const Eigen::Matrix<double, 6, 6> normal =
          j * j.transpose() + damping * damping * Eigen::Matrix<double, 6, 6>::Identity();
      step = j.transpose() * normal.ldlt().solve(weight.asDiagonal() * e);
      bool held = false;
      for (Eigen::Index v = 0; v < n; ++v)
        if ((x[v] <= lower[v] && step[v] < 0) || (x[v] >= upper[v] && step[v] > 0)) {
          if (j.col(v).squaredNorm() > 0) held = true;
          j.col(v).setZero();
          step[v] = 0;
        }
      if (!held) break;
    }
    if (redundant && converged) {
      // Along the self-motion: (I − J⁺J)(rest − x), which leaves the pose as it is to first order.
      ++sliding;
      Eigen::VectorXd pull(n);
      for (Eigen::Index v = 0; v < n; ++v) pull[v] = 0.5 * (rest[v] - x[v]);
      const Eigen::Matrix<double, 6, 6> gram = j * j.transpose();
      step += pull - j.transpose() * gram.ldlt().solve(j * pull);
      if (step.norm() < 1e-12) return true;
    }
    for (Eigen::Index v = 0; v < n; ++v) trial[v] = std::clamp(x[v] + step[v], lower[v], upper[v]);
    p.set(trial.data());
    const Eigen::Matrix<double, 6, 1> e_trial = p.error();
    const double norm_trial = weighted_norm(e_trial);
    if (norm_trial < norm || (converged && norm_trial <= std::max(norm, aim))) {
      x = trial, e = e_trial, norm = norm_trial;
      damping = std::max(damping / 4, 1e-9);
    } else {
      p.set(x.data());
      damping *= 8;
      if (damping > 1e3) break;
    }
  }
  p.set(x.data());
  return p.within(tolerance);
}

}  // namespace

InverseKinematics::InverseKinematics(const KinematicTree& tree, int tip, std::vector<int> variables,
                                     std::vector<double> rest, const IkOptions& options)
    : tree_(tree), tip_(tip), variables_(std::move(variables)), rest_(std::move(rest)), options_(options) {
  if (tip < 0 || tip >= int(tree.links.size())) throw Error("inverse kinematics: no such tip link");
  if (variables_.empty() || rest_.size() != variables_.size())
    throw Error("inverse kinematics: needs joints to move and one rest value for each");
  if (options_.starts < 1 || options_.solutions < 1 || options_.max_evaluations < 1 ||
      !(options_.tolerance > 0))
    throw Error("inverse kinematics: starts, solutions and evaluations must be positive");
  chain_ = tree.chain_to(tip);
  // Rates of every chain joint per unit of each variable (the mimics are linear).
  rates_ = Eigen::MatrixXd::Zero(Eigen::Index(chain_.size()), Eigen::Index(variables_.size()));
  for (std::size_t v = 0; v < variables_.size(); ++v) {
    if (std::find(chain_.begin(), chain_.end(), variables_[v]) == chain_.end())
      throw Error("inverse kinematics: joint " + tree.joints[variables_[v]].name + " does not move the tip");
    std::vector<double> zero(tree.joints.size(), 0.0), one = zero;
    one[variables_[v]] = 1;
    tree.apply_mimics(zero);
    tree.apply_mimics(one);
    for (std::size_t c = 0; c < chain_.size(); ++c)
      rates_(Eigen::Index(c), Eigen::Index(v)) = one[chain_[c]] - zero[chain_[c]];
  }
  for (int k : variables_) {
    lower_.push_back(tree.joints[k].lower);
    upper_.push_back(tree.joints[k].upper);
  }
  // The starts: the rest posture, then postures drawn within the limits and within half a turn of rest.
  std::mt19937_64 random(options_.seed);
  starts_.push_back(rest_);
  for (int s = 1; s < options_.starts; ++s) {
    std::vector<double> x(variables_.size());
    for (std::size_t v = 0; v < x.size(); ++v) {
      const double lo = std::max(lower_[v], rest_[v] - M_PI), hi = std::min(upper_[v], rest_[v] + M_PI);
      x[v] = std::uniform_real_distribution<double>(lo, hi)(random);
    }
    starts_.push_back(x);
  }
}

InverseKinematics::InverseKinematics(const RobotModel& robot, const IkOptions& options)
    : InverseKinematics(robot.arm, robot.flange, robot.variables, robot.rest, options) {
  ur_lengths_ = robot.ur_lengths;
}

std::vector<std::vector<double>> InverseKinematics::solve_all(const Pose& root, const Pose& target) const {
  Problem p{tree_, chain_, variables_, rates_,
            tip_,  root,   target,     std::vector<double>(tree_.joints.size(), 0.0),
            {}};
  p.poses.assign(tree_.links.size(), root);
  std::vector<std::pair<double, std::vector<double>>> found;  // squared distance to rest, values
  const auto keep = [&](const std::vector<double>& x) {
    double distance = 0;
    for (std::size_t v = 0; v < x.size(); ++v) distance += (x[v] - rest_[v]) * (x[v] - rest_[v]);
    for (const auto& [d, y] : found) {
      double apart = 0;
      for (std::size_t v = 0; v < x.size(); ++v) apart = std::max(apart, std::abs(x[v] - y[v]));
      if (apart < kSameSolution) return;
    }
    found.emplace_back(distance, x);
  };
  const auto sorted = [&] {
    std::stable_sort(found.begin(), found.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::vector<double>> out;
    for (auto& [d, x] : found) out.push_back(std::move(x));
    if (int(out.size()) > options_.solutions) out.resize(options_.solutions);
    return out;
  };
  if (!ur_lengths_.empty()) {
    // Closed form: each of the eight solutions, every angle moved by whole turns into its limits nearest the
    // rest value, checked (and polished, if rounding left it short of the tolerance) on the tree itself.
    const detail::UrGeometry ur{ur_lengths_[0], ur_lengths_[1], ur_lengths_[2],
                                ur_lengths_[3], ur_lengths_[4], ur_lengths_[5]};
    for (const std::array<double, 6>& solution : detail::ur_inverse(ur, root.inverse() * target, rest_[5])) {
      std::vector<double> x(solution.begin(), solution.end());
      bool within = true;
      for (std::size_t v = 0; v < x.size() && within; ++v) {
        const double turns = std::round((rest_[v] - x[v]) / (2 * M_PI));
        double best_value = std::numeric_limits<double>::quiet_NaN();
        for (double k : {turns - 1, turns, turns + 1}) {
          const double value = x[v] + 2 * M_PI * k;
          if (value >= lower_[v] && value <= upper_[v] &&
              (std::isnan(best_value) || std::abs(value - rest_[v]) < std::abs(best_value - rest_[v])))
            best_value = value;
        }
        within = !std::isnan(best_value);
        x[v] = best_value;
      }
      if (!within) continue;
      p.set(x.data());
      if (!p.within(1e-3 * options_.tolerance) &&
          !damped_newton(p, x, lower_, upper_, rest_, options_.tolerance, 4))
        continue;
      keep(x);
    }
    return sorted();
  }
  // Damped Newton steps from each start, a redundant arm sliding towards the rest posture from the first
  // start and towards the start itself from the others (solutions along its self-motion, for an arm that must
  // avoid something); where none converges (the limits stopped them, or a local minimum), NLopt's SLSQP from
  // the end point that came closest, then Newton steps to the tolerance.
  std::vector<double> closest;
  double closest_error = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < starts_.size() && int(found.size()) < options_.solutions; ++s) {
    std::vector<double> x = starts_[s];
    if (damped_newton(p, x, lower_, upper_, s == 0 ? rest_ : starts_[s], options_.tolerance,
                      kNewtonIterations)) {
      keep(x);
    } else if (found.empty()) {
      p.set(x.data());
      const double error = weighted_norm(p.error());
      if (error < closest_error) closest = x, closest_error = error;
    }
  }
  if (found.empty() && !closest.empty() && options_.fallback) {
    slsqp(p, closest, lower_, upper_, options_.max_evaluations);
    if (damped_newton(p, closest, lower_, upper_, rest_, options_.tolerance, kNewtonIterations))
      keep(closest);
  }
  return sorted();
}

std::optional<std::vector<double>> InverseKinematics::solve(const Pose& root, const Pose& target) const {
  std::vector<std::vector<double>> all = solve_all(root, target);
  if (all.empty()) return std::nullopt;
  return std::move(all.front());
}

}  // namespace graspkit::grasp
