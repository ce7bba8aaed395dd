#include "gantry/loads/roller_solver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>

#include "roller_warm_start.hpp"

namespace gantry {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using SubMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxRollerUnknowns>;

RollerVector project(const RollerSystem& s, const RollerVector& d) {
  RollerVector x = d;
  for (int i = 0; i < x.size(); ++i)
    if (s.unilateral[i] && x[i] < 0) x[i] = 0;
  return x;
}

// minimum-norm least squares on the columns flagged in `in`, zero elsewhere
RollerVector subset_least_squares(const RollerMatrix& A, const std::vector<bool>& in, const Vector6& b) {
  const int n = static_cast<int>(A.cols());
  SubMatrix As(6, 0);
  std::vector<int> cols;
  for (int i = 0; i < n; ++i)
    if (in[i]) cols.push_back(i);
  As.resize(6, static_cast<Eigen::Index>(cols.size()));
  for (size_t c = 0; c < cols.size(); ++c) As.col(static_cast<Eigen::Index>(c)) = A.col(cols[c]);
  RollerVector x = RollerVector::Zero(n);
  if (cols.empty()) return x;
  const Eigen::CompleteOrthogonalDecomposition<SubMatrix> cod(As);
  const RollerVector z = cod.solve(b);
  for (size_t c = 0; c < cols.size(); ++c) x[cols[c]] = z[static_cast<Eigen::Index>(c)];
  return x;
}

// Lawson-Hanson active set for min |A x - b| with x >= 0 on the unilateral unknowns, the others
// free (Lawson & Hanson, Solving Least Squares Problems, 1974, ch. 23). Used to tell whether any
// admissible reactions balance the load at all.
RollerVector nonnegative_least_squares(const RollerSystem& s, const Vector6& b, double tol) {
  const int n = static_cast<int>(s.A.cols());
  std::vector<bool> passive(n);
  for (int i = 0; i < n; ++i) passive[i] = !s.unilateral[i];
  RollerVector x = subset_least_squares(s.A, passive, b);
  for (int outer = 0; outer < 4 * n + 8; ++outer) {
    const RollerVector w = s.A.transpose() * (b - s.A * x);
    int j = -1;
    double best = tol;
    for (int i = 0; i < n; ++i)
      if (!passive[i] && w[i] > best) best = w[i], j = i;
    if (j < 0) break;
    passive[j] = true;
    for (int inner = 0; inner < 4 * n + 8; ++inner) {
      const RollerVector z = subset_least_squares(s.A, passive, b);
      double alpha = 1;
      int blocking = -1;
      for (int i = 0; i < n; ++i)
        if (passive[i] && s.unilateral[i] && z[i] <= 0) {
          const double a = x[i] / (x[i] - z[i]);
          if (a < alpha) alpha = a, blocking = i;
        }
      if (blocking < 0) {
        x = z;
        break;
      }
      x += alpha * (z - x);
      for (int i = 0; i < n; ++i)
        if (passive[i] && s.unilateral[i] && x[i] <= tol * 1e-3) passive[i] = false, x[i] = 0;
    }
  }
  return x;
}

double unbalanced_part(const RollerSystem& s, const Vector6& b) { return unchecked::unbalanced_part(s, b.data()); }
using unchecked::balances;
using unchecked::piece_solution;
using unchecked::scaled_load;
using unchecked::ScaledLoad;

bool piece_solution(const RollerSystem& s, const RollerPiece& pc, const Vector6& b, double tol, bool balanced,
                    RollerVector& x) {
  double y[kMaxRollerUnknowns];
  if (!piece_solution(s, pc, b.data(), tol, balanced, y)) return false;
  x = Eigen::Map<const RollerVector>(y, pc.X.rows());
  return true;
}

double dual_value(const Vector6& b, const Vector6& u, const RollerVector& x) {
  return b.dot(u) - 0.5 * x.squaredNorm();
}

// Lift-off that no precomputed piece settles (more cam followers than pieces are kept for, or a
// load at a piece's boundary) and tipping. Kept out of line so that the common paths above stay
// small.
[[gnu::noinline]] RollerSolution solve_general(const RollerSystem& s, const Vector6& b, double tol) {
  RollerSolution out;
  const int n = static_cast<int>(s.A.cols());
  // is any admissible x in equilibrium? (if not, the member tips: report the best it can do)
  const RollerVector ls = nonnegative_least_squares(s, b, tol);
  const double residual = (s.A * ls - b).norm();
  if (residual > 1e-9 * b.norm() + 1e-12) {
    out.x = ls;
    out.balanced = false;
    out.unbalanced = residual;
    return out;
  }

  // semismooth Newton on the concave dual phi(u) = b.u - |x(u)|^2 / 2, x(u) = max(0, A^T u)
  const Matrix6 G = s.A * s.A.transpose();
  Vector6 u = G.completeOrthogonalDecomposition().solve(b);
  RollerVector x = project(s, s.A.transpose() * u);
  for (int it = 0; it < 200; ++it) {
    const Vector6 r = b - s.A * x;
    if (r.norm() <= tol) break;
    Matrix6 H = Matrix6::Zero();
    const RollerVector d = s.A.transpose() * u;
    for (int i = 0; i < n; ++i)
      if (!s.unilateral[i] || d[i] > 0) H += s.A.col(i) * s.A.col(i).transpose();
    H.diagonal().array() += 1e-13 * (H.trace() + 1);
    const Vector6 step = H.ldlt().solve(r);
    const double phi0 = dual_value(b, u, x);
    double t = 1;
    for (int ls_it = 0; ls_it < 80; ++ls_it, t *= 0.5) {
      const Vector6 ut = u + t * step;
      const RollerVector xt = project(s, s.A.transpose() * ut);
      if (dual_value(b, ut, xt) >= phi0 + 1e-4 * t * r.dot(step) || ls_it == 79) {
        u = ut;
        x = xt;
        break;
      }
    }
  }
  // polish: the exact minimum-norm reactions on the loaded set the iteration found
  std::vector<bool> loaded(n);
  for (int i = 0; i < n; ++i) loaded[i] = !s.unilateral[i] || x[i] > 0;
  const RollerVector polished = subset_least_squares(s.A, loaded, b);
  bool admissible_polish = (s.A * polished - b).norm() <= tol * 10;
  for (int i = 0; i < n; ++i)
    if (s.unilateral[i] && polished[i] < -tol) admissible_polish = false;
  if (admissible_polish) x = project(s, polished);
  out.x = x;
  out.unbalanced = (s.A * x - b).norm();
  out.balanced = out.unbalanced <= 1e-9 * b.norm() + 1e-12;
  if (!out.balanced) {  // not converged: the least-squares reactions are in equilibrium, use them
    out.x = ls;
    out.unbalanced = residual;
    out.balanced = true;
  }
  return out;
}

}  // namespace

