// SPDX-License-Identifier: MIT
#include "diagnose/material_paths.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "base/error.h"

namespace fe2dem {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Mat3 cauchy(const MaterialResponse& r, const Mat3& F) { return r.P * F.transpose() / F.determinant(); }

/// A root of the decreasing function g between x0 (g0 = g(x0)) and a point found by
/// stepping away from it by `step`, doubling; bracketed secant (Illinois) to |g| <= tol.
double decreasing_root(const std::function<double(double)>& g, double x0, double g0, double step, double tol) {
  if (std::abs(g0) <= tol) return x0;
  const double dir = g0 > 0 ? 1 : -1;  // g decreasing: positive g wants a larger x
  double a = x0, ga = g0, b = x0, gb = g0;
  for (int k = 0; k < 60 && gb * dir > 0; ++k, step *= 2) {
    a = b;
    ga = gb;
    b = x0 + dir * step;
    gb = g(b);
    FE2DEM_CHECK(std::isfinite(gb), "the stress control found no finite stress at " << b);
  }
  FE2DEM_CHECK(gb * dir <= 0, "the stress control found no bracket for the target stress");
  int side = 0;
  for (int k = 0; k < 200; ++k) {
    const double x = (a * gb - b * ga) / (gb - ga);
    const double gx = g(x);
    if (std::abs(gx) <= tol || std::abs(b - a) <= 1e-15 * std::abs(x)) return x;
    if (gx * gb < 0) {
      a = b;
      ga = gb;
      side = 0;
    } else if (side == -1) {
      ga *= 0.5;  // Illinois: halve the end that stays
    } else {
      side = -1;
    }
    b = x;
    gb = gx;
  }
  return b;
}

}  // namespace

PathKind path_kind(const std::string& name) {
  if (name == "uniaxial_strain") return PathKind::uniaxial_strain;
  if (name == "isotropic") return PathKind::isotropic;
  if (name == "isotropic_stress") return PathKind::isotropic_stress;
  if (name == "simple_shear") return PathKind::simple_shear;
  if (name == "triaxial") return PathKind::triaxial;
  FE2DEM_FAIL("unknown path kind '" << name
                                    << "'; expected uniaxial_strain, isotropic, isotropic_stress, simple_shear or triaxial");
}

const char* path_kind_name(PathKind k) {
  switch (k) {
    case PathKind::uniaxial_strain: return "uniaxial_strain";
    case PathKind::isotropic: return "isotropic";
    case PathKind::isotropic_stress: return "isotropic_stress";
    case PathKind::simple_shear: return "simple_shear";
    case PathKind::triaxial: return "triaxial";
  }
  return "";
}

std::vector<std::string> path_channels(PathKind k) {
  switch (k) {
    case PathKind::uniaxial_strain: return {"axial", "lateral"};
    case PathKind::isotropic: return {"p"};
    case PathKind::isotropic_stress: return {"volumetric_strain"};
    case PathKind::simple_shear: return {"shear", "p"};
    case PathKind::triaxial: return {"q", "volumetric_strain"};
  }
  return {};
}

bool is_strain_channel(const std::string& name) { return name == "volumetric_strain"; }

