#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "gantry/loads/body_loads.hpp"
#include "gantry/loads/centre_loads.hpp"
#include "gantry/loads/distribution.hpp"
#include "gantry/loads/kinematics.hpp"
#include "search.hpp"

namespace gantry::envelope_detail {

namespace {

// The multi-affine loads at one state, without the rollers.
void record(const Model& model, const Plan& p, const State& s, Data& data, double* out) {
  compute_kinematics(model, s, data);
  compute_link_loads(model, s, data);
  reduce_loads_to_centres(model, data);
  const int n = model.n_axes();
  int ri = 0;
  for (int k = 0; k < n; ++k) {
    const Wrench& w = data.axis[k].centre_load_W;
    for (int c = 0; c < 3; ++c) out[centre_rec(k, c)] = w.force[c], out[centre_rec(k, 3 + c)] = w.moment[c];
    const Vector6 b = split_drive_load(model, data, k);
    out[drive_rec(n, k)] = data.axis[k].drive;
    // each parallel drive's force: linear in the centre load, so multi-affine as the drive's
    if (p.share_first[k] >= 0)
      for (size_t i = 0; i < data.axis[k].per_drive_N.size(); ++i)
        out[p.share_first[k] + static_cast<int>(i)] = data.axis[k].per_drive_N[i];
    if (ri < static_cast<int>(p.roller_axes.size()) && p.roller_axes[ri] == k) {
      for (int c = 0; c < 6; ++c) out[guide_rec(n, ri, c)] = b[c];
      ++ri;
    }
  }
}

// The coefficients of every record at (case cs, vertex v) from its samples over the angle grid
// (raw[s * n_rec + j]): a record whose samples agree keeps its mean only.
void fit_series(const Plan& p, int cs, int v, const double* raw, Series& ser) {
  for (int j = 0; j < p.n_rec; ++j) {
    double lo = kInf, hi = -kInf, mean = 0;
    for (int s = 0; s < p.S; ++s) {
      const double f = raw[s * p.n_rec + j];
      lo = std::min(lo, f), hi = std::max(hi, f), mean += f;
      ser.scale[j] = std::max(ser.scale[j], std::abs(f));
    }
    mean /= p.S;
    ser.mean[ser.flag(cs, v, j)] = mean;
    if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) continue;
    ser.varies[ser.flag(cs, v, j)] = 1;
    ser.any_varies[static_cast<size_t>(cs) * p.n_rec + j] = 1;
    ser.first[ser.flag(cs, v, j)] = static_cast<int>(ser.pool.size());
    ser.pool.resize(ser.pool.size() + p.S);
    // discrete Fourier transform on the tensor grid: exact for degree <= K (no aliasing)
    for (int h = 0; h < p.S; ++h) {
      Complex sum = 0;
      for (int s = 0; s < p.S; ++s) {
        double phase = 0;
        for (size_t r = 0; r < p.angles.size(); ++r)
          phase -= kTwoPi * p.harmonic[h][r] * p.sample[s][r] / (2 * p.angles[r].K + 1);
        sum += raw[s * p.n_rec + j] * Complex(std::cos(phase), std::sin(phase));
      }
      ser.pool[static_cast<size_t>(ser.first[ser.flag(cs, v, j)]) + h] = sum / static_cast<double>(p.S);
    }
  }
}

}  // namespace

void sample_series(const Model& model, const Plan& p, Envelope& env, Series& ser, std::vector<double>& all) {
  ser.pool.clear();
  ser.S = p.S;
  ser.n_rec = p.n_rec;
  ser.nv = p.nv;
  const size_t n_cases = p.cases.size();
  ser.mean.assign(n_cases * p.nv * p.n_rec, 0.0);
  ser.first.assign(n_cases * p.nv * p.n_rec, -1);
  ser.varies.assign(n_cases * p.nv * p.n_rec, 0);
  ser.any_varies.assign(n_cases * p.n_rec, 0);
  ser.scale.assign(p.n_rec, 0.0);
  std::vector<double> theta(p.angles.size());
  Data data(model);
  // The loads are affine in the accelerations at fixed positions, angles and speeds, so a vertex
  // is the load at zero acceleration plus +-(its change for each acceleration at +A): 1 + n_a
  // evaluations per corner of the positions instead of 2^n_a.
  std::vector<int> accel_dims, pos_dims;
  for (size_t i = 0; i < p.box.size(); ++i) (p.box[i].accel ? accel_dims : pos_dims).push_back(static_cast<int>(i));
  all.assign(static_cast<size_t>(p.nv) * p.S * p.n_rec, 0.0);  // [(v * S + s) * n_rec + j]
  std::vector<double> base(p.n_rec), step(accel_dims.size() * p.n_rec), corners;
  for (size_t cs = 0; cs < n_cases; ++cs) {
    for (int s = 0; s < p.S; ++s) {
      for (size_t r = 0; r < p.angles.size(); ++r) theta[r] = kTwoPi * p.sample[s][r] / (2 * p.angles[r].K + 1);
      for (int pv = 0; pv < (1 << pos_dims.size()); ++pv) {
        std::vector<double> x(p.box.size(), 0.0);
        int v0 = 0;
        for (size_t i = 0; i < pos_dims.size(); ++i) {
          const bool high = (pv >> i) & 1;
          x[pos_dims[i]] = high ? p.box[pos_dims[i]].hi : p.box[pos_dims[i]].lo;
          if (high) v0 |= 1 << pos_dims[i];
        }
        record(model, p, state_at(model, p, static_cast<int>(cs), x, theta), data, base.data());
        ++env.evaluations;
        for (size_t i = 0; i < accel_dims.size(); ++i) {
          std::vector<double> xa = x;
          xa[accel_dims[i]] = p.box[accel_dims[i]].hi;
          record(model, p, state_at(model, p, static_cast<int>(cs), xa, theta), data, &step[i * p.n_rec]);
          ++env.evaluations;
          for (int j = 0; j < p.n_rec; ++j) step[i * p.n_rec + j] -= base[j];
        }
        // every sign pattern of the accelerations, by doubling: start from all at -A and add
        // 2 x (change at +A) for each acceleration in turn (vectorisable, no branches)
        const int na = static_cast<int>(accel_dims.size());
        corners.resize((size_t{1} << na) * p.n_rec);
        for (int j = 0; j < p.n_rec; ++j) {
          double f = base[j];
          for (int i = 0; i < na; ++i) f -= step[i * p.n_rec + j];
          corners[j] = f;
        }
        for (int i = 0; i < na; ++i) {
          const double* st = &step[i * p.n_rec];
          for (int k = 0; k < (1 << i); ++k) {
            const double* from = &corners[static_cast<size_t>(k) * p.n_rec];
            double* to = &corners[static_cast<size_t>(k | (1 << i)) * p.n_rec];
            for (int j = 0; j < p.n_rec; ++j) to[j] = from[j] + 2 * st[j];
          }
        }
        for (int av = 0; av < (1 << na); ++av) {
          int v = v0;
          for (int i = 0; i < na; ++i)
            if ((av >> i) & 1) v |= 1 << accel_dims[i];
          std::copy_n(&corners[static_cast<size_t>(av) * p.n_rec], p.n_rec,
                      &all[(static_cast<size_t>(v) * p.S + s) * p.n_rec]);
        }
      }
    }
    for (int v = 0; v < p.nv; ++v)
      fit_series(p, static_cast<int>(cs), v, &all[static_cast<size_t>(v) * p.S * p.n_rec], ser);
  }
}

}  // namespace gantry::envelope_detail
