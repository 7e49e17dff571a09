// SPDX-License-Identifier: MIT
#include "lab/protocols.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

#include "base/error.h"
#include "base/output.h"
#include "lab/minimise.h"

namespace fe2dem {

namespace {

/// The checks both porous fits make on a branch; returns the number of rows.
std::size_t check_branch(const UnloadingBranch& b) {
  FE2DEM_CHECK(b.ln_volume.size() >= 4 && b.pressure.size() == b.ln_volume.size(),
               "porous elasticity needs at least 4 rows of an unloading branch, got " << b.ln_volume.size());
  FE2DEM_CHECK(b.pressure.front() > 0 && b.pressure.back() < b.pressure.front(),
               "porous elasticity needs an unloading branch whose pressure falls from a positive "
               "peak (peak " << b.pressure.front() << " Pa, last " << b.pressure.back() << " Pa)");
  return b.ln_volume.size();
}

/// A porous law through every branch from its own peak, ln V - ln V_peak = -kappa_hat w_b
/// ln((p + t_b)/(p_b + t_b)), with each branch's weight w_b and tensile limit t_b from `law`:
/// kappa_hat by linear least squares (into kh); returns the SSE of ln V, and each branch's
/// RMS into per_branch when given.
double fit_branches(const std::vector<UnloadingBranch>& branches,
                    const std::function<std::pair<double, double>(const UnloadingBranch&)>& law, double& kh,
                    std::vector<double>* per_branch = nullptr) {
  double uv = 0, vv = 0;
  for (const UnloadingBranch& b : branches) {
    const auto [w, pt] = law(b);
    for (std::size_t i = 0; i < b.ln_volume.size(); ++i) {
      const double u = b.ln_volume[i] - b.ln_volume.front(),
                   v = w * std::log((b.pressure[i] + pt) / (b.pressure.front() + pt));
      uv += u * v;
      vv += v * v;
    }
  }
  kh = vv > 0 ? -uv / vv : 0;
  double sse = 0;
  for (const UnloadingBranch& b : branches) {
    const auto [w, pt] = law(b);
    double sb = 0;
    for (std::size_t i = 0; i < b.ln_volume.size(); ++i) {
      const double r = b.ln_volume[i] - b.ln_volume.front() +
                       kh * w * std::log((b.pressure[i] + pt) / (b.pressure.front() + pt));
      sb += r * r;
    }
    if (per_branch) per_branch->push_back(std::sqrt(sb / double(b.ln_volume.size())));
    sse += sb;
  }
  return sse;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

std::size_t argmax(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}

// Linear interpolation of y at x on the first segment of a (loading) branch that
// brackets it; NaN when x is outside the branch.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, std::size_t end, double at) {
  for (std::size_t i = 1; i < end; ++i) {
    const double a = x[i - 1], b = x[i];
    if ((a <= at && at <= b) || (b <= at && at <= a)) {
      if (b == a) return y[i];
      return y[i - 1] + (y[i] - y[i - 1]) * (at - a) / (b - a);
    }
  }
  return kNaN;
}

void require_rows(const StageRecord& r, std::size_t n, const char* what) {
  FE2DEM_CHECK(r.size() >= n, what << " analysis needs at least " << n << " records of the stage, got "
                                   << r.size() << "; lower run.record_every");
}

}  // namespace

nlohmann::json analyse_compaction(const StageRecord& r, const std::filesystem::path& csv) {
  require_rows(r, 4, "the compaction");
  const auto eps = r.column("stage_volumetric_strain");
  const auto sb = r.column("wall_stress_z_min_Pa"), st = r.column("wall_stress_z_max_Pa");
  const auto com = r.column("com_z_m"), zb = r.column("wall_position_z_min_m"), zt = r.column("wall_position_z_max_m");
  const auto nb = r.column("volume_fraction_bottom_half"), nt = r.column("volume_fraction_top_half");
  const auto energy = r.column("elastic_energy_J");
  const std::size_t n = eps.size(), peak = argmax(eps);
  const double eps_max = eps[peak];
  const double sb_max = *std::max_element(sb.begin(), sb.end());
  const double st_max = *std::max_element(st.begin(), st.end());

  // Unloading: the strain at which the top wall leaves the sample (its stress falls
  // below 1 % of the largest) is the residual compaction; the rest was recovered.
  double eps_residual = eps.back();
  bool separated = false;
  for (std::size_t i = peak; i < n; ++i)
    if (st[i] <= 0.01 * st_max) {
      eps_residual = eps[i];
      separated = true;
      break;
    }

  // Centre of mass under homogeneous compaction: every height scaled towards the bottom
  // wall with the box (from the stage's own start, so a sample that starts uneven is
  // measured against itself).
  std::vector<double> com_h(n);
  for (std::size_t i = 0; i < n; ++i)
    com_h[i] = zb[i] + (com.front() - zb.front()) * (zt[i] - zb[i]) / (zt.front() - zb.front());
  {
    CsvWriter out(csv, {"volumetric_strain", "stress_bottom_Pa", "stress_top_Pa", "com_z_m",
                        "com_z_homogeneous_m", "volume_fraction_bottom_half",
                        "volume_fraction_top_half", "elastic_energy_J", "unloading"});
    for (std::size_t i = 0; i < n; ++i)
      out.row({eps[i], sb[i], st[i], com[i], com_h[i], nb[i], nt[i], energy[i], i > peak ? 1.0 : 0.0});
  }
  nlohmann::json j;
  j["volumetric_strain_max"] = eps_max;
  j["stress_bottom_max_Pa"] = sb_max;
  j["stress_top_max_Pa"] = st_max;
  j["stress_bottom_over_top_at_max"] = st[peak] > 0 ? sb[peak] / st[peak] : kNaN;
  j["stress_bottom_start_Pa"] = sb.front();
  // Soft and stiff regions (thesis section 4.3.4): secant moduli below and above the
  // region boundary eps_vol = 0.1. (Key names hold no dots: sweeps address them by path.)
  if (eps_max > 0.12) {
    const double s01 = interpolate(eps, sb, peak + 1, 0.1);
    j["region_boundary_volumetric_strain"] = 0.1;
    j["stress_bottom_at_region_boundary_Pa"] = number(s01);
    j["soft_region_secant_modulus_Pa"] = number((s01 - sb.front()) / 0.1);
    j["stiff_region_secant_modulus_Pa"] = number((sb[peak] - s01) / (eps_max - 0.1));
  }
  j["volumetric_strain_residual"] = eps_residual;
  j["elastic_recovery"] = eps_max - eps_residual;
  j["top_wall_separated"] = separated;
  // Centre of mass against the height it would have under homogeneous compaction: above
  // it, the upper part compacted more (thesis Fig. 23: 0.042 m against 0.040 m).
  j["com_z_start_m"] = com.front();
  j["com_z_at_max_m"] = com[peak];
  j["com_z_end_m"] = com.back();
  j["com_z_homogeneous_at_max_m"] = com_h[peak];
  j["com_z_excess_at_max_m"] = com[peak] - com_h[peak];
  j["volume_fraction_bottom_half_start"] = nb.front();
  j["volume_fraction_top_half_start"] = nt.front();
  j["volume_fraction_bottom_half_at_max"] = nb[peak];
  j["volume_fraction_top_half_at_max"] = nt[peak];
  j["compaction_bottom_half_at_max"] = nb[peak] / nb.front() - 1.0;
  j["compaction_top_half_at_max"] = nt[peak] / nt.front() - 1.0;
  j["elastic_energy_at_max_J"] = energy[peak];
  return j;
}

PorousFit fit_porous_unloading(const std::vector<double>& x, const std::vector<double>& y) {
  return fit_porous_unloading(std::vector<UnloadingBranch>{{x, y}});
}

PorousFit fit_porous_unloading(const std::vector<UnloadingBranch>& branches) {
  FE2DEM_CHECK(!branches.empty(), "porous elasticity needs an unloading branch, got none");
  double y_min = 0, y_top = 0;
  std::size_t n = 0;
  for (const UnloadingBranch& b : branches) {
    n += check_branch(b);
    y_min = std::min(y_min, *std::min_element(b.pressure.begin(), b.pressure.end()));
    y_top = std::max(y_top, b.pressure.front());
  }
  // One p_t for every branch, weight 1.
  const auto fit = [&](double pt, double& kh, std::vector<double>* per_branch = nullptr) {
    return fit_branches(branches, [pt](const UnloadingBranch&) { return std::pair{1.0, pt}; }, kh, per_branch);
  };
  // p_t > -min(p) keeps every logarithm defined (an adhesive branch goes below zero).
  const double lo = std::log(std::max(1e-6 * y_top, -y_min + 1e-9 * y_top));
  // Up to 1e3 of the highest peak: there the law is linear over the branches (K = p_t / kappa_hat).
  const double hi = std::log(1e3 * y_top);
  double kh = 0;
  const ScanMinimum m = minimise_scan_golden([&](double l) { return fit(std::exp(l), kh); }, lo, hi, 120, 100);
  PorousFit f;
  f.tensile_limit = std::exp(m.x);
  f.rms_ln_volume = std::sqrt(fit(f.tensile_limit, f.kappa_hat, &f.branch_rms) / double(n));
  f.rows = n;
  f.at_bound = m.at_bound;
  return f;
}

TiedPorousFit fit_tied_porous_unloading(const std::vector<UnloadingBranch>& branches) {
  FE2DEM_CHECK(!branches.empty(), "tied porous elasticity needs unloading branches, got none");
  double p_lo = 1e300, p_hi = 0, chi_lo = 1e-3;
  std::size_t n = 0;
  for (const UnloadingBranch& b : branches) {
    n += check_branch(b);
    p_lo = std::min(p_lo, b.pressure.front());
    p_hi = std::max(p_hi, b.pressure.front());
    // chi p_b > -min(p) keeps every logarithm defined.
    const double y_min = *std::min_element(b.pressure.begin(), b.pressure.end());
    chi_lo = std::max(chi_lo, (-y_min + 1e-9 * b.pressure.front()) / b.pressure.front());
  }
  FE2DEM_CHECK(p_hi >= 2 * p_lo, "tied porous elasticity needs unloading branches from peaks at least a factor 2 "
                                 "apart (got " << p_lo << " to " << p_hi << " Pa)");
  // Branch b's weight (p_b / p_ref)^(1 - m) and tensile limit chi p_b.
  const auto fit = [&](double chi, double m, double& kh, std::vector<double>* per_branch = nullptr) {
    return fit_branches(
        branches,
        [&](const UnloadingBranch& b) {
          const double pb = b.pressure.front();
          return std::pair{std::pow(pb / p_hi, 1 - m), chi * pb};
        },
        kh, per_branch);
  };
  const double lo = std::log(chi_lo), hi = std::log(1e3);
  double kh = 0;
  bool chi_bound = false;
  const auto best_chi = [&](double m) {
    const ScanMinimum c = minimise_scan_golden([&](double l) { return fit(std::exp(l), m, kh); }, lo, hi, 60, 60);
    chi_bound = c.at_bound;
    return std::exp(c.x);
  };
  const ScanMinimum mm = minimise_scan_golden([&](double m) { return fit(best_chi(m), m, kh); }, 0, 1, 20, 40);
  TiedPorousFit f;
  f.modulus_exponent = mm.x;
  f.tensile_limit_ratio = best_chi(mm.x);
  f.ratio_at_bound = chi_bound;
  f.exponent_at_bound = mm.at_bound;
  f.rms_ln_volume = std::sqrt(fit(f.tensile_limit_ratio, f.modulus_exponent, f.kappa_hat, &f.branch_rms) / double(n));
  f.reference_pressure = p_hi;
  f.rows = n;
  return f;
}

namespace {

/// The running maxima of v, starting from `from`: a branch made monotone.
std::vector<double> running_max(std::vector<double> v, double from) {
  for (double& x : v) x = from = std::max(from, x);
  return v;
}

/// `points` rows of a hardening table equally spaced in plastic strain up to epl[peak]:
/// the first loading row reaching each target, interpolated (epl non-decreasing), and for
/// the first point the last row without plastic strain (the elastic limit). Written
/// to `csv` (point, eps_vol_pl, p_c_Pa, eps_vol) and returned as JSON rows.
nlohmann::json write_hardening_table(const std::vector<double>& epl, const std::vector<double>& pc,
                                     const std::vector<double>& eps, std::size_t peak, int points,
                                     const std::filesystem::path& csv) {
  nlohmann::json table = nlohmann::json::array();
  CsvWriter out(csv, {"point", "eps_vol_pl", "p_c_Pa", "eps_vol"});
  const double top = epl[peak];
  FE2DEM_CHECK(top > 0, "the hydrostatic stage produced no plastic volumetric strain (largest "
                        "volumetric strain " << eps[peak] << "); compress further");
  double last_e = -1;
  int k = 1;
  for (int q = 0; q < points; ++q) {
    const double target = top * q / (points - 1);
    std::size_t i = 0;
    while (i < peak && epl[i] < target) ++i;
    if (q == 0)  // round-off aside
      while (i < peak && epl[i + 1] <= 1e-9 * top) ++i;
    double value = pc[i], total = eps[i];
    if (q > 0 && i > 0 && epl[i] > epl[i - 1]) {
      const double w = (target - epl[i - 1]) / (epl[i] - epl[i - 1]);
      value = pc[i - 1] + w * (pc[i] - pc[i - 1]);
      total = eps[i - 1] + w * (eps[i] - eps[i - 1]);
    }
    if (q > 0 && !(target > last_e)) continue;
    out.row({double(k), target, value, total});
    table.push_back({{"point", k}, {"eps_vol_pl", target}, {"p_c_Pa", value}, {"eps_vol", total}});
    last_e = target;
    ++k;
  }
  return table;
}

}  // namespace

nlohmann::json analyse_hydrostatic(const StageRecord& r, int points, const std::filesystem::path& csv,
                                   const std::filesystem::path& hardening_csv,
                                   const std::filesystem::path& porous_hardening_csv) {
  require_rows(r, 4, "the hydrostatic");
  const auto eps = r.column("stage_volumetric_strain");
  // The walls' mean stress; in a periodic cell the particles' (Love-Weber) pressure.
  const auto& cols = r.columns();
  const bool walls = std::find(cols.begin(), cols.end(), "mean_wall_stress_Pa") != cols.end();
  const auto p = r.column(walls ? "mean_wall_stress_Pa" : "pressure_Pa");
  const std::size_t n = eps.size(), peak = argmax(eps);
  const double p0 = p.front();

  // Unloading bulk modulus: slope of p vs eps on the unloading branch from the peak down
  // to half the peak pressure. Without an unloading branch the elastic strain is taken as
  // zero, the thesis's approximation ("the elastic part is negligible").
  std::vector<double> ue, up;
  for (std::size_t i = peak; i < n && p[i] >= 0.5 * p[peak]; ++i) {
    ue.push_back(eps[i]);
    up.push_back(p[i]);
  }
  const double k_unload = ue.size() >= 3 ? least_squares_slope(ue, up) : kNaN;
  const bool elastic_known = std::isfinite(k_unload) && k_unload > 0;

  // Plastic volumetric strain on the loading branch, made monotone (running maxima) so
  // the hardening table is strictly increasing, as Cam Clay requires.
  std::vector<double> epl(peak + 1);
  for (std::size_t i = 0; i <= peak; ++i) epl[i] = elastic_known ? eps[i] - (p[i] - p0) / k_unload : eps[i];
  epl = running_max(epl, 0.0);
  const std::vector<double> pc = running_max({p.begin(), p.begin() + std::ptrdiff_t(peak) + 1}, p0);
  {
    CsvWriter out(csv, {"volumetric_strain", "pressure_Pa", "plastic_volumetric_strain", "unloading"});
    for (std::size_t i = 0; i < n; ++i)
      out.row({eps[i], p[i], i <= peak ? epl[i] : kNaN, i > peak ? 1.0 : 0.0});
  }
  nlohmann::json j;
  j["hardening_table"] = write_hardening_table(epl, pc, eps, peak, points, hardening_csv);

  // Porous elasticity on the unloading branches in the model's measures (ln V, Kirchhoff
  // pressure J p): each from a peak of the volumetric strain while it falls, down to 2 % of
  // that peak's pressure (below it the walls lose the packing).
  std::vector<UnloadingBranch> branches;
  for (std::size_t top = 0; top + 1 < n; ++top) {
    if (!(eps[top + 1] < eps[top]) || (top > 0 && eps[top - 1] > eps[top])) continue;
    UnloadingBranch b;
    for (std::size_t i = top; i < n && (i == top || eps[i] < eps[i - 1]) && p[i] >= 0.02 * p[top]; ++i) {
      b.ln_volume.push_back(std::log(1 - eps[i]));
      b.pressure.push_back((1 - eps[i]) * p[i]);
    }
    // A branch before the last peak counts when its pressure halves (a cycle, not a servo's
    // ripple).
    const double fall = top == peak ? 1.0 : 0.5;
    if (b.ln_volume.size() >= 4 && b.pressure.front() > 0 && b.pressure.back() < fall * b.pressure.front())
      branches.push_back(std::move(b));
  }
  if (!branches.empty()) {
    const PorousFit f = fit_porous_unloading(branches);
    nlohmann::json each = nlohmann::json::array();
    for (std::size_t k = 0; k < branches.size(); ++k) {
      const UnloadingBranch& b = branches[k];
      const PorousFit g = fit_porous_unloading(b.ln_volume, b.pressure);
      each.push_back({{"peak_Pa", b.pressure.front()}, {"rows", g.rows}, {"kappa_hat", g.kappa_hat},
                      {"tensile_limit_Pa", g.tensile_limit}, {"tensile_limit_at_search_bound", g.at_bound},
                      {"rms_ln_volume", g.rms_ln_volume}, {"rms_ln_volume_of_the_joint_law", f.branch_rms[k]}});
    }
    nlohmann::json pj = {{"kappa_hat", f.kappa_hat},
                         {"tensile_limit_Pa", f.tensile_limit},
                         {"tensile_limit_at_search_bound", f.at_bound},
                         {"rms_ln_volume", f.rms_ln_volume},
                         {"unloading_rows", f.rows},
                         {"branches", each}};
    if (std::find(cols.begin(), cols.end(), "volume_fraction") != cols.end()) {
      const double e0 = 1 / r.column("volume_fraction").front() - 1;
      pj["e0"] = e0;
      pj["kappa"] = f.kappa_hat * (1 + e0);
    }
    // The hardening table in the model's measures: the log compaction less an elastic part
    // of the Kirchhoff pressure tau (relative to the stage's start), into `file`.
    const auto table_less = [&](const std::function<double(double)>& elastic_part, const std::filesystem::path& file) {
      std::vector<double> lepl(peak + 1), tau(peak + 1), leps(peak + 1);
      for (std::size_t i = 0; i <= peak; ++i) {
        const double J = 1 - eps[i];
        tau[i] = J * p[i];
        leps[i] = -std::log(J);
        lepl[i] = leps[i] - elastic_part(tau[i]);
      }
      return write_hardening_table(running_max(lepl, 0.0), running_max(tau, p0), leps, peak, points, file);
    };
    if (!porous_hardening_csv.empty()) {
      const double pt = f.tensile_limit;
      pj["hardening_table"] = table_less(
          [&](double tau) { return f.kappa_hat * std::log(std::max(tau + pt, 1e-300) / (p0 + pt)); },
          porous_hardening_csv);
      pj["hardening_measures"] = "log_kirchhoff";
    }
    // The law tied to the yield pressure where the branches' peaks identify it.
    const auto [lowest, highest] = std::minmax_element(
        branches.begin(), branches.end(),
        [](const UnloadingBranch& a, const UnloadingBranch& b) { return a.pressure.front() < b.pressure.front(); });
    if (highest->pressure.front() >= 2 * lowest->pressure.front()) {
      const TiedPorousFit t = fit_tied_porous_unloading(branches);
      nlohmann::json tj = {{"kappa_hat", t.kappa_hat},
                           {"tensile_limit_ratio", t.tensile_limit_ratio},
                           {"tensile_limit_ratio_at_search_bound", t.ratio_at_bound},
                           {"modulus_exponent", t.modulus_exponent},
                           {"modulus_exponent_at_search_bound", t.exponent_at_bound},
                           {"reference_pressure_Pa", t.reference_pressure},
                           {"rms_ln_volume", t.rms_ln_volume},
                           {"unloading_rows", t.rows}};
      if (pj.contains("e0")) tj["kappa"] = t.kappa_hat * (1 + pj["e0"].get<double>());
      for (std::size_t k = 0; k < branches.size(); ++k)
        pj["branches"][k]["rms_ln_volume_of_the_tied_law"] = t.branch_rms[k];
      if (!porous_hardening_csv.empty()) {
        // On the normal consolidation line p_c = tau and the elastic part is kappa_hat(tau)
        // ln(1 + 1/chi), relative to the stage's start.
        const auto kh = [&](double tau) { return t.kappa_hat * std::pow(tau / t.reference_pressure, 1 - t.modulus_exponent); };
        const double lnr = std::log(1 + 1 / t.tensile_limit_ratio);
        std::filesystem::path tied_csv = porous_hardening_csv;
        tied_csv.replace_filename(porous_hardening_csv.stem().string() + "_tied.csv");
        tj["hardening_table"] =
            table_less([&](double tau) { return (kh(std::max(tau, p0)) - kh(p0)) * lnr; }, tied_csv);
      }
      pj["tied"] = tj;
    }
    j["porous_elasticity"] = pj;
  }
  j["volumetric_strain_max"] = eps[peak];
  j["pressure_start_Pa"] = p0;
  j["pressure_max_Pa"] = p[peak];
  j["bulk_modulus_unloading_Pa"] = number(k_unload);
  j["plastic_strain_from"] = elastic_known ? "eps_vol - (p - p0)/K_unloading" : "eps_vol (no unloading branch)";
  j["plastic_volumetric_strain_max"] = epl[peak];
  j["residual_volumetric_strain"] = eps.back();
  return j;
}

nlohmann::json analyse_triaxial(const StageRecord& r, const std::filesystem::path& csv) {
  require_rows(r, 8, "the triaxial");
  const auto ea = r.column("stage_axial_strain"), ev = r.column("stage_volumetric_strain");
  const auto sb = r.column("wall_stress_z_min_Pa"), st = r.column("wall_stress_z_max_Pa");
  std::vector<std::vector<double>> side;
  for (const char* w : {"x_min", "x_max", "y_min", "y_max"})
    side.push_back(r.column(std::string("wall_stress_") + w + "_Pa"));
  const auto lxx = r.column("stress_xx_Pa"), lyy = r.column("stress_yy_Pa"), lzz = r.column("stress_zz_Pa");
  const std::size_t n = ea.size();
  std::vector<double> s1(n), s3(n), p(n), q(n), ratio(n), ratio_lw(n);
  for (std::size_t i = 0; i < n; ++i) {
    s1[i] = 0.5 * (sb[i] + st[i]);
    s3[i] = 0.25 * (side[0][i] + side[1][i] + side[2][i] + side[3][i]);
    p[i] = (s1[i] + 2.0 * s3[i]) / 3.0;  // eq. 40
    q[i] = s1[i] - s3[i];                // eq. 41
    ratio[i] = p[i] > 0 ? q[i] / p[i] : kNaN;
    // The same from the Love-Weber stress of the particles (compression positive): free
    // of what the walls add (friction and adhesion at the walls, the drag of the
    // background damping that makes the top and bottom wall stresses differ).
    const double pl = -(lxx[i] + lyy[i] + lzz[i]) / 3.0, ql = -lzz[i] + 0.5 * (lxx[i] + lyy[i]);
    ratio_lw[i] = pl > 0 ? ql / pl : kNaN;
  }
  {
    CsvWriter out(csv, {"axial_strain", "volumetric_strain", "sigma_1_Pa", "sigma_3_Pa", "p_Pa", "q_Pa",
                        "q_over_p", "q_over_p_love_weber"});
    for (std::size_t i = 0; i < n; ++i) out.row({ea[i], ev[i], s1[i], s3[i], p[i], q[i], ratio[i], ratio_lw[i]});
  }
  // Critical state: the last quarter of the axial strain.
  const double ea_max = *std::max_element(ea.begin(), ea.end());
  double sum = 0, sum2 = 0, s3sum = 0, s3sum2 = 0, psum = 0, qsum = 0, lwsum = 0, topsum = 0, botsum = 0;
  double plsum = 0, qlsum = 0;
  int m = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (ea[i] >= 0.75 * ea_max && std::isfinite(ratio[i])) {
      sum += ratio[i];
      sum2 += ratio[i] * ratio[i];
      s3sum += s3[i];
      s3sum2 += s3[i] * s3[i];
      psum += p[i];
      qsum += q[i];
      lwsum += ratio_lw[i];
      plsum += -(lxx[i] + lyy[i] + lzz[i]) / 3.0;
      qlsum += -lzz[i] + 0.5 * (lxx[i] + lyy[i]);
      topsum += st[i];
      botsum += sb[i];
      ++m;
    }
  FE2DEM_CHECK(m >= 2, "the triaxial analysis needs records over the last quarter of the axial strain; lower run.record_every");
  const double mean = sum / m, sd = std::sqrt(std::max(0.0, sum2 / m - mean * mean));
  const double s3mean = s3sum / m, s3sd = std::sqrt(std::max(0.0, s3sum2 / m - s3mean * s3mean));
  std::size_t ipk = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(ratio[i]) && (!std::isfinite(ratio[ipk]) || ratio[i] > ratio[ipk])) ipk = i;
  nlohmann::json j;
  j["axial_strain_max"] = ea_max;
  j["M_critical_state"] = mean;
  j["M_critical_state_std"] = sd;
  j["M_critical_state_love_weber"] = lwsum / m;
  j["stress_top_over_bottom_critical_state"] = number(topsum / botsum);
  j["q_over_p_peak"] = number(ratio[ipk]);
  j["axial_strain_at_peak"] = ea[ipk];
  j["p_critical_state_Pa"] = psum / m;
  j["q_critical_state_Pa"] = qsum / m;
  j["p_critical_state_love_weber_Pa"] = plsum / m;
  j["q_critical_state_love_weber_Pa"] = qlsum / m;
  j["sigma_3_start_Pa"] = s3.front();
  j["sigma_3_critical_state_Pa"] = s3mean;
  j["sigma_3_critical_state_relative_std"] = s3mean > 0 ? s3sd / s3mean : kNaN;
  j["volumetric_strain_end"] = ev.back();
  return j;
}

StageAnalyses thesis_analyses() {
  using File = std::function<std::filesystem::path(const std::string&)>;
  return {{"compaction",
           [](const StageSpec&, const StageRecord& r, const File& file) {
             return analyse_compaction(r, file("compaction"));
           }},
          {"hydrostatic",
           [](const StageSpec& st, const StageRecord& r, const File& file) {
             return analyse_hydrostatic(r, st.hardening_points, file("hydrostatic"), file("hardening"),
                                        file("hardening_porous"));
           }},
          {"triaxial", [](const StageSpec&, const StageRecord& r, const File& file) {
             return analyse_triaxial(r, file("triaxial"));
           }}};
}

}  // namespace fe2dem