PathResponse drive_path(const MaterialPoint& point, PathKind kind, const std::vector<double>& strain,
                        double confinement, double max_increment, double compaction) {
  FE2DEM_CHECK(max_increment > 0, "drive_path: max_increment must be positive");
  const std::size_t n = strain.size(), nc = path_channels(kind).size();
  PathResponse out;
  out.channels.assign(nc, std::vector<double>(n, kNaN));
  out.volumetric_strain.assign(n, kNaN);
  std::unique_ptr<MaterialPoint> mp = point.clone();
  const double tol = 1e-9 * std::max(confinement, 1.0);  // Pa, on the lateral stress
  // A step whose trial the material refuses (a return mapping that does not converge far
  // outside a small surface) is done as two halves, as the FE solver cuts a step back.
  constexpr int kMaxHalvings = 12;
  std::size_t k = 0;
  try {
    // The mean Cauchy stress of a trial at the isotropic stretch x.
    const auto p_at = [&](double x) { return -cauchy(mp->trial(x * Mat3::Identity(), 1), x * Mat3::Identity()).trace() / 3; };
    // Consolidation (a triaxial path, or another one given a confinement: a sample
    // prepared at that pressure): isotropic compression in volumetric steps of at most
    // max_increment until p passes the confinement, then the stretch that gives it exactly.
    double s = 1;
    if (confinement > 0) {
      double p = 0, de = max_increment;
      for (int it = 0; it < 100000; ++it) {
        const double s_next = std::cbrt(std::pow(s, 3) - de);
        double p_next;
        try {
          p_next = p_at(s_next);
        } catch (const Error&) {
          FE2DEM_CHECK(de > max_increment / (1 << kMaxHalvings), "the consolidation failed at p = " << p << " Pa");
          de /= 2;
          continue;
        }
        if (p_next >= confinement) {
          s = decreasing_root([&](double x) { return p_at(x) - confinement; }, s, p - confinement, s - s_next, tol);
          break;
        }
        mp->commit();
        s = s_next;
        p = p_next;
        de = std::min(2 * de, max_increment);
        FE2DEM_CHECK(s > 0.1, "the consolidation did not reach the confinement " << confinement << " Pa");
      }
      mp->trial(s * Mat3::Identity(), 1);
      mp->commit();
    }
    if (kind == PathKind::isotropic_stress) {
      // Each record's mean stress by the isotropic stretch, from the last one's; a stress
      // the material refuses in one step is reached in two halves (in p).
      const double J0 = s * s * s;
      double p = confinement > 0 ? confinement : p_at(1);
      std::function<void(double, int)> reach = [&](double target, int depth) {
        try {
          const double ptol = 1e-9 * std::max(std::abs(target), 1.0);
          s = decreasing_root([&](double x) { return p_at(x) - target; }, s, p - target, 1e-4 * s, ptol);
          mp->trial(s * Mat3::Identity(), 1);
          mp->commit();
          p = target;
        } catch (const Error&) {
          if (depth >= kMaxHalvings) throw;
          reach(0.5 * (p + target), depth + 1);
          reach(target, depth + 1);
        }
      };
      for (; k < n; ++k) {
        reach(strain[k], 0);
        out.volumetric_strain[k] = out.channels[0][k] = 1 - s * s * s / J0;
      }
      return out;
    }
    if (kind == PathKind::simple_shear) {
      // Kinematic along F(t) from t = a (committed) to b in sub-steps of at most
      // max_increment, a sub-step the material refuses done as two halves.
      std::function<Mat3(double)> F_at;
      MaterialResponse last;
      std::function<void(double, double, int)> go = [&](double a, double b, int depth) {
        try {
          last = mp->trial(F_at(b), 1);
          mp->commit();
        } catch (const Error&) {
          if (depth >= kMaxHalvings) throw;
          go(a, 0.5 * (a + b), depth + 1);
          go(0.5 * (a + b), b, depth + 1);
        }
      };
      const auto walk = [&](double a, double b) {
        const int sub = std::max(1, static_cast<int>(std::ceil(std::abs(b - a) / max_increment)));
        for (int j = 1; j <= sub; ++j) go(a + (b - a) * (j - 1) / sub, a + (b - a) * j / sub, 0);
      };
      F_at = [&](double t) -> Mat3 { return Eigen::Vector3d(s, s, s * (1 - t)).asDiagonal(); };
      walk(0, compaction);
      const Mat3 F0 = F_at(compaction);
      F_at = [&](double g) -> Mat3 {
        Mat3 F = F0;
        F(0, 2) = g * F0(2, 2);
        return F;
      };
      double g = 0;
      for (; k < n; ++k) {
        walk(g, strain[k]);
        g = strain[k];
        const Mat3 F = F_at(g), sg = cauchy(last, F);
        out.channels[0][k] = sg(0, 2);
        out.channels[1][k] = -sg.trace() / 3;
        out.volumetric_strain[k] = 1 - F.determinant() / (s * s * s);
      }
      return out;
    }
    if (kind == PathKind::triaxial) {
      FE2DEM_CHECK(confinement > 0, "a triaxial path needs a positive confinement");
      const double J0 = s * s * s;
      double lambda = s, dlambda = 0;  // the last step's change of the lateral stretch
      Mat3 F = Mat3::Identity(), sig = Mat3::Zero();
      // Axial strain a to b at the confinement (lambda from the lateral stress), the search
      // started from the stretch extrapolated from the last step.
      std::function<void(double, double, int)> advance = [&](double a, double b, int depth) {
        const double Fz = s * (1 - b), lambda0 = lambda;
        const auto g = [&](double l) {
          const Mat3 Fl = Eigen::Vector3d(l, l, Fz).asDiagonal();
          const Mat3 sl = cauchy(mp->trial(Fl, 1), Fl);
          return -0.5 * (sl(0, 0) + sl(1, 1)) - confinement;
        };
        try {
          const double x0 = lambda + dlambda;
          lambda = decreasing_root(g, x0, g(x0), 0.1 * std::abs(dlambda) + 1e-8 * lambda, tol);
          dlambda = lambda - lambda0;
          F = Eigen::Vector3d(lambda, lambda, Fz).asDiagonal();
          sig = cauchy(mp->trial(F, 1), F);
          mp->commit();
        } catch (const Error&) {
          if (depth >= kMaxHalvings) throw;
          lambda = lambda0;
          dlambda = 0;
          advance(a, 0.5 * (a + b), depth + 1);
          advance(0.5 * (a + b), b, depth + 1);
        }
      };
      double e = 0;
      for (; k < n; ++k) {
        const int sub = std::max(1, static_cast<int>(std::ceil(std::abs(strain[k] - e) / max_increment)));
        for (int j = 1; j <= sub; ++j) advance(e + (strain[k] - e) * (j - 1) / sub, e + (strain[k] - e) * j / sub, 0);
        out.channels[0][k] = -sig(2, 2) + 0.5 * (sig(0, 0) + sig(1, 1));
        out.volumetric_strain[k] = out.channels[1][k] = 1 - F.determinant() / J0;
        e = strain[k];
      }
      return out;
    }
    // Mold and walls: kinematic from the consolidated state (the identity without a
    // confinement), the platens leaving the sample where its stress vanishes.
    const auto F_of = [&](double e) -> Mat3 {
      if (kind == PathKind::isotropic) return s * std::cbrt(1 - e) * Mat3::Identity();
      return Eigen::Vector3d(s, s, s * (1 - e)).asDiagonal();
    };
    Mat3 sig = Mat3::Zero();
    double e = 0;  // the committed strain
    // Strain a (committed) to b; false where unloading reaches a state the platens cannot
    // hold (the stress they carry not positive), with the state left at the last sub-step.
    std::function<bool(double, double, int)> advance = [&](double a, double b, int depth) -> bool {
      try {
        const Mat3 F = F_of(b);
        const Mat3 sb = cauchy(mp->trial(F, 1), F);
        const double carried = kind == PathKind::isotropic ? -sb.trace() / 3 : -sb(2, 2);
        if (b < a && carried <= 0) return false;
        mp->commit();
        sig = sb;
        e = b;
        return true;
      } catch (const Error&) {
        if (depth >= kMaxHalvings) throw;
        return advance(a, 0.5 * (a + b), depth + 1) && advance(0.5 * (a + b), b, depth + 1);
      }
    };
    bool detached = false;
    for (; k < n; ++k) {
      const double e_start = e;
      const int sub = std::max(1, static_cast<int>(std::ceil(std::abs(strain[k] - e_start) / max_increment)));
      for (int j = 1; j <= sub && !detached; ++j) {
        if (advance(e, e_start + (strain[k] - e_start) * j / sub, 0)) continue;
        // Unloading: the platens leave where the stress they carry vanishes. Walls on every
        // side leave an unstressed sample; a mold's top platen leaves the sample free to
        // expand upwards (sigma_zz = 0) while the sides keep what they hold.
        detached = true;
        if (kind == PathKind::isotropic) {
          sig.setZero();
        } else {
          const auto g = [&](double fz) {
            const Mat3 Fz = Eigen::Vector3d(s, s, fz).asDiagonal();
            return -cauchy(mp->trial(Fz, 1), Fz)(2, 2);
          };
          const double f0 = s * (1 - e);
          const double fz = decreasing_root(g, f0, g(f0), 1e-6 + max_increment, 1e-10 * std::max(1.0, std::abs(sig(2, 2))));
          const Mat3 Fz = Eigen::Vector3d(s, s, fz).asDiagonal();
          sig = cauchy(mp->trial(Fz, 1), Fz);
          mp->commit();
        }
      }
      if (kind == PathKind::isotropic) {
        out.channels[0][k] = -sig.trace() / 3;
      } else {
        out.channels[0][k] = -sig(2, 2);
        out.channels[1][k] = -0.5 * (sig(0, 0) + sig(1, 1));
      }
      out.volumetric_strain[k] = e;
    }
  } catch (const Error& err) {
    out.ok = false;
    out.error = "at record " + std::to_string(k) + ": " + err.what();
    for (auto& c : out.channels) std::fill(c.begin() + static_cast<long>(k), c.end(), kNaN);
  }
  return out;
}

}  // namespace fe2dem
