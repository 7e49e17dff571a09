// SPDX-License-Identifier: MIT
#include "coupling/dem_rve.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <array>
#include <atomic>
#include <limits>
#include <map>

#include "base/error.h"
#include "micro/contact_key.h"
#include "micro/io/checkpoint.h"

namespace fe2dem {

std::atomic<long> DemRve::unsettled_trials_{0};

const char* tangent_name(DemRveSettings::Tangent t) {
  switch (t) {
    case DemRveSettings::Tangent::Condensed:
      return "condensed";
    case DemRveSettings::Tangent::FiniteDifference:
      return "finite_difference";
    case DemRveSettings::Tangent::Affine:
      return "affine";
  }
  return "?";
}

DemRve::DemRve(System prepared, std::shared_ptr<const DemRveSettings> settings)
    : settings_(std::move(settings)), committed_(std::move(prepared)) {
  FE2DEM_CHECK(committed_.cell && !committed_.walls,
               "a DEM RVE needs a periodic sample (a cell, no walls)");
  H0_ = committed_.cell->H();
  V0_ = committed_.volume();
  double sum = 0;
  for (double a : committed_.particles.radius) sum += 2 * a;
  d_mean_ = sum / double(committed_.particles.size());
  // No growth, no cell motion until a trial prescribes one.
  committed_.begin_stage(Growth{}, nullptr, nullptr);
  trial_ = committed_;
}

std::int64_t DemRve::substeps_for(const Mat3& F_new) const {
  const DemRveSettings& st = *settings_;
  const double strain = (F_new * F_n_.inverse() - Mat3::Identity()).norm();
  const double p = std::max(-committed_.stress().trace() / 3.0, st.pressure_floor);
  // I = eps_dot d sqrt(rho / p)  ->  eps_dot, then the duration of the increment.
  const double rate = st.inertial_number / (d_mean_ * std::sqrt(committed_.density / p));
  const double steps = strain / rate / committed_.dt;
  return std::max<std::int64_t>(st.min_substeps, static_cast<std::int64_t>(std::ceil(steps)));
}

System DemRve::relax(const Mat3& F_new, std::int64_t n_sub, RveTrialRecord& rec) const {
  const DemRveSettings& st = *settings_;
  System s = committed_;
  rec = RveTrialRecord{};
  rec.substeps = n_sub > 0 ? n_sub : substeps_for(F_new);
  double power = st.track_work ? s.contact_power() : 0.0;
  const auto step = [&] {
    s.advance();
    if (!st.track_work) return;
    const double p1 = s.contact_power();
    rec.internal_work += 0.5 * (power + p1) * s.dt;
    power = p1;
  };
  CellControl deform;
  deform.target_F = F_new * F_n_.inverse();
  deform.duration = double(rec.substeps) * s.dt;
  s.begin_stage(Growth{}, nullptr, &deform);
  for (std::int64_t k = 0; k < rec.substeps; ++k) step();
  // The cell sits at F_new H0 up to round-off; hold it there.
  s.cell->set_H(F_new * H0_);
  s.begin_stage(Growth{}, nullptr, nullptr);
  const auto norm_of = [&](const Mat3& m) { return std::max(m.norm(), st.pressure_floor); };
  Mat3 before = s.stress();
  while (true) {
    for (int k = 0; k < st.hold_window; ++k) step();
    rec.hold_steps += st.hold_window;
    const Mat3 after = s.stress();
    rec.hold_change = (after - before).norm() / norm_of(after);
    if (rec.hold_change <= st.hold_tolerance) break;
    if (rec.hold_steps >= st.max_hold_steps) {
      rec.hold_converged = false;
      break;
    }
    before = after;
  }
  return s;
}

Mat3 DemRve::first_piola(const System& s, const Mat3& F) const {
  return F.determinant() * s.stress() * F.inverse().transpose();
}

MaterialResponse DemRve::trial(const Mat3& F_new, double) {
  FE2DEM_CHECK(F_new.determinant() > 0, "DEM RVE: deformation gradient with det F = "
                                            << F_new.determinant() << " (expected > 0)");
  trial_ = relax(F_new, 0, record_);
  F_trial_ = F_new;
  has_trial_ = true;
  if (!record_.hold_converged && unsettled_trials_++ == 0) {
    std::cerr << "warning: DEM RVE did not settle within max_hold_steps = "
              << settings_->max_hold_steps << " (relative stress change " << record_.hold_change
              << " > hold tolerance " << settings_->hold_tolerance
              << "); raise max_hold_steps or lower the inertial number (reported once; the "
                 "summary counts them)\n";
  }
  MaterialResponse r;
  r.P = first_piola(trial_, F_new);
  r.dPdF = tangent(settings_->tangent);
  r.plastic_volumetric_strain = std::numeric_limits<double>::quiet_NaN();
  r.yield_size = std::numeric_limits<double>::quiet_NaN();
  return r;
}

std::vector<char> DemRve::loaded_in_trial() const {
  // Contacts are matched by (i, j, K): K = shift + image_i - image_j survives wrapping.
  const auto key = [](const System& s, const ParticlePair& p) {
    return ContactKey::of(p.i, p.j, p.shift, s.particles.image);
  };
  std::map<ContactKey, double> before;
  for (const ParticlePair& p : committed_.pairs())
    if (p.touching) before.emplace(key(committed_, p), p.history.normal.delta_max);
  std::vector<char> loading(trial_.pairs().size(), 0);
  for (std::size_t c = 0; c < loading.size(); ++c) {
    const ParticlePair& p = trial_.pairs()[c];
    if (!p.touching) continue;
    const auto it = before.find(key(trial_, p));
    loading[c] = it == before.end() || p.history.normal.delta_max > it->second;
  }
  return loading;
}

NetworkTangent DemRve::network(bool affine) const {
  const std::vector<char> loading = loaded_in_trial();
  return network_tangent(trial_, affine, settings_->regularisation, &loading);
}

Mat9 DemRve::tangent(DemRveSettings::Tangent method) {
  if (method == DemRveSettings::Tangent::FiniteDifference) {
    // Central differences of the trial map, each perturbed trial with the sub-step count
    // of the unperturbed one and held by the same rule (a hold of fixed length leaves
    // the slow modes of the perturbation unrelaxed and biases the differences).
    const double h = settings_->fd_step;
    Mat9 D;
    RveTrialRecord rec;
    for (int k = 0; k < 3; ++k)
      for (int L = 0; L < 3; ++L) {
        Mat3 dF = Mat3::Zero();
        dF(k, L) = h;
        const Mat3 Pp = first_piola(relax(F_trial_ + dF, record_.substeps, rec), F_trial_ + dF);
        const Mat3 Pm = first_piola(relax(F_trial_ - dF, record_.substeps, rec), F_trial_ - dF);
        for (int i = 0; i < 3; ++i)
          for (int J = 0; J < 3; ++J) D(voigt9(i, J), voigt9(k, L)) = (Pp(i, J) - Pm(i, J)) / (2 * h);
      }
    return D;
  }
  const NetworkTangent net = network(method == DemRveSettings::Tangent::Affine);
  return first_piola_tangent(net.dsigmaV_dG, trial_.stress(), F_trial_, trial_.volume(), V0_);
}

void DemRve::commit() {
  FE2DEM_CHECK(has_trial_, "DEM RVE: commit() without a trial");
  std::swap(committed_, trial_);
  F_n_ = F_trial_;
  work_n_ += record_.internal_work;
  has_trial_ = false;
}

double DemRve::stiffness_scale() const {
  const NetworkTangent net = network_tangent(committed_, true);
  const Mat9 D = first_piola_tangent(net.dsigmaV_dG, committed_.stress(), F_n_,
                                     committed_.volume(), V0_);
  double scale = 0;
  for (int i = 0; i < 9; ++i) scale = std::max(scale, D(i, i));
  // A packing without contacts: one contact's stiffness over a particle diameter.
  return scale > 0 ? scale : committed_.particle_law.normal.k1 / d_mean_;
}

void DemRve::pack(std::vector<double>& out) const {
  out.insert(out.end(), F_n_.data(), F_n_.data() + 9);
  out.push_back(work_n_);
  pack_system(committed_, out);
}

const double* DemRve::unpack(const double* in, const double* end) {
  FE2DEM_CHECK(end - in >= 10, "packed DEM RVE state is truncated");
  F_n_ = Eigen::Map<const Mat3>(in);
  work_n_ = in[9];
  const double* next = unpack_system(in + 10, end, committed_);
  committed_.begin_stage(Growth{}, nullptr, nullptr);
  has_trial_ = false;
  return next;
}

}  // namespace fe2dem
