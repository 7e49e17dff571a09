// SPDX-License-Identifier: MIT
#include "diagnose/diagnose.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <sstream>

#include "diagnose/dataset.h"
#include "diagnose/fit.h"
#include "diagnose/forward_model.h"
#include "diagnose/mechanisms.h"
#include "diagnose/model_noise.h"
#include "diagnose/outputs.h"
#include "diagnose/structure.h"
#include "base/clock.h"
#include "base/error.h"
#include "base/format.h"
#include "base/output.h"

namespace fe2dem {

namespace fs = std::filesystem;

namespace {

using namespace report;


// A complete start (baseline values, then the mechanism's) for `m` from another fit of a
// mechanism it contains or is contained in (Mechanism::start_from); empty when unrelated.
std::vector<double> nested_start(const Mechanism& m, const Fit& f, std::size_t n_baseline) {
  const std::vector<double> own(f.best.values.begin() + n_baseline, f.best.values.end());
  const std::vector<double> v = m.start_from(*f.candidate.mechanism, own);
  if (v.empty()) return {};
  std::vector<double> full(f.best.values.begin(), f.best.values.begin() + n_baseline);
  full.insert(full.end(), v.begin(), v.end());
  return full;
}

// The selection among the fitted candidates.
struct Selection {
  std::vector<std::size_t> order;  ///< candidates by BIC
  const Fit* winner = nullptr;     ///< the significant candidate of lowest BIC
  const Fit* runner = nullptr;     ///< the best other one
  bool separable = true;
  std::string separating;          ///< the test that would separate them
};

// One `fe2dem diagnose` run: the dataset, the fits, the selection and the outputs.
class DiagnosisJob {
 public:
  DiagnosisJob(const std::string& dataset_file, const DiagnoseOptions& opt);
  nlohmann::json run();

 private:
  void report_dataset();
  nlohmann::json finish_without_curves();
  void fit_candidates();
  void continue_nested_fits();
  void refit_baseline();
  void restart_from_final_baseline();
  void estimate_noise();
  void select();
  double gain(const Fit& f) const { return 1.0 - f.best.heldout_rmse_rel / base_.best.heldout_rmse_rel; }
  // Beats the baseline on the diagnosis's own packing (BIC and held-out gain) ...
  bool screened(const Fit& f) const { return base_.bic - f.bic >= kSignificantBic && gain(f) >= kSignificantGain; }
  // ... and, where the model's noise was estimated, on the further packings too.
  bool significant(const Fit& f) const {
    if (!screened(f) || f.mechanism_off(base_c_.params.size())) return false;
    const auto it = replicated_.find(&f);
    return it == replicated_.end() ||
           (it->second.mean >= kSignificantGain && it->second.mean - 2 * it->second.std_error > 0);
  }
  void replicate_candidates();
  void refit_winner_on_packings();
  nlohmann::json replicated_json(const Fit& f) const;
  // The size rule: particles per box that would bring the packing scatter to kSizeScatter
  // if it fell as 1/sqrt(N) - a lower bound, as it falls more slowly on the model deck
  // (bench/diagnose/noise_size); the current count when it is there already.
  int recommended_particles_per_box() const {
    const int now = d_.settings.particles_per_box;
    return noise_.scatter_rms <= kSizeScatter
               ? now
               : static_cast<int>(std::ceil(now * std::pow(noise_.scatter_rms / kSizeScatter, 2)));
  }
  void write_candidates_csv() const;
  void summarize_fits();
  void summarize_model();
  void report_model();
  void report_candidates();
  void report_selection();
  void draw_figures();
  nlohmann::json finish();

