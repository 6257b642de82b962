#include "model/two_link/seed_pole_fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "common/error.hpp"
#include "model/two_link/link_modes.hpp"

namespace flexarm::model::two_link {
namespace {

constexpr int kModes = 3;  // the seed's three per link (figure 4)

// The residual vector r with J = r' r: sqrt(w) times each log residual, 24 entries.
Eigen::VectorXd weightedResiduals(const TwoLinkParameters& arm) {
  const std::vector<SeedPoleResidual> rows = seedPoleResiduals(arm);
  Eigen::VectorXd r(2 * static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double s = std::sqrt(rows[k].weight);
    r(2 * static_cast<Eigen::Index>(k)) = s * rows[k].frequencyResidual;
    r(2 * static_cast<Eigen::Index>(k) + 1) = s * rows[k].decayResidual;
  }
  return r;
}

TwoLinkParameters withLogValues(TwoLinkParameters arm, const Eigen::VectorXd& logValues) {
  for (std::size_t k = 0; k < kSeedFitParameters.size(); ++k)
    parameterValue(arm, kSeedFitParameters[k]) = std::exp(logValues(static_cast<Eigen::Index>(k)));
  return arm;
}

}  // namespace

const char* toString(SeedFitParameter parameter) {
  switch (parameter) {
    case SeedFitParameter::Link1YoungsModulus:
      return "link1YoungsModulus";
    case SeedFitParameter::Link2YoungsModulus:
      return "link2YoungsModulus";
    case SeedFitParameter::Link1Damping:
      return "link1Damping";
    case SeedFitParameter::Link2Damping:
      return "link2Damping";
  }
  return "?";
}

double& parameterValue(TwoLinkParameters& arm, SeedFitParameter parameter) {
  switch (parameter) {
    case SeedFitParameter::Link1YoungsModulus:
      return arm.link1.youngsModulus;
    case SeedFitParameter::Link2YoungsModulus:
      return arm.link2.youngsModulus;
    case SeedFitParameter::Link1Damping:
      return arm.link1.dampingCoefficient;
    case SeedFitParameter::Link2Damping:
      return arm.link2.dampingCoefficient;
  }
  throw Error(ErrorCode::InvalidArgument, "parameterValue: unknown SeedFitParameter");
}

std::vector<std::complex<double>> subsystemPoles(const TwoLinkParameters& arm, int link) {
  if (link != 1 && link != 2) throw Error(ErrorCode::InvalidArgument, "subsystemPoles: link must be 1 or 2");
  const LinkParameters& p = link == 1 ? arm.link1 : arm.link2;
  const LinkModes modes =
      computeLinkModes(p, link == 1 ? arm.link1TipBody() : arm.link2TipBody(), arm.modeCount, arm.shearCorrection);
  std::vector<std::complex<double>> poles;
  for (int i = 0; i < modes.count; ++i) {
    const double rate = p.dampingCoefficient / modes.modalMass(i),
                 omega = modes.frequency(i);  // eq 55
    const double imaginary2 = omega * omega - 0.25 * rate * rate;
    if (!(imaginary2 > 0.0))
      throw Error(ErrorCode::InvalidArgument, "subsystemPoles: mode " + std::to_string(i + 1) + " of link " +
                                                  std::to_string(link) + " is overdamped (c_j / m_ij >= 2 omega_ij)");
    poles.emplace_back(-0.5 * rate, std::sqrt(imaginary2));
  }
  return poles;
}

std::vector<SeedPoleResidual> seedPoleResiduals(const TwoLinkParameters& arm) {
  TwoLinkParameters seedModes = arm;
  seedModes.modeCount = kModes;
  std::vector<SeedPoleResidual> rows;
  for (int link = 1; link <= 2; ++link) {
    const std::vector<std::complex<double>> poles = subsystemPoles(seedModes, link);
    const auto& seed = kSeedOpenLoopPoles[static_cast<std::size_t>(link - 1)];
    for (int i = 0; i < kModes; ++i) {
      SeedPoleResidual row;
      row.link = link;
      row.mode = i + 1;
      row.seed = seed[static_cast<std::size_t>(i)];
      row.model = poles[static_cast<std::size_t>(i)];
      row.frequencyResidual = std::log(row.model.imag() / row.seed.imag());
      row.decayResidual = std::log(row.model.real() / row.seed.real());
      const double ratio = seed[0].imag() / row.seed.imag();
      row.weight = ratio * ratio;
      rows.push_back(row);
    }
  }
  return rows;
}

double seedPoleObjective(const TwoLinkParameters& arm) { return weightedResiduals(arm).squaredNorm(); }

SeedPoleFit fitSeedPoles(const TwoLinkParameters& start) {
  const Eigen::Index n = static_cast<Eigen::Index>(kSeedFitParameters.size());
  Eigen::VectorXd x(n);
  {
    TwoLinkParameters copy = start;
    for (Eigen::Index k = 0; k < n; ++k)
      x(k) = std::log(parameterValue(copy, kSeedFitParameters[static_cast<std::size_t>(k)]));
  }
  SeedPoleFit fit;
  fit.startObjective = seedPoleObjective(start);
  Eigen::VectorXd r = weightedResiduals(withLogValues(start, x));
  double cost = r.squaredNorm(), lambda = 1e-3;
  const double h = 1e-6;  // in log space: a relative step of 1e-6
  for (int iteration = 1; iteration <= 200; ++iteration) {
    Eigen::MatrixXd jacobian(r.size(), n);
    for (Eigen::Index k = 0; k < n; ++k) {
      Eigen::VectorXd up = x, down = x;
      up(k) += h;
      down(k) -= h;
      jacobian.col(k) =
          (weightedResiduals(withLogValues(start, up)) - weightedResiduals(withLogValues(start, down))) / (2 * h);
    }
    const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    const Eigen::VectorXd gradient = jacobian.transpose() * r;
    bool improved = false;
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += lambda * normal.diagonal();
      const Eigen::VectorXd step = -damped.ldlt().solve(gradient);
      const Eigen::VectorXd trial = x + step;
      Eigen::VectorXd trialResiduals;
      try {
        trialResiduals = weightedResiduals(withLogValues(start, trial));
      } catch (const Error&) {  // an overdamped trial: shorten the step
        lambda *= 10.0;
        continue;
      }
      const double trialCost = trialResiduals.squaredNorm();
      if (trialCost < cost) {
        const double change = cost - trialCost;
        x = trial;
        r = trialResiduals;
        cost = trialCost;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        if (change <= 1e-14 * cost) {
          fit.iterations = iteration;
          fit.arm = withLogValues(start, x);
          fit.objective = cost;
          fit.residuals = seedPoleResiduals(fit.arm);
          return fit;
        }
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) {  // no descent left at any damping: a minimum to rounding
      fit.iterations = iteration;
      fit.arm = withLogValues(start, x);
      fit.objective = cost;
      fit.residuals = seedPoleResiduals(fit.arm);
      return fit;
    }
  }
  throw Error(ErrorCode::NotConverged,
              "fitSeedPoles: no minimum of the seed-pole objective within 200 "
              "iterations");
}

void writeSeedPoleFitTable(std::ostream& out, const SeedPoleFit& fit) {
  char line[256];
  out << "link,mode,seed real,seed imaginary,model real,model "
         "imaginary,frequency residual,decay residual,weight\n";
  for (const SeedPoleResidual& row : fit.residuals) {
    std::snprintf(line, sizeof line, "%d,%d,%.2f,%.2f,%.4f,%.4f,%.5f,%.5f,%.5f\n", row.link, row.mode, row.seed.real(),
                  row.seed.imag(), row.model.real(), row.model.imag(), row.frequencyResidual, row.decayResidual,
                  row.weight);
    out << line;
  }
  out << "parameter,fitted value,objective\n";
  TwoLinkParameters arm = fit.arm;
  for (SeedFitParameter parameter : kSeedFitParameters) {
    std::snprintf(line, sizeof line, "%s,%.6g,%.6g\n", toString(parameter), parameterValue(arm, parameter),
                  fit.objective);
    out << line;
  }
}

}  // namespace flexarm::model::two_link
