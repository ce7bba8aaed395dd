// The warm start of solve_roller_reactions: whether the rollers' last piece still holds at a new
// load, and its reactions if so. Private to the library, and inline so that distribute_loads'
// clones (unchecked.hpp) take it in whole: the load then stays in registers from the drive split
// to the roller maps, instead of crossing a call through memory (where a 16-byte load waits
// on a load stored 8 bytes at a time).
#pragma once

#include <cmath>
#include <cstring>

#include "gantry/model/roller_system.hpp"
#include "lanes4.hpp"
#include "unchecked.hpp"

namespace gantry::unchecked {

// what a load leaves that no reactions can produce: exactly the unbalanced part for a spanning
// piece's (or the bilateral) minimum-norm reactions
// (its square, and the part itself)
GANTRY_HOT_INLINE double unbalanced_part_sq(const RollerSystem& s, const double* b) {
  double sum = 0;
  for (Eigen::Index r = 0, rows = s.left_null.rows(); r < rows; ++r) {
    double v = s.left_null(r, 0) * b[0];
    for (Eigen::Index c = 1; c < 6; ++c) v += s.left_null(r, c) * b[c];
    sum += v * v;
  }
  return sum;
}
GANTRY_HOT_INLINE double unbalanced_part(const RollerSystem& s, const double* b) {
  return std::sqrt(unbalanced_part_sq(s, b));
}

// the load with its moments divided by the layout's lever (multiplied by its inverse, kept with
// the system: a division's latency sat on this path), so that one tolerance serves all six rows,
// and its squared norm (the warm start's tests need no square root, whose latency would sit on
// this path too)
struct ScaledLoad {
  double b[6];
  double norm_sq;
  double norm() const { return std::sqrt(norm_sq); }
};
GANTRY_HOT_INLINE ScaledLoad scaled_load(const RollerSystem& s, const double* b_raw) {
  ScaledLoad out;
  double* b = out.b;
  const double inv_L = s.inv_length_scale;
  b[0] = b_raw[0], b[1] = b_raw[1], b[2] = b_raw[2];
  b[3] = b_raw[3] * inv_L, b[4] = b_raw[4] * inv_L, b[5] = b_raw[5] * inv_L;
  out.norm_sq = b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3] + b[4] * b[4] + b[5] * b[5];
  return out;
}

inline bool balances(double unbalanced, double b_norm) { return unbalanced <= 1e-9 * b_norm + 1e-12; }

// The warm start's tests in squares of the scaled load's norm |b| (no square root on its path),
// for one state (solve_in_piece) and four (evaluate_x4.cpp) alike: the load balances where its
// unbalanced part u holds u^2 <= kWarmBalanceRelSq |b|^2 + kWarmBalanceAbsSq, the sufficient test
// for balances()' u <= 1e-9 |b| + 1e-12; a piece's inequality holds where its row y >= 0 or
// y^2 <= kWarmPieceRelSq |b|^2, the full solve's 1e-12 |b| a hair inside for rounding.
inline constexpr double kWarmBalanceRelSq = 1e-18;
inline constexpr double kWarmBalanceAbsSq = 1e-24;
inline constexpr double kWarmPieceRelSq = (1 - 1e-9) * 1e-24;

// Products M b for a map in the block layout of RollerPiece::G_blocks (every row of each block,
// the padding's zeros included), each row summed in column order. Written with four-lane vectors
// where the compiler has them (it does not vectorise the plain loops by itself here): one AVX
// register per block in the x86-64-v3 clones, two SSE2 halves in the baseline ones. b's six
// broadcasts are made once per piece (Splat6) and passed by value, so that they stay in registers.
static_assert(kRollerBlock == 4, "the block products are written for blocks of four rows");
#if defined(GANTRY_HAS_LANES4)
// the four rows of M b of the block at m, from b's six elements splat over four lanes
GANTRY_HOT_INLINE Lanes4 block_rows(const double* m, Lanes4 b0, Lanes4 b1, Lanes4 b2, Lanes4 b3, Lanes4 b4, Lanes4 b5) {
  Lanes4 acc = lanes(m) * b0;
  acc += lanes(m + 4) * b1;
  acc += lanes(m + 8) * b2;
  acc += lanes(m + 12) * b3;
  acc += lanes(m + 16) * b4;
  acc += lanes(m + 20) * b5;
  return acc;
}

// b's six elements, each over four lanes, made once for both products of a piece
struct Splat6 {
  Lanes4 b0, b1, b2, b3, b4, b5;
};
GANTRY_HOT_INLINE Splat6 splat6(const double* b) {
  return {splat(b[0]), splat(b[1]), splat(b[2]), splat(b[3]), splat(b[4]), splat(b[5])};
}