  const std::string file_;
  const DiagnoseOptions& opt_;
  const std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  std::ostream* log_;
  Dataset d_;
  OutputDir out_;
  nlohmann::json summary_;
  std::ostringstream rep_;
  std::unique_ptr<ForwardModel> fm_;
  std::unique_ptr<Evaluator> ev_;
  Candidate base_c_;
  Fit base_;
  std::vector<const Mechanism*> mechs_;
  std::vector<Fit> fits_;
  nlohmann::json skipped_ = nlohmann::json::object();
  ResidualStructure structure_;
  Selection sel_;
  ModelNoise noise_;
  double sigma_e_ = NAN;                   ///< the measurement's scatter the baseline's likelihood fits
  std::map<const Fit*, ReplicatedGain> replicated_;  ///< screened candidates on the further packings
  nlohmann::json particles_ = nlohmann::json::object();  ///< per test with a curve
};

DiagnosisJob::DiagnosisJob(const std::string& dataset_file, const DiagnoseOptions& opt)
    : file_(dataset_file), opt_(opt), log_(opt.log), d_(read_dataset(dataset_file, opt.overrides)), out_(opt.out) {}

void DiagnosisJob::report_dataset() {
  summary_["fe2dem_version"] = FE2DEM_VERSION;
  summary_["input_file"] = file_;
  summary_["dataset"] = d_.name;
  nlohmann::json findings = nlohmann::json::array();
  int n_warn = 0;
  for (const Finding& f : d_.findings) {
    findings.push_back(finding_json(f));
    if (f.severity != "ok") ++n_warn;
  }
  summary_["findings"] = findings;
  summary_["n_inconsistent"] = n_warn;
  if (log_) {
    *log_ << "[diagnose] " << file_ << ": " << d_.tests.size() << " test(s), " << n_warn
          << " consistency finding(s)" << std::endl;
    for (const Finding& f : d_.findings)
      if (f.severity != "ok") *log_ << "[diagnose]   " << f.test << " / " << f.check << ": " << f.message << std::endl;
  }
  rep_ << "# Diagnosis: " << d_.name << "\n\n";
  if (!d_.source.empty()) rep_ << "Source: " << d_.source << "\n\n";
  rep_ << "Dataset `" << file_ << "`, " << d_.tests.size() << " test(s).\n\n";
  rep_ << "| test | l0 (mm) | D (mm) | l0/D | strain rate (1/s) | T (C) | points | unloading | platen |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const MeasuredTest& t : d_.tests)
    rep_ << "| " << t.name << " | " << num(t.l0 * 1e3) << " | " << num(t.mold_diameter * 1e3) << " | " << num(t.slenderness(), 3)
         << " | " << num(t.strain_rate, 3) << " | " << num(t.temperature - 273.15, 3) << " | " << t.points.size() << " | "
         << (t.has_unloading ? "yes" : "no") << " | " << (t.measured_at == Platen::Top ? "top" : "bottom")
         << (t.has_other_platen ? " + other" : "") << " |\n";
  rep_ << "\n## Consistency of the data\n\n";
  if (d_.findings.empty()) rep_ << "Nothing in the data is stated twice; no consistency check applies.\n";
  for (const Finding& f : d_.findings)
    rep_ << "- **" << (f.severity == "ok" ? "ok" : "INCONSISTENT") << "** " << f.test << ", " << f.check << ": " << f.message << "\n";
}

nlohmann::json DiagnosisJob::finish_without_curves() {
  rep_ << "\n## Model comparison\n\nNo test has a measured curve (only final states), so no model is fitted: "
          "the diagnosis needs stress-strain curves.\n";
  summary_["cause"] = nullptr;
  summary_["note"] = "no measured curves: consistency checks only";
  summary_["elapsed_s"] = seconds_since(t0_);
  write_text_atomically(out_.path("report.md"), rep_.str());
  write_json(out_.path("summary.json"), summary_);
  out_.commit();
  return summary_;
}

// The baseline, then every applicable mechanism, each started also from the fits of the
// mechanisms it contains.
void DiagnosisJob::fit_candidates() {
  const DiagnosisSettings& st = d_.settings;
  if (log_) *log_ << "[diagnose] candidate 1: baseline (k1, mu, stress scale)" << std::endl;
  base_ = fit_candidate(*ev_, base_c_, {}, st.max_evaluations, log_);
  for (const auto& m : mechanism_registry()) {
    if (!st.candidates.empty() && std::find(st.candidates.begin(), st.candidates.end(), m->name()) == st.candidates.end())
      continue;
    const std::string why = m->not_applicable(d_);
    if (!why.empty()) {
      skipped_[m->name()] = why;
      if (log_) *log_ << "[diagnose] " << m->name() << " not tried: " << why << std::endl;
      continue;
    }
    mechs_.push_back(m.get());
  }
  for (const std::string& name : st.candidates) find_mechanism(name);  // unknown names fail
  for (std::size_t k = 0; k < mechs_.size(); ++k) {
    if (log_) *log_ << "[diagnose] candidate " << k + 2 << "/" << mechs_.size() + 1 << ": " << mechs_[k]->name() << std::endl;
    std::vector<std::vector<double>> starts;
    for (const Fit& f : fits_)
      if (std::vector<double> full = nested_start(*mechs_[k], f, base_c_.params.size()); !full.empty())
        starts.push_back(std::move(full));
    fits_.push_back(fit_candidate(*ev_, make_candidate(mechs_[k], d_, *fm_), base_.best.values, st.max_evaluations, log_, starts));
  }
}

// Nested mechanisms: each fit continued from the other's optimum, both ways, twice (each
// may improve on the other's continuation), keeping whatever is better.
void DiagnosisJob::continue_nested_fits() {
  const int budget = std::max(8, d_.settings.max_evaluations / 2);
  for (int round = 0; round < 2; ++round)
    for (std::size_t k = 0; k < fits_.size(); ++k)
      for (std::size_t o = 0; o < fits_.size(); ++o) {
        if (o == k) continue;
        const Fit& f = fits_[o];
        const std::vector<double> full = nested_start(*mechs_[k], f, base_c_.params.size());
        if (full.empty()) continue;
        if (log_) *log_ << "[diagnose] " << mechs_[k]->name() << " continued from " << f.candidate.name << "'s optimum" << std::endl;
        Fit again = fit_candidate(*ev_, fits_[k].candidate, full, budget, log_, {full});
        if (again.best.sse < fits_[k].best.sse) {
          again.evaluations += fits_[k].evaluations;
          fits_[k] = std::move(again);
        } else {
          fits_[k].evaluations += again.evaluations;
        }
      }
}

// The baseline searched again from the best candidate's baseline parameters, so that a
// candidate's gain is not the baseline search stopping early.
void DiagnosisJob::refit_baseline() {
  if (fits_.empty()) return;
  const auto best = std::min_element(fits_.begin(), fits_.end(), [](const Fit& a, const Fit& b) { return a.best.sse < b.best.sse; });
  const std::vector<double> startv(best->best.values.begin(), best->best.values.begin() + base_c_.params.size());
  if (log_) *log_ << "[diagnose] baseline again from " << best->candidate.name << "'s k1 and mu" << std::endl;
  Fit again = fit_candidate(*ev_, base_c_, startv, std::max(8, d_.settings.max_evaluations / 2), log_);
  if (again.best.sse < base_.best.sse) {
    again.evaluations += base_.evaluations;
    base_ = std::move(again);
  } else {
    base_.evaluations += again.evaluations;
  }
}

// A candidate contains the baseline (its mechanism at its neutral values), so it can do no
// worse than the final baseline: one that ends worse started from an earlier baseline
// optimum and is searched again from the final one.
void DiagnosisJob::restart_from_final_baseline() {
  const std::size_t nb = base_c_.params.size();
  for (Fit& f : fits_) {
    if (f.best.sse <= base_.best.sse) continue;
    std::vector<double> full(base_.best.values.begin(), base_.best.values.end());
    bool neutral = true;
    for (std::size_t i = nb; i < f.candidate.params.size(); ++i) {
      neutral = neutral && std::isfinite(f.candidate.params[i].neutral);
      full.push_back(f.candidate.params[i].neutral);
    }
    if (!neutral) continue;
    if (log_) *log_ << "[diagnose] " << f.candidate.name << " again from the final baseline" << std::endl;
    Fit again = fit_candidate(*ev_, f.candidate, base_.best.values, std::max(8, d_.settings.max_evaluations / 2), log_,
                              {full}, false);
    again.evaluations += f.evaluations;
    if (again.best.sse < f.best.sse) f = std::move(again);
    else f.evaluations = again.evaluations;
  }
}

// The model's own scatter at the fitted baseline (other packings), then every fit's BIC
// with the model's variance added to the measurement's.
void DiagnosisJob::estimate_noise() {
  const int k = d_.settings.noise_replicates;
  if (k == 0) return;
  noise_ = estimate_model_noise(*fm_, base_c_, base_.best, k, log_);
  base_.bic = noisy_bic(base_.best, noise_.variance, base_.n_params, &sigma_e_);
  for (Fit& f : fits_) f.bic = noisy_bic(f.best, noise_.variance, f.n_params);
  const auto n = static_cast<double>(base_.best.n_fit);
  base_.aic = base_.bic + base_.n_params * (2 - std::log(n));
  for (Fit& f : fits_) f.aic = f.bic + f.n_params * (2 - std::log(n));
  if (log_)
    *log_ << "[diagnose] model noise over " << noise_.seeds.size() << " packings: residual scatter "
          << pct(noise_.scatter_rms) << " RMS, held-out error scatter " << pct(noise_.heldout_scatter) << std::endl;
}

// Every candidate that beats the baseline on the diagnosis's own packing is run at its
// optimum on the further packings: its gain must replicate there.
void DiagnosisJob::replicate_candidates() {
  if (!noise_.estimated()) return;
  for (const Fit& f : fits_) {
    if (!screened(f)) continue;
    if (log_) *log_ << "[diagnose] " << f.candidate.name << " on the further packings" << std::endl;
    replicated_[&f] = replicate_gain(noise_, f.candidate, f.best, gain(f));
  }
}

nlohmann::json DiagnosisJob::replicated_json(const Fit& f) const {
  const auto it = replicated_.find(&f);
  if (it == replicated_.end()) return nullptr;
  return {{"per_packing", it->second.per_packing}, {"mean", it->second.mean}, {"std_error", it->second.std_error}};
}

void DiagnosisJob::select() {
  sel_.order.resize(fits_.size());
  for (std::size_t k = 0; k < sel_.order.size(); ++k) sel_.order[k] = k;
  std::sort(sel_.order.begin(), sel_.order.end(), [&](std::size_t a, std::size_t b) { return fits_[a].bic < fits_[b].bic; });
  for (std::size_t k : sel_.order)
    if (significant(fits_[k])) {
      sel_.winner = &fits_[k];
      break;
    }
  for (std::size_t k : sel_.order)
    if (&fits_[k] != sel_.winner) {
      sel_.runner = &fits_[k];
      break;
    }
  if (sel_.winner && sel_.runner && sel_.runner->bic < base_.bic && sel_.runner->bic - sel_.winner->bic < kSeparableBic) {
    sel_.separable = false;
    sel_.separating = separating_test(*sel_.winner->candidate.mechanism, *sel_.runner->candidate.mechanism, d_);
  }
}

// The winner fitted again with each further packing as the model: the spread of its values
// over the packings is what the model's own packing does to the estimate, which the
// Gauss-Newton error (one packing, independent residuals) does not know. The standard
// error reported combines both.
void DiagnosisJob::refit_winner_on_packings() {
  if (!sel_.winner || !noise_.estimated()) return;
  Fit& w = fits_[static_cast<std::size_t>(sel_.winner - fits_.data())];
  w.packing_values = {w.best.values};
  const int budget = std::max(12, d_.settings.max_evaluations / 2);
  for (std::size_t k = 0; k < noise_.models.size(); ++k) {
    if (log_) *log_ << "[diagnose] " << w.candidate.name << " fitted on packing " << noise_.seeds[k + 1] << std::endl;
    Evaluator ek(*noise_.models[k]);
    const Fit fk = fit_candidate(ek, w.candidate, w.best.values, budget, nullptr, {w.best.values}, false);
    w.packing_values.push_back(fk.best.values);
  }
  w.gauss_newton_error = w.std_error;
  const double m = w.packing_values.size();
  for (std::size_t i = 0; i < w.std_error.size(); ++i) {
    double mean = 0, var = 0;
    for (const auto& v : w.packing_values) mean += v[i] / m;
    for (const auto& v : w.packing_values) var += (v[i] - mean) * (v[i] - mean) / (m - 1);
    const double gn = std::isfinite(w.std_error[i]) ? w.std_error[i] : 0.0;
    w.std_error[i] = std::sqrt(gn * gn + var);
  }
}

void DiagnosisJob::write_candidates_csv() const {
  std::ofstream f(out_.path("candidates.csv"));
  f << "candidate,parameters,sse,n_fit,bic,delta_bic,aic,heldout_rmse_rel,heldout_rmse_Pa,heldout_max_Pa,heldout_gain,evaluations,values\n";
  const auto row = [&](const Fit& x) {
    f << x.candidate.name << "," << x.n_params << "," << x.best.sse << "," << x.best.n_fit << "," << x.bic << ","
      << base_.bic - x.bic << "," << x.aic << "," << x.best.heldout_rmse_rel << "," << x.best.heldout_rmse_pa << ","
      << x.best.heldout_max_pa << "," << gain(x) << "," << x.evaluations << ",";
    for (std::size_t i = 0; i < x.candidate.params.size(); ++i)
      f << (i ? " " : "") << x.candidate.params[i].name << "=" << x.best.values[i];
    f << " scale=" << x.best.scale << "\n";
  };
  row(base_);
  for (const Fit& x : fits_) row(x);
}

void DiagnosisJob::summarize_fits() {
  const Fit* winner = sel_.winner;
  const Fit* runner = sel_.runner;
  const Fit& ext = winner ? *winner : base_;
  nlohmann::json cands = nlohmann::json::array();
  for (const Fit& x : fits_)
    cands.push_back({{"name", x.candidate.name}, {"bic", x.bic}, {"delta_bic", base_.bic - x.bic}, {"aic", x.aic},
                     {"heldout_rmse_relative", x.best.heldout_rmse_rel}, {"heldout_rmse_Pa", x.best.heldout_rmse_pa},
                     {"heldout_gain", gain(x)}, {"replicated_gain", replicated_json(x)},
                     {"significant", significant(x)}, {"mechanism_off", x.mechanism_off(base_c_.params.size())}, {"parameters", params_json(x)},
                     {"scale", x.best.scale}, {"evaluations", x.evaluations}});
  summary_["baseline"] = {{"parameters", params_json(base_)}, {"scale", base_.best.scale}, {"bic", base_.bic},
                          {"rms_relative_fit", std::sqrt(base_.best.sse / base_.best.n_fit)}, {"evaluations", base_.evaluations}};
  summary_["baseline_rmse"] = base_.best.heldout_rmse_pa;
  summary_["baseline_rmse_relative"] = base_.best.heldout_rmse_rel;
  summary_["baseline_max_error_Pa"] = base_.best.heldout_max_pa;
  summary_["cause"] = winner ? winner->candidate.name : "no significant discrepancy";
  summary_["cause_description"] = winner ? winner->candidate.mechanism->cause() : "no candidate mechanism beats the baseline significantly";
  nlohmann::json cp = nlohmann::json::object();
  if (winner) {
    const nlohmann::json all = params_json(*winner);
    for (std::size_t i = base_c_.params.size(); i < winner->candidate.params.size(); ++i)
      cp[winner->candidate.params[i].name] = all[winner->candidate.params[i].name];
  }
  summary_["cause_parameters"] = cp;
  summary_["extended_rmse"] = ext.best.heldout_rmse_pa;
  summary_["extended_rmse_relative"] = ext.best.heldout_rmse_rel;
  summary_["extended_max_error_Pa"] = ext.best.heldout_max_pa;
  summary_["heldout_gain"] = winner ? gain(*winner) : 0.0;
  summary_["heldout_gain_Pa"] = winner ? 1.0 - winner->best.heldout_rmse_pa / base_.best.heldout_rmse_pa : 0.0;
  summary_["runner_up"] = runner ? nlohmann::json{{"name", runner->candidate.name},
                                                  {"delta_bic_vs_baseline", base_.bic - runner->bic},
                                                  {"bic_margin", winner ? runner->bic - winner->bic : NAN},
                                                  {"heldout_gain", gain(*runner)},
                                                  {"significant", significant(*runner)}}
                                 : nlohmann::json();
  summary_["separable"] = sel_.separable;
  summary_["separating_test"] = sel_.separating;
  summary_["candidates"] = cands;
  summary_["not_tried"] = skipped_;
}

void DiagnosisJob::summarize_model() {
  const DiagnosisSettings& st = d_.settings;
  summary_["residual_structure"] = {{"statement", structure_.statement}, {"runs_z_worst", structure_.runs_z_worst},
                                    {"collinear", structure_.collinear}};
  summary_["thresholds"] = {{"significant_delta_bic", kSignificantBic}, {"significant_heldout_gain", kSignificantGain},
                            {"separable_bic_margin", kSeparableBic}, {"size_residual_scatter", kSizeScatter}};
  if (noise_.estimated()) {
    summary_["model_noise"] = {{"packing_seeds", noise_.seeds},
                               {"heldout_rmse_relative", noise_.heldout_rmse_rel},
                               {"heldout_scatter_relative", noise_.heldout_scatter},
                               {"residual_scatter_rms", noise_.scatter_rms},
                               {"measurement_sigma", sigma_e_},
                               {"size_ok", noise_.scatter_rms <= kSizeScatter},
                               {"recommended_particles_per_box", recommended_particles_per_box()}};
  } else {
    summary_["model_noise"] = nullptr;
  }
  summary_["model"] = {{"deck", st.model}, {"box_m", st.box}, {"particles_per_box", st.particles_per_box},
                       {"loading_time", st.loading_time}};
  for (std::size_t i = 0; i < d_.tests.size(); ++i)
    if (!d_.tests[i].points.empty()) particles_[d_.tests[i].name] = fm_->particles(static_cast<int>(i));
  summary_["model"]["particles"] = particles_;
  summary_["model"]["initial_state_setting"] = st.initial_state;
  nlohmann::json init = nlohmann::json::object();
  for (std::size_t i = 0; i < d_.tests.size(); ++i) {
    if (d_.tests[i].points.empty()) continue;
    const InitialState& in = fm_->initial_state(static_cast<int>(i));
    init[d_.tests[i].name] = {{"method", in.method}, {"stated_volume_fraction", in.stated},
                              {"volume_fraction", in.fraction}, {"pressure_Pa", in.pressure},
                              {"press", d_.tests[i].has_time ? "time column" : "constant speed"},
                              {"physical_loading_time_s", fm_->physical_loading_time(static_cast<int>(i))}};
  }
  summary_["model"]["initial_state"] = init;
  nlohmann::json f = nlohmann::json::array();
  for (const Finding& x : fm_->initial_state_findings()) f.push_back(finding_json(x));
  summary_["model"]["initial_state_findings"] = f;
  summary_["evaluations"] = ev_->count();
  summary_["model_runs"] = ev_->runs();
}

void DiagnosisJob::report_model() {
  const DiagnosisSettings& st = d_.settings;
  rep_ << "\n## Model\n\nDEM uniaxial compaction (deck `" << st.model << "`), reduced to a box of " << num(st.box)
       << " m side at the mold's cross-section area and each test's l0/D; particles per test:";
  for (auto it = particles_.begin(); it != particles_.end(); ++it) rep_ << " " << it.key() << " " << it.value();
  rep_ << ".\n\n| test | stated nu0 | model nu0 | model p0 (Pa) | initial state | press history | loading time (s) |\n"
          "|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < d_.tests.size(); ++i) {
    if (d_.tests[i].points.empty()) continue;
    const InitialState& in = fm_->initial_state(static_cast<int>(i));
    rep_ << "| " << d_.tests[i].name << " | " << num(in.stated, 3) << " | " << num(in.fraction, 3) << " | "
         << num(in.pressure, 3) << " | " << (in.method == "volume_fraction" ? "swelled to nu0" : "stamp pressure") << " | "
         << (d_.tests[i].has_time ? "time column" : "constant speed") << " | "
         << num(fm_->physical_loading_time(static_cast<int>(i)), 3) << " |\n";
  }
  rep_ << "\n";
  for (const Finding& x : fm_->initial_state_findings())
    if (x.severity != "ok") rep_ << "- **Initial state not matched** " << x.test << ": " << x.message << ".\n";
  rep_ << "\nLoading over " << num(st.loading_time) << " model time units. Residuals r = ln((model + c)/(measured + c)), c = "
       << pct(st.stress_floor) << " of each test's peak (relative errors above c); " << pct(st.heldout_fraction)
       << " of each curve (whole blocks of consecutive points) held out of every fit.\n";
  if (noise_.estimated()) {
    rep_ << "\n**Model noise.** The fitted baseline run on " << noise_.seeds.size() - 1
         << " further packings of the same samples (seeds";
    for (std::size_t k = 1; k < noise_.seeds.size(); ++k) rep_ << " " << noise_.seeds[k];
    rep_ << "): held-out error";
    for (double h : noise_.heldout_rmse_rel) rep_ << " " << pct(h);
    rep_ << " (the diagnosis's own packing first), a scatter of " << pct(noise_.heldout_scatter)
         << " from one packing to the next; the residuals move by " << pct(noise_.scatter_rms)
         << " RMS between packings, against a measurement scatter of " << pct(sigma_e_)
         << " that the likelihood fits beside it. The BICs below add the model's variance to the measurement's, and a"
            " candidate's held-out gain must replicate on the further packings (their mean at least "
         << pct(kSignificantGain) << " and more than twice its standard error).";
    if (noise_.scatter_rms > kSizeScatter)
      rep_ << " **Too few particles per box for effects of a few percent**: at least " << recommended_particles_per_box()
           << " particles per box (now " << st.particles_per_box << ") to bring the packing scatter to "
           << pct(kSizeScatter) << " - that is where it would be if it fell as 1/sqrt(N); measured on the model deck it"
              " falls more slowly (about N^-0.26 from 53 to 1099 particles a test, docs/diagnose.md) - in a box large"
              " enough for the model deck's initial lattice (the thesis's radii take about 100 particles per 0.05 m,"
              " 1331 per 0.12 m).";
    rep_ << "\n";
  }
  rep_ << "\n## 1. Baseline calibration\n\n" << params_text(base_) << "; stress scale s = " << num(base_.best.scale)
       << " (physical k1 = s k1_model = " << num(base_.best.scale * base_.best.values[0] * fm_->units().to_si(dims::stiffness))
       << " N/m). " << base_.evaluations << " model evaluations.\n\n";
  rep_ << "| test | points | RMSE | bias | max error | runs z | lag-1 autocorrelation |\n|---|---|---|---|---|---|---|\n";
  for (const TestResidualStats& t : structure_.tests)
    rep_ << "| " << t.test << " | " << t.n << " | " << pct(t.rmse_rel) << " | " << pct(t.bias_rel) << " | "
         << pct(t.max_abs_rel) << " | " << num(t.runs_z, 3) << " | " << num(t.lag1, 3) << " |\n";
  rep_ << "\n## 2. What the baseline gets wrong\n\n" << structure_.statement << "\n\n";
  rep_ << "| covariate | spread of mean residual | Spearman | bins (value: mean residual) |\n|---|---|---|---|\n";
  for (const CovariateEffect& c : structure_.covariates) {
    rep_ << "| " << c.name << " | " << pct(c.spread) << " | " << num(c.spearman, 3) << " | ";
    for (std::size_t k = 0; k < c.mean.size(); ++k) rep_ << (k ? "; " : "") << num(c.centre[k], 3) << ": " << pct(c.mean[k]);
    rep_ << " |\n";
  }
}

void DiagnosisJob::report_candidates() {
  rep_ << "\n![residuals](residuals.png)\n\n## 3. Candidate mechanisms\n\n";
  rep_ << "| candidate | parameters | ΔBIC vs baseline | held-out RMSE | held-out gain | gain over packings (mean ± SE) | significant |\n"
          "|---|---|---|---|---|---|---|\n";
  rep_ << "| baseline | " << params_text(base_) << " | 0 | " << pct(base_.best.heldout_rmse_rel) << " | - | - | - |\n";
  for (std::size_t k : sel_.order) {
    const Fit& x = fits_[k];
    rep_ << "| " << x.candidate.name << " | " << params_text(x) << " | " << num(base_.bic - x.bic, 4) << " | "
         << pct(x.best.heldout_rmse_rel) << " | " << pct(gain(x)) << " | ";
    if (const auto it = replicated_.find(&x); it != replicated_.end())
      rep_ << pct(it->second.mean) << " ± " << pct(it->second.std_error);
    else
      rep_ << "-";
    rep_ << " | " << (significant(x) ? "yes" : x.mechanism_off(base_c_.params.size()) ? "no (its mechanism is off at its bound)" : "no") << " |\n";
  }
  for (auto it = skipped_.begin(); it != skipped_.end(); ++it)
    rep_ << "\nNot tried: " << it.key() << " (" << it.value().get<std::string>() << ").";
}

void DiagnosisJob::report_selection() {
  const Fit* winner = sel_.winner;
  const Fit* runner = sel_.runner;
  rep_ << "\n\n## 4. Selection\n\n";
  if (winner) {
    rep_ << "**Cause: " << winner->candidate.name << "** - " << winner->candidate.mechanism->cause() << ". ";
    rep_ << "ΔBIC = " << num(base_.bic - winner->bic, 4) << " over the baseline, held-out gain " << pct(gain(*winner)) << ". ";
    if (runner)
      rep_ << "Runner-up: " << runner->candidate.name << " (ΔBIC " << num(base_.bic - runner->bic, 4) << ", margin "
           << num(runner->bic - winner->bic, 4) << " in BIC). ";
    if (sel_.separable) {
      rep_ << "The data separate the winner from the runner-up.\n";
    } else {
      const double margin = runner->bic - winner->bic;
      rep_ << "**The data cannot separate " << winner->candidate.name << " from " << runner->candidate.name << "**: ";
      if (margin >= 0)
        rep_ << "both improve on the baseline and their BICs differ by " << num(margin, 3) << ", less than "
             << num(kSeparableBic) << ". ";
      else
        rep_ << runner->candidate.name << " has the lower BIC (by " << num(-margin, 3)
             << ") but is not significant (held-out gain " << pct(gain(*runner)) << " against " << pct(gain(*winner))
             << (replicated_.count(runner) ? ", or its gain does not replicate on the further packings" : "")
             << "), so the criteria disagree. ";
      rep_ << "T" << sel_.separating.substr(1) << ".\n";
    }
  } else {
    rep_ << "**No significant discrepancy**: no candidate lowers the BIC by " << num(kSignificantBic)
         << " and the held-out error by " << pct(kSignificantGain)
         << (noise_.estimated() ? " on the diagnosis's packing and on average over the further ones" : "")
         << " with its mechanism acting.";
    if (runner) {
      rep_ << " Best candidate: " << runner->candidate.name << " (ΔBIC " << num(base_.bic - runner->bic, 4)
           << ", held-out gain " << pct(gain(*runner)) << ").";
      if (runner->mechanism_off(base_c_.params.size()) && screened(*runner))
        rep_ << " Its parameters end at the bound where its mechanism vanishes, so what it gains is the model's"
                " run-to-run difference (another path through the packing), not " << runner->candidate.name << ".";
    }
    rep_ << "\n";
  }
  rep_ << "\n## 5. Gain\n\n| model | held-out RMSE (Pa) | held-out RMSE (relative) | held-out max error (Pa) |\n|---|---|---|---|\n";
  rep_ << "| baseline | " << num(base_.best.heldout_rmse_pa) << " | " << pct(base_.best.heldout_rmse_rel) << " | "
       << num(base_.best.heldout_max_pa) << " |\n";
  if (winner) {
    rep_ << "| " << winner->candidate.name << " | " << num(winner->best.heldout_rmse_pa) << " | "
         << pct(winner->best.heldout_rmse_rel) << " | " << num(winner->best.heldout_max_pa) << " |\n\n";
    if (winner->packing_values.empty()) {
      rep_ << "Fitted mechanism parameters (Gauss-Newton standard errors): " << params_text(*winner, base_c_.params.size())
           << ".\n";
    } else {
      rep_ << "Fitted mechanism parameters: " << params_text(*winner, base_c_.params.size())
           << "; the standard errors combine the Gauss-Newton error with the spread of the estimate when the winner is "
              "fitted again on each further packing:";
      for (std::size_t i = base_c_.params.size(); i < winner->candidate.params.size(); ++i) {
        rep_ << " " << winner->candidate.params[i].name << " =";
        for (const auto& v : winner->packing_values) rep_ << " " << num(v[i]);
        rep_ << " (Gauss-Newton ± " << num(winner->gauss_newton_error[i], 2) << ")";
      }
      rep_ << ".\n";
    }
  }
  rep_ << "\n![curves](curves.png)\n";
}

// Figures (Debian's python3 with matplotlib; the report says so when they are missing).
void DiagnosisJob::draw_figures() {
  const bool figures = report::draw_figures(out_, "plot_diagnosis.py");
  if (!figures) rep_ << "\n(Figures not drawn: run `scripts/plot_diagnosis.py DIR`; see plot.log.)\n";
  summary_["figures"] = figures;
}

nlohmann::json DiagnosisJob::finish() {
  summary_["elapsed_s"] = seconds_since(t0_);
  write_text_atomically(out_.path("report.md"), rep_.str());
  write_json(out_.path("summary.json"), summary_);
  out_.commit();
  if (log_)
    *log_ << "[diagnose] cause: " << summary_["cause"].get<std::string>() << "; held-out gain "
          << pct(summary_["heldout_gain"].get<double>()) << "; " << ev_->count() << " evaluations (" << ev_->runs() << " model runs) in "
          << num(summary_["elapsed_s"].get<double>(), 3) << " s -> " << opt_.out.string() << "/report.md" << std::endl;
  return summary_;
}

nlohmann::json DiagnosisJob::run() {
  report_dataset();
  if (!d_.has_curves()) return finish_without_curves();
  // 1. Forward model and baseline; 2. candidates.
  fm_ = std::make_unique<ForwardModel>(d_, log_);
  ev_ = std::make_unique<Evaluator>(*fm_);
  base_c_ = make_candidate(nullptr, d_, *fm_);
  fit_candidates();
  continue_nested_fits();
  refit_baseline();
  restart_from_final_baseline();
  estimate_noise();
  replicate_candidates();
  structure_ = analyse_residuals(base_.best, d_);
  // 3. Selection; 4. outputs.
  select();
  refit_winner_on_packings();
  write_csvs(out_, d_, base_.best, (sel_.winner ? *sel_.winner : base_).best);
  write_candidates_csv();
  summarize_fits();
  summarize_model();
  report_model();
  report_candidates();
  report_selection();
  draw_figures();
  return finish();
}

}  // namespace

nlohmann::json run_diagnosis(const std::string& dataset_file, const DiagnoseOptions& opt) {
  if (is_continuum_dataset(dataset_file)) return run_continuum_diagnosis(dataset_file, opt);
  return DiagnosisJob(dataset_file, opt).run();
}

}  // namespace fe2dem
