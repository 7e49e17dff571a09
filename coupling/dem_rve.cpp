// SPDX-License-Identifier: MIT
#include "coupling/dem_rve.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <array>
#include <atomic>
#include <functional>
#include <map>

#include "base/error.h"
#include "micro/contact_key.h"
#include "micro/io/checkpoint.h"

namespace fe2dem {

std::atomic<long> DemRve::unsettled_trials_{0}, DemRve::dem_trials_{0}, DemRve::linearised_trials_{0};
std::atomic<long long> DemRve::dem_steps_{0};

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

double default_stress_resolution(const QuasiStaticRule& rule) {
  if (rule.criterion == QuasiStaticRule::Criterion::StressWindow) return rule.tolerance;
  return 1e-3;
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
  const double strain = (F_new * F_dem_.inverse() - Mat3::Identity()).norm();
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
  const auto step_work = [&] {
    const double p1 = s.contact_power();
    rec.internal_work += 0.5 * (power + p1) * s.dt;
    power = p1;
  };
  CellControl deform;
  deform.target_F = F_new * F_dem_.inverse();
  deform.duration = double(rec.substeps) * s.dt;
  s.begin_stage(Growth{}, nullptr, &deform);
  for (std::int64_t k = 0; k < rec.substeps; ++k) {
    s.advance();
    if (st.track_work) step_work();
  }
  // The cell sits at F_new H0 up to round-off; hold it there.
  s.cell->set_H(F_new * H0_);
  s.begin_stage(Growth{}, nullptr, nullptr);
  const HoldRecord hold = hold_until_static(s, st.hold, st.track_work ? std::function<void()>(step_work) : nullptr);
  rec.hold_steps = hold.steps;
  rec.hold_change = hold.measure;
  rec.hold_converged = hold.converged;
  return s;
}

Mat3 DemRve::first_piola(const System& s, const Mat3& F) const {
  return F.determinant() * s.stress() * F.inverse().transpose();
}

bool DemRve::may_linearise(const Mat3& F_new, double factor) const {
  const DemRveSettings& st = *settings_;
  if (st.adaptive_strain <= 0 || skips_ < 0 || skips_ >= st.adaptive_max_skips) return false;
  const Mat3 dF = F_new - F_dem_;
  if (!(dF.norm() < factor * st.adaptive_strain)) return false;
  // A reversal of the loading direction changes the contacts' branches (k1 -> k2):
  // increments of a tenth of the threshold or more against the last one run the DEM.
  const Mat3 d = F_new - F_n_;
  return !(d.norm() >= 0.1 * st.adaptive_strain && (d.array() * dF_dem_.array()).sum() < 0);
}

MaterialResponse DemRve::trial(const Mat3& F_new, double) {
  FE2DEM_CHECK(F_new.determinant() > 0, "DEM RVE: deformation gradient with det F = "
                                            << F_new.determinant() << " (expected > 0)");
  F_trial_ = F_new;
  has_trial_ = true;
  MaterialResponse& r = response_;
  r = MaterialResponse{};  // its diagnostics default to NaN: an RVE has none of them
  if (step_mode_ != StepMode::Dem && may_linearise(F_new, step_mode_ == StepMode::Linearise ? 2.0 : 1.0)) {
    step_mode_ = StepMode::Linearise;
    record_ = RveTrialRecord{};
    record_.linearised = true;
    r.linearised = true;
    ++linearised_trials_;
    const Mat3 dF = F_new - F_dem_;
    r.P = P_dem_;
    for (int i = 0; i < 3; ++i)
      for (int J = 0; J < 3; ++J)
        for (int k = 0; k < 3; ++k)
          for (int L = 0; L < 3; ++L) r.P(i, J) += A_dem_(voigt9(i, J), voigt9(k, L)) * dF(k, L);
    r.dPdF = A_dem_;
    tangent_ready_ = true;
    return r;
  }
  step_mode_ = StepMode::Dem;
  trial_ = relax(F_new, 0, record_);
  ++dem_trials_;
  dem_steps_ += record_.substeps + record_.hold_steps;
  if (!record_.hold_converged && unsettled_trials_++ == 0) {
    const QuasiStaticRule& h = settings_->hold;
    std::cerr << "warning: DEM RVE did not settle within hold.max_steps = " << h.max_steps << " ("
              << criterion_name(h.criterion) << " " << record_.hold_change << " > hold tolerance "
              << h.tolerance << "); raise max_steps or lower the inertial number (reported once; the "
                 "summary counts them)\n";
  }
  r.P = first_piola(trial_, F_new);
  r.tangent_deferred = true;
  tangent_ready_ = false;
  return r;
}

Mat9 DemRve::deferred_tangent() {
  FE2DEM_CHECK(has_trial_, "DEM RVE: a tangent without a trial");
  if (!tangent_ready_) {
    response_.dPdF = tangent(settings_->tangent);
    tangent_ready_ = true;
  }
  return response_.dPdF;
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
  if (record_.linearised) return A_dem_;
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
  if (record_.linearised) {
    ++skips_;
  } else {
    // The linearisation needs the tangent of the state it starts from.
    if (settings_->adaptive_strain > 0) deferred_tangent();
    std::swap(committed_, trial_);
    dF_dem_ = F_trial_ - F_dem_;
    F_dem_ = F_trial_;
    P_dem_ = response_.P;
    A_dem_ = tangent_ready_ ? response_.dPdF : Mat9::Zero();
    skips_ = 0;
    work_n_ += record_.internal_work;
  }
  F_n_ = F_trial_;
  has_trial_ = false;
  step_mode_ = StepMode::Undecided;
}

double DemRve::stress_resolution() const {
  const double r = settings_->stress_resolution;
  return r > 0 ? r : default_stress_resolution(settings_->hold);
}

double DemRve::stiffness_scale() const {
  const NetworkTangent net = network_tangent(committed_, true);
  const Mat9 D = first_piola_tangent(net.dsigmaV_dG, committed_.stress(), F_dem_,
                                     committed_.volume(), V0_);
  double scale = 0;
  for (int i = 0; i < 9; ++i) scale = std::max(scale, D(i, i));
  // A packing without contacts: one contact's stiffness over a particle diameter.
  return scale > 0 ? scale : committed_.particle_law.normal.k1 / d_mean_;
}

void DemRve::pack(std::vector<double>& out) const {
  const auto put = [&](const auto& m) { out.insert(out.end(), m.data(), m.data() + m.size()); };
  put(F_n_);
  out.push_back(work_n_);
  put(F_dem_);
  put(P_dem_);
  put(dF_dem_);
  put(A_dem_);
  out.push_back(double(skips_));
  pack_system(committed_, out);
}

const double* DemRve::unpack(const double* in, const double* end) {
  constexpr std::ptrdiff_t head = 9 + 1 + 3 * 9 + 81 + 1;
  FE2DEM_CHECK(end - in >= head, "packed DEM RVE state is truncated");
  const auto get = [&](auto& m) {
    std::copy(in, in + m.size(), m.data());
    in += m.size();
  };
  get(F_n_);
  work_n_ = *in++;
  get(F_dem_);
  get(P_dem_);
  get(dF_dem_);
  get(A_dem_);
  skips_ = int(*in++);
  const double* next = unpack_system(in, end, committed_);
  committed_.begin_stage(Growth{}, nullptr, nullptr);
  has_trial_ = false;
  step_mode_ = StepMode::Undecided;
  return next;
}

}  // namespace fe2dem
