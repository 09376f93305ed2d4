#include "moments.h"

#include <algorithm>

namespace primseg {
namespace {

using moments_detail::kSymmetricTables;

}  // namespace

void PositionMoments::addPoint(const Eigen::Vector3d& q, double weight) {
  // Entries in the order of kSymmetricTables.entries3/entries4, written out (speed: constant
  // indices); each product is formed left to right as in weight·q_i·q_j·q_k(·q_l).
  const double x = q[0], y = q[1], z = q[2];
  s0 += weight;
  s1 += weight * q;
  s2.noalias() += weight * q * q.transpose();
  s3[0] += weight * x * x * x;
  s3[1] += weight * x * x * y;
  s3[2] += weight * x * x * z;
  s3[3] += weight * x * y * y;
  s3[4] += weight * x * y * z;
  s3[5] += weight * x * z * z;
  s3[6] += weight * y * y * y;
  s3[7] += weight * y * y * z;
  s3[8] += weight * y * z * z;
  s3[9] += weight * z * z * z;
  s4[0] += weight * x * x * x * x;
  s4[1] += weight * x * x * x * y;
  s4[2] += weight * x * x * x * z;
  s4[3] += weight * x * x * y * y;
  s4[4] += weight * x * x * y * z;
  s4[5] += weight * x * x * z * z;
  s4[6] += weight * x * y * y * y;
  s4[7] += weight * x * y * y * z;
  s4[8] += weight * x * y * z * z;
  s4[9] += weight * x * z * z * z;
  s4[10] += weight * y * y * y * y;
  s4[11] += weight * y * y * y * z;
  s4[12] += weight * y * y * z * z;
  s4[13] += weight * y * z * z * z;
  s4[14] += weight * z * z * z * z;
}

void PositionMoments::add(const PositionMoments& other) {
  s0 += other.s0;
  s1 += other.s1;
  s2 += other.s2;
  for (int e = 0; e < 10; ++e) s3[e] += other.s3[e];
  for (int e = 0; e < 15; ++e) s4[e] += other.s4[e];
}

namespace {

// One entry of the shifted 3rd and 4th orders (binomial expansion of Σw·Π(q_i - t_i) over every
// subset of the multi-index). Templates so that every index is a compile-time constant: the
// compiler then reads the moments straight from their slots (speed; the arithmetic, and so
// every bit of the result, is that of the loop it replaces).
template <int I, int J, int K>
inline double shiftedThird(const PositionMoments& m, const Eigen::Vector3d& t) {
  constexpr int e = kSymmetricTables.order3[(I * 3 + J) * 3 + K];
  return m.s3[e] - t[I] * m.s2(J, K) - t[J] * m.s2(I, K) - t[K] * m.s2(I, J) +
         t[I] * t[J] * m.s1[K] + t[I] * t[K] * m.s1[J] + t[J] * t[K] * m.s1[I] -
         t[I] * t[J] * t[K] * m.s0;
}

template <int I, int J, int K, int L>
inline double shiftedFourth(const PositionMoments& m, const Eigen::Vector3d& t) {
  constexpr int e = kSymmetricTables.order4[((I * 3 + J) * 3 + K) * 3 + L];
  return m.s4[e] - t[I] * m.third(J, K, L) - t[J] * m.third(I, K, L) - t[K] * m.third(I, J, L) -
         t[L] * m.third(I, J, K) + t[I] * t[J] * m.s2(K, L) + t[I] * t[K] * m.s2(J, L) +
         t[I] * t[L] * m.s2(J, K) + t[J] * t[K] * m.s2(I, L) + t[J] * t[L] * m.s2(I, K) +
         t[K] * t[L] * m.s2(I, J) - t[I] * t[J] * t[K] * m.s1[L] - t[I] * t[J] * t[L] * m.s1[K] -
         t[I] * t[K] * t[L] * m.s1[J] - t[J] * t[K] * t[L] * m.s1[I] +
         t[I] * t[J] * t[K] * t[L] * m.s0;
}

}  // namespace

PositionMoments PositionMoments::shifted(const Eigen::Vector3d& t) const {
  PositionMoments out;
  out.s0 = s0;
  out.s1 = s1 - t * s0;
  out.s2 = s2 - t * s1.transpose() - s1 * t.transpose() + s0 * t * t.transpose();
  // Entries in the order of kSymmetricTables.entries3/entries4 (sorted multi-indices).
  out.s3 = {shiftedThird<0, 0, 0>(*this, t), shiftedThird<0, 0, 1>(*this, t),
            shiftedThird<0, 0, 2>(*this, t), shiftedThird<0, 1, 1>(*this, t),
            shiftedThird<0, 1, 2>(*this, t), shiftedThird<0, 2, 2>(*this, t),
            shiftedThird<1, 1, 1>(*this, t), shiftedThird<1, 1, 2>(*this, t),
            shiftedThird<1, 2, 2>(*this, t), shiftedThird<2, 2, 2>(*this, t)};
  out.s4 = {shiftedFourth<0, 0, 0, 0>(*this, t), shiftedFourth<0, 0, 0, 1>(*this, t),
            shiftedFourth<0, 0, 0, 2>(*this, t), shiftedFourth<0, 0, 1, 1>(*this, t),
            shiftedFourth<0, 0, 1, 2>(*this, t), shiftedFourth<0, 0, 2, 2>(*this, t),
            shiftedFourth<0, 1, 1, 1>(*this, t), shiftedFourth<0, 1, 1, 2>(*this, t),
            shiftedFourth<0, 1, 2, 2>(*this, t), shiftedFourth<0, 2, 2, 2>(*this, t),
            shiftedFourth<1, 1, 1, 1>(*this, t), shiftedFourth<1, 1, 1, 2>(*this, t),
            shiftedFourth<1, 1, 2, 2>(*this, t), shiftedFourth<1, 2, 2, 2>(*this, t),
            shiftedFourth<2, 2, 2, 2>(*this, t)};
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