// whether every row y of M b holds y >= -tol, tested as y >= 0 or y^2 <= tol_sq = tol^2 (no
// square root): a piece's inequalities, four at a time (the padding rows read 0, which holds)
GANTRY_HOT_INLINE bool block_rows_hold(const double* m, size_t values, const Splat6& b, double tol_sq) {
  const Lanes4 limit = splat(tol_sq), zero = splat(0.0);
  Mask4 below = {0, 0, 0, 0};
  for (const double* end = m + values; m != end; m += 6 * kRollerBlock) {
    const Lanes4 y = block_rows(m, b.b0, b.b1, b.b2, b.b3, b.b4, b.b5);
    below |= (y < zero) & (y * y > limit);
  }
  return (below[0] | below[1] | below[2] | below[3]) == 0;
}

// y = max(M b, floor) block by block (y and floor hold whole blocks): a piece's reactions with
// the cam followers' radial loads clamped at zero. `v < f ? f : v` keeps a NaN, as
// std::max(v, 0.0) does.
GANTRY_HOT_INLINE void block_apply(const double* m, size_t values, const Splat6& b, const double* floor, double* y) {
  for (const double* end = m + values; m != end; m += 6 * kRollerBlock, y += kRollerBlock, floor += kRollerBlock) {
    const Lanes4 r = block_rows(m, b.b0, b.b1, b.b2, b.b3, b.b4, b.b5), f = lanes(floor);
    const Lanes4 clamped = r < f ? f : r;
    std::memcpy(y, &clamped, sizeof clamped);
  }
}
#else
inline void block_product(const double* m, size_t values, const double* b, double* y) {
  for (const double* end = m + values; m != end; m += 6 * kRollerBlock, y += kRollerBlock)
    for (int r = 0; r < kRollerBlock; ++r) {
      double acc = m[r] * b[0];
      for (int c = 1; c < 6; ++c) acc += m[c * kRollerBlock + r] * b[c];
      y[r] = acc;
    }
}
inline bool block_rows_hold(const double* m, size_t values, const double* b, double tol_sq) {
  double y[kMaxRollerUnknowns + kRollerBlock];
  block_product(m, values, b, y);
  for (size_t r = 0; r < values / 6; ++r)
    if (y[r] < 0 && y[r] * y[r] > tol_sq) return false;
  return true;
}
inline void block_apply(const double* m, size_t values, const double* b, const double* floor, double* y) {
  block_product(m, values, b, y);
  for (size_t r = 0; r < values / 6; ++r) y[r] = y[r] < floor[r] ? floor[r] : y[r];
}
#endif

// The reactions of one piece at b (scaled), when its inequalities hold there within tol
// (tol_sq = tol^2) and the load balances, written in whole blocks into x (kMaxRollerUnknowns
// values). Only a piece that spans what A spans has its multipliers checked, so only such a piece
// proves optimality; a narrower one can balance b without being the minimum-norm solution.
GANTRY_HOT_INLINE bool piece_solution_sq(const RollerSystem& s, const RollerPiece& pc, const double* b, double tol_sq,
                                         bool balanced, double* x) {
  if (!pc.spans || !balanced) return false;
#if defined(GANTRY_HAS_LANES4)
  const Splat6 bs = splat6(b);
#else
  const double* bs = b;
#endif
  // G's rows are unit vectors: one tolerance on b's scale serves them all
  if (!block_rows_hold(pc.G_blocks.data(), pc.G_blocks.size(), bs, tol_sq)) return false;
  block_apply(pc.X_blocks.data(), pc.X_blocks.size(), bs, s.floor_blocks.data(), x);
  return true;
}
GANTRY_HOT_INLINE bool piece_solution(const RollerSystem& s, const RollerPiece& pc, const double* b, double tol,
                                      bool balanced, double* x) {
  return piece_solution_sq(s, pc, b, tol * tol, balanced, x);
}

// The warm start of solve_roller_reactions alone: whether its piece `piece` holds at the load
// (sl: scaled_load of b_raw; it balances and its inequalities hold), and if so its reactions in x (system.A.cols()
// values) and the load's unbalanced part, as solve_roller_reactions would return them. x must hold kMaxRollerUnknowns
// values: the reactions are written in whole blocks of kRollerBlock.
GANTRY_HOT_INLINE bool solve_in_piece(const RollerSystem& s, const ScaledLoad& sl, int piece, double* x,
                                      double& unbalanced) {
  if (piece < 0 || piece >= static_cast<int>(s.pieces.size())) return false;
  // as solve_roller_reactions: the unbalanced part of the scaled load, then the piece's
  // inequalities, with squared tests. The balance test is the sufficient u^2 <= a^2 + c^2 for
  // balances()' u <= a + c (a = 1e-9 |b|, c = 1e-12), so that a load it refuses, in the thin band
  // between the two, goes to solve_roller_reactions, which gives the same answer; the inequalities
  // keep the warm start's 1e-12 |b|, a hair inside it for rounding.
  const double u_sq = unbalanced_part_sq(s, sl.b);
  unbalanced = std::sqrt(u_sq);
  const bool balanced = u_sq <= kWarmBalanceRelSq * sl.norm_sq + kWarmBalanceAbsSq;
  return piece_solution_sq(s, s.pieces[piece], sl.b, kWarmPieceRelSq * sl.norm_sq, balanced, x);
}

}  // namespace gantry::unchecked
