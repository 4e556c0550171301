#pragma once

#include <Eigen/Core>

#include <complex>

namespace moorsim::testing {

/// Eigenvalues of a general real square matrix (Eigen's EigenSolver, without eigenvectors).
/// Compiled once, optimized, in the support library: the test programs are built at -O0, where
/// the template's instantiation cost compile time in every test that used it and ran several times
/// slower. Throws std::runtime_error if the solver does not converge.
Eigen::VectorXcd general_eigenvalues(const Eigen::MatrixXd& a);

}  // namespace moorsim::testing
