#pragma once
// The phi functions of exponential integrators, phi_0(Z) = e^Z and
//   phi_k(Z) = sum_j Z^j / (j + k)!,  so that  phi_k(Z) = I / k! + Z phi_{k+1}(Z),
// for k = 0..4, of Z and of Z / 2 (the half step), for a small dense matrix. Computed by
// balancing (a diagonal similarity of powers of two, exact in floating point, which evens the rows
// and columns of a matrix whose positions and rates differ by orders of magnitude), scaling by
// 2^-s until the norm is at most 1/4, a Taylor series of phi_4, the recurrence above for phi_3..phi_0,
// and s doublings
//   phi_k(2W) = 2^-k [ e^W phi_k(W) + sum_{j=1..k} phi_j(W) / (k - j)! ].
// The doubling before the last gives the functions of Z / 2.
#include <Eigen/Core>
#include <array>

namespace flexarm::model::two_link {

struct PhiFunctions {
  std::array<Eigen::MatrixXd, 5> of;      // phi_k(Z)
  std::array<Eigen::MatrixXd, 5> ofHalf;  // phi_k(Z / 2)
  int doublings = 0;                      // s
};

// Throws flexarm::Error(InvalidArgument) for a matrix that is not square, empty or not finite.
PhiFunctions phiFunctions(const Eigen::Ref<const Eigen::MatrixXd>& z);

}  // namespace flexarm::model::two_link
