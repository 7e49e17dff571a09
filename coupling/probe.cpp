// SPDX-License-Identifier: MIT
#include "coupling/probe.h"

#include <chrono>
#include <cmath>
#include <ostream>

#include "base/clock.h"
#include "base/error.h"
#include "micro/io/checkpoint.h"
#include "base/hdf5_file.h"
#include "base/output.h"

namespace fe2dem {

Mat3 ProbePath::F(int k) const {
  const double s = strain * double(k) / double(steps);
  Mat3 F = Mat3::Identity();
  if (kind == "isotropic") {
    F *= 1 - s;
  } else if (kind == "oedometric" || kind == "triaxial") {
    F(2, 2) = 1 - s;
  } else if (kind == "simple_shear") {
    F(0, 2) = s;
  } else {
    F = table[std::size_t(k)];
  }
  return F;
}

ProbeDeck load_probe_deck(const std::string& file, const std::vector<std::string>& overrides) {
  InputMap root = InputMap::load(file, overrides);
  ProbeDeck d;
  d.file = file;
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  InputMap r = root.map("rve");
  d.rve = read_rve_spec(r, dir);
  if (d.rve.variants != 1)
    r.fail("variants", "1 (a probe drives one RVE; probe another seed with set: [\"sample.generate.seed=...\"])");
  if (d.rve.settings->adaptive_strain > 0)
    r.fail("adaptive", "no adaptive evaluation in a probe (it runs the DEM at every step)");
  r.finish();
  InputMap p = root.map("path");
  ProbePath& path = d.path;
  path.kind = p.choice("kind", {"isotropic", "oedometric", "triaxial", "simple_shear", "table"}, "oedometric");
  if (path.kind == "table") {
    path.table.push_back(Mat3::Identity());
    for (const auto& row : p.rows("F", std::vector<Dim>(9, dims::none))) {
      Mat3 F;
      for (int i = 0; i < 9; ++i) F(i / 3, i % 3) = row[std::size_t(i)];
      if (!(F.determinant() > 0)) p.fail("F", "rows of 9 components (F11 F12 ... F33) with det F > 0");
      path.table.push_back(F);
    }
    path.steps = int(path.table.size()) - 1;
  } else {
    path.strain = p.number("strain", dims::none, Range::open(-0.9, 0.9));
    path.steps = int(p.integer("steps", 1, 100000));
  }
  if (path.kind == "triaxial")
    path.lateral_stress = p.number("lateral_stress", dims::stress, Range::positive());
  p.finish();
  d.tangent_check_every = int(root.integer("tangent_check_every", 0, 1 << 30, 0));
  root.finish();
  d.echo = root.echo();
  return d;
}

namespace {

Mat3 cauchy(const Mat3& P, const Mat3& F) { return P * F.transpose() / F.determinant(); }

/// Fabric, coordination and contact regimes of a relaxed packing.
struct NetworkState {
  Mat3 fabric = Mat3::Zero();
  double Z = 0, Z_nonrattler = 0;
  double loading = 0, unloading = 0, adhesive = 0, sliding = 0;  ///< fractions of the contacts
};

NetworkState network_state(const System& s) {
  NetworkState st;
  std::vector<int> count(s.particles.size(), 0);
  int nc = 0;
  for (const ParticlePair& p : s.pairs()) {
    if (!p.touching) continue;
    ++nc;
    ++count[p.i], ++count[p.j];
    const Vec3 n = s.branch(p).normalized();
    st.fabric += n * n.transpose();
    if (p.fn < 0) {
      st.adhesive += 1;
    } else if (p.delta >= p.history.normal.delta_max * (1 - 1e-9)) {
      st.loading += 1;
    } else {
      st.unloading += 1;
    }
    st.sliding += p.history.sliding.sliding;
  }
  if (nc == 0) return st;
  st.fabric /= nc;
  for (double* f : {&st.loading, &st.unloading, &st.adhesive, &st.sliding}) *f /= nc;
  st.Z = 2.0 * nc / double(s.particles.size());
  int n2 = 0, c2 = 0;
  for (int c : count)
    if (c >= 2) ++n2, c2 += c;
  st.Z_nonrattler = n2 ? double(c2) / n2 : 0.0;
  return st;
}

}  // namespace

nlohmann::json run_probe(const ProbeDeck& deck, const std::filesystem::path& out_dir, std::ostream* log) {
  const auto t_start = std::chrono::steady_clock::now();
  OutputDir out(out_dir);
  RveSpec spec = deck.rve;
  const bool prepared_here = !spec.sample;
  System sample = prepare_rve_sample(spec, log);
  // A sample prepared here is kept, usable as `sample:` of later runs (as FE2 keeps it).
  if (prepared_here) save_checkpoint(out.path("rve_sample.h5").string(), sample, RunPosition{});
  DemRve rve(std::move(sample), spec.settings);
  const ProbePath& path = deck.path;
  if (log)
    *log << "[probe] " << deck.file << ": " << path.kind << ", " << path.steps << " steps, tangent "
         << tangent_name(spec.settings->tangent) << std::endl;

  std::vector<std::string> cols = {"step"};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cols.push_back("F" + std::to_string(i + 1) + std::to_string(j + 1));
  for (const char* c : {"sxx", "syy", "szz", "syz", "sxz", "sxy", "p", "q", "eps_vol", "eps_axial",
                        "volume_fraction", "Z", "Z_nonrattler", "fabric_xx", "fabric_yy", "fabric_zz",
                        "fabric_yz", "fabric_xz", "fabric_xy", "loading", "unloading", "adhesive",
                        "sliding", "C11", "C22", "C33", "C12", "C13", "C23", "C44", "C55", "C66",
                        "substeps", "hold_steps", "hold_change", "control_iterations", "contact_work_J"})
    cols.push_back(c);
  CsvWriter csv(out.path("probe.csv"), cols);
  std::unique_ptr<CsvWriter> check;
  if (deck.tangent_check_every > 0)
    check = std::make_unique<CsvWriter>(
        out.path("tangent_check.csv"),
        std::vector<std::string>{"step", "condensed_vs_fd", "affine_vs_fd", "condensed_s", "fd_s"});
  std::vector<double> C6_all, dPdF_all;

  Mat3 F = Mat3::Identity();
  MaterialResponse r;
  long unsettled = 0;
  double max_check = 0;
  // Cost of the trials (RVE evaluations): count, time, DEM steps.
  long trials = 0;
  double trial_s = 0, substeps = 0, hold_steps = 0;
  const auto timed_trial = [&](const Mat3& Fk) {
    const auto t0 = std::chrono::steady_clock::now();
    MaterialResponse res = rve.trial(Fk, 1);
    if (res.tangent_deferred) res.dPdF = rve.deferred_tangent();
    trial_s += seconds_since(t0);
    ++trials;
    substeps += double(rve.last_record().substeps);
    hold_steps += double(rve.last_record().hold_steps);
    return res;
  };
  for (int k = 0; k <= path.steps; ++k) {
    int control_its = 0;
    if (k == 0) {
      r = timed_trial(F);
    } else if (path.kind == "triaxial") {
      // Mixed control: the lateral stretch lambda (F_xx = F_yy) such that the mean lateral
      // Cauchy stress is -lateral_stress; Newton with the RVE's tangent.
      Mat3 Fk = path.F(k);
      Fk(0, 0) = Fk(1, 1) = F(0, 0);
      for (;;) {
        r = timed_trial(Fk);
        const Mat3 s = cauchy(r.P, Fk);
        const double res = 0.5 * (s(0, 0) + s(1, 1)) + path.lateral_stress;
        if (std::abs(res) <= 1e-3 * path.lateral_stress || control_its == 20) break;
        const auto lateral_slope = [&](const Mat9& dPdF) {
          const Mat9 c = spatial_tangent(r.P, dPdF, Fk);
          return 0.5 * (c(0, 0) + c(0, 4) + c(4, 0) + c(4, 4)) / Fk(0, 0);
        };
        double slope = lateral_slope(r.dPdF);
        // A sliding network's condensed tangent can be indefinite: fall back on the affine
        // estimate, stiffer but positive (the iteration then converges linearly).
        if (!(slope > 0)) slope = lateral_slope(rve.tangent(DemRveSettings::Tangent::Affine));
        FE2DEM_CHECK(slope > 0, "probe: the lateral stiffness is not positive (" << slope
                                    << " Pa) at step " << k << "; the triaxial control cannot proceed");
        Fk(0, 0) = Fk(1, 1) = Fk(0, 0) - res / slope;
        ++control_its;
      }
      if (control_its == 20 && log)
        *log << "[probe] warning: step " << k << ": lateral stress control stopped after 20 iterations"
             << std::endl;
      F = Fk;
    } else {
      F = path.F(k);
      r = timed_trial(F);
    }
    const RveTrialRecord rec = rve.last_record();
    unsettled += !rec.hold_converged;
    if (check && k > 0 && k % deck.tangent_check_every == 0) {
      auto t0 = std::chrono::steady_clock::now();
      const Mat9 Dc = rve.tangent(DemRveSettings::Tangent::Condensed);
      const double tc = seconds_since(t0);
      t0 = std::chrono::steady_clock::now();
      const Mat9 Dfd = rve.tangent(DemRveSettings::Tangent::FiniteDifference);
      const double tf = seconds_since(t0);
      const Mat9 Da = rve.tangent(DemRveSettings::Tangent::Affine);
      const double ec = (Dc - Dfd).norm() / Dfd.norm(), ea = (Da - Dfd).norm() / Dfd.norm();
      max_check = std::max(max_check, ec);
      check->row({double(k), ec, ea, tc, tf});
      check->flush();
      if (log)
        *log << "[probe] step " << k << ": tangent |condensed - fd|/|fd| = " << ec
             << ", |affine - fd|/|fd| = " << ea << "; condensed " << tc << " s, fd " << tf << " s"
             << std::endl;
    }
    const System& s = rve.trial_system();
    const NetworkState net = network_state(s);
    const Mat3 sig = cauchy(r.P, F);
    const double p = -sig.trace() / 3;
    const Mat3 dev = sig + p * Mat3::Identity();
    const double q = std::sqrt(1.5 * dev.squaredNorm());
    const auto C = voigt6(spatial_tangent(r.P, r.dPdF, F));
    std::vector<double> row = {double(k)};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) row.push_back(F(i, j));
    for (double v : {sig(0, 0), sig(1, 1), sig(2, 2), sig(1, 2), sig(0, 2), sig(0, 1), p, q,
                     1 - F.determinant(), 1 - F(2, 2), s.volume_fraction(), net.Z, net.Z_nonrattler,
                     net.fabric(0, 0), net.fabric(1, 1), net.fabric(2, 2), net.fabric(1, 2),
                     net.fabric(0, 2), net.fabric(0, 1), net.loading, net.unloading, net.adhesive,
                     net.sliding, C(0, 0), C(1, 1), C(2, 2), C(0, 1), C(0, 2), C(1, 2), C(3, 3),
                     C(4, 4), C(5, 5), double(rec.substeps), double(rec.hold_steps), rec.hold_change,
                     double(control_its), rve.committed_work() + rec.internal_work})
      row.push_back(v);
    csv.row(row);
    csv.flush();
    C6_all.insert(C6_all.end(), C.data(), C.data() + 36);
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 9; ++j) dPdF_all.push_back(r.dPdF(i, j));
    rve.commit();
    if (log)
      *log << "[probe] step " << k << "/" << path.steps << "  p = " << p << " Pa  q = " << q
           << " Pa  Z = " << net.Z << "  (" << rec.substeps << " + " << rec.hold_steps << " DEM steps)"
           << std::endl;
  }
  {
    H5File f(out.path("tangents.h5").string(), H5File::Mode::Create);
    H5Group g = f.root();
    g.write_string("tangent", tangent_name(spec.settings->tangent));
    g.write("voigt6", C6_all, 36);  // row-major per step: C_IJ, Voigt order xx yy zz yz xz xy
    g.write("dPdF", dPdF_all, 81);  // (voigt9(i,J), voigt9(k,L)) row-major per step
  }
  nlohmann::json summary = {{"command", "probe"},
                            {"deck", deck.echo},
                            {"particles", rve.committed_system().particles.size()},
                            {"steps", path.steps},
                            {"unsettled_trials", unsettled},
                            {"trials", {{"count", trials},
                                        {"seconds", trial_s},
                                        {"per_core_second", double(trials) / trial_s},
                                        {"substeps_mean", substeps / double(trials)},
                                        {"hold_steps_mean", hold_steps / double(trials)}}},
                            {"sample_prepared_here", prepared_here},
                            {"wall_s", seconds_since(t_start)}};
  if (check) summary["tangent_check_max_condensed_vs_fd"] = max_check;
  write_json(out.path("summary.json"), summary);
  out.commit();
  if (log) *log << "[probe] done in " << seconds_since(t_start) << " s; outputs in " << out_dir.string() << std::endl;
  return summary;
}

}  // namespace fe2dem
