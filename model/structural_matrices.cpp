#include "model/structural_matrices.hpp"

#include "model/beam_element.hpp"
#include "model/root_offset.hpp"

namespace flexarm::model {

StructuralMatrices assembleStructuralMatrices(const ArmParameters& p) {
  p.validate();
  const int n = p.elementCount;
  const int fullSize = 2 * n + 3;  // [theta, w_0, theta_0, ..., w_n, theta_n] before the BCs
  const double l = p.elementLength();
  Eigen::MatrixXd mFull = Eigen::MatrixXd::Zero(fullSize, fullSize);
  Eigen::MatrixXd kFull = Eigen::MatrixXd::Zero(fullSize, fullSize);
  const Matrix5 ke = elementStiffnessMatrix(l, p.flexuralRigidity());
  for (int k = 1; k <= n; ++k) {
    const Matrix5 me = elementMassMatrix(k, l, p.massPerLength());
    // Element k couples theta (global 0) with nodes k-1 and k (global 1 + 2(k-1) ...).
    const int map[5] = {0, 2 * k - 1, 2 * k, 2 * k + 1, 2 * k + 2};
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) {
        mFull(map[i], map[j]) += me(i, j);
        kFull(map[i], map[j]) += ke(i, j);
      }
    }
  }
  // Pinned hub: w_0 = theta_0 = 0 removes global rows/columns 1 and 2 (seed, after eq 7).
  const int size = 2 * n + 1;
  StructuralMatrices out;
  auto reduce = [&](const Eigen::MatrixXd& full) {
    Eigen::MatrixXd r(size, size);
    auto g = [](int i) { return i == 0 ? 0 : i + 2; };
    for (int i = 0; i < size; ++i)
      for (int j = 0; j < size; ++j) r(i, j) = full(g(i), g(j));
    return r;
  };
  out.mass = reduce(mFull);
  out.stiffness = reduce(kFull);

  const double L = p.length;
  const int wn = deflectionDof(n);
  const int tn = slopeDof(n);
  Eigen::MatrixXd& m = out.mass;
  m(kHubAngleDof, kHubAngleDof) += p.hubInertia + p.payloadMass * L * L + p.payloadRotaryInertia;
  m(kHubAngleDof, wn) += p.payloadMass * L;
  m(wn, kHubAngleDof) += p.payloadMass * L;
  m(wn, wn) += p.payloadMass;
  m(kHubAngleDof, tn) += p.payloadRotaryInertia;
  m(tn, kHubAngleDof) += p.payloadRotaryInertia;
  m(tn, tn) += p.payloadRotaryInertia;
  if (p.hubRadius != 0.0) addRootOffset(out, p, p.hubRadius);  // skipped at 0: the seed's matrices, bit for bit
  return out;
}

}  // namespace flexarm::model
