#include "rfid_stereo_nav/core/nav/least_squares_pose.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/nav/pose2d_ops.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rfid_stereo_nav::core
{

void LeastSquaresParams::validate() const
{
  if (max_iterations < 1) throw ConfigError("max_iterations must be >= 1");
  if (!(step_tolerance > 0.0)) throw ConfigError("step_tolerance must be > 0");
  if (!(initial_damping >= 0.0)) throw ConfigError("initial_damping must be >= 0");
  if (!(max_condition > 1.0)) throw ConfigError("max_condition must be > 1");
  if (!(huber_threshold >= 0.0)) throw ConfigError("huber_threshold must be >= 0 (0 = off)");
}

namespace
{

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

/// Robust weight and cost of one normalised residual.
double huberWeight(double r, double k)
{
  return k > 0.0 && std::abs(r) > k ? k / std::abs(r) : 1.0;
}
double huberCost(double r, double k)
{
  const double a = std::abs(r);
  return k > 0.0 && a > k ? k * a - 0.5 * k * k : 0.5 * r * r;
}

struct Linearisation
{
  Matrix3 H = Matrix3::Zero();  // J^T W J
  Vector3 g = Vector3::Zero();  // J^T W r
  double cost = 0.0;            // robust cost
  double chi2 = 0.0;            // plain sum of squared normalised residuals
};

/// Normalised residuals (predicted - measured) / sigma and their Jacobian rows at @p p.
Linearisation linearise(const std::vector<LandmarkObservation>& obs, const CameraMount2D& mount,
                        const mrpt::math::TPose2D& p, double huber)
{
  Linearisation lin;
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  const double cx = p.x + c * mount.x_m - s * mount.y_m;
  const double cy = p.y + s * mount.x_m + c * mount.y_m;
  const double dcx_dth = -s * mount.x_m - c * mount.y_m;
  const double dcy_dth = c * mount.x_m - s * mount.y_m;
  const auto add = [&](double r, const Vector3& j) {
    const double w = huberWeight(r, huber);
    lin.H += w * j * j.transpose();
    lin.g += w * r * j;
    lin.cost += huberCost(r, huber);
    lin.chi2 += r * r;
  };
  for (const LandmarkObservation& o : obs) {
    const double dx = o.x_m - cx, dy = o.y_m - cy;
    const double q = dx * dx + dy * dy;
    const double bearing = std::atan2(dy, dx) - p.phi - mount.yaw_rad;
    const double rb = wrapAngle(bearing - o.bearing_rad) / o.sigma_bearing_rad;
    Vector3 jb(dy / q, -dx / q, (dy * dcx_dth - dx * dcy_dth) / q - 1.0);
    add(rb, jb / o.sigma_bearing_rad);
    if (o.hasRange()) {
      const double rho = std::sqrt(q);
      const double rr = (rho - o.range_m) / o.sigma_range_m;
      Vector3 jr(-dx / rho, -dy / rho, -(dx * dcx_dth + dy * dcy_dth) / rho);
      add(rr, jr / o.sigma_range_m);
    }
  }
  return lin;
}

PoseEstimate fail(PoseEstimate e, PoseStatus status, std::string detail)
{
  e.status = status;
  e.detail = std::move(detail);
  return e;
}

}  // namespace

PoseEstimate leastSquaresPose(const std::vector<LandmarkObservation>& obs,
                              const CameraMount2D& mount,
                              const mrpt::math::TPose2D& initial_guess,
                              const LeastSquaresParams& params)
{
  params.validate();
  PoseEstimate e;
  e.pose = initial_guess;
  int bearings = 0, with_range = 0;
  for (const LandmarkObservation& o : obs) {
    if (!std::isfinite(o.x_m) || !std::isfinite(o.y_m) || !std::isfinite(o.bearing_rad))
      throw std::invalid_argument("leastSquaresPose: tag '" + o.tag_id +
                                  "' has a non-finite position or bearing");
    if (!(o.sigma_bearing_rad > 0.0) || (o.hasRange() && !(o.sigma_range_m > 0.0)))
      throw std::invalid_argument("leastSquaresPose: tag '" + o.tag_id +
                                  "' has a non-positive sigma");
    if (o.hasRange() && std::isinf(o.range_m))
      throw std::invalid_argument("leastSquaresPose: tag '" + o.tag_id + "' has an infinite range");
    ++bearings;
    with_range += o.hasRange() ? 1 : 0;
    e.residuals += o.hasRange() ? 2 : 1;
  }
  if (bearings < 3 && with_range < 2)
    return fail(e, PoseStatus::kTooFewLandmarks,
                std::to_string(bearings) + " bearings, " + std::to_string(with_range) +
                    " with ranges: need 3 bearings or 2 with ranges");
  for (const LandmarkObservation& o : obs) {
    if (std::abs(o.bearing_rad) >= M_PI / 2 || (o.hasRange() && !(o.range_m > 0.0)))
      return fail(e, PoseStatus::kBehindCamera,
                  "tag '" + o.tag_id + "' is measured behind the camera (bearing " +
                      std::to_string(o.bearing_rad) + " rad)");
  }

  double lambda = params.initial_damping;
  Linearisation lin = linearise(obs, mount, e.pose, params.huber_threshold);
  bool converged = false;
  for (e.iterations = 1; e.iterations <= params.max_iterations; ++e.iterations) {
    Matrix3 A = lin.H;
    A.diagonal() += lambda * lin.H.diagonal();
    const Eigen::LDLT<Matrix3> ldlt(A);
    const Vector3 step = ldlt.solve(-lin.g);
    if (ldlt.info() != Eigen::Success || !step.allFinite()) break;
    const mrpt::math::TPose2D next{e.pose.x + step(0), e.pose.y + step(1),
                                   wrapAngle(e.pose.phi + step(2))};
    const Linearisation trial = linearise(obs, mount, next, params.huber_threshold);
    if (trial.cost <= lin.cost) {
      e.pose = next;
      lin = trial;
      lambda *= 0.1;
      if (step.norm() < params.step_tolerance) {
        converged = true;
        break;
      }
    } else {
      lambda = std::max(lambda, 1e-9) * 10.0;
      // No step at any damping lowers the cost: at the minimum to machine precision.
      if (step.norm() < params.step_tolerance) {
        converged = true;
        break;
      }
    }
  }
  e.iterations = std::min(e.iterations, params.max_iterations);
  e.chi2 = lin.chi2;
  e.rms_normalised = std::sqrt(lin.chi2 / e.residuals);

  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(lin.H);
  const double smallest = eig.eigenvalues()(0), largest = eig.eigenvalues()(2);
  e.condition_number =
      smallest > 0.0 ? largest / smallest : std::numeric_limits<double>::infinity();
  if (!(e.condition_number <= params.max_condition))
    return fail(e, PoseStatus::kDegenerate,
                "the measurements do not fix the pose: condition number of J^T W J " +
                    std::to_string(e.condition_number));
  e.covariance = lin.H.inverse();
  for (const LandmarkObservation& o : obs) {
    if (std::abs(predictBearing(e.pose, mount, o.x_m, o.y_m)) >= M_PI / 2)
      return fail(e, PoseStatus::kBehindCamera,
                  "the solution puts tag '" + o.tag_id + "' behind the camera");
  }
  if (!converged)
    return fail(e, PoseStatus::kNotConverged,
                "no convergence in " + std::to_string(params.max_iterations) + " iterations");
  e.status = PoseStatus::kOk;
  return e;
}

PoseEstimate localizeFromLandmarks(const std::vector<LandmarkObservation>& obs,
                                   const CameraMount2D& mount,
                                   const std::optional<mrpt::math::TPose2D>& prior,
                                   const LeastSquaresParams& params,
                                   const ClosedFormParams& closed_form_params)
{
  std::array<LandmarkObservation, 4> node;
  std::array<int, 4> seen{};
  for (const LandmarkObservation& o : obs) {
    if (o.node_index >= 1 && o.node_index <= 4) {
      node[static_cast<std::size_t>(o.node_index - 1)] = o;
      ++seen[static_cast<std::size_t>(o.node_index - 1)];
    }
  }
  const bool have_node = seen == std::array<int, 4>{1, 1, 1, 1};
  PoseEstimate e;
  if (have_node) {
    const ClosedFormResult cf = closedFormPose(node, mount, closed_form_params);
    if (cf.status == PoseStatus::kOk) {
      e = leastSquaresPose(obs, mount, cf.pose, params);
      e.initial_from_closed_form = true;
      return e;
    }
    if (!prior) return fail(e, cf.status, "closed form: " + cf.detail + "; and no prior");
  }
  if (!prior)
    return fail(e, PoseStatus::kTooFewLandmarks,
                "no node of four tags for the closed form and no prior to start from");
  return leastSquaresPose(obs, mount, *prior, params);
}

}  // namespace rfid_stereo_nav::core
