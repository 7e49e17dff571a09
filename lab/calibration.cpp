// SPDX-License-Identifier: MIT
#include "lab/calibration.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "base/error.h"
#include "base/format.h"
#include "base/input.h"

namespace fe2dem {

namespace {

double get(const nlohmann::json& j, const char* key, const std::string& what) {
  FE2DEM_CHECK(j.contains(key) && j[key].is_number(),
               what << " has no '" << key << "' (the analysis found no value for it)");
  return j[key].get<double>();
}

/// A table's p_c at plastic strain e, linear between its rows (rows: {eps_vol_pl, p_c_Pa}).
double table_at(const nlohmann::json& rows, double e) {
  const std::size_t n = rows.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double a = rows[i - 1]["eps_vol_pl"].get<double>(), b = rows[i]["eps_vol_pl"].get<double>();
    if (e <= b || i + 1 == n) {
      const double w = b > a ? std::clamp((e - a) / (b - a), 0.0, 1.0) : 1.0;
      return rows[i - 1]["p_c_Pa"].get<double>() * (1 - w) + rows[i]["p_c_Pa"].get<double>() * w;
    }
  }
  return rows[0]["p_c_Pa"].get<double>();
}

/// The seeds' tables on one grid from 0 to the smallest of their last plastic strains.
nlohmann::json mean_table(const std::vector<nlohmann::json>& tables, int points, const char* measures) {
  double top = 1e300;
  for (const auto& t : tables) top = std::min(top, t.back()["eps_vol_pl"].get<double>());
  nlohmann::json eps = nlohmann::json::array(), mean = nlohmann::json::array(), sd = nlohmann::json::array(),
                 per = nlohmann::json::array();
  for (int k = 0; k < points; ++k) {
    const double e = top * k / (points - 1);
    std::vector<double> v;
    for (const auto& t : tables) v.push_back(table_at(t, e));
    const nlohmann::json s = scatter(v);
    eps.push_back(e);
    mean.push_back(s["mean"]);
    sd.push_back(s["sd"]);
    per.push_back(v);
  }
  return {{"measures", measures}, {"eps_vol_pl", eps}, {"p_c_Pa_mean", mean}, {"p_c_Pa_sd", sd},
          {"p_c_Pa_per_seed", per}};
}

/// Elasticity (porous and linear) and hardening (both measures) from one hydrostatic test's
/// analyses, one per seed; `what_prefix` and the seed's number name a run in errors.
nlohmann::json hydrostatic_sections(const std::vector<nlohmann::json>& runs, const std::string& what_prefix,
                                    const CalibrationOptions& opt) {
  std::vector<double> kappa, kappa_hat, e0, pt, rms, K;
  int at_bound = 0;
  std::vector<nlohmann::json> tables, tables_linear;
  for (std::size_t s = 0; s < runs.size(); ++s) {
    const nlohmann::json& h = runs[s];
    const std::string what = what_prefix + " " + std::to_string(s + 1);
    FE2DEM_CHECK(h.contains("porous_elasticity"),
                 what << " has no unloading branch to fit elasticity on (the walls must move out again)");
    const nlohmann::json& pe = h["porous_elasticity"];
    kappa_hat.push_back(get(pe, "kappa_hat", what));
    kappa.push_back(get(pe, "kappa", what));
    e0.push_back(get(pe, "e0", what));
    pt.push_back(get(pe, "tensile_limit_Pa", what));
    rms.push_back(get(pe, "rms_ln_volume", what));
    at_bound += pe.value("tensile_limit_at_search_bound", false) ? 1 : 0;
    K.push_back(get(h, "bulk_modulus_unloading_Pa", what));
    tables.push_back(pe.at("hardening_table"));
    tables_linear.push_back(h.at("hardening_table"));
  }
  nlohmann::json out;
  out["porous_elasticity"] = {{"kappa", scatter(kappa)},
                              {"kappa_hat", scatter(kappa_hat)},
                              {"e0", scatter(e0)},
                              {"tensile_limit_Pa", scatter(pt)},
                              {"rms_ln_volume", scatter(rms)},
                              {"seeds_with_tensile_limit_at_search_bound", at_bound},
                              {"nu", opt.nu}};
  std::vector<double> E;
  for (double k : K) E.push_back(3 * k * (1 - 2 * opt.nu));
  out["linear_elasticity"] = {{"bulk_modulus_unloading_Pa", scatter(K)}, {"E_Pa", scatter(E)}, {"nu", opt.nu}};
  if (opt.tied_elasticity) {
    // Each seed's kappa_hat holds at its own highest peak: carried to the seeds' geometric
    // mean of those with that seed's exponent.
    std::vector<double> chi, m, ref, khs, ks, trms;
    std::vector<nlohmann::json> tied_tables;
    double log_ref = 0;
    for (std::size_t s = 0; s < runs.size(); ++s) {
      const std::string what = what_prefix + " " + std::to_string(s + 1);
      const nlohmann::json& pe = runs[s]["porous_elasticity"];
      FE2DEM_CHECK(pe.contains("tied"), what << " has no unloading branches from peaks a factor 2 apart, which an "
                                                "elasticity tied to the yield pressure needs (a load-unload cycle "
                                                "before the last peak)");
      const nlohmann::json& t = pe["tied"];
      chi.push_back(get(t, "tensile_limit_ratio", what));
      m.push_back(get(t, "modulus_exponent", what));
      ref.push_back(get(t, "reference_pressure_Pa", what));
      khs.push_back(get(t, "kappa_hat", what));
      trms.push_back(get(t, "rms_ln_volume", what));
      tied_tables.push_back(t.at("hardening_table"));
      log_ref += std::log(ref.back()) / double(runs.size());
    }
    const double p_ref = std::exp(log_ref);
    for (std::size_t s = 0; s < khs.size(); ++s) {
      khs[s] *= std::pow(p_ref / ref[s], 1 - m[s]);
      ks.push_back(khs[s] * (1 + e0[s]));
    }
    out["tied_elasticity"] = {{"kappa", scatter(ks)},
                              {"kappa_hat", scatter(khs)},
                              {"tensile_limit_ratio", scatter(chi)},
                              {"modulus_exponent", scatter(m)},
                              {"reference_pressure_Pa", p_ref},
                              {"reference_pressures_Pa_per_seed", ref},
                              {"rms_ln_volume", scatter(trms)}};
    tables = tied_tables;
  }
  out["hardening"] = mean_table(tables, opt.points, "log_kirchhoff");
  out["hardening_linear"] = mean_table(tables_linear, opt.points, "engineering_cauchy");
  // A constant shear modulus: nu's G at the geometric mean of the table's pressures (the
  // tied law's bulk modulus there on the normal consolidation line, p_c = p).
  const nlohmann::json& hard = out["hardening"];
  const double p_mid = std::sqrt(hard["p_c_Pa_mean"].front().get<double>() * hard["p_c_Pa_mean"].back().get<double>());
  double K_mid = 0;
  if (opt.tied_elasticity) {
    const nlohmann::json& t = out["tied_elasticity"];
    const double chi = t["tensile_limit_ratio"]["mean"].get<double>(), m = t["modulus_exponent"]["mean"].get<double>();
    const double kh = t["kappa_hat"]["mean"].get<double>() * std::pow(p_mid / t["reference_pressure_Pa"].get<double>(), 1 - m);
    K_mid = (1 + chi) * p_mid / kh;
  } else {
    const double kh = out["porous_elasticity"]["kappa_hat"]["mean"].get<double>();
    K_mid = (p_mid + out["porous_elasticity"]["tensile_limit_Pa"]["mean"].get<double>()) / kh;
  }
  nlohmann::json& el = opt.tied_elasticity ? out["tied_elasticity"] : out["porous_elasticity"];
  el["shear_modulus_Pa"] = 1.5 * (1 - 2 * opt.nu) / (1 + opt.nu) * K_mid;
  el["shear_modulus_from"] = "nu's 3 (1 - 2 nu) / (2 (1 + nu)) K at the geometric mean of the hardening table's pressures";
  return out;
}

/// The Cam Clay map from a hydrostatic test's sections (the seeds' means) and the surface.
/// The yield surface and flow the calibration makes: the critical state's M and X, the
/// probes' beta, K and flow_M (1, 1 and 0, associated, where not identified).
struct Surface {
  double M = 1, beta = 1, K = 1, X = 0, flow_M = 0;
};

nlohmann::json material_of(const nlohmann::json& h, const Surface& sf) {
  const nlohmann::json& hard = h["hardening"];
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t k = 0; k < hard["eps_vol_pl"].size(); ++k)
    points.push_back({hard["eps_vol_pl"][k], hard["p_c_Pa_mean"][k]});
  const nlohmann::json& pe = h["porous_elasticity"];
  nlohmann::json el = {{"model", "porous"}, {"e0", pe["e0"]["mean"]}};
  if (h.contains("tied_elasticity")) {
    const nlohmann::json& t = h["tied_elasticity"];
    el["kappa"] = t["kappa"]["mean"];
    el["tensile_limit_ratio"] = t["tensile_limit_ratio"]["mean"];
    el["modulus_exponent"] = t["modulus_exponent"]["mean"];
    el["reference_pressure"] = t["reference_pressure_Pa"];
    el["shear_modulus"] = t["shear_modulus_Pa"];
  } else {
    el["kappa"] = pe["kappa"]["mean"];
    el["tensile_limit"] = pe["tensile_limit_Pa"]["mean"];
    el["shear_modulus"] = pe["shear_modulus_Pa"];
  }
  return {{"model", "cam_clay"},
          {"elasticity", el},
          {"M", sf.M},
          {"flow_M", sf.flow_M},
          {"beta", sf.beta},
          {"K", sf.K},
          {"tensile_strength", sf.X},
          {"hardening", {{"measures", "log_kirchhoff"}, {"points", points}}}};
}

}  // namespace

