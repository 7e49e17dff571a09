// SPDX-License-Identifier: MIT
#include "coupling/probe.h"

#include <chrono>
#include <cmath>
#include <ostream>

#include "base/clock.h"
#include "base/csv_table.h"
#include "base/error.h"
#include "micro/io/checkpoint.h"
#include "base/hdf5_file.h"
#include "base/output.h"

namespace fe2dem {

Mat3 ProbeSegment::F(int k) const {
  const double s = strain * double(k) / double(steps);
  Mat3 F = Mat3::Identity();
  if (kind == "isotropic") {
    F *= 1 - s;  // under pressure control strain is 0: the stretch is solved for
  } else if (kind == "stress") {
    // the stretches are solved for
  } else if (kind == "oedometric" || kind == "triaxial") {
    F(2, 2) = 1 - s;
  } else if (kind == "simple_shear") {
    F(0, 2) = s;
  } else {
    F = table[std::size_t(k)];
  }
  return F;
}

int ProbePath::steps() const {
  int n = 0;
  for (const ProbeSegment& s : segments) n += s.steps;
  return n;
}

namespace {

ProbeSegment read_segment(InputMap& p) {
  ProbeSegment seg;
  seg.kind = p.choice("kind", {"isotropic", "oedometric", "triaxial", "stress", "simple_shear", "table"}, "oedometric");
  if (seg.kind == "table" && p.one_of({"F", "file"}) == "file") {
    // A deformation history (e.g. a macro run's history.csv of one point): every row a step.
    seg.table = deformation_history(CsvTable::read(p.readable_file("file", "CSV file (columns F11 ... F33)").string()));
    seg.steps = int(seg.table.size()) - 1;
  } else if (seg.kind == "table") {
    seg.table.push_back(Mat3::Identity());
    for (const auto& row : p.rows("F", std::vector<Dim>(9, dims::none))) {
      Mat3 F;
      for (int i = 0; i < 9; ++i) F(i / 3, i % 3) = row[std::size_t(i)];
      if (!(F.determinant() > 0)) p.fail("F", "rows of 9 components (F11 F12 ... F33) with det F > 0");
      seg.table.push_back(F);
    }
    seg.steps = int(seg.table.size()) - 1;
  } else if (seg.kind == "stress") {
    seg.p = p.number("p", dims::stress, Range::positive());
    seg.q = p.number("q", dims::stress);
    seg.steps = int(p.integer("steps", 1, 100000));
  } else {
    if (seg.kind == "isotropic" && p.one_of({"strain", "pressure"}) == "pressure")
      seg.pressure = p.number("pressure", dims::stress, Range::positive());
    else
      seg.strain = p.number("strain", dims::none, Range::open(-0.9, 0.9));
    seg.steps = int(p.integer("steps", 1, 100000));
  }
  if (seg.kind == "triaxial")
    seg.lateral_stress = p.number("lateral_stress", dims::stress, Range::positive());
  p.finish();
  return seg;
}

}  // namespace

ProbeDeck load_probe_deck(const std::string& file, const std::vector<std::string>& overrides) {
  InputMap root = InputMap::load(file, overrides);
  ProbeDeck d;
  d.file = file;
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  const std::string point = root.one_of({"rve", "material"});
  if (point == "rve") {
    InputMap r = root.map("rve");
    d.rve = read_rve_spec(r, dir);
    if (d.rve->variants != 1)
      r.fail("variants", "1 (a probe drives one RVE; probe another seed with set: [\"sample.generate.seed=...\"])");
    if (d.rve->settings->adaptive_strain > 0)
      r.fail("adaptive", "no adaptive evaluation in a probe (it runs the DEM at every step)");
    r.finish();
  } else {
    InputMap m = root.map("material");
    d.material = read_material(m, dir);
  }
  if (auto c = root.optional_map("consolidate")) {
    ProbeConsolidation pc;
    pc.pressure = c->number("pressure", dims::stress, Range::positive());
    pc.steps = int(c->integer("steps", 1, 100000, 10));
    c->finish();
    d.consolidate = pc;
  }
  if (root.is_list("path")) {
    for (InputMap& p : root.map_list("path")) d.path.segments.push_back(read_segment(p));
  } else {
    InputMap p = root.map("path");
    d.path.segments.push_back(read_segment(p));
  }
  d.tangent_check_every = int(root.integer("tangent_check_every", 0, 1 << 30, 0));
  if (d.tangent_check_every > 0 && !d.rve)
    root.fail("tangent_check_every", "0 for a `material:` (the check compares a DEM RVE's tangents)");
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
  std::unique_ptr<MaterialPoint> point;
  bool prepared_here = false;
  if (deck.rve) {
    const RveSpec& spec = *deck.rve;
    prepared_here = !spec.sample;
    // A sample prepared here is kept as read, usable as `sample:` of later runs: a probe
    // of it repeats this one's bit for bit.
    System as_read;
    System sample = prepare_rve_sample(spec, log, prepared_here ? &as_read : nullptr);
    if (prepared_here) save_checkpoint(out.path("rve_sample.h5").string(), as_read, RunPosition{});
    point = std::make_unique<DemRve>(std::move(sample), spec.settings);
  } else {
    point = deck.material->make_prototypes(MPI_COMM_SELF, log).front()->clone();
  }
  // The DEM RVE's own records (network, DEM steps), also for `material: {model: dem_rve}`.
  DemRve* rve = dynamic_cast<DemRve*>(point.get());
  const std::string what =
      rve ? "DEM RVE, tangent " + std::string(tangent_name(rve->settings().tangent)) : deck.material->name();
  const ProbePath& path = deck.path;
  if (log) {
    *log << "[probe] " << deck.file << ": " << what << "; " << path.segments.size() << " segment(s):";
    for (const ProbeSegment& seg : path.segments) *log << " " << seg.kind << " (" << seg.steps << " steps)";
    *log << std::endl;
  }

  std::vector<std::string> cols = {"step", "segment"};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cols.push_back("F" + std::to_string(i + 1) + std::to_string(j + 1));
  for (const char* c : {"sxx", "syy", "szz", "syz", "sxz", "sxy", "p", "q", "eps_vol", "eps_axial",
                        "segment_axial_strain", "segment_shear_strain_yz", "segment_shear_strain_xz",
                        "segment_shear_strain_xy", "C11", "C22", "C33", "C12", "C13", "C23", "C44", "C55",
                        "C66", "control_iterations", "plastic_volumetric_strain", "yield_pressure"})
    cols.push_back(c);
  if (rve)
    for (const char* c : {"volume_fraction", "Z", "Z_nonrattler", "fabric_xx", "fabric_yy", "fabric_zz", "fabric_yz",
                          "fabric_xz", "fabric_xy", "loading", "unloading", "adhesive", "sliding", "substeps",
                          "hold_steps", "hold_change", "contact_work_J"})
      cols.push_back(c);
  CsvWriter csv(out.path("probe.csv"), cols);
  std::unique_ptr<CsvWriter> check;
  if (deck.tangent_check_every > 0 && rve)
    check = std::make_unique<CsvWriter>(
        out.path("tangent_check.csv"),
        std::vector<std::string>{"step", "condensed_vs_fd", "affine_vs_fd", "condensed_s", "fd_s"});
  std::vector<double> C6_all, dPdF_all;

  MaterialResponse r;
  long unsettled = 0;
  long unconverged_controls = 0;  // steps whose stress control stopped at max_control_its
  double max_check = 0;
  // Cost of the trials: count, time and, for an RVE, DEM steps.
  long trials = 0;
  double trial_s = 0, substeps = 0, hold_steps = 0;
  const auto timed_trial = [&](const Mat3& Fk) {
    const auto t0 = std::chrono::steady_clock::now();
    MaterialResponse res = point->trial(Fk, 1);
    if (res.tangent_deferred) res.dPdF = point->deferred_tangent();
    trial_s += seconds_since(t0);
    ++trials;
    if (rve) {
      substeps += double(rve->last_record().substeps);
      hold_steps += double(rve->last_record().hold_steps);
    }
    return res;
  };
  // The stress controls (consolidation, triaxial) stop at this relative error: an RVE's
  // stress is known to its hold tolerance, a continuum's to round-off.
  const double control_tol = point->stress_resolution() > 0 ? std::max(1e-3, point->stress_resolution()) : 1e-9;
  const int max_control_its = 20;
  // The slope of a stress against a stretch from a trial's tangent; a sliding network's
  // condensed tangent can be indefinite: then the RVE's affine estimate, stiffer but of the
  // right sign (the control then converges linearly).
  const auto slope_of = [&](const auto& slope_from, const Mat3& Fk, double sign) {
    double slope = slope_from(r.dPdF, Fk);
    if (!(sign * slope > 0) && rve) slope = slope_from(rve->tangent(DemRveSettings::Tangent::Affine), Fk);
    return slope;
  };

  // Isotropic stress control: F = lambda F_base with the mean Cauchy stress at `target`;
  // Newton on lambda from its current value, dp/dlambda = -(1 / (3 lambda)) sum_ab c_aa,bb
  // (the spatial tangent at G = (dlambda / lambda) I). Returns the iterations.
  const auto isotropic_control = [&](double target, double scale, const Mat3& F_base, double& lambda,
                                     const std::string& where) {
    for (int its = 0;; ++its) {
      const Mat3 Fk = lambda * F_base;
      r = timed_trial(Fk);
      const double p = -cauchy(r.P, Fk).trace() / 3;
      if (std::abs(p - target) <= control_tol * scale) return its;
      FE2DEM_CHECK(its < max_control_its, deck.file << ": " << where << ": the mean stress did not reach " << target
                                                    << " Pa in " << max_control_its << " iterations (it is " << p
                                                    << " Pa)");
      const auto slope_from = [&](const Mat9& dPdF, const Mat3& Fl) {
        const Mat9 cs = spatial_tangent(r.P, dPdF, Fl);
        double sum = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) sum += cs(voigt9(a, a), voigt9(b, b));
        return -sum / (3 * lambda);
      };
      const double slope = slope_of(slope_from, Fk, -1);
      FE2DEM_CHECK(slope < 0, deck.file << ": " << where << ": the bulk stiffness is not positive (dp/dlambda = "
                                        << slope << " Pa) at " << p << " Pa");
      lambda -= (p - target) / slope;
    }
  };

