#include "stimuli/mocap/rigid_align.h"

#include <Eigen/SVD>

namespace facestudy::mocap {

Eigen::Isometry3d ArunAlign(const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to) {
  const Eigen::Vector3d cf = from.rowwise().mean(), ct = to.rowwise().mean();
  const Eigen::Matrix3d h = (from.colwise() - cf) * (to.colwise() - ct).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  // A reflection (det < 0) is replaced by the nearest proper rotation.
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = svd.matrixV() * d * svd.matrixU().transpose();
  t.translation() = ct - t.linear() * cf;
  return t;
}

bool IsCollinear(const Eigen::Matrix3Xd& points, double relative) {
  if (points.cols() < 3) return true;
  const Eigen::Matrix3Xd c = points.colwise() - points.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(c);
  const Eigen::Vector3d s = svd.singularValues();
  return !(s[0] > 0) || s[1] < relative * s[0];
}

}  // namespace facestudy::mocap