CalibrationSpec read_calibration(const std::string& file, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  InputMap root = InputMap::load(file, overrides);
  CalibrationSpec spec;
  spec.file = file;
  const fs::path base = fs::path(file).parent_path();
  const std::vector<std::string> common = root.has("set") ? root.strings("set") : std::vector<std::string>{};
  InputMap seeds = root.map("seeds");
  const std::string seed_key = seeds.string("key");
  spec.seeds = seeds.strings("values");
  if (spec.seeds.empty()) FE2DEM_FAIL(file << ": seeds.values: expected at least one seed");
  seeds.finish();

  // One hydrostatic test, or a list of named ones.
  struct Hydrostatic {
    std::string name, deck;
    std::vector<std::string> set;
  };
  std::vector<Hydrostatic> hydro;
  const auto read_hydrostatic = [&](InputMap& h, bool named) {
    Hydrostatic t;
    if (named) {
      t.name = h.string("name");
      if (t.name.empty() || folder_safe(t.name) != t.name)
        h.fail("name", "a name of letters, digits and . - _ (it names files: camclay_NAME.yaml)");
      for (const Hydrostatic& o : hydro)
        if (o.name == t.name) h.fail("name", "a name that no other hydrostatic test has");
    }
    t.deck = deck_path(h, base);
    if (h.has("set")) t.set = h.strings("set");
    h.finish();
    hydro.push_back(t);
  };
  if (root.is_list("hydrostatic")) {
    for (InputMap& h : root.map_list("hydrostatic")) read_hydrostatic(h, true);
    if (hydro.empty()) FE2DEM_FAIL(file << ": hydrostatic: expected at least one test");
  } else {
    InputMap h = root.map("hydrostatic");
    read_hydrostatic(h, false);
  }
  InputMap t = root.map("triaxial");
  const std::string tdeck = deck_path(t, base);
  const std::vector<std::string> tset = t.has("set") ? t.strings("set") : std::vector<std::string>{};
  const std::vector<std::string> keys = t.strings("confinement_keys");
  spec.confinements = t.strings("confinements");
  if (keys.empty() || spec.confinements.empty())
    FE2DEM_FAIL(t.file() << ": triaxial: expected at least one of confinement_keys and of confinements");
  t.finish();
  std::string ydeck, yseed;
  std::vector<std::string> yset;
  if (auto y = root.optional_map("yield_points")) {
    ydeck = deck_path(*y, base);
    if (y->has("set")) yset = y->strings("set");
    yseed = y->string("seed_override", seed_key + "={seed}");
    if (yseed.find("{seed}") == std::string::npos || yseed.find('=') == std::string::npos)
      y->fail("seed_override", "an override KEY=VALUE with {seed} where the seed goes, e.g. "
                               "'rve.set[0]=sample.generate.seed={seed}'");
    spec.yield_segment = int(y->integer("segment", 1, 1000));
    spec.yield_preconsolidation = y->number("preconsolidation", dims::stress, Range::non_negative(), 0.0);
    for (const auto& row : y->rows("targets", {dims::stress, dims::stress})) {
      if (!(row[0] > 0)) y->fail("targets", "rows [p, q] with p > 0 (Pa; q > 0 in compression, < 0 in extension)");
      spec.yield_targets.emplace_back(row[0], row[1]);
    }
    if (spec.yield_targets.size() < 2)
      y->fail("targets", "at least two probe targets [p, q] (a surface needs two yield points)");
    y->finish();
  }
  spec.options.nu = root.number("nu", dims::none, Range::open(-1, 0.5), 0.3);
  spec.options.points = static_cast<int>(root.integer("hardening_points", 2, 1000, 11));
  spec.options.tied_elasticity = root.choice("elasticity", {"porous", "tied"}, "porous") == "tied";
  spec.jobs = static_cast<int>(root.integer("jobs", 0, 1024, 0));
  root.finish();

  const auto make = [&](const std::string& name, const std::string& deck, const std::vector<std::string>& own,
                        const std::string& seed, const std::string& conf) {
    SweepCase c;
    c.name = name;
    c.deck = deck;
    c.overrides = own;
    c.overrides.insert(c.overrides.end(), common.begin(), common.end());
    c.overrides.push_back(seed_key + "=" + seed);
    c.parameters["seed"] = seed;
    if (!conf.empty()) {
      for (const std::string& k : keys) c.overrides.push_back(k + "=" + conf);
      c.parameters["confinement"] = conf;
    }
    return c;
  };
  spec.hydrostatic_name = hydro.front().name;
  for (std::size_t k = 0; k < hydro.size(); ++k) {
    std::vector<SweepCase> cases;
    const std::string prefix = k == 0 ? "hydrostatic_seed" : "hydrostatic_" + hydro[k].name + "_seed";
    for (const std::string& s : spec.seeds)
      cases.push_back(make(prefix + folder_safe(s), hydro[k].deck, hydro[k].set, s, ""));
    if (k == 0)
      spec.hydrostatic = cases;
    else
      spec.further_hydrostatic.emplace_back(hydro[k].name, cases);
  }
  for (const std::string& c : spec.confinements) {
    spec.triaxial.emplace_back();
    for (const std::string& s : spec.seeds)
      spec.triaxial.back().push_back(
          make("triaxial_" + folder_safe(c) + "_seed" + folder_safe(s), tdeck, tset, s, c));
  }
  // Probes of a DEM RVE share their seed's sample: the first target's probe prepares it and
  // keeps it as read (rve_sample.h5), the others read it (a probe of a kept sample repeats
  // the one that prepared it bit for bit), so each seed's sample is prepared once.
  bool share_sample = false;
  if (!ydeck.empty()) {
    InputMap pm = InputMap::load(ydeck, yset);
    if (auto r = pm.optional_map("rve")) share_sample = !r->has("sample");
  }
  const auto probe_name = [](std::size_t i, const std::string& seed) {
    return "yield_" + std::to_string(i + 1) + "_seed" + folder_safe(seed);
  };
  for (std::size_t i = 0; i < spec.yield_targets.size(); ++i) {
    spec.yield_probes.emplace_back();
    for (const std::string& sd : spec.seeds) {
      SweepCase c;
      c.name = probe_name(i, sd);
      if (share_sample && i > 0) {
        c.after = probe_name(0, sd);
        c.late_overrides.push_back("rve.sample={cases}/" + c.after + "/rve_sample.h5");
      }
      c.deck = ydeck;
      c.command = "probe";
      c.overrides = yset;
      std::string seed = yseed;
      seed.replace(seed.find("{seed}"), 6, sd);
      c.overrides.push_back(seed);
      const std::string seg = "path[" + std::to_string(spec.yield_segment - 1) + "]";
      c.overrides.push_back(seg + ".p=" + format_number(spec.yield_targets[i].first, 10));
      c.overrides.push_back(seg + ".q=" + format_number(spec.yield_targets[i].second, 10));
      c.parameters["seed"] = sd;
      c.parameters["target_p_Pa"] = spec.yield_targets[i].first;
      c.parameters["target_q_Pa"] = spec.yield_targets[i].second;
      spec.yield_probes.back().push_back(c);
    }
  }
  return spec;
}

