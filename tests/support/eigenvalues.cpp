#include "support/eigenvalues.hpp"

#include <Eigen/Eigenvalues>

#include <stdexcept>

namespace moorsim::testing {

Eigen::VectorXcd general_eigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(a, false);
  if (eig.info() != Eigen::Success) throw std::runtime_error("EigenSolver did not converge");
  return eig.eigenvalues();
}

}  // namespace moorsim::testing
