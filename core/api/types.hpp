#pragma once
// Basic numeric types shared by the core and by every plugin.
#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace strand {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
/// Column-major compressed sparse column matrix with 32-bit indices (KLU/UMFPACK "di" layout).
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Index of a degree of freedom in the model's list of all DOFs (fixed ones included).
using DofId = int;

}  // namespace strand
