// SPDX-License-Identifier: MIT
#include "diagnose/continuum.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "base/csv_table.h"
#include "base/error.h"
#include "base/input.h"
#include "lab/compare.h"
#include "macro/material/cam_clay_material.h"

namespace fe2dem {

namespace {

/// One branch of a measured curve: its records kept where the strain moves on (a wall that
/// pauses or jitters by a rounding would make the interpolation ill-posed).
struct Branch {
  bool unloading = false;
  std::vector<double> e;
  std::vector<std::vector<double>> v;  ///< per channel
  /// Channel values at strain x, interpolated linearly (held beyond the ends).
  std::vector<double> at(double x) const {
    std::size_t j = 1;
    while (j + 1 < e.size() && (unloading ? e[j] > x : e[j] < x)) ++j;
    const double w = std::clamp((x - e[j - 1]) / (e[j] - e[j - 1]), 0.0, 1.0);
    std::vector<double> out;
    for (const auto& c : v) out.push_back(c[j - 1] + w * (c[j] - c[j - 1]));
    return out;
  }
};

/// Which columns make a path's curve.
struct CurveColumns {
  std::string strain, branch, stage_column;
  double stage_value = 0;
  bool stress_abscissa = false;  ///< the `strain` column is a mean stress (isotropic_stress)
  std::vector<std::vector<std::string>> channels;  ///< per channel: columns averaged
};

/// A strain reversal smaller than this share of the curve's strain range is no new branch.
constexpr double kBranchReversal = 0.02;

/// A measured curve's branches: where the branch column changes (loading/unloading or
/// 0/1), else where the strain turns (by more than kBranchReversal of its range: a single
/// loading and unloading, or load-unload cycles); the first branch starts at zero strain
/// (at its first record where the abscissa is a stress), each later one where the one
/// before ended.
/// `carried` (an index into cc.channels, or -1) is the stress the platens carry: the
/// curve ends where it first turns tensile on an unloading branch, and `dropped` counts
/// the records after (a test whose platens stick to the sample and pull on it, as the
/// DEM's adhesive walls do, goes on where a platen that cannot pull - the model's - has left).
std::vector<Branch> read_branches(const std::string& file, const CurveColumns& cc, const std::string& path,
                                  int carried, int& dropped, bool& released) {
  const CsvTable t = CsvTable::read(file);
  const int strain_col = t.column(cc.strain);
  const int branch_col = cc.branch.empty() ? -1 : t.column(cc.branch);
  const int stage_col = cc.stage_column.empty() ? -1 : t.column(cc.stage_column);
  std::vector<std::vector<int>> cols;
  for (const auto& names : cc.channels) {
    cols.emplace_back();
    for (const std::string& n : names) cols.back().push_back(t.column(n));
  }
  std::vector<double> e;
  std::vector<int> unloading;
  std::vector<std::vector<double>> vals(cols.size());
  for (const CsvTable::Row& r : t.rows()) {
    if (stage_col >= 0 && t.number(r, stage_col, -1e300, 1e300) != cc.stage_value) continue;
    e.push_back(cc.stress_abscissa ? t.number(r, strain_col, -1e300, 1e300) : t.number(r, strain_col, -1, 1));
    if (branch_col >= 0) {
      const std::string& b = t.cell(r, branch_col);
      FE2DEM_CHECK(b == "0" || b == "1" || b == "loading" || b == "unloading",
                   file << ":" << r.line << ": column '" << t.header()[branch_col] << "' is '" << b
                        << "'; expected loading, unloading, 0 or 1");
      unloading.push_back(b == "1" || b == "unloading");
    }
    for (std::size_t k = 0; k < cols.size(); ++k) {
      double s = 0;
      for (int col : cols[k]) s += t.number(r, col, -1e300, 1e300);
      vals[k].push_back(s / cols[k].size());
    }
  }
  FE2DEM_CHECK(e.size() >= 3, file << ": path '" << path << "' has " << e.size()
                                   << " records; expected at least 3 (a stage filter that matches none?)");
  // The first record of each branch after the first.
  std::vector<std::size_t> starts;
  if (branch_col >= 0) {
    for (std::size_t i = 1; i < e.size(); ++i)
      if (unloading[i] != unloading[i - 1]) starts.push_back(i);
  } else {
    const auto [lo, hi] = std::minmax_element(e.begin(), e.end());
    const std::vector<std::size_t> tp = turning_points(e, kBranchReversal * (*hi - *lo));
    for (std::size_t j = 1; j + 1 < tp.size(); ++j) starts.push_back(tp[j] + 1);
    unloading.assign(e.size(), 0);
    for (std::size_t j = 0; j + 1 < tp.size(); ++j)
      if (e[tp[j + 1]] < e[tp[j]])
        for (std::size_t i = j ? tp[j] + 1 : 0; i <= tp[j + 1]; ++i) unloading[i] = 1;
  }
  std::vector<Branch> out;
  released = false;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (released) {
      ++dropped;
      continue;
    }
    if (out.empty() || std::find(starts.begin(), starts.end(), i) != starts.end()) {
      out.emplace_back();
      out.back().unloading = unloading[i];
      out.back().v.assign(cols.size(), {});
    }
    Branch& b = out.back();
    const auto add = [&](double x, std::size_t j) {
      if (!b.e.empty() && (b.unloading ? x >= b.e.back() : x <= b.e.back())) return;
      b.e.push_back(x);
      for (std::size_t k = 0; k < cols.size(); ++k) b.v[k].push_back(vals[k][j]);
    };
    if (b.e.empty() && out.size() > 1) add(e[i - 1], i - 1);                      // where the last one ended
    if (b.e.empty() && out.size() == 1 && !b.unloading && e[i] > 0 && !cc.stress_abscissa)
      add(0.0, i);  // the path starts at zero strain
    add(e[i], i);
    released = b.unloading && carried >= 0 && vals[carried][i] <= 0;
  }
  FE2DEM_CHECK(!out[0].unloading && out[0].e.size() >= 2,
               file << ": path '" << path << "' has no loading branch (strain never increases)");
  return out;
}

ContinuumPath read_path(InputMap& m, const std::filesystem::path& dir, int points, double stress_floor) {
  ContinuumPath p;
  p.name = m.string("name");
  const std::string kind =
      m.choice("kind", {"uniaxial_strain", "isotropic", "isotropic_stress", "simple_shear", "triaxial"},
               "uniaxial_strain");
  p.kind = path_kind(kind);
  if (p.kind == PathKind::triaxial)
    p.confinement = m.number("confinement", dims::stress, Range::positive());
  else  // a path from a sample prepared at this pressure
    p.confinement = m.number("confinement", dims::stress, Range::non_negative(), 0.0);
  if (p.kind == PathKind::simple_shear) p.compaction = m.number("compaction", dims::none, Range::open(-0.9, 0.9), 0.0);
  InputMap c = m.map("curve");
  // One file, or several: replicates of the test (e.g. packing seeds), averaged record by
  // record on the first one's strains; their spread is the measurement's own scatter.
  std::vector<std::string> files = c.is_scalar("file") ? std::vector<std::string>{c.string("file")} : c.strings("file");
  if (files.empty()) c.fail("file", "a CSV file or a list of them");
  for (std::string& f : files) {
    f = (dir / f).string();
    if (!std::filesystem::exists(f)) c.fail("file", "a CSV file (" + f + " does not exist)");
  }
  p.files = files;
  CurveColumns cc;
  cc.strain = c.string("strain");
  cc.stress_abscissa = p.kind == PathKind::isotropic_stress;
  cc.branch = c.string("branch", "");
  if (auto s = c.optional_map("stage")) {
    cc.stage_column = s->string("column");
    cc.stage_value = s->number("value", dims::none);
    s->finish();
  }
  const std::vector<std::string> allowed = path_channels(p.kind);
  InputMap chm = c.map("channels");
  for (std::size_t a = 0; a < allowed.size(); ++a) {
    if (!chm.has(allowed[a])) continue;
    p.channels.push_back(allowed[a]);
    p.channel_index.push_back(static_cast<int>(a));
    cc.channels.push_back(chm.is_scalar(allowed[a]) ? std::vector<std::string>{chm.string(allowed[a])}
                                                    : chm.strings(allowed[a]));
  }
  if (p.channels.empty()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    chm.fail_here("a " + kind + " path measures " + list + "; name at least one of them (NAME: COLUMN)");
  }
  chm.finish();
  c.finish();
  m.finish();
  // The stress the platens carry: a mold's axial stress, the walls' p.
  int carried = -1;
  for (std::size_t c = 0; c < p.channels.size(); ++c)
    if ((p.kind == PathKind::uniaxial_strain && p.channels[c] == "axial") || (p.kind == PathKind::isotropic && p.channels[c] == "p"))
      carried = static_cast<int>(c);
  std::vector<std::vector<Branch>> reps;
  std::vector<char> released(files.size(), 0);
  for (std::size_t r = 0; r < files.size(); ++r) {
    bool rel = false;
    reps.push_back(read_branches(files[r], cc, p.name, carried, p.dropped_in_tension, rel));
    released[r] = rel;
  }
  // The records: on each branch of the first replicate, `points` strains evenly over a
  // loading one, half as many over an unloading one. A replicate released earlier (its
  // platens left) has fewer branches: past its release the stress they carry is zero.
  std::vector<std::vector<std::vector<double>>> per_rep(reps.size());  // replicate, channel, record
  for (std::size_t bi = 0; bi < reps[0].size(); ++bi) {
    const Branch& b0 = reps[0][bi];
    if (b0.e.size() < 2) continue;
    const int n = b0.unloading ? std::max(2, points / 2) : points;
    for (int k = 1; k <= n; ++k) {
      const double x = b0.e.front() + (b0.e.back() - b0.e.front()) * k / n;
      p.strain.push_back(x);
      p.unloading.push_back(b0.unloading);
      for (std::size_t r = 0; r < reps.size(); ++r) {
        const bool has = bi < reps[r].size() && reps[r][bi].e.size() >= 2;
        FE2DEM_CHECK(has || released[r], p.files[r] << ": path '" << p.name << "' has " << reps[r].size()
                                                     << " branches where " << p.files[0] << " has " << reps[0].size()
                                                     << "; expected replicates of one test");
        FE2DEM_CHECK(!has || reps[r][bi].unloading == b0.unloading,
                     p.files[r] << ": path '" << p.name << "': branch " << bi + 1 << " is "
                                << (b0.unloading ? "loading" : "unloading") << " where it is "
                                << (b0.unloading ? "unloading" : "loading") << " in " << p.files[0]
                                << "; expected replicates of one test");
        const std::vector<double> v = has ? reps[r][bi].at(x) : std::vector<double>(cc.channels.size(), 0.0);
        per_rep[r].resize(v.size());
        for (std::size_t ch = 0; ch < v.size(); ++ch)
          per_rep[r][ch].push_back(b0.unloading && static_cast<int>(ch) == carried ? std::max(v[ch], 0.0) : v[ch]);
      }
    }
  }
  const std::size_t nrec = p.strain.size(), nrep = reps.size();
  p.measured.assign(p.channels.size(), std::vector<double>(nrec, 0.0));
  for (std::size_t ch = 0; ch < p.channels.size(); ++ch) {
    for (std::size_t k = 0; k < nrec; ++k) {
      for (std::size_t r = 0; r < nrep; ++r) p.measured[ch][k] += per_rep[r][ch][k] / nrep;
    }
    double peak = 0;
    for (double v : p.measured[ch]) peak = std::max(peak, is_strain_channel(p.channels[ch]) ? std::abs(v) : v);
    p.peak.push_back(std::max(peak, is_strain_channel(p.channels[ch]) ? 1e-6 : 1.0));
  }
  // The scatter in the residuals' own measure: the spread over the replicates of ln(v + c)
  // (a stress) or of v over the channel's peak (a strain).
  p.scatter.assign(p.channels.size(), std::vector<double>(nrec, NAN));
  if (nrep >= 2)
    for (std::size_t ch = 0; ch < p.channels.size(); ++ch)
      for (std::size_t k = 0; k < nrec; ++k) {
        const double floor = stress_floor * p.peak[ch];
        const bool strain = is_strain_channel(p.channels[ch]);
        double m1 = 0, m2 = 0;
        for (std::size_t r = 0; r < nrep; ++r) {
          const double l = strain ? per_rep[r][ch][k] / p.peak[ch] : std::log(std::max(per_rep[r][ch][k], 0.0) + floor);
          m1 += l / nrep;
          m2 += l * l / nrep;
        }
        p.scatter[ch][k] = std::sqrt(std::max(m2 - m1 * m1, 0.0) * nrep / (nrep - 1));
      }
  return p;
}

}  // namespace

