#include "controllers/two_link_joint_servo.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "common/error.hpp"
#include "model/two_link/rigid_dynamics.hpp"

namespace flexarm::control {

std::complex<double> jointServoBaseAcceleration(const model::two_link::TwoLinkParameters& parameters, int link,
                                                double omega, const Eigen::Vector2d& proportionalGain,
                                                const Eigen::Vector2d& derivativeGain) {
  if (link != 1 && link != 2) throw Error(ErrorCode::InvalidArgument, "jointServoBaseAcceleration: link must be 1 or 2");
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw Error(ErrorCode::InvalidArgument, "jointServoBaseAcceleration: omega must be positive and finite");
  if (!proportionalGain.allFinite() || !derivativeGain.allFinite())
    throw Error(ErrorCode::InvalidArgument, "jointServoBaseAcceleration: the gains must be finite");
  const Eigen::Matrix2d d =
      model::two_link::rigidTerms(parameters, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()).inertia;
  Eigen::Matrix2cd impedance = (-omega * omega * d).cast<std::complex<double>>();
  for (int j = 0; j < 2; ++j) impedance(j, j) += std::complex<double>(proportionalGain(j), omega * derivativeGain(j));
  const Eigen::Vector2cd angle = impedance.partialPivLu().solve(Eigen::Vector2cd::Unit(link - 1));
  const std::complex<double> base = link == 1 ? angle(0) : angle(0) + angle(1);
  return -omega * omega * base;
}

}  // namespace flexarm::control
