// Fixture for generated_standalone_detects: needs a header outside the standard library (refused).
#pragma once
#include <Eigen/Core>
inline double law_needs_eigen(const Eigen::Vector3d& x) { return x.norm(); }