ContinuumDataset read_continuum_dataset(const std::string& file, const std::vector<std::string>& overrides) {
  InputMap root = InputMap::load(file, overrides);
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  ContinuumDataset d;
  d.file = file;
  d.name = root.string("name");
  d.source = root.string("source", "");
  d.material_file = (dir / root.string("material")).string();
  if (!std::filesystem::exists(d.material_file))
    root.fail("material", "a material file (" + d.material_file + " does not exist)");
  {
    InputMap mf = InputMap::load(d.material_file);
    InputMap m = mf.map("material");
    const std::string model = m.string("model", "cam_clay");
    if (model != "cam_clay") m.fail("model", "cam_clay (the continuum model the diagnosis extends)");
    d.material = *read_cam_clay_params(m, std::filesystem::path(d.material_file).parent_path(), true);
    m.finish();
    mf.finish();
  }
  if (auto g = root.optional_map("diagnosis")) {
    if (g->has("candidates")) d.candidates = g->strings("candidates");
    d.max_evaluations = static_cast<int>(g->integer("max_evaluations", 10, 100000, d.max_evaluations));
    d.points_per_branch = static_cast<int>(g->integer("points_per_branch", 4, 10000, d.points_per_branch));
    d.stress_floor = g->number("stress_floor", dims::none, Range::open(0, 1), d.stress_floor);
    g->finish();
  }
  for (InputMap& p : root.map_list("paths")) d.paths.push_back(read_path(p, dir, d.points_per_branch, d.stress_floor));
  for (std::size_t i = 0; i < d.paths.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      FE2DEM_CHECK(d.paths[i].name != d.paths[j].name,
                   file << ": paths[" << i << "].name '" << d.paths[i].name << "' is used twice; expected unique names");
  root.finish();
  const std::vector<ContinuumCandidate> all = continuum_candidates(d);
  for (const std::string& n : d.candidates) {
    const bool known = std::any_of(all.begin() + 1, all.end(), [&](const ContinuumCandidate& c) { return c.name == n; });
    if (!known) {
      std::string list;
      for (std::size_t k = 1; k < all.size(); ++k) list += (k > 1 ? ", " : "") + all[k].name;
      FE2DEM_FAIL(file << ": diagnosis.candidates has '" << n << "'; expected some of " << list);
    }
  }
  return d;
}

std::vector<ContinuumCandidate> continuum_candidates(const ContinuumDataset& d) {
  const CamClayParams& m = d.material;
  std::vector<ContinuumParam> base;
  base.push_back({"hardening_scale", "1", "factor on the hardening table's p_c", 1, 0.05, 20, true});
  if (m.porous) {
    const double k = m.porous->kappa;
    base.push_back({"kappa", "1", "porous elasticity's logarithmic bulk modulus", k, k / 20, k * 20, true});
    if (m.porous->shear_modulus > 0) {
      const double g = m.porous->shear_modulus;
      base.push_back({"shear_modulus", "Pa", "the elastic shear modulus G", g, g / 100, g * 100, true});
    } else {
      base.push_back({"nu", "1", "Poisson's ratio", m.nu, 0, 0.45, false});
    }
  } else {
    const double e = m.youngs_modulus;
    base.push_back({"E", "Pa", "Young's modulus", e, e / 1000, e * 1000, true});
  }
  base.push_back({"M", "1", "the critical state line's slope", m.M, 0.2, 3, true});
  std::vector<ContinuumCandidate> out;
  ContinuumCandidate b;
  b.name = "baseline";
  b.cause = "Cam Clay as calibrated, its constants refitted";
  b.params = base;
  b.n_baseline = base.size();
  out.push_back(b);

  // The baseline plus one parameter of its own.
  const auto extension = [&](const std::string& name, const std::string& cause, const ContinuumParam& p) {
    ContinuumCandidate c = b;
    c.name = name;
    c.cause = cause;
    c.params.push_back(p);
    return c;
  };
  out.push_back(extension("wet_side_shape",
                          "the yield surface's wet side (p > p_c/2) is not the ellipse: Abaqus's beta shapes it, and "
                          "a path that yields there at a stress ratio (the mold's K0 path) compacts at another "
                          "pressure than the hydrostatic test's table says",
                          {"beta", "1", "the wet side's shape (1: the ellipse)", 1, 0.05, 5, true, 1}));
  out.push_back(extension("overconsolidation",
                          "the sample starts denser than the normal consolidation line at its preparation pressure "
                          "(on the dry side): its yield pressure is a multiple of that pressure, so it is stiff at "
                          "first, peaks and dilates in shear",
                          {"ocr", "1", "initial yield pressure over the preparation pressure", 2, 1, 100, true, 1}));
  out.push_back(extension("subloading",
                          "the packing yields gradually and goes on compacting under repeated loading inside its "
                          "yield surface: plastic strain on a subloading surface through the stress (Hashiguchi), "
                          "whose size follows the plastic strain towards the yield surface's, so a reloading "
                          "ratchets and a closed stress cycle dissipates",
                          {"subloading_u", "1", "the subloading surface's rate u (dR = -u ln R |deps_pl|)", 10, 0.3,
                           1e4, true, 1e4}));
  out.push_back(extension("nonassociated_flow",
                          "the plastic flow is not normal to the yield surface: the packing's dilatancy at a stress "
                          "ratio differs from what the ellipse's normal gives, which sets the mold's lateral stress "
                          "(K0) and its compaction at a given pressure",
                          {"flow_ratio", "1", "the plastic potential's slope over M (1: associated)", 1, 0.2, 5, true, 1}));

  if (m.porous) {
    ContinuumCandidate lin;
    lin.name = "linear_elasticity";
    lin.cause = "the elastic response is linear (constant E, nu: the thesis's Table 7) rather than "
                "pressure-dependent (porous)";
    lin.params = {base.front(), base.back()};  // the hardening level and M; the elastic law is its own
    lin.n_baseline = 2;
    const double e0 = m.youngs_modulus_at(m.hardening.p_c(0) * 100, 0);
    lin.params.push_back({"E", "Pa", "Young's modulus", e0, e0 / 1000, e0 * 1000, true});
    lin.params.push_back({"nu", "1", "Poisson's ratio", 0.3, 0, 0.45, false});
    lin.replaces_porous = true;
    out.push_back(lin);

    // The porous law with its tensile limit tied to the yield pressure reached, p_t = chi
    // p_c. Its slope's exponent m stays 1 (kappa constant): paths whose unloadings start
    // within a factor of a few in pressure do not identify it (a calibration through
    // branches from 2 to 100 MPa does, lab/protocols.h).
    ContinuumCandidate tied = extension(
        "tied_elasticity",
        "the unloading stiffness depends on the pressure the packing was loaded to (its density and contact "
        "network), not on the current pressure alone: each unloading branch is a porous law, but its tensile limit "
        "follows the yield pressure reached (p_t = chi p_c)",
        {"tensile_limit_ratio", "1", "the porous law's tensile limit over the yield pressure", 1, 1e-2, 1e2, true});
    if (m.porous->tied())
      tied.not_applicable = "the material's elasticity is tied to the yield pressure already";
    else if (std::none_of(d.paths.begin(), d.paths.end(), [](const ContinuumPath& p) {
               return std::find(p.unloading.begin(), p.unloading.end(), true) != p.unloading.end();
             }))
      tied.not_applicable = "no path unloads, and the elasticity's tie to the yield pressure acts on unloading "
                            "branches: a load-unload cycle would inform it";
    out.push_back(tied);
  }

  // K acts where the third invariant's ratio r/q is not 1: a simple shear (axisymmetric
  // compression has r/q = 1, so g = 1 whatever K is).
  ContinuumCandidate k = extension("flow_stress_ratio",
                                   "the flow stress differs between triaxial tension and compression (Abaqus's K): "
                                   "in simple shear, between the two, the deviatoric section is smaller than the "
                                   "triaxial critical state says, and the stress ratio the packing reaches lower",
                                   {"K", "1", "flow stress in tension over compression", 0.9, 0.778, 1, false, 1});
  if (std::none_of(d.paths.begin(), d.paths.end(), [](const ContinuumPath& p) { return p.kind == PathKind::simple_shear; }))
    k.not_applicable = "every path is axisymmetric compression (the third invariant's ratio r/q is 1 throughout), "
                       "where K has no effect: a triaxial extension or a simple shear would inform it";
  out.push_back(k);
  return out;
}

CamClayParams ContinuumCandidate::material(const std::vector<double>& v, const ContinuumDataset& d,
                                           const ContinuumPath& path) const {
  CamClayParams m = d.material;
  double scale = 1, ocr = 1, flow_ratio = 1;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string& n = params[i].name;
    if (n == "hardening_scale") scale = v[i];
    if (n == "kappa") m.porous->kappa = v[i];
    if (n == "shear_modulus") m.porous->shear_modulus = v[i];
    if (n == "nu") m.nu = v[i];
    if (n == "E") m.youngs_modulus = v[i];
    if (n == "M") m.M = v[i];
    if (n == "beta") m.beta = v[i];
    if (n == "ocr") ocr = v[i];
    if (n == "K") m.flow_stress_ratio = v[i];
    if (n == "flow_ratio") flow_ratio = v[i];
    if (n == "tensile_limit_ratio") m.porous->tensile_limit_ratio = v[i];
    if (n == "subloading_u") m.subloading_u = v[i];
  }
  m.flow_M = flow_ratio == 1 ? 0 : flow_ratio * m.M;
  if (replaces_porous) m.porous.reset();
  std::vector<double> pc = m.hardening.stresses();
  for (double& x : pc) x *= scale;
  m.hardening = HardeningTable(m.hardening.strains(), pc, "hardening");
  // The initial state: yielded to the preparation pressure (the path's confinement; the
  // table's start for a loose sample), times the overconsolidation.
  const double p_y = std::max(path.confinement, pc.front()) * ocr;
  m.initial_plastic_strain = p_y > pc.front() ? m.hardening.strain_at(std::min(p_y, pc.back()), "initial state") : 0;
  m.validate(name);
  return m;
}