  // Axisymmetric stress control: F = diag(l, l, a) F_base with the mean lateral Cauchy
  // stress and the axial one at their targets. Newton on (l, a), predicted from the last
  // converged response, its 2x2 Jacobian from the spatial tangent (G = diag(dl/l, dl/l,
  // da/a)) and then Broyden-updated from the trials: a yielding network's condensed
  // tangent is too stiff for Newton to converge on it alone. Where the tangent's Jacobian is
  // not positive definite (a sliding network's condensed tangent can be indefinite), the
  // affine one; steps of at most 1 % in a stretch. Returns the trials made; warns and keeps
  // the last trial when the stresses miss their targets after max_control_its.
  const auto axisymmetric_control = [&](double s_lat, double s_ax, double scale, const Mat3& F_base, double& l,
                                        double& a, const std::string& where) {
    const auto residual = [&] {
      const Mat3 s = cauchy(r.P, Vec3(l, l, a).asDiagonal() * F_base);
      return Eigen::Vector2d(0.5 * (s(0, 0) + s(1, 1)) - s_lat, s(2, 2) - s_ax);
    };
    const auto jacobian = [&](const Mat9& dPdF) {
      const Mat9 c = spatial_tangent(r.P, dPdF, Vec3(l, l, a).asDiagonal() * F_base);
      const auto C = [&](int i, int j) { return c(voigt9(i, i), voigt9(j, j)); };
      Eigen::Matrix2d J;
      J << 0.5 * (C(0, 0) + C(0, 1) + C(1, 0) + C(1, 1)) / l, 0.5 * (C(0, 2) + C(1, 2)) / a,
          (C(2, 0) + C(2, 1)) / l, C(2, 2) / a;
      return J;
    };
    const auto admissible = [](const Eigen::Matrix2d& J) {
      return J(0, 0) > 0 && J(1, 1) > 0 && J.determinant() > 0;
    };
    Eigen::Matrix2d J = jacobian(r.dPdF);
    if (!admissible(J) && rve) J = jacobian(rve->tangent(DemRveSettings::Tangent::Affine));
    FE2DEM_CHECK(admissible(J), deck.file << ": " << where << ": the axisymmetric stiffness is not positive definite (J = ["
                                          << J(0, 0) << " " << J(0, 1) << "; " << J(1, 0) << " " << J(1, 1) << "] Pa)");
    Eigen::Vector2d res = residual();
    for (int its = 0;; ++its) {
      if (its > 0 && res.cwiseAbs().maxCoeff() <= control_tol * scale) return its;
      if (its == max_control_its) {
        ++unconverged_controls;
        if (log)
          *log << "[probe] warning: " << where << ": the stresses missed their targets by (" << res(0) << ", "
               << res(1) << ") Pa (lateral, axial) after " << its << " trials; kept" << std::endl;
        return its;
      }
      Eigen::Vector2d dx = -J.partialPivLu().solve(res);
      // At most 1 % of stretch per iteration: near the critical state the axial stiffness
      // collapses and a full step would throw the cell far past its target.
      if (dx.cwiseAbs().maxCoeff() > 0.01) dx *= 0.01 / dx.cwiseAbs().maxCoeff();
      l += dx(0);
      a += dx(1);
      r = timed_trial(Vec3(l, l, a).asDiagonal() * F_base);
      const Eigen::Vector2d res_new = residual();
      const Eigen::Matrix2d Jb = J + (res_new - res - J * dx) * dx.transpose() / dx.squaredNorm();
      if (admissible(Jb)) J = Jb;
      res = res_new;
    }
  };

