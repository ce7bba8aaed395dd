// Four doubles processed by one instruction where the CPU has AVX (two SSE2 halves otherwise):
// GCC's and clang's vector extension, and 3-vectors and 3x3 matrices of them, one lane per
// sample. Private to the library: the roller maps' block products (roller_warm_start.hpp) and
// the four-sample evaluation of load histories (evaluate_x4.hpp) are written with them.
#pragma once

#if defined(__GNUC__)
#define GANTRY_HAS_LANES4 1

#include <cstdint>
#include <cstring>

#include "gantry/core/types.hpp"
#include "unchecked.hpp"

// the helpers below are always inlined, so their four-lane values never cross a call (the
// warning is about the ABI of such calls in the baseline clones; GCC reports it at the end of the
// including file, so it stays off there)
#pragma GCC diagnostic ignored "-Wpsabi"

namespace gantry::unchecked {

// aligned to 32 bytes in every clone (the baseline target would give them 16, which an AVX clone
// reading them with aligned loads does not expect). A template argument loses the attribute, so
// containers hold them inside structs (std::vector<Lanes4> would not be aligned).
using Lanes4 = double __attribute__((vector_size(32), aligned(32)));
using Mask4 = std::int64_t __attribute__((vector_size(32), aligned(32)));

GANTRY_HOT_INLINE Lanes4 lanes(const double* p) {
  Lanes4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
GANTRY_HOT_INLINE Lanes4 splat(double x) { return Lanes4{x, x, x, x}; }
GANTRY_HOT_INLINE bool any_lane(Mask4 m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }
GANTRY_HOT_INLINE bool every_lane(Mask4 m) { return (m[0] & m[1] & m[2] & m[3]) != 0; }
// |x| lane by lane: the sign bit cleared, as std::abs does
GANTRY_HOT_INLINE Lanes4 abs_lanes(Lanes4 x) {
  constexpr std::int64_t magnitude = INT64_MAX;
  return reinterpret_cast<Lanes4>(reinterpret_cast<Mask4>(x) & Mask4{magnitude, magnitude, magnitude, magnitude});
}

// a 3-vector in each lane
struct V3x4 {
  Lanes4 x, y, z;
};
// a 3x3 matrix in each lane, m[row][col]
struct M3x4 {
  Lanes4 m[3][3];
};

GANTRY_HOT_INLINE V3x4 zero3() { return {splat(0), splat(0), splat(0)}; }
// the same vector in every lane
GANTRY_HOT_INLINE V3x4 splat3(const Vector3& v) { return {splat(v.x()), splat(v.y()), splat(v.z())}; }
GANTRY_HOT_INLINE V3x4 operator+(const V3x4& a, const V3x4& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
GANTRY_HOT_INLINE V3x4 operator-(const V3x4& a, const V3x4& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
GANTRY_HOT_INLINE V3x4& operator+=(V3x4& a, const V3x4& b) { return a = a + b; }
GANTRY_HOT_INLINE V3x4& operator-=(V3x4& a, const V3x4& b) { return a = a - b; }
GANTRY_HOT_INLINE V3x4 operator*(const V3x4& a, Lanes4 s) { return {a.x * s, a.y * s, a.z * s}; }
// a vector of the model (the same in every lane) times a value per lane
GANTRY_HOT_INLINE V3x4 scaled(const Vector3& d, Lanes4 s) { return {d.x() * s, d.y() * s, d.z() * s}; }
GANTRY_HOT_INLINE V3x4 cross(const V3x4& a, const V3x4& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
GANTRY_HOT_INLINE Lanes4 dot(const V3x4& a, const V3x4& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
GANTRY_HOT_INLINE Lanes4 dot(const V3x4& a, const Vector3& d) { return a.x * d.x() + a.y * d.y() + a.z * d.z(); }
GANTRY_HOT_INLINE V3x4 operator*(const M3x4& R, const V3x4& v) {
  return {R.m[0][0] * v.x + R.m[0][1] * v.y + R.m[0][2] * v.z, R.m[1][0] * v.x + R.m[1][1] * v.y + R.m[1][2] * v.z,
          R.m[2][0] * v.x + R.m[2][1] * v.y + R.m[2][2] * v.z};
}
GANTRY_HOT_INLINE V3x4 transpose_times(const M3x4& R, const V3x4& v) {
  return {R.m[0][0] * v.x + R.m[1][0] * v.y + R.m[2][0] * v.z, R.m[0][1] * v.x + R.m[1][1] * v.y + R.m[2][1] * v.z,
          R.m[0][2] * v.x + R.m[1][2] * v.y + R.m[2][2] * v.z};
}
// a matrix of the model (the same in every lane) times a vector per lane
GANTRY_HOT_INLINE V3x4 operator*(const Matrix3& A, const V3x4& v) {
  return {A(0, 0) * v.x + A(0, 1) * v.y + A(0, 2) * v.z, A(1, 0) * v.x + A(1, 1) * v.y + A(1, 2) * v.z,
          A(2, 0) * v.x + A(2, 1) * v.y + A(2, 2) * v.z};
}
GANTRY_HOT_INLINE V3x4 operator*(const M3x4& R, const Vector3& v) {
  return {R.m[0][0] * v.x() + R.m[0][1] * v.y() + R.m[0][2] * v.z(),
          R.m[1][0] * v.x() + R.m[1][1] * v.y() + R.m[1][2] * v.z(),
          R.m[2][0] * v.x() + R.m[2][1] * v.y() + R.m[2][2] * v.z()};
}
GANTRY_HOT_INLINE M3x4 operator*(const M3x4& A, const M3x4& B) {
  M3x4 C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) C.m[r][c] = A.m[r][0] * B.m[0][c] + A.m[r][1] * B.m[1][c] + A.m[r][2] * B.m[2][c];
  return C;
}
GANTRY_HOT_INLINE M3x4 identity3() {
  M3x4 I;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) I.m[r][c] = splat(r == c ? 1.0 : 0.0);
  return I;
}

}  // namespace gantry::unchecked

#endif