nlohmann::json scatter(const std::vector<double>& v) {
  const double n = double(v.size());
  double m = 0;
  for (double x : v) m += x;
  m /= n;
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return {{"mean", m}, {"sd", v.size() > 1 ? std::sqrt(s / (n - 1)) : 0.0}, {"values", v}};
}

nlohmann::json calibrate_cam_clay(const CalibrationRuns& runs, const CalibrationOptions& opt) {
  const std::size_t seeds = runs.hydrostatic.size();
  FE2DEM_CHECK(seeds >= 1, "calibration: no hydrostatic runs");
  FE2DEM_CHECK(runs.triaxial.size() == runs.pressures.size() && !runs.pressures.empty(),
               "calibration: one list of triaxial runs per confinement, at least one confinement");
  nlohmann::json out;
  out["seeds"] = seeds;

  // Elasticity and hardening from the hydrostatic test of every seed.
  out.update(hydrostatic_sections(runs.hydrostatic, "hydrostatic run", opt));

  // The critical state line per seed.
  const std::size_t np = runs.pressures.size();
  nlohmann::json per = nlohmann::json::array();
  std::vector<std::vector<double>> pcs(seeds), qcs(seeds);
  std::vector<double> M_peak_all;
  for (std::size_t i = 0; i < np; ++i) {
    FE2DEM_CHECK(runs.triaxial[i].size() == seeds,
                 "calibration: " << runs.triaxial[i].size() << " triaxial runs at " << runs.pressures[i]
                                 << " Pa, expected one per seed (" << seeds << ")");
    std::vector<double> Mw, Mlw, peak, p, q;
    for (std::size_t s = 0; s < seeds; ++s) {
      const nlohmann::json& t = runs.triaxial[i][s];
      const std::string what = "triaxial run at " + std::to_string(runs.pressures[i]) + " Pa, seed " + std::to_string(s + 1);
      Mw.push_back(get(t, "M_critical_state", what));
      Mlw.push_back(get(t, "M_critical_state_love_weber", what));
      peak.push_back(get(t, "q_over_p_peak", what));
      p.push_back(get(t, "p_critical_state_love_weber_Pa", what));
      q.push_back(get(t, "q_critical_state_love_weber_Pa", what));
      pcs[s].push_back(p.back());
      qcs[s].push_back(q.back());
    }
    M_peak_all.insert(M_peak_all.end(), peak.begin(), peak.end());
    per.push_back({{"confinement_Pa", runs.pressures[i]},
                   {"M_walls", scatter(Mw)},
                   {"M_love_weber", scatter(Mlw)},
                   {"q_over_p_peak_walls", scatter(peak)},
                   {"p_love_weber_Pa", scatter(p)},
                   {"q_love_weber_Pa", scatter(q)}});
  }
  std::vector<double> M, c;
  for (std::size_t s = 0; s < seeds; ++s) {
    if (np == 1) {
      M.push_back(qcs[s][0] / pcs[s][0]);
      c.push_back(0);
      continue;
    }
    // Weighted least squares of q = M p + c with weights 1/p^2: relative residuals, so
    // that every decade of confinement counts alike.
    double sw = 0, sp = 0, sq = 0, spp = 0, spq = 0;
    for (std::size_t i = 0; i < np; ++i) {
      const double w = 1 / (pcs[s][i] * pcs[s][i]);
      sw += w;
      sp += w * pcs[s][i];
      sq += w * qcs[s][i];
      spp += w * pcs[s][i] * pcs[s][i];
      spq += w * pcs[s][i] * qcs[s][i];
    }
    const double det = sw * spp - sp * sp;
    M.push_back((sw * spq - sp * sq) / det);
    c.push_back((spp * sq - sp * spq) / det);
  }
  const nlohmann::json Ms = scatter(M), cs = scatter(c);
  const double M_mean = Ms["mean"].get<double>(), c_mean = cs["mean"].get<double>();
  const double X = M_mean > 0 ? std::max(0.0, c_mean / M_mean) : 0.0;
  out["critical_state"] = {
      {"per_confinement", per},
      {"M", Ms},
      {"cohesion_Pa", cs},
      {"tensile_strength_Pa", X},
      {"M_peak_walls", scatter(M_peak_all)},
      {"fit", np > 1 ? "q = M p + c per seed over the confinements (Love-Weber p, q; weights 1/p^2)"
                     : "q / p at the one confinement (Love-Weber)"}};
  // The yield surface: per seed, its probes' yield points and that seed's M and X.
  Surface sf;
  sf.M = M_mean, sf.X = X;
  bool beta_ok = false, K_ok = false, flow_ok = false;
  if (!runs.yield_probes.empty()) {
    FE2DEM_CHECK(runs.yield_targets.size() == runs.yield_probes.size(),
                 "calibration: one target per list of yield probes");
    nlohmann::json probes = nlohmann::json::array();
    std::vector<std::vector<YieldPoint>> per_seed(seeds);
    for (std::size_t i = 0; i < runs.yield_probes.size(); ++i) {
      FE2DEM_CHECK(runs.yield_probes[i].size() == seeds, "calibration: " << runs.yield_probes[i].size()
                                                                          << " yield probes towards target " << i + 1
                                                                          << ", expected one per seed (" << seeds << ")");
      nlohmann::json seeds_json = nlohmann::json::array();
      std::vector<double> py, qy;
      for (std::size_t s = 0; s < seeds; ++s) {
        const YieldPoint y = bilinear_yield_point(runs.yield_probes[i][s]);
        seeds_json.push_back({{"found", y.found}, {"p_Pa", y.p}, {"q_Pa", y.q}, {"distance_Pa", y.distance},
                              {"compliance_ratio", y.compliance_ratio}, {"rms_strain", y.rms},
                              {"flow_p_Pa", y.flow_p}, {"flow_q_Pa", y.flow_q},
                              {"flow_angle_deg", flow_angle(y)}, {"why", y.why}});
        if (!y.found) continue;
        per_seed[s].push_back(y);
        py.push_back(y.p);
        qy.push_back(y.q);
      }
      nlohmann::json pr = {{"target_p_Pa", runs.yield_targets[i].first},
                           {"target_q_Pa", runs.yield_targets[i].second},
                           {"seeds", seeds_json},
                           {"found", py.size()}};
      if (!py.empty()) pr["p_Pa"] = scatter(py), pr["q_Pa"] = scatter(qy);
      probes.push_back(pr);
    }
    std::vector<double> betas, Ks, pcs_fit, rmss, flows, flow_ratios;
    int beta_bound = 0, K_bound = 0, beta_id = 0, K_id = 0, flow_bound = 0, flow_id = 0;
    nlohmann::json fits = nlohmann::json::array();
    for (std::size_t s = 0; s < seeds; ++s) {
      const std::size_t needed = runs.yield_preconsolidation > 0 ? 1 : 2;
      if (per_seed[s].size() < needed) {
        fits.push_back({{"seed", s + 1}, {"fitted", false},
                        {"why", "fewer than " + std::to_string(needed) + " yield point(s) found"}});
        continue;
      }
      const double Xs = M[s] > 0 ? std::max(0.0, c[s] / M[s]) : 0.0;
      const YieldSurfaceFit f = fit_yield_surface(per_seed[s], M[s], Xs, runs.yield_preconsolidation);
      betas.push_back(f.beta);
      Ks.push_back(f.K);
      pcs_fit.push_back(f.p_c);
      rmss.push_back(f.rms);
      beta_bound += f.beta_at_bound, K_bound += f.K_at_bound, beta_id += f.beta_identified, K_id += f.K_identified;
      // The plastic potential's slope from the flow past the same points, on this surface.
      const FlowSlopeFit g = fit_flow_slope(per_seed[s], f, M[s], Xs);
      flows.push_back(g.flow_M);
      flow_ratios.push_back(g.flow_M / M[s]);
      flow_bound += g.at_bound, flow_id += g.identified;
      fits.push_back({{"seed", s + 1}, {"fitted", true}, {"points", per_seed[s].size()}, {"M", M[s]}, {"X_Pa", Xs},
                      {"a_Pa", f.a}, {"beta", f.beta}, {"K", f.K}, {"p_c_Pa", f.p_c}, {"rms", f.rms},
                      {"beta_identified", f.beta_identified}, {"K_identified", f.K_identified},
                      {"beta_at_bound", f.beta_at_bound}, {"K_at_bound", f.K_at_bound},
                      {"flow_M", g.flow_M}, {"flow_rms_angle_deg", g.rms_angle_deg},
                      {"flow_rms_angle_associated_deg", g.rms_angle_associated_deg},
                      {"flow_identified", g.identified}, {"flow_M_at_bound", g.at_bound}});
    }
    nlohmann::json ys = {{"method", "bilinear yield point per probe (lab/yield_surface.h); per seed the Abaqus "
                                    "surface on the triaxial meridians fitted to its points, with its M and X, "
                                    "and the plastic potential's slope flow_M fitted to the angles of the plastic "
                                    "flow past them"},
                         {"preconsolidation_Pa", runs.yield_preconsolidation > 0
                                                     ? nlohmann::json(runs.yield_preconsolidation)
                                                     : nlohmann::json("fitted")},
                         {"probes", probes},
                         {"fits", fits},
                         {"seeds_fitted", betas.size()}};
    // A parameter is identified when every fitted seed's points identify it.
    beta_ok = !betas.empty() && beta_id == int(betas.size());
    K_ok = !Ks.empty() && K_id == int(Ks.size());
    flow_ok = !flows.empty() && flow_id == int(flows.size());
    if (!betas.empty()) {
      ys["p_c_Pa"] = scatter(pcs_fit);
      ys["rms"] = scatter(rmss);
    }
    if (beta_ok) {
      ys["beta"] = scatter(betas);
      ys["beta_seeds_at_bound"] = beta_bound;
      sf.beta = ys["beta"]["mean"].get<double>();
    }
    if (K_ok) {
      ys["K"] = scatter(Ks);
      ys["K_seeds_at_bound"] = K_bound;
      sf.K = ys["K"]["mean"].get<double>();
    }
    if (flow_ok) {
      ys["flow_M"] = scatter(flows);
      ys["flow_M_over_M"] = scatter(flow_ratios);
      ys["flow_M_seeds_at_bound"] = flow_bound;
      sf.flow_M = ys["flow_M"]["mean"].get<double>();
    }
    out["yield_surface"] = ys;
  }
  out["not_identified"] = nlohmann::json::array();
  if (!beta_ok)
    out["not_identified"].push_back(
        "beta (the wet side's shape: needs yield points of stress probes with 0 < q/p < M, `yield_points`)");
  if (!K_ok)
    out["not_identified"].push_back("K (the deviatoric section: needs a stress probe in triaxial extension, q < 0)");
  if (!flow_ok)
    out["not_identified"].push_back(
        "flow_M (the plastic potential's slope: needs yield points of sheared stress probes, `yield_points`; "
        "associated flow assumed)");
  out["not_identified"].push_back("nu (stated, not measured)");

  // The material: means of the above; one more per further hydrostatic test.
  FE2DEM_CHECK(M_mean > 0, "calibration: the critical state line has slope M = " << M_mean << ", expected > 0");
  out["material"] = material_of(out, sf);
  out["further_hydrostatic"] = nlohmann::json::array();
  for (const auto& [name, tests] : runs.further_hydrostatic) {
    FE2DEM_CHECK(tests.size() == seeds, "calibration: " << tests.size() << " runs of the hydrostatic test '" << name
                                                         << "', expected one per seed (" << seeds << ")");
    nlohmann::json h = hydrostatic_sections(tests, "hydrostatic '" + name + "' run", opt);
    h["name"] = name;
    h["material"] = material_of(h, sf);
    out["further_hydrostatic"].push_back(h);
  }
  return out;
}

}  // namespace fe2dem