  // Isotropic consolidation: F = lambda I with the mean Cauchy stress at each target.
  Mat3 F = Mat3::Identity();
  nlohmann::json consolidation = nullptr;
  if (deck.consolidate) {
    const ProbeConsolidation& c = *deck.consolidate;
    double lambda = 1;
    int iterations = 0;
    for (int k = 1; k <= c.steps; ++k) {
      iterations += isotropic_control(c.pressure * double(k) / double(c.steps), c.pressure, Mat3::Identity(), lambda,
                                      "consolidate: increment " + std::to_string(k) + " of " +
                                          std::to_string(c.steps));
      point->commit();
    }
    F = lambda * Mat3::Identity();
    const double p = -cauchy(r.P, F).trace() / 3;
    consolidation = {{"pressure_Pa", p}, {"stretch", lambda}, {"volumetric_strain", 1 - std::pow(lambda, 3)},
                     {"increments", c.steps}, {"iterations", iterations}};
    if (log)
      *log << "[probe] consolidated to p = " << p << " Pa at eps_vol = " << 1 - std::pow(lambda, 3) << " ("
           << iterations << " iterations)" << std::endl;
  }
  const Mat3 F0inv = F.inverse();  // the path's F is relative to the consolidated state

  const auto record = [&](int step, int segment, const Mat3& F_start, int control_its) {
    const Mat3 Fp = F * F0inv, Fs = F * F_start.inverse();
    const Mat3 sig = cauchy(r.P, F);
    const double p = -sig.trace() / 3;
    const Mat3 dev = sig + p * Mat3::Identity();
    const double q = std::sqrt(1.5 * dev.squaredNorm());
    const auto C = voigt6(spatial_tangent(r.P, r.dPdF, F));
    std::vector<double> row = {double(step), double(segment)};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) row.push_back(Fp(i, j));
    for (double v : {sig(0, 0), sig(1, 1), sig(2, 2), sig(1, 2), sig(0, 2), sig(0, 1), p, q, 1 - Fp.determinant(),
                     1 - Fp(2, 2), 1 - Fs(2, 2), Fs(1, 2) + Fs(2, 1), Fs(0, 2) + Fs(2, 0), Fs(0, 1) + Fs(1, 0),
                     C(0, 0), C(1, 1), C(2, 2), C(0, 1), C(0, 2), C(1, 2), C(3, 3), C(4, 4), C(5, 5),
                     double(control_its), r.plastic_volumetric_strain, r.yield_size})
      row.push_back(v);
    const NetworkState net = rve ? network_state(rve->trial_system()) : NetworkState{};
    if (rve) {
      const RveTrialRecord& rec = rve->last_record();
      for (double v : {rve->trial_system().volume_fraction(), net.Z, net.Z_nonrattler, net.fabric(0, 0),
                       net.fabric(1, 1), net.fabric(2, 2), net.fabric(1, 2), net.fabric(0, 2), net.fabric(0, 1),
                       net.loading, net.unloading, net.adhesive, net.sliding, double(rec.substeps),
                       double(rec.hold_steps), rec.hold_change, rve->committed_work() + rec.internal_work})
        row.push_back(v);
    }
    csv.row(row);
    csv.flush();
    C6_all.insert(C6_all.end(), C.data(), C.data() + 36);
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 9; ++j) dPdF_all.push_back(r.dPdF(i, j));
    if (log) {
      // A stress segment controls the signed q = sigma_lateral - sigma_zz, not Mises's.
      const bool axisymmetric = segment >= 1 && path.segments[std::size_t(segment - 1)].kind == "stress";
      *log << "[probe] step " << step << "/" << path.steps() << "  p = " << p << " Pa  "
           << (axisymmetric ? "q (lateral - axial) = " : "q = ")
           << (axisymmetric ? 0.5 * (sig(0, 0) + sig(1, 1)) - sig(2, 2) : q) << " Pa";
      if (rve)
        *log << "  Z = " << net.Z << "  (" << rve->last_record().substeps << " + "
             << rve->last_record().hold_steps << " DEM steps)";
      *log << std::endl;
    }
  };
  const auto tangent_check = [&](int step) {
    auto t0 = std::chrono::steady_clock::now();
    const Mat9 Dc = rve->tangent(DemRveSettings::Tangent::Condensed);
    const double tc = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const Mat9 Dfd = rve->tangent(DemRveSettings::Tangent::FiniteDifference);
    const double tf = seconds_since(t0);
    const Mat9 Da = rve->tangent(DemRveSettings::Tangent::Affine);
    const double ec = (Dc - Dfd).norm() / Dfd.norm(), ea = (Da - Dfd).norm() / Dfd.norm();
    max_check = std::max(max_check, ec);
    check->row({double(step), ec, ea, tc, tf});
    check->flush();
    if (log)
      *log << "[probe] step " << step << ": tangent |condensed - fd|/|fd| = " << ec << ", |affine - fd|/|fd| = " << ea
           << "; condensed " << tc << " s, fd " << tf << " s" << std::endl;
  };
  const auto commit = [&] {
    if (rve) unsettled += !rve->last_record().hold_converged;
    point->commit();
  };

  r = timed_trial(F);
  record(0, 0, F, 0);
  commit();
  int step = 0;
  for (std::size_t si = 0; si < path.segments.size(); ++si) {
    const ProbeSegment& seg = path.segments[si];
    const Mat3 F_start = F;
    const Mat3 s_start = cauchy(r.P, F);
    const double p_start = -s_start.trace() / 3;
    double lambda = 1;  // isotropic pressure control: F = lambda F_start
    // stress control: F = diag(l, l, a) F_start, from the start's axisymmetric stress
    double stretch_lateral = 1, stretch_axial = 1;
    const double q_start = 0.5 * (s_start(0, 0) + s_start(1, 1)) - s_start(2, 2);
    if (seg.kind == "stress") {
      const double lat_gap = std::abs(s_start(0, 0) - s_start(1, 1));
      const double shear = s_start(1, 2) * s_start(1, 2) + s_start(0, 2) * s_start(0, 2) + s_start(0, 1) * s_start(0, 1);
      if (log && (lat_gap > 0.05 * std::max(p_start, 1.0) || std::sqrt(shear) > 0.05 * std::max(p_start, 1.0)))
        *log << "[probe] warning: path[" << si << "] starts from a stress that is not axisymmetric about z "
             << "(sxx - syy = " << s_start(0, 0) - s_start(1, 1) << " Pa); the control holds the lateral mean" << std::endl;
    }
    for (int k = 1; k <= seg.steps; ++k) {
      ++step;
      int control_its = 0;
      Mat3 Fk = seg.F(k) * F_start;
      if (seg.kind == "triaxial") {
        // Mixed control: the lateral stretch (F_xx = F_yy) such that the mean lateral Cauchy
        // stress is -lateral_stress; Newton with the point's tangent.
        const auto lateral_slope = [&](const Mat9& dPdF, const Mat3& Fl) {
          const Mat9 c = spatial_tangent(r.P, dPdF, Fl);
          return 0.5 * (c(0, 0) + c(0, 4) + c(4, 0) + c(4, 4)) / Fl(0, 0);
        };
        Fk(0, 0) = Fk(1, 1) = F(0, 0);
        for (;;) {
          r = timed_trial(Fk);
          const Mat3 s = cauchy(r.P, Fk);
          const double res = 0.5 * (s(0, 0) + s(1, 1)) + seg.lateral_stress;
          if (std::abs(res) <= control_tol * seg.lateral_stress || control_its == max_control_its) break;
          const double slope = slope_of(lateral_slope, Fk, 1);
          FE2DEM_CHECK(slope > 0, "probe: the lateral stiffness is not positive (" << slope << " Pa) at step " << step
                                                                                   << "; the triaxial control cannot proceed");
          Fk(0, 0) = Fk(1, 1) = Fk(0, 0) - res / slope;
          ++control_its;
        }
        if (control_its == max_control_its) {
          ++unconverged_controls;
          if (log)
            *log << "[probe] warning: step " << step << ": lateral stress control stopped after " << max_control_its
                 << " iterations" << std::endl;
        }
      } else if (seg.kind == "stress") {
        // (p, q) from the segment start's to the segment's, linearly.
        const double w = double(k) / double(seg.steps);
        const double pk = p_start + (seg.p - p_start) * w, qk = q_start + (seg.q - q_start) * w;
        control_its = axisymmetric_control(-(pk - qk / 3), -(pk + 2 * qk / 3),
                                           std::max({seg.p, p_start, std::abs(seg.q), std::abs(q_start)}), F_start,
                                           stretch_lateral, stretch_axial,
                                           "path[" + std::to_string(si) + "] step " + std::to_string(k));
        Fk = Vec3(stretch_lateral, stretch_lateral, stretch_axial).asDiagonal() * F_start;
      } else if (seg.kind == "isotropic" && seg.pressure > 0) {
        // The mean stress from the segment start's to `pressure` in equal increments.
        const double target = p_start + (seg.pressure - p_start) * double(k) / double(seg.steps);
        control_its = isotropic_control(target, std::max(seg.pressure, p_start), F_start, lambda,
                                        "path[" + std::to_string(si) + "] step " + std::to_string(k));
        Fk = lambda * F_start;
      } else {
        r = timed_trial(Fk);
      }
      F = Fk;
      if (check && step % deck.tangent_check_every == 0) tangent_check(step);
      record(step, int(si) + 1, F_start, control_its);
      commit();
    }
  }
  {
    H5File f(out.path("tangents.h5").string(), H5File::Mode::Create);
    H5Group g = f.root();
    g.write_string("tangent", rve ? tangent_name(rve->settings().tangent) : "consistent");
    g.write("voigt6", C6_all, 36);  // row-major per step: C_IJ, Voigt order xx yy zz yz xz xy
    g.write("dPdF", dPdF_all, 81);  // (voigt9(i,J), voigt9(k,L)) row-major per step
  }
  nlohmann::json trials_json = {{"count", trials}, {"seconds", trial_s}, {"per_core_second", double(trials) / trial_s}};
  if (rve) {
    trials_json["substeps_mean"] = substeps / double(trials);
    trials_json["hold_steps_mean"] = hold_steps / double(trials);
  }
  nlohmann::json summary = {{"command", "probe"},
                            {"deck", deck.echo},
                            {"point", rve ? "dem_rve" : deck.material->name()},
                            {"steps", path.steps()},
                            {"segments", path.segments.size()},
                            {"consolidation", consolidation},
                            {"unconverged_stress_controls", unconverged_controls},
                            {"trials", trials_json},
                            {"wall_s", seconds_since(t_start)}};
  if (rve) {
    summary["particles"] = rve->committed_system().particles.size();
    summary["unsettled_trials"] = unsettled;
    summary["sample_prepared_here"] = prepared_here;
  }
  if (check) summary["tangent_check_max_condensed_vs_fd"] = max_check;
  write_json(out.path("summary.json"), summary);
  out.commit();
  if (log) *log << "[probe] done in " << seconds_since(t_start) << " s; outputs in " << out_dir.string() << std::endl;
  return summary;
}

}  // namespace fe2dem
