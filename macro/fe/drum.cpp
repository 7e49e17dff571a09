// SPDX-License-Identifier: MIT
#include "macro/fe/drum.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "base/error.h"
#include "macro/fe/boundaries.h"
#include "macro/fe/gather.h"
#include "macro/fe/petsc_check.h"

namespace fe2dem {

namespace {

// Steps of the central differences of the node kernel, relative to the drum's radius (and
// in radians for the angle). The kernel is piecewise smooth, with kinks at contact onset
// and at the stick/slip switch; the differences stay on the branch the node is on, so the
// derivatives are that branch's (one-sided at a kink) and exact to ~1e-8.
constexpr double kStep = 1e-8;

// The root of a non-increasing function f(x) -> {value, slope, tolerance} from x0: Newton
// steps of at most max_step, a step that doubles from `step` where the function is flat,
// and bisection once a bracket is known and Newton would leave it or does not halve |f|.
// The drum's equations are piecewise smooth (contact onset, stick/slip) and monotone, so
// this finds the root; `ok` is cleared when 200 evaluations do not.
template <class F>
double monotone_root(const F& f, double x0, double step, double max_step, bool& ok) {
  double x = x0;
  std::array<double, 3> g = f(x);
  double lo = NAN, hi = NAN;  // f(lo) > 0 > f(hi): lo < hi
  double last = INFINITY;     // |f| before this step
  for (int k = 0; k < 200; ++k) {
    if (std::abs(g[0]) <= g[2]) return x;
    const bool slow = std::abs(g[0]) > 0.5 * last;  // Newton does not contract here
    last = std::abs(g[0]);
    if (g[0] > 0) lo = x;
    else hi = x;
    double next;
    const bool bracket = !std::isnan(lo) && !std::isnan(hi);
    if (bracket && slow) {
      next = 0.5 * (lo + hi);
    } else if (g[1] < 0) {
      next = x - std::clamp(g[0] / g[1], -max_step, max_step);
    } else if (bracket) {
      next = 0.5 * (lo + hi);
    } else {
      next = x + (g[0] > 0 ? step : -step);
      step = std::min(2 * step, max_step);
    }
    if (bracket && !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    x = next;
    g = f(x);
  }
  if (std::abs(g[0]) > g[2]) ok = false;
  return x;
}

}  // namespace

DrumContact::DrumContact(const MacroDeck& deck, const FeMesh& mesh, const MaterialPoint& material)
    : spec_(*deck.drum), file_(deck.file), comm_(mesh.comm()), dim_(mesh.dim()) {
  // Penalty moduli (Pa; divided by h below): the deck's multiples of E, or the material's own.
  const double E = material.stiffness_scale();
  const double kn_mod = spec_.penalty ? *spec_.penalty * E : material.contact_modulus();
  const double kt_mod = spec_.tangential_penalty ? *spec_.tangential_penalty * E : kn_mod;
  const std::vector<char> on = select_nodes(spec_.surface, deck, mesh);
  Vec areas = face_areas(on, mesh);
  const PetscScalar* ar;
  FE2DEM_PETSC(VecGetArrayRead(areas, &ar));
  const VertexCoordinates coords(mesh.dm());
  const int v = dim_ - 1;
  // Maxima over the surface nodes of -x, x, the height, -y and y (the drum's axis in 3D).
  double ext[5] = {-1e300, -1e300, -1e300, -1e300, -1e300};
  for (PetscInt p = mesh.vertex_begin(); p < mesh.vertex_end(); ++p) {
    if (!on[p - mesh.vertex_begin()]) continue;
    const PetscInt row = mesh.global_dof(p, 0);
    if (row < 0) continue;  // another rank owns it
    Node n;
    n.row = row;
    for (int i = 0; i < dim_; ++i) n.X[i] = coords(p)[i];
    n.area = ar[row - mesh.row_begin()];
    if (!(n.area > 0)) continue;  // a node of the selection on no face of it
    // Penalties per unit area, modulus / h, with h the node's face size.
    const double h = dim_ == 3 ? std::sqrt(n.area) : n.area;
    n.kn = kn_mod * n.area / h;
    n.kt = kt_mod * n.area / h;
    n.xn = n.x = n.X;
    nodes_.push_back(n);
    ext[0] = std::max(ext[0], -n.X[0]);
    ext[1] = std::max(ext[1], n.X[0]);
    ext[2] = std::max(ext[2], n.X[v]);
    if (dim_ == 3) {
      ext[3] = std::max(ext[3], -n.X[1]);
      ext[4] = std::max(ext[4], n.X[1]);
    }
  }
  FE2DEM_PETSC(VecRestoreArrayRead(areas, &ar));
  FE2DEM_PETSC(VecDestroy(&areas));
  MPI_Allreduce(MPI_IN_PLACE, ext, 5, MPI_DOUBLE, MPI_MAX, comm_);
  const double xlo = -ext[0], xhi = ext[1];
  xlo_ = xlo, xhi_ = xhi;
  top_ = ext[2];
  // The abutments: ten times the normal penalty of a node of unit area.
  abutment_stiffness_ = 10 * kn_mod;
  width_ = dim_ == 3 ? ext[4] + ext[3] : 1.0;
  FE2DEM_CHECK(width_ > 0, file_ << ": drum.surface has no width along the drum's axis (y)");

  // The path must keep the drum's axis over the surface.
  const History& pos = spec_.position;
  std::vector<double> xs = pos.kind == History::Kind::Table ? pos.v : std::vector<double>{pos.at(0)};
  if (pos.kind == History::Kind::Linear || pos.kind == History::Kind::Sine)
    FE2DEM_FAIL(file_ << ": drum.position: a number or a table (the drum must stay over the surface)");
  const double reach = spec_.abutments ? spec_.radius : 0.0;  // on an abutment, beyond the ends
  for (double x : xs)
    if (x < xlo - reach - 1e-12 || x > xhi + reach + 1e-12)
      FE2DEM_FAIL(file_ << ": drum." << (spec_.passes ? "path" : "position") << " takes the drum's axis to x = " << x
                        << ", outside the surface it rolls on (x in [" << xlo - reach << ", " << xhi + reach << "]"
                        << (spec_.abutments ? ", abutments included" : "") << ")");

  height_unknown_ = spec_.line_load.has_value();
  angle_unknown_ = spec_.friction > 0 &&
                   (spec_.rotation == DrumSpec::Rotation::Towed || spec_.rotation == DrumSpec::Rotation::Torque);
  unknowns_ = int(height_unknown_) + int(angle_unknown_);
  can_ = ca_ = pos.at(0);
  thn_ = th_ = prescribed_angle(0);
  cvn_ = cv_ = height_unknown_ ? touching_height() : prescribed_height(0);
}

double DrumContact::prescribed_height(double t) const { return top_ - spec_.sinkage->at(t); }

double DrumContact::load(double t) const {
  double P = spec_.line_load->at(t);
  if (spec_.vibration_force > 0 && t > spec_.vibration_from && t < spec_.vibration_to)
    P += spec_.vibration_force * std::sin(2 * std::numbers::pi * spec_.vibration_frequency * (t - spec_.vibration_from));
  return P;
}

std::array<double, 2> DrumContact::inertia(double cv, double t) const {
  const double dt = t - tn_;
  if (!height_unknown_ || !(spec_.mass > 0) || !(dt > 0)) return {0, 0};
  const double m = spec_.mass * width_, b = spec_.newmark_beta;
  const double a = (cv - cvn_ - dt * vn_) / (b * dt * dt) - (0.5 / b - 1) * an_;
  return {m * a, m / (b * dt * dt)};
}

double DrumContact::prescribed_angle(double t) const {
  // Fixed: 0. Rolling, and a frictionless drum whatever its drive (its angle does not
  // matter then): as if it rolled without slip.
  if (spec_.rotation == DrumSpec::Rotation::Fixed && spec_.friction > 0) return 0;
  return -(spec_.position.at(t) - spec_.position.at(0)) / spec_.radius;
}

double DrumContact::touching_height() const {
  const int v = dim_ - 1;
  const double R = spec_.radius;
  double h = -1e300;
  for (const Node& n : nodes_) {
    const double dx = n.x[0] - ca_;
    if (std::abs(dx) < R) h = std::max(h, n.x[v] - dx * dx / (R + std::sqrt(R * R - dx * dx)));
  }
  MPI_Allreduce(MPI_IN_PLACE, &h, 1, MPI_DOUBLE, MPI_MAX, comm_);
  if (spec_.abutments) {
    // Level with the top beyond the ends; over the gap, the edge's corner.
    const double dx = ca_ < xlo_ ? 0.0 : ca_ > xhi_ ? 0.0 : std::min(ca_ - xlo_, xhi_ - ca_);
    if (dx < R) h = std::max(h, top_ - dx * dx / (R + std::sqrt(R * R - dx * dx)));
  }
  FE2DEM_CHECK(h > -1e299, file_ << ": no surface node under the drum at x = " << ca_);
  return h;
}

std::array<double, 2> DrumContact::abutment_force(double cv) const {
  if (!spec_.abutments) return {0, 0};
  std::array<double, 2> f = {0, 0};
  for (const double edge : {xlo_, xhi_}) {
    const bool beyond = edge == xlo_ ? ca_ <= xlo_ : ca_ >= xhi_;
    Vec3 corner = Vec3::Zero();
    corner[0] = beyond ? ca_ : edge;  // on the slab: the point under the axis
    corner[dim_ - 1] = top_;
    const double g = gap(corner, cv);
    if (g >= 0) continue;
    const double ra = ca_ - corner[0], rv = cv + spec_.radius - top_, d = std::hypot(ra, rv);
    f[0] += abutment_stiffness_ * (-g) * rv / d;
    f[1] += abutment_stiffness_ * (-g) * ra / d;
  }
  return f;
}

double DrumContact::gap(const Vec3& x, double cv) const {
  const double ra = x[0] - ca_, e = x[dim_ - 1] - cv;
  return gap(ra, e, std::hypot(ra, e - spec_.radius));
}

double DrumContact::gap(double ra, double e, double d) const {
  // e is the height above the drum's lowest point: the gap |x - centre| - R from small
  // differences, free of the cancellation that a penalty of 1e11 Pa/m would feel.
  const double R = spec_.radius;
  return (ra * ra + e * (e - 2 * R)) / (d + R);
}

std::array<double, 4> DrumContact::kernel(Node& n, const Vec3& x, double cv, double th, bool keep, const Branch* on,
                                          Branch* seen) const {
  const int v = dim_ - 1;
  const double R = spec_.radius;
  const double ra = x[0] - ca_, rv = x[v] - cv - R;
  const double d = std::hypot(ra, rv);
  const double gap = this->gap(ra, x[v] - cv, d);
  const double fn = n.lam - n.kn * gap;  // augmented: the multiplier plus the penalty
  std::array<double, 4> out = {0, 0, 0, 0};
  if (keep) {
    n.gap = gap;
    n.fn = std::max(fn, 0.0);
    n.contact = fn > 0;
    n.slip = false;
    n.tau[0] = n.tau[1] = 0;
    n.f.setZero();
  }
  const bool contact = on ? on->contact : fn > 0;
  if (seen) *seen = Branch{contact, false, fn};
  if (!contact) return out;
  const double na = ra / d, nv = rv / d;
  const double ta = -nv, tv = na;  // the drum's surface direction, counter-clockwise
  double tau[2] = {0, 0};
  bool slip = false;
  if (spec_.friction > 0) {
    // Slip of the node relative to the drum's surface point it touches, since the commit.
    const double dra = (x[0] - n.xn[0]) - (ca_ - can_), drv = (x[v] - n.xn[v]) - (cv - cvn_);
    tau[0] = n.taun[0] - n.kt * (ta * dra + tv * drv - R * (th - thn_));
    if (dim_ == 3) tau[1] = n.taun[1] - n.kt * (x[1] - n.xn[1]);
    const double norm = std::hypot(tau[0], tau[1]), cap = spec_.friction * fn;
    slip = on ? on->slip : norm > cap;
    if (slip && norm > 0) {
      tau[0] *= cap / norm;
      tau[1] *= cap / norm;
    }
  }
  out[0] = fn * na + tau[0] * ta;
  out[v] = fn * nv + tau[0] * tv;
  if (dim_ == 3) out[1] = tau[1];
  out[3] = -R * tau[0];  // torque on the drum: its lever R n crossed with -(force on the body)
  if (seen) seen->slip = slip;
  if (keep) {
    n.slip = slip;
    n.tau[0] = tau[0];
    n.tau[1] = tau[1];
    for (int i = 0; i < dim_; ++i) n.f[i] = out[i];
  }
  return out;
}

bool DrumContact::evaluate(Vec x, double t) {
  error_.clear();
  t_ = t;
  ca_ = spec_.position.at(t);
  const int v = dim_ - 1;
  {
    PetscInt r0;
    FE2DEM_PETSC(VecGetOwnershipRange(x, &r0, nullptr));
    const PetscScalar* xa;
    FE2DEM_PETSC(VecGetArrayRead(x, &xa));
    for (Node& n : nodes_)
      for (int i = 0; i < dim_; ++i) n.x[i] = n.X[i] + xa[n.row - r0 + i];
    FE2DEM_PETSC(VecRestoreArrayRead(x, &xa));
  }
  const double R = spec_.radius;
  const double P = height_unknown_ ? load(t) * width_ : 0;
  const double M = spec_.rotation == DrumSpec::Rotation::Torque ? spec_.torque.at(t) * width_ : 0;
  // The drum's equations: G0 = (upward force on the drum) - P, G1 = (torque on the drum)
  // + M, both non-increasing in the height and the angle; their Jacobian J by central
  // differences of the node kernels; the sum of the normal forces and the nodes in contact.
  struct Sweep {
    double G[2], J[2][2], fsum, count, ksum, ktsum;
  };
  const auto sweep = [&](double c, double a, bool keep) {
    double s[10] = {};
    const double hv = kStep * R, ha = kStep;
    for (Node& n : nodes_) {
      Branch b;
      const std::array<double, 4> y = kernel(n, n.x, c, a, keep, nullptr, &b);
      if (!b.contact) continue;
      s[0] -= y[v];
      s[1] += y[3];
      const std::array<double, 4> yp = kernel(n, n.x, c + hv, a, false, &b), ym = kernel(n, n.x, c - hv, a, false, &b);
      const std::array<double, 4> zp = kernel(n, n.x, c, a + ha, false, &b), zm = kernel(n, n.x, c, a - ha, false, &b);
      s[2] -= (yp[v] - ym[v]) / (2 * hv);
      s[3] -= (zp[v] - zm[v]) / (2 * ha);
      s[4] += (yp[3] - ym[3]) / (2 * hv);
      s[5] += (zp[3] - zm[3]) / (2 * ha);
      s[6] += b.fn;
      s[7] += 1;
      s[8] += n.kn;
      s[9] += n.kt;
    }
    MPI_Allreduce(MPI_IN_PLACE, s, 10, MPI_DOUBLE, MPI_SUM, comm_);
    if (spec_.abutments) {  // the same on every rank: added after the sum
      const double fa = abutment_force(c)[0] * width_;
      if (fa > 0) {
        s[0] += fa;
        s[2] += (abutment_force(c + hv)[0] - abutment_force(c - hv)[0]) * width_ / (2 * hv);
        s[6] += fa;
        s[7] += 1;
        s[8] += abutment_stiffness_ * width_;
      }
    }
    // A drum with a mass: the upward force less the line load accelerates it.
    const std::array<double, 2> in = inertia(c, t);
    return Sweep{{s[0] - P - in[0], s[1] + M}, {{s[2] - in[1], s[3]}, {s[4], s[5]}}, s[6], s[7], s[8], s[9]};
  };
  // The force is known to 1e-10 of the load, or to what the rounding of the heights allows
  // (the penalties, and a drum's inertia over the step, times a few ulps of the
  // coordinates). A vibrating drum's load may pull (exciter beyond the line load).
  const double ulp = 8 * std::numeric_limits<double>::epsilon() * (std::abs(top_) + std::abs(cv_) + 1e-6 * R);
  const double k_inertia = inertia(cv_, t)[1];
  const auto force_tol = [&](const Sweep& w) {
    return 1e-10 * std::max(std::abs(P), w.fsum) + ulp * (w.ksum + k_inertia) + 1e-300;
  };
  // The torque likewise, or to what the rounding of the angle a allows (a few ulps of it
  // times the sticking nodes' k_t R^2: near lift-off, where the caps are small, one ulp
  // can take a node from stick to slip, and 1e-10 of the load is below that jump).
  const auto torque_tol = [&](const Sweep& w, double a) {
    return 1e-10 * R * (spec_.friction * w.fsum + std::abs(M)) +
           4 * std::numeric_limits<double>::epsilon() * std::abs(a) * w.ktsum * R * R + 1e-300;
  };
  bool ok = true, inner_ok = true;
  // The angle for a given height (towed or driven drums); only the final one must succeed.
  const auto solve_angle = [&](double c, double a0, bool& ok) {
    if (!angle_unknown_) return prescribed_angle(t);
    return monotone_root(
        [&](double a) {
          const Sweep w = sweep(c, a, false);
          return std::array<double, 3>{w.G[1], w.J[1][1], torque_tol(w, a)};
        },
        a0, 1e-6, 0.05, ok);
  };
  double cv = height_unknown_ ? cv_ : prescribed_height(t);
  double th = angle_unknown_ ? th_ : prescribed_angle(t);
  // Not touching: lower the drum onto the surface (a drum with a mass may fly instead: its
  // equation of motion has a root off the surface too).
  if (height_unknown_ && k_inertia == 0 && sweep(cv, th, false).count == 0) {
    cv = touching_height();
    if (P > 0) cv -= 1e-9 * R;
  }
  if (height_unknown_) {
    cv = monotone_root(
        [&](double c) {
          th = solve_angle(c, th, inner_ok);
          const Sweep w = sweep(c, th, false);
          // The slope along the angle's solution.
          const double slope = w.J[0][0] - (angle_unknown_ && w.J[1][1] != 0 ? w.J[0][1] * w.J[1][0] / w.J[1][1] : 0);
          return std::array<double, 3>{w.G[0], slope, force_tol(w)};
        },
        cv, 1e-9 * R, 0.01 * R, ok);
  }
  th = solve_angle(cv, th, ok);
  if (!ok) {
    const Sweep w = sweep(cv, th, false);
    std::ostringstream o;
    o << "the drum's equilibrium has no solution at x = " << ca_ << " (force residual " << w.G[0]
      << " N, torque residual " << w.G[1] << " N m"
      << (spec_.rotation == DrumSpec::Rotation::Torque ? "; is the torque beyond what friction carries?" : "") << ")";
    error_ = o.str();
    return false;
  }
  cv_ = cv;
  th_ = th;
  if (const std::array<double, 2> in = inertia(cv, t); in[1] > 0) {
    acc_ = in[0] / (spec_.mass * width_);
    vel_ = vn_ + (t - tn_) * ((1 - spec_.newmark_gamma) * an_ + spec_.newmark_gamma * acc_);
  } else {
    acc_ = vel_ = 0;  // at rest: the start, or a drum without a mass
  }
  const Sweep w = sweep(cv, th, true);
  // The inverse of the unknowns' Jacobian, for the coupling block (a saturated equation,
  // every node slipping, has no inverse: its row is left out).
  Jinv_[0][0] = Jinv_[0][1] = Jinv_[1][0] = Jinv_[1][1] = 0;
  const double det = w.J[0][0] * w.J[1][1] - w.J[0][1] * w.J[1][0];
  if (height_unknown_ && angle_unknown_ && det != 0) {
    Jinv_[0][0] = w.J[1][1] / det, Jinv_[0][1] = -w.J[0][1] / det;
    Jinv_[1][0] = -w.J[1][0] / det, Jinv_[1][1] = w.J[0][0] / det;
  } else if (height_unknown_ && w.J[0][0] != 0) {
    Jinv_[0][0] = 1 / w.J[0][0];
  } else if (angle_unknown_ && !height_unknown_ && w.J[1][1] != 0) {
    Jinv_[1][1] = 1 / w.J[1][1];
  }
  return true;
}

void DrumContact::subtract_forces(Vec f) const {
  PetscInt r0;
  FE2DEM_PETSC(VecGetOwnershipRange(f, &r0, nullptr));
  PetscScalar* fa;
  FE2DEM_PETSC(VecGetArray(f, &fa));
  for (const Node& n : nodes_)
    if (n.contact)
      for (int i = 0; i < dim_; ++i) fa[n.row - r0 + i] -= n.f[i];
  FE2DEM_PETSC(VecRestoreArray(f, &fa));
}

void DrumContact::add_jacobian(Mat A) const {
  const int v = dim_ - 1, d = dim_;
  const double hx = kStep * spec_.radius, hv = kStep * spec_.radius, ha = kStep;
  // Per node in contact: D_x = d(kernel)/dx (4 x dim) and D_q = d(kernel)/d(height, angle).
  std::vector<PetscInt> rows;
  std::vector<double> dx, dq;
  for (const Node& n0 : nodes_) {
    if (!n0.contact) continue;
    Node n = n0;
    const Branch b{true, n0.slip};  // the last evaluation's
    rows.push_back(n.row);
    std::array<double, 12> Dx{};
    for (int j = 0; j < d; ++j) {
      Vec3 xp = n.x, xm = n.x;
      xp[j] += hx;
      xm[j] -= hx;
      const std::array<double, 4> yp = kernel(n, xp, cv_, th_, false, &b), ym = kernel(n, xm, cv_, th_, false, &b);
      for (int r = 0; r < 4; ++r) Dx[r * 3 + j] = (yp[r] - ym[r]) / (2 * hx);
    }
    const std::array<double, 4> yp = kernel(n, n.x, cv_ + hv, th_, false, &b),
                                ym = kernel(n, n.x, cv_ - hv, th_, false, &b);
    const std::array<double, 4> zp = kernel(n, n.x, cv_, th_ + ha, false, &b),
                                zm = kernel(n, n.x, cv_, th_ - ha, false, &b);
    for (int r = 0; r < 4; ++r) {
      dq.push_back((yp[r] - ym[r]) / (2 * hv));
      dq.push_back((zp[r] - zm[r]) / (2 * ha));
    }
    dx.insert(dx.end(), Dx.begin(), Dx.end());
    // The node's own stiffness: the residual holds -f.
    double K[9];
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) K[i * d + j] = -Dx[i * 3 + j];
    PetscInt idx[3] = {n.row, n.row + 1, n.row + 2};
    FE2DEM_PETSC(MatSetValues(A, d, idx, d, idx, K, ADD_VALUES));
  }
  if (unknowns_ > 0) {
    // dR_i/dx_j = dF_i/dq J^-1 dG/dx_j for every pair of nodes in contact, with the
    // equations' rows dG0/dx_j = -D_x[v] and dG1/dx_j = D_x[torque] gathered from all ranks.
    std::vector<double> mine;  // per node: row, then dG0/dx (3), dG1/dx (3)
    for (std::size_t k = 0; k < rows.size(); ++k) {
      mine.push_back(double(rows[k]));
      for (int j = 0; j < 3; ++j) mine.push_back(-dx[k * 12 + v * 3 + j]);
      for (int j = 0; j < 3; ++j) mine.push_back(dx[k * 12 + 3 * 3 + j]);
    }
    const std::vector<double> all = all_gather(mine, comm_);
    const std::size_t nall = all.size() / 7;
    std::vector<PetscInt> cols;
    for (std::size_t j = 0; j < nall; ++j)
      for (int c = 0; c < d; ++c) cols.push_back(PetscInt(all[7 * j]) + c);
    std::vector<double> block(std::size_t(d) * cols.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      // C = dF_i/dq J^-1 (dim x 2)
      double C[3][2];
      for (int i = 0; i < d; ++i)
        for (int b = 0; b < 2; ++b) C[i][b] = dq[k * 8 + i * 2 + 0] * Jinv_[0][b] + dq[k * 8 + i * 2 + 1] * Jinv_[1][b];
      for (int i = 0; i < d; ++i)
        for (std::size_t j = 0; j < nall; ++j)
          for (int c = 0; c < d; ++c)
            block[i * cols.size() + j * d + c] = C[i][0] * all[7 * j + 1 + c] + C[i][1] * all[7 * j + 4 + c];
      PetscInt idx[3] = {rows[k], rows[k] + 1, rows[k] + 2};
      FE2DEM_PETSC(MatSetValues(A, d, idx, PetscInt(cols.size()), cols.data(), block.data(), ADD_VALUES));
    }
  }
  FE2DEM_PETSC(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  FE2DEM_PETSC(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
}

void DrumContact::begin_step() {
  for (Node& n : nodes_) n.lam = n.lamn;
}

bool DrumContact::augment() {
  if (spec_.augmentations == 0) return false;
  double s[2] = {0, 0};  // largest change, largest force
  for (Node& n : nodes_) {
    s[0] = std::max(s[0], std::abs(n.fn - n.lam));
    s[1] = std::max(s[1], n.fn);
    n.lam = n.fn;
  }
  MPI_Allreduce(MPI_IN_PLACE, s, 2, MPI_DOUBLE, MPI_MAX, comm_);
  return s[0] > spec_.augmentation_tolerance * s[1];
}

std::vector<DrumContact::SurfacePoint> DrumContact::surface() const {
  std::vector<SurfacePoint> out;
  for (const Node& n : nodes_) out.push_back({n.X, n.xn - n.X});
  return out;
}

void DrumContact::commit() {
  for (Node& n : nodes_) {
    n.xn = n.x;
    n.lamn = n.lam = spec_.augmentations > 0 ? n.fn : 0;
    n.taun[0] = n.contact ? n.tau[0] : 0;
    n.taun[1] = n.contact ? n.tau[1] : 0;
  }
  can_ = ca_, cvn_ = cv_, thn_ = th_;
  tn_ = t_, vn_ = vel_, an_ = acc_;
}

void DrumContact::pack(std::vector<double>& out) const {
  out.insert(out.end(), {can_, cvn_, thn_, tn_, vn_, an_});
  for (const Node& n : nodes_) out.insert(out.end(), {n.xn[0], n.xn[1], n.xn[2], n.taun[0], n.taun[1], n.lamn});
}

const double* DrumContact::unpack(const double* in, const double* end) {
  FE2DEM_CHECK(end - in == std::ptrdiff_t(6 + 6 * nodes_.size()),
               "checkpoint drum state has " << (end - in) << " values on this rank, expected " << 6 + 6 * nodes_.size());
  can_ = ca_ = in[0], cvn_ = cv_ = in[1], thn_ = th_ = in[2];
  tn_ = t_ = in[3], vn_ = vel_ = in[4], an_ = acc_ = in[5];
  in += 6;
  for (Node& n : nodes_) {
    n.x = n.xn = Vec3(in[0], in[1], in[2]);
    n.taun[0] = in[3], n.taun[1] = in[4];
    n.lamn = n.lam = in[5];
    in += 6;
  }
  return in;
}

DrumContact::Measures DrumContact::measures() const {
  Measures m;
  m.x = ca_, m.height = cv_ + spec_.radius, m.angle = th_;
  m.sinkage = top_ - cv_;
  m.line_load = height_unknown_ ? load(t_) : NAN;
  double s[7] = {}, mx[3] = {-1e300, -1e300, 0};  // -min x, max x, peak pressure
  for (const Node& n : nodes_) {
    if (!n.contact) continue;
    s[6] += 0.5 * n.kn * n.gap * n.gap;
    if (n.kt > 0) s[6] += 0.5 * (n.tau[0] * n.tau[0] + n.tau[1] * n.tau[1]) / n.kt;
    for (int i = 0; i < dim_; ++i) s[i] -= n.f[i];
    s[3] -= spec_.radius * n.tau[0];
    s[4] += 1;
    s[5] += n.slip ? 1 : 0;
    mx[0] = std::max(mx[0], -n.x[0]);
    mx[1] = std::max(mx[1], n.x[0]);
    mx[2] = std::max(mx[2], n.fn / n.area);
  }
  MPI_Allreduce(MPI_IN_PLACE, s, 7, MPI_DOUBLE, MPI_SUM, comm_);
  MPI_Allreduce(MPI_IN_PLACE, mx, 3, MPI_DOUBLE, MPI_MAX, comm_);
  m.force = Vec3(s[0], s[1], s[2]) / width_;
  m.abutment_force = abutment_force(cv_)[0];
  m.torque = s[3] / width_;
  m.nodes_in_contact = long(s[4]);
  m.nodes_slipping = long(s[5]);
  m.contact_length = m.nodes_in_contact > 0 ? mx[1] + mx[0] : 0;
  m.peak_pressure = mx[2];
  m.spring_energy = s[6] / width_;
  m.velocity = vel_;
  m.acceleration = acc_;
  m.kinetic_energy = 0.5 * spec_.mass * vel_ * vel_;
  return m;
}

std::vector<DrumContact::NodeRow> DrumContact::contact_rows() const {
  const int v = dim_ - 1;
  std::vector<NodeRow> out;
  for (const Node& n : nodes_)
    if (n.contact) out.push_back({n.X[0], n.x[0], n.x[v], n.fn / n.area, n.tau[0] / n.area, n.slip});
  return out;
}

}  // namespace fe2dem
