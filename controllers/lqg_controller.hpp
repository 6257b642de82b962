#pragma once
// The observer-based LQR controller as it runs on the control computer, one sample at a time:
//   correct:  zHat_k|k = zHat_k|k-1 + L (y_k - C zHat_k|k-1 - D a_{k-1})   (a: torque acting before t_k)
//   command:  u_k = sat(-K (zHat_k|k - z_ref)),  z_ref = the arm at rest at the reference angle
//             (with a one-sample delay the state is augmented with the torque still acting)
//   predict:  zHat_{k+1|k} = Ad zHat_k|k + Bd a_k
// command() is a pure function of the current measurement, so a master can read the torque at the
// sampling instant; advance() commits the sample. The estimate of a measurement is computed once
// and reused by command(), estimatedTipDeflection() and advance() (nothing is allocated per sample).
#include <Eigen/Core>

#include "controllers/kalman.hpp"
#include "controllers/lqr.hpp"
#include "controllers/reduced_model.hpp"

namespace flexarm::control {

struct Measurement {
  double hubAngle = 0.0;
  double hubVelocity = 0.0;
  double tipAcceleration = 0.0;
};

class LqgController {
 public:
  LqgController(ReducedArmModel model, LqrDesign lqr, ObserverDesign observer, double torqueLimit);

  // Starts from the arm at rest at `hubAngle`, no torque acting.
  void initialise(double hubAngle);
  double command(const Measurement& y, double referenceAngle) const;
  void advance(const Measurement& y, double referenceAngle);
  Eigen::VectorXd estimate(const Measurement& y) const;  // zHat_k|k
  double estimatedTipDeflection(const Measurement& y) const;

  const ReducedArmModel& model() const { return model_; }
  const LqrDesign& lqr() const { return lqr_; }
  const ObserverDesign& observer() const { return observer_; }

  struct State {
    Eigen::VectorXd prediction;  // zHat_k|k-1
    double actingTorque = 0.0;   // a_{k-1}
    double lastCommand = 0.0;    // u_{k-1}
  };
  const State& state() const { return state_; }
  void restore(const State& state);

 private:
  const Eigen::VectorXd& cachedEstimate(const Measurement& y) const;
  double commandFrom(const Eigen::VectorXd& estimate, double referenceAngle) const;

  ReducedArmModel model_;
  LqrDesign lqr_;
  ObserverDesign observer_;
  double torqueLimit_;
  State state_;
  Eigen::VectorXd restDirection_;  // restAt(1): the rest state is linear in the angle
  // The estimate of `estimatedFor_` from the current state (valid until the state changes).
  mutable Eigen::VectorXd estimate_, correction_, error_;
  mutable Measurement estimatedFor_;
  mutable bool estimateValid_ = false;
};

// The design every user of this controller makes (the LqrController FMU, the cross-check sets,
// the report), in one place: the design arm reduced to its rigid-body mode and flexibleModes
// flexible ones, the sampled LQR (seed 002 eq 89 at samplePeriod), the Kalman observer. The
// defaults are the LqrController FMU's start values (its cross-check set holds them equal).
struct LqgSettings {
  int flexibleModes = 2;
  LqrWeights weights{4000.0, 2e5, 50.0, 20.0, 100.0};
  double samplePeriod = 1e-3;
  bool oneSampleDelay = false;
  NoiseLevels noise{};
  double torqueLimit = 0.3;
};

// The LqrController FMU's design arm at its start values: the rig's beam with a 20 g payload and
// the rig's hub on 8 elements, 1 % modal damping.
model::ArmParameters lqrStartDesignArm();

LqgController designLqgController(const model::FlexibleArm& designArm, const LqgSettings& settings = {});

}  // namespace flexarm::control
