#include "moments.h"

#include <algorithm>

namespace primseg {
namespace {

using moments_detail::kSymmetricTables;

}  // namespace

void PositionMoments::addPoint(const Eigen::Vector3d& q, double weight) {
  const auto& index = kSymmetricTables;
  s0 += weight;
  s1 += weight * q;
  s2.noalias() += weight * q * q.transpose();
  for (int e = 0; e < 10; ++e) {
    const auto& m = index.entries3[e];
    s3[e] += weight * q[m[0]] * q[m[1]] * q[m[2]];
  }
  for (int e = 0; e < 15; ++e) {
    const auto& m = index.entries4[e];
    s4[e] += weight * q[m[0]] * q[m[1]] * q[m[2]] * q[m[3]];
  }
}

void PositionMoments::add(const PositionMoments& other) {
  s0 += other.s0;
  s1 += other.s1;
  s2 += other.s2;
  for (int e = 0; e < 10; ++e) s3[e] += other.s3[e];
  for (int e = 0; e < 15; ++e) s4[e] += other.s4[e];
}

PositionMoments PositionMoments::shifted(const Eigen::Vector3d& t) const {
  // Binomial expansion of Σw·Π(q_i - t_i) over every subset of the multi-index.
  const auto& index = kSymmetricTables;
  PositionMoments out;
  out.s0 = s0;
  out.s1 = s1 - t * s0;
  out.s2 = s2 - t * s1.transpose() - s1 * t.transpose() + s0 * t * t.transpose();
  for (int e = 0; e < 10; ++e) {
    const int i = index.entries3[e][0], j = index.entries3[e][1], k = index.entries3[e][2];
    out.s3[e] = s3[e] - t[i] * s2(j, k) - t[j] * s2(i, k) - t[k] * s2(i, j) + t[i] * t[j] * s1[k] +
                t[i] * t[k] * s1[j] + t[j] * t[k] * s1[i] - t[i] * t[j] * t[k] * s0;
  }
  for (int e = 0; e < 15; ++e) {
    const int i = index.entries4[e][0], j = index.entries4[e][1], k = index.entries4[e][2],
              l = index.entries4[e][3];
    out.s4[e] = s4[e] - t[i] * third(j, k, l) - t[j] * third(i, k, l) - t[k] * third(i, j, l) -
                t[l] * third(i, j, k) + t[i] * t[j] * s2(k, l) + t[i] * t[k] * s2(j, l) +
                t[i] * t[l] * s2(j, k) + t[j] * t[k] * s2(i, l) + t[j] * t[l] * s2(i, k) +
                t[k] * t[l] * s2(i, j) - t[i] * t[j] * t[k] * s1[l] - t[i] * t[j] * t[l] * s1[k] -
                t[i] * t[k] * t[l] * s1[j] - t[j] * t[k] * t[l] * s1[i] +
                t[i] * t[j] * t[k] * t[l] * s0;
  }
  return out;
}

double PositionMoments::contract3(const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                                  const Eigen::Vector3d& z) const {
  double sum = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) sum += x[i] * y[j] * z[k] * third(i, j, k);
  return sum;
}

double PositionMoments::quadricSquaredSum(const Eigen::Matrix3d& m, const Eigen::Vector3d& b,
                                          double c) const {
  // F² = (pᵀMp)² + 2(pᵀMp)(b·p) + (2c·M + b bᵀ):ppᵀ + 2c·b·p + c²
  double quartic = 0.0, cubic = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double mij = m(i, j);
      if (mij == 0.0) continue;
      for (int k = 0; k < 3; ++k) {
        cubic += mij * b[k] * third(i, j, k);
        for (int l = 0; l < 3; ++l) quartic += mij * m(k, l) * fourth(i, j, k, l);
      }
    }
  const Eigen::Matrix3d quadraticForm = 2.0 * c * m + b * b.transpose();
  const double quadratic = (quadraticForm.array() * s2.array()).sum();
  return quartic + 2.0 * cubic + quadratic + 2.0 * c * b.dot(s1) + c * c * s0;
}

void NormalMoments::addFace(const Eigen::Vector3d& normal, const Eigen::Vector3d& centroid,
                            double weight) {
  area += weight;
  n1 += weight * normal;
  n2.noalias() += weight * normal * normal.transpose();
  tangentOffset += weight * normal.dot(centroid) * normal;
}

void NormalMoments::add(const NormalMoments& other) {
  area += other.area;
  n1 += other.n1;
  n2 += other.n2;
  tangentOffset += other.tangentOffset;
}

NormalMoments NormalMoments::shifted(const Eigen::Vector3d& t) const {
  NormalMoments out = *this;
  out.tangentOffset = tangentOffset - n2 * t;
  return out;
}

}  // namespace primseg
