#include "controllers/two_link_subsystem.hpp"

#include "common/error.hpp"
#include "model/two_link/rigid_dynamics.hpp"

namespace flexarm::control {

FlexibleSubsystem flexibleSubsystem(const model::two_link::TwoLinkArm& arm, int link) {
  if (link != 1 && link != 2) throw Error(ErrorCode::InvalidArgument, "flexibleSubsystem: link must be 1 or 2");
  const model::two_link::LinkModes& modes = arm.modes(link);
  const model::two_link::TwoLinkParameters& p = arm.parameters();
  const double damping = link == 1 ? p.link1.dampingCoefficient : p.link2.dampingCoefficient;
  const Eigen::Matrix2d d = model::two_link::rigidTerms(p, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()).inertia;
  const int n = modes.count;
  FlexibleSubsystem s;
  s.jointInertia = link == 1 ? d(0, 0) : d(1, 1);
  s.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  s.B = Eigen::VectorXd::Zero(2 * n);
  s.C = Eigen::RowVectorXd::Zero(2 * n);
  const Eigen::VectorXd tip = modes.shape(modes.length);
  for (int i = 0; i < n; ++i) {
    s.A(2 * i, 2 * i + 1) = 1.0;  // eq 55
    s.A(2 * i + 1, 2 * i) = -modes.frequency(i) * modes.frequency(i);
    s.A(2 * i + 1, 2 * i + 1) = -damping / modes.modalMass(i);
    s.B(2 * i + 1) = -modes.rotationCoupling(i) / (modes.modalMass(i) * s.jointInertia);  // eq 56
    s.C(2 * i) = tip(i);  // eq 57 at x = l
  }
  return s;
}

}  // namespace flexarm::control