std::vector<PathResponse> run_continuum(const ContinuumCandidate& c, const std::vector<double>& v,
                                        const ContinuumDataset& d) {
  std::vector<PathResponse> out;
  for (const ContinuumPath& p : d.paths) {
    try {
      const HenckyCamClay point(std::make_shared<const CamClayParams>(c.material(v, d, p)));
      out.push_back(drive_path(point, p.kind, p.strain, p.confinement, 1e-3, p.compaction));
    } catch (const Error& e) {
      PathResponse r;
      r.ok = false;
      r.error = e.what();
      out.push_back(r);
    }
  }
  return out;
}

std::vector<double> continuum_residuals(const ContinuumPath& p, const PathResponse& r, double stress_floor) {
  std::vector<double> res;
  if (!r.ok) return res;
  for (std::size_t c = 0; c < p.channels.size(); ++c) {
    const double floor = stress_floor * p.peak[c];
    const bool strain = is_strain_channel(p.channels[c]);
    const std::vector<double>& model = r.channels[p.channel_index[c]];
    for (std::size_t k = 0; k < p.strain.size(); ++k) {
      if (!std::isfinite(model[k])) return {};
      if (strain) {
        res.push_back((model[k] - p.measured[c][k]) / p.peak[c]);
        continue;
      }
      const double mk = std::max(model[k], 0.0), dk = std::max(p.measured[c][k], 0.0);
      res.push_back(std::log((mk + floor) / (dk + floor)));
    }
  }
  return res;
}

}  // namespace fe2dem