// One function, a little long on purpose: the warm start, the piece scan and the least-squares
// fall-back share the scaled load and its tolerances, and read best as one sequence.
RollerSolution solve_roller_reactions(const RollerSystem& s, const Vector6& b_raw, int* piece_hint) {
  const ScaledLoad sl = scaled_load(s, b_raw.data());
  const Vector6 b = Eigen::Map<const Vector6>(sl.b);
  const double b_norm = sl.norm();
  const double tol = 1e-12 * (b_norm + 1e-300);
  RollerSolution out;
  const int n = static_cast<int>(s.A.cols());
  if (n == 0) {
    out.x.resize(0);
    out.unbalanced = b.norm();
    out.balanced = out.unbalanced <= 1e-9 * (b_raw.norm() + 1e-300);
    return out;
  }
  int dummy = -1;
  int& hint = piece_hint ? *piece_hint : dummy;
  out.unbalanced = unbalanced_part(s, b);
  out.balanced = balances(out.unbalanced, b_norm);
  // warm start: the piece of the caller's last solve (a history's next sample is nearly always
  // in the same one), proven by its inequalities like any other
  if (hint >= 0 && hint < static_cast<int>(s.pieces.size())) {
    out.x.resize(n);
    // (out.x's storage holds kMaxRollerUnknowns values, whole blocks for piece_solution)
    if (piece_solution(s, s.pieces[hint], b.data(), 1e-12 * b_norm, out.balanced, out.x.data())) return out;
  }
  hint = -1;

  // fast path: the bilateral minimum-norm reactions are admissible (no roller lifts off)
  out.x = s.A_pinv * b;
  bool admissible = true;
  for (int i = 0; i < n && admissible; ++i)
    if (s.unilateral[i] && out.x[i] < -tol) admissible = false;
  if (admissible) {
    for (int i = 0; i < n; ++i)
      if (s.unilateral[i] && out.x[i] < 0) out.x[i] = 0;
    if (!s.piece_of_mask.empty()) hint = s.piece_of_mask.back();  // every follower in contact
    return out;
  }

  // the piece that the bilateral solution's signs point at, then any piece whose inequalities hold
  if (!s.pieces.empty()) {
    const RollerVector x0 = out.x;
    long mask = 0;
    for (int i = 0, f = 0; i < n; ++i)
      if (s.unilateral[i]) mask |= static_cast<long>(x0[i] >= -tol) << f++;  // ties count as contact
    // active set on the pieces, one follower at a time: the most violated inequality of the
    // current piece flips its follower (out if the piece would pull it, in if its multiplier
    // says it would push), keeping to pieces that span what A spans, until all hold
    const double ptol = 1e-12 * b_norm;
    const auto spans = [&](long m) {
      const int pi = s.piece_of_mask[static_cast<size_t>(m)];
      return pi >= 0 && s.pieces[pi].spans;
    };
    if (!spans(mask)) mask = static_cast<long>(s.piece_of_mask.size()) - 1;  // every follower in contact
    int guess = -1;
    for (int it = 0; it < 4 * n + 8 && spans(mask); ++it) {
      guess = s.piece_of_mask[static_cast<size_t>(mask)];
      const RollerPiece& pc = s.pieces[guess];
      double worst = -ptol;
      long flip = 0;
      for (size_t g = 0; g < pc.ineq.size(); ++g) {
        const double v = pc.ineq[g].dot(b) / pc.ineq_norm[g];
        const long bit = 1L << s.follower_bit[pc.ineq_unknown[g]];
        if (v < worst && spans(mask ^ bit)) worst = v, flip = bit;
      }
      if (flip == 0) {
        if (piece_solution(s, pc, b, ptol, out.balanced, out.x)) {
          hint = guess;
          return out;
        }
        break;
      }
      mask ^= flip;
    }
    for (size_t pi = 0; pi < s.pieces.size(); ++pi)
      if (static_cast<int>(pi) != guess && piece_solution(s, s.pieces[pi], b, ptol, out.balanced, out.x)) {
        hint = static_cast<int>(pi);
        return out;
      }
  }

  return solve_general(s, b, tol);
}

}  // namespace gantry
