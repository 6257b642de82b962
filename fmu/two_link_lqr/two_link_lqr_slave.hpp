#pragma once
// The per-link quadratic optimal controller FMU "TwoLinkLqr" for the two-link arm (seed 002
// eqs 63-93): controllers/two_link_lqr.* with its observer behind the FMI layer. It adds
// tau_j = -K_j qhat_j to a feed-forward torque (the computed-torque FMU's) for each link.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "controllers/two_link_lqr.hpp"
#include "fmu/fmu_definition.hpp"
#include "fmu/slave.hpp"
#include "fmu/slave_time.hpp"

namespace flexarm::fmu {

struct TwoLinkLqrVariables {
  double designPayloadMass = 0.1;
  std::int32_t designModeCount = 3;
  double tipDeflectionWeight = 2.0;          // mu, seed eq 90
  double torqueWeight = 1.4142135623730951;  // eta, seed eq 91
  double processNoise = 1.0, measurementNoise = 1e-8;
  // Inputs.
  double feedforwardTorque1 = 0.0, feedforwardTorque2 = 0.0;
  double measuredTipDeflection1 = 0.0, measuredTipDeflection2 = 0.0;
  // Outputs.
  double torque1 = 0.0, torque2 = 0.0;
  double estimatedTipDeflection1 = 0.0, estimatedTipDeflection2 = 0.0;
};

// One link's observer-based feedback, discretised exactly (zero-order hold) for one step size:
// qhat_{k+1} = F qhat_k + G [tau_ff - tau_ff0; y - y0], F, G of A - B K - L C, [B L].
struct LinkObserverStep {
  double step = 0.0;
  Eigen::MatrixXd F, G;
};
LinkObserverStep discretiseLinkObserver(const control::LinkLqrDesign& design, double step);

class TwoLinkLqrSlave final : public SlaveWithVariables<TwoLinkLqrVariables> {
 public:
  explicit TwoLinkLqrSlave(const SlaveContext& context);
  void setupExperiment(const ExperimentSetup& setup) override { time_.setup(setup.startTime); }
  void exitInitialization() override;
  void doStep(double currentTime, double stepSize) override;
  void updateOutputs() override;
  void reset() override;
  void saveState(StateWriter& writer) const override;
  void restoreState(StateReader& reader) override;
  bool initialized() const override { return time_.initialized; }

 private:
  const std::array<control::LinkLqrDesign, 2>& design();
  void clearEstimates();

  SlaveContext context_;
  // The parameters a design is made from; compared at every step, so held as a fixed array (nothing
  // allocated per step).
  using DesignKey = std::array<double, 6>;
  DesignKey designKey() const;

  std::optional<std::array<control::LinkLqrDesign, 2>> design_;
  DesignKey designedFrom_{};
  std::array<std::optional<LinkObserverStep>, 2> discrete_;
  SlaveTime time_;
  std::array<Eigen::VectorXd, 2> estimate_;  // qhat_j, [q1, q1', q2, q2', ...] (m, m/s)
  std::array<Eigen::VectorXd, 2> next_;      // doStep's qhat_{k+1}, swapped in when finite
  Eigen::Vector2d startTorque_ = Eigen::Vector2d::Zero();      // N m, tau_ff at t0 (holds the arm)
  Eigen::Vector2d startDeflection_ = Eigen::Vector2d::Zero();  // m, the static sag at t0
};

const FmuDefinition& twoLinkLqrFmu();

}  // namespace flexarm::fmu
