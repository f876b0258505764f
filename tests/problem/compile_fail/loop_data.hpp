// The data of the loop-closer compile-fail cases: a place descriptor and a confirmed match.
#pragma once
#include <Eigen/Core>

struct Place {
  Eigen::Vector4d descriptor;
};
struct Match {
  Eigen::Vector3d z;
  Eigen::Matrix3d cov;
};
