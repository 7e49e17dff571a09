// SPDX-License-Identifier: MIT
#include "macro/fe/run.h"

#include <chrono>
#include <cmath>
#include <algorithm>
#include <iomanip>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

#include "base/clock.h"
#include "base/error.h"
#include "base/hdf5_file.h"
#include "base/input.h"
#include "base/memory.h"
#include "base/output.h"
#include "macro/fe/fields.h"
#include "macro/fe/gather.h"
#include "macro/fe/passes.h"
#include "macro/fe/solid.h"
#include "macro/material/cam_clay.h"

namespace fe2dem {

namespace {

// A box or layer mesh's memory, estimated before PETSc allocates it, against what this
// node has: the share of the ranks on it (of the dofs) must fit in MemAvailable. Measured
// with the default solvers: 6.4 kB a dof in 3D (GAMG, 28k dofs), 5.1 kB in 2D (LU, 33k
// dofs), over ~60 MB for the process; the check uses 4 and 2 kB, a lower bound, so that it
// only refuses what cannot run. Gmsh meshes are read by PETSc and not estimated.
void check_mesh_fits(const MacroDeck& deck, MPI_Comm comm) {
  const MeshSpec& m = deck.mesh;
  if (m.kind == "gmsh") return;
  double nodes = 1;
  for (int i = 0; i < m.dim; ++i) nodes *= m.cells[std::size_t(i)] + 1.0;
  const double dofs = m.dim * nodes, per_dof = m.dim == 3 ? 4096.0 : 2048.0;
  MPI_Comm node;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int here = 1, size = 1;
  MPI_Comm_size(node, &here);
  MPI_Comm_free(&node);
  MPI_Comm_size(comm, &size);
  const double need = dofs * per_dof * here / size;
  const std::optional<double> avail = available_memory_bytes();
  int refuse = avail && need > *avail, any = 0;
  MPI_Allreduce(&refuse, &any, 1, MPI_INT, MPI_MAX, comm);
  if (!any) return;
  double a = avail ? *avail : std::numeric_limits<double>::infinity(), least = a;
  MPI_Allreduce(&a, &least, 1, MPI_DOUBLE, MPI_MIN, comm);
  std::ostringstream cells;
  for (int i = 0; i < m.dim; ++i) cells << (i ? ", " : "") << m.cells[std::size_t(i)];
  FE2DEM_FAIL(deck.file << ": mesh." << m.kind << ".cells = [" << cells.str() << "] gives "
                        << std::setprecision(3) << dofs << " dofs, which need at least " << need / 1e9
                        << " GB on a node (" << per_dof / 1024 << " kB a dof, " << here << " of " << size
                        << " ranks there), and the node has " << least / 1e9
                        << " GB available; expected a mesh that fits (fewer cells, or more nodes)");
}

/// Columns of drum_contact.csv and of newton.csv.
constexpr std::size_t kDrumColumns = 8, kNewtonColumns = 6;

/// One `fe2dem macro` run: the solid, its outputs and the step control.
class MacroJob {
 public:
  MacroJob(const MacroDeck& deck, const MacroRunOptions& opt, MPI_Comm comm);
  /// From the checkpoint of opt.restart, or from the state at t = 0.
  void start();
  /// Load steps to the end time, each cut back until it converges.
  void run_steps();
  /// final.h5, summary.json, and the outputs moved into DIR.
  nlohmann::json finish();

 private:
  void open_outputs();
  std::vector<std::string> curve_columns() const;
  void record(long step, double t, double dt, int its);
  void log_pass() const;
  /// The drum's columns of curve.csv, its nodes in contact into drum_contact.csv, and its
  /// part of the summary.
  nlohmann::json record_drum(long step, double t, std::vector<double>& row);
  void checkpoint(const std::string& name);
  void restart();
  /// One accepted step (cut back and retried until it converges); its Newton result.
  Solid::StepResult step(double& dt_try, int& attempt);
  /// Releases the unilateral boundaries the converged state pulls on; whether any was.
  bool release_pulled(double t);
  nlohmann::json summary_json(double wall);

  const MacroDeck& deck_;
  const MacroRunOptions& opt_;
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  std::ostream* log_ = nullptr;
  std::chrono::steady_clock::time_point t_start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point t_progress_ = t_start_;  ///< of the last progress line
  double last_linearised_ = 0;  ///< fraction of the Gauss points linearised in the last step
  Prototypes prototypes_;
  std::unique_ptr<Solid> solid_;
  std::unique_ptr<OutputDir> out_;
  std::filesystem::path stage_dir_;
  std::vector<std::string> cols_;
  std::unique_ptr<CsvWriter> curve_, newton_, drum_contact_;
  std::unique_ptr<FieldWriter> fields_;
  std::unique_ptr<PassRecorder> passes_;  ///< a drum's path of passes: what each pass did
  std::vector<double> curve_rows_;  ///< every row so far (they travel in checkpoints)
  std::vector<double> drum_rows_;   ///< and every row of drum_contact.csv
  std::vector<double> newton_rows_;  ///< and of newton.csv
  /// The history points' cells: the owning rank, its local cell and the reference centroid.
  struct HistoryCell {
    int rank = -1, cell = -1;
    Vec3 centroid = Vec3::Zero();
  };
  std::vector<HistoryCell> history_;
  std::unique_ptr<CsvWriter> history_csv_;
  std::vector<double> history_rows_;  ///< and of history.csv
  static constexpr std::size_t kHistoryColumns = 25;
  void locate_history();
  void record_history(long step, double t);
  nlohmann::json last_;
  double t_ = 0, dt_ = 0, next_output_ = 0, eps_t_ = 0, peak_compression_ = 0;
  long total_iterations_ = 0, cutbacks_ = 0, steps_ = 0, attempts_ = 0;
  long matrix_free_retries_ = 0, matrix_free_steps_ = 0;  ///< retries, and those that converged
  int max_step_iterations_ = 0;
};

MacroJob::MacroJob(const MacroDeck& deck, const MacroRunOptions& opt, MPI_Comm comm)
    : deck_(deck), opt_(opt), comm_(comm) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &size_);
  log_ = rank_ == 0 ? opt.log : nullptr;
  check_mesh_fits(deck, comm);
  prototypes_ = deck.material->make_prototypes(comm, log_);
  solid_ = std::make_unique<Solid>(deck, prototypes_, comm, opt.petsc_options);
  solid_->set_threads(opt.threads);
  if (log_)
    *log_ << "[macro] " << deck.file << ": " << solid_->global_cells() << " "
          << (solid_->dim() == 3 ? "hexahedra" : "plane-strain quadrilaterals") << ", "
          << solid_->global_dofs() << " dofs, " << size_ << " rank" << (size_ > 1 ? "s" : "") << " x "
          << solid_->threads() << " thread" << (solid_->threads() > 1 ? "s" : "")
          << ", material " << deck.material->name() << ", linear solver " << solid_->linear_solver()
          << std::endl;
  dt_ = deck.steps.dt;
  eps_t_ = 1e-12 * deck.steps.end_time;
  open_outputs();
}

void MacroJob::open_outputs() {
  // Rank 0 writes; the staging folder's name travels to the other ranks.
  std::string staging;
  if (rank_ == 0) {
    out_ = std::make_unique<OutputDir>(opt_.out);
    staging = out_->staging().string();
  }
  int len = static_cast<int>(staging.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, comm_);
  staging.resize(static_cast<std::size_t>(len));
  MPI_Bcast(staging.data(), len, MPI_CHAR, 0, comm_);
  stage_dir_ = staging;
  if (rank_ == 0) deck_.material->write_outputs(prototypes_, stage_dir_);
  cols_ = curve_columns();
  if (rank_ == 0) {
    curve_ = std::make_unique<CsvWriter>(stage_dir_ / "curve.csv", cols_);
    newton_ = std::make_unique<CsvWriter>(
        stage_dir_ / "newton.csv",
        std::vector<std::string>{"step", "attempt", "time", "dt", "iteration", "residual_norm"});
    if (deck_.drum)
      drum_contact_ = std::make_unique<CsvWriter>(
          stage_dir_ / "drum_contact.csv",
          std::vector<std::string>{"step", "time", "X", "x", "height", "pressure_Pa", "shear_Pa", "slip"});
    if (!deck_.history.empty())
      history_csv_ = std::make_unique<CsvWriter>(
          stage_dir_ / "history.csv",
          std::vector<std::string>{"step", "time", "point", "X", "Y", "Z", "F11", "F12", "F13", "F21", "F22", "F23",
                                   "F31", "F32", "F33", "sxx", "syy", "szz", "syz", "sxz", "sxy", "p", "q",
                                   "eps_vol", "eps_vol_plastic"});
  }
  locate_history();
  fields_ = std::make_unique<FieldWriter>(*solid_, stage_dir_ / "fields.h5", stage_dir_ / "fields.xmf",
                                          deck_.initial_volume_fraction, comm_,
                                          deck_.material->linearises());
  if (deck_.drum && !deck_.drum->pass_ends.empty())
    passes_ = std::make_unique<PassRecorder>(deck_, *solid_, stage_dir_, comm_);
}

std::vector<std::string> MacroJob::curve_columns() const {
  const int dim = solid_->dim();
  std::vector<std::string> cols = {"step", "time", "dt", "iterations"};
  // Per boundary: the mean displacement of its nodes (the components it names), the
  // prescribed traction, and the reaction force of displacement boundaries.
  for (const BoundarySpec& b : deck_.boundary) {
    for (int i = 0; i < dim; ++i)
      if (b.component[i]) cols.push_back(b.name + "_u" + kAxisNames[i]);
    if (b.kind == BoundarySpec::Kind::Traction)
      for (int i = 0; i < dim; ++i)
        if (b.component[i]) cols.push_back(b.name + "_t" + kAxisNames[i]);
    if (b.kind == BoundarySpec::Kind::Displacement)
      for (int i = 0; i < dim; ++i) cols.push_back(b.name + "_f" + kAxisNames[i]);
  }
  for (const char* c : {"sxx", "syy", "szz", "syz", "sxz", "sxy", "p", "q", "volume", "eps_vol",
                        "eps_vol_plastic"})
    cols.push_back(c);
  if (deck_.initial_volume_fraction) cols.push_back("volume_fraction");
  cols.push_back("linearised_fraction");
  if (deck_.drum) {
    for (const char* c : {"drum_x", "drum_height", "drum_angle", "drum_sinkage", "drum_line_load"}) cols.push_back(c);
    for (int i = 0; i < dim; ++i) cols.push_back(std::string("drum_f") + kAxisNames[i]);
    for (const char* c : {"drum_torque", "drum_contact_length", "drum_peak_pressure", "drum_nodes_in_contact",
                          "drum_nodes_slipping", "drum_abutment_force"})
      cols.push_back(c);
    if (deck_.drum->mass > 0)
      for (const char* c : {"drum_velocity", "drum_acceleration"}) cols.push_back(c);
  }
  return cols;
}

void MacroJob::record(long step, double t, double dt, int its) {
  const int dim = solid_->dim();
  const std::vector<Vec3> reac = solid_->reactions();
  const Solid::Averages a = solid_->averages();
  std::vector<double> row = {double(step), t, dt, double(its)};
  for (std::size_t b = 0; b < deck_.boundary.size(); ++b) {
    const BoundarySpec& s = deck_.boundary[b];
    const Vec3 u = solid_->boundary_displacement(b), v = solid_->boundary_value(b, t);
    for (int i = 0; i < dim; ++i)
      if (s.component[i]) row.push_back(u[i]);
    if (s.kind == BoundarySpec::Kind::Traction)
      for (int i = 0; i < dim; ++i)
        if (s.component[i]) row.push_back(v[i]);
    if (s.kind == BoundarySpec::Kind::Displacement)
      for (int i = 0; i < dim; ++i) row.push_back(reac[b][i]);
  }
  const Mat3& S = a.sigma;
  const double p = pressure(S), q = mises(S);
  const double ev = 1 - a.volume / a.volume0;
  for (double v : {S(0, 0), S(1, 1), S(2, 2), S(1, 2), S(0, 2), S(0, 1), p, q, a.volume, ev,
                   a.plastic_volumetric_strain})
    row.push_back(v);
  if (deck_.initial_volume_fraction) row.push_back(*deck_.initial_volume_fraction / (1 - ev));
  row.push_back(a.linearised_fraction);
  last_linearised_ = a.linearised_fraction;
  const nlohmann::json drum = deck_.drum ? record_drum(step, t, row) : nlohmann::json();
  if (curve_) {
    curve_->row(row);
    curve_->flush();
  }
  curve_rows_.insert(curve_rows_.end(), row.begin(), row.end());
  record_history(step, t);
  peak_compression_ = std::max(peak_compression_, -S(dim - 1, dim - 1));
  last_ = {{"time", t},
           {"sigma_Pa", {S(0, 0), S(1, 1), S(2, 2), S(1, 2), S(0, 2), S(0, 1)}},
           {"p_Pa", p},
           {"q_Pa", q},
           {"eps_vol", ev},
           {"eps_vol_plastic", a.plastic_volumetric_strain}};
  nlohmann::json rj = nlohmann::json::object();
  for (std::size_t b = 0; b < deck_.boundary.size(); ++b)
    if (deck_.boundary[b].kind == BoundarySpec::Kind::Displacement)
      rj[deck_.boundary[b].name] = {reac[b][0], reac[b][1], reac[b][2]};
  last_["reactions_N"] = rj;
  if (deck_.drum) last_["drum"] = drum;
}

// Each history point's cell: the nearest reference centroid over all ranks (ties: the
// lowest rank).
void MacroJob::locate_history() {
  const std::vector<Vec3> centroids = solid_->cell_centroids();
  for (const HistoryPoint& h : deck_.history) {
    struct {
      double d;
      int rank;
    } mine{1e300, rank_}, best{};
    int cell = -1;
    for (std::size_t c = 0; c < centroids.size(); ++c) {
      const double d = (centroids[c] - h.at).norm();
      if (d < mine.d) mine.d = d, cell = int(c);
    }
    MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm_);
    HistoryCell hc;
    hc.rank = best.rank;
    hc.cell = best.rank == rank_ ? cell : -1;
    if (hc.cell >= 0) hc.centroid = centroids[std::size_t(cell)];
    MPI_Bcast(hc.centroid.data(), 3, MPI_DOUBLE, hc.rank, comm_);
    history_.push_back(hc);
  }
}

// The history points' rows of this step: the cells' mean F and stress, gathered on rank 0
// in the deck's order.
void MacroJob::record_history(long step, double t) {
  if (history_.empty()) return;
  std::vector<double> mine;
  bool any = false;
  for (const HistoryCell& h : history_) any = any || h.rank == rank_;
  if (any) {
    const Solid::CellFields f = solid_->cell_fields();
    for (std::size_t k = 0; k < history_.size(); ++k) {
      const HistoryCell& h = history_[k];
      if (h.rank != rank_) continue;
      const std::size_t c = std::size_t(h.cell);
      const double* sg = &f.sigma[6 * c];  // xx xy xz yy yz zz
      std::vector<double> r = {double(step), t, double(k), h.centroid[0], h.centroid[1], h.centroid[2]};
      r.insert(r.end(), f.F.begin() + long(9 * c), f.F.begin() + long(9 * c + 9));
      for (double v : {sg[0], sg[3], sg[5], sg[4], sg[2], sg[1], f.p[c], f.q[c], f.eps_vol[c], f.eps_vol_plastic[c]})
        r.push_back(v);
      mine.insert(mine.end(), r.begin(), r.end());
    }
  }
  std::vector<double> all = gather(mine, comm_);
  if (!history_csv_) return;
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i + kHistoryColumns <= all.size(); i += kHistoryColumns)
    rows.emplace_back(all.begin() + long(i), all.begin() + long(i + kHistoryColumns));
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a[2] < b[2]; });
  for (const auto& r : rows) {
    history_csv_->row(r);
    history_rows_.insert(history_rows_.end(), r.begin(), r.end());
  }
  history_csv_->flush();
}

void MacroJob::log_pass() const {
  const nlohmann::json all = passes_->summary();
  if (all.empty()) return;  // rank 0 keeps the rows
  const nlohmann::json& p = all.back();
  const auto val = [&](const char* k) { return p.contains(k) ? p[k].get<double>() : NAN; };
  *log_ << "[macro] pass " << p["pass"].get<long>() << " of " << deck_.drum->passes << " done at t = "
        << std::setprecision(4) << t_ << ": rolled zone volume fraction " << val("volume_fraction")
        << ", eps_vol " << val("eps_vol") << ", rut " << 1e3 * val("rut_depth_m") << " mm, bow wave "
        << 1e3 * val("bow_wave_m") << " mm, max sinkage " << 1e3 * val("max_sinkage_m") << " mm" << std::endl;
}

nlohmann::json MacroJob::record_drum(long step, double t, std::vector<double>& row) {
  const DrumContact& drum = *solid_->drum();
  const DrumContact::Measures m = drum.measures();
  for (double v : {m.x, m.height, m.angle, m.sinkage, m.line_load}) row.push_back(v);
  for (int i = 0; i < solid_->dim(); ++i) row.push_back(m.force[i]);
  for (double v : {m.torque, m.contact_length, m.peak_pressure, double(m.nodes_in_contact), double(m.nodes_slipping),
                   m.abutment_force})
    row.push_back(v);
  if (drum.inertial()) row.insert(row.end(), {m.velocity, m.acceleration});
  // The nodes in contact, in the order of their reference x whatever the ranks.
  std::vector<double> mine;
  for (const DrumContact::NodeRow& r : drum.contact_rows())
    mine.insert(mine.end(), {r.X, r.x, r.y, r.pressure, r.shear, r.slip ? 1.0 : 0.0});
  std::vector<double> all = gather(mine, comm_);
  if (drum_contact_) {
    std::vector<std::vector<double>> rows;
    for (std::size_t i = 0; i + 6 <= all.size(); i += 6)
      rows.push_back({double(step), t, all[i], all[i + 1], all[i + 2], all[i + 3], all[i + 4], all[i + 5]});
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a[2] < b[2]; });
    for (const auto& r : rows) {
      drum_contact_->row(r);
      drum_rows_.insert(drum_rows_.end(), r.begin(), r.end());
    }
    drum_contact_->flush();
  }
  nlohmann::json j = {{"x_m", m.x},
                   {"height_m", m.height},
                   {"angle_rad", m.angle},
                   {"sinkage_m", m.sinkage},
                   {"force_N_per_m", {m.force[0], m.force[1], m.force[2]}},
                   {"torque_N_m_per_m", m.torque},
                   {"contact_length_m", m.contact_length},
                   {"peak_pressure_Pa", m.peak_pressure},
                   {"nodes_in_contact", m.nodes_in_contact},
                   {"nodes_slipping", m.nodes_slipping},
                   {"abutment_force_N_per_m", m.abutment_force}};
  if (std::isfinite(m.line_load)) j["line_load_N_per_m"] = m.line_load;
  if (drum.inertial()) {
    j["velocity_m_per_s"] = m.velocity;
    j["acceleration_m_per_s2"] = m.acceleration;
    j["kinetic_energy_J_per_m"] = m.kinetic_energy;
  }
  return j;
}

// Checkpoints: the solid's committed state, the step controls and the curve so far.
void MacroJob::checkpoint(const std::string& name) {
  std::unique_ptr<H5File> f;
  std::unique_ptr<H5Group> g;
  const nlohmann::json counters = deck_.material->counters(comm_);
  if (rank_ == 0) {
    f = std::make_unique<H5File>((stage_dir_ / (name + ".tmp")).string(), H5File::Mode::Create);
    g = std::make_unique<H5Group>(f->root().create_group("macro"));
    g->write("controls", std::vector<double>{t_, dt_, next_output_, peak_compression_, double(steps_),
                                             double(attempts_), double(cutbacks_), double(total_iterations_),
                                             double(max_step_iterations_), double(matrix_free_retries_),
                                             double(matrix_free_steps_)});
    g->write("curve", curve_rows_, cols_.size());
    if (deck_.drum) g->write("drum_contact", drum_rows_, kDrumColumns);
    g->write("newton", newton_rows_, kNewtonColumns);
    if (!deck_.history.empty()) g->write("history", history_rows_, kHistoryColumns);
    g->write_string("deck", deck_.echo.dump());
    if (!counters.is_null()) g->write_string("material_counters", counters.dump());
  }
  if (passes_) passes_->save(g.get());
  solid_->save_state(g.get());
  if (rank_ == 0) {
    g.reset();
    f.reset();
    std::filesystem::rename(stage_dir_ / (name + ".tmp"), stage_dir_ / name);
  }
}

void MacroJob::restart() {
  std::unique_ptr<H5File> f;
  std::unique_ptr<H5Group> g;
  std::vector<double> c(11, 0.0), rows;
  std::string refused;  // rank 0's verdict on the deck, for every rank
  std::string counters;  // the material's counters before the restart (older checkpoints: none)
  if (rank_ == 0) {
    f = std::make_unique<H5File>(opt_.restart.string(), H5File::Mode::Read);
    g = std::make_unique<H5Group>(f->root().open_group("macro"));
    c = g->read_doubles("controls");
    FE2DEM_CHECK(c.size() == 9 || c.size() == 11, opt_.restart.string() << ": not a macro checkpoint");
    c.resize(11, 0.0);  // older checkpoints: no matrix-free counts
    // Only the deck that wrote the checkpoint continues it (older checkpoints hold no deck).
    if (g->has("deck")) {
      try {
        check_restart_deck(deck_.echo, g->read_string("deck"), opt_.restart.string(),
                           {"steps.end_time", "steps.checkpoint_every", "steps.output_interval"});
      } catch (const Error& e) {
        refused = e.what();
      }
    }
    rows = g->read_doubles("curve", cols_.size());
    if (deck_.drum) drum_rows_ = g->read_doubles("drum_contact", kDrumColumns);
    if (g->has("newton")) newton_rows_ = g->read_doubles("newton", kNewtonColumns);  // older checkpoints: none
    if (!deck_.history.empty() && g->has("history")) history_rows_ = g->read_doubles("history", kHistoryColumns);
    if (g->has("material_counters")) counters = g->read_string("material_counters");
  }
  int len = static_cast<int>(refused.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, comm_);
  refused.resize(static_cast<std::size_t>(len));
  MPI_Bcast(refused.data(), len, MPI_CHAR, 0, comm_);
  if (!refused.empty()) throw Error(refused);
  len = static_cast<int>(counters.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, comm_);
  counters.resize(static_cast<std::size_t>(len));
  MPI_Bcast(counters.data(), len, MPI_CHAR, 0, comm_);
  if (!counters.empty()) deck_.material->resume_counters(nlohmann::json::parse(counters), comm_);
  solid_->load_state(g.get());
  MPI_Bcast(c.data(), 11, MPI_DOUBLE, 0, comm_);
  t_ = c[0], dt_ = c[1], next_output_ = c[2], peak_compression_ = c[3];
  steps_ = long(c[4]), attempts_ = long(c[5]), cutbacks_ = long(c[6]), total_iterations_ = long(c[7]);
  max_step_iterations_ = int(c[8]);
  matrix_free_retries_ = long(c[9]), matrix_free_steps_ = long(c[10]);
  // The rows before the checkpoint, so that the restarted run's tables are whole.
  const auto replay = [](CsvWriter* w, const std::vector<double>& r, std::size_t cols) {
    if (w)
      for (std::size_t i = 0; i < r.size(); i += cols)
        w->row(std::vector<double>(r.begin() + long(i), r.begin() + long(i + cols)));
  };
  curve_rows_ = rows;
  replay(curve_.get(), curve_rows_, cols_.size());
  replay(newton_.get(), newton_rows_, kNewtonColumns);
  replay(drum_contact_.get(), drum_rows_, kDrumColumns);
  replay(history_csv_.get(), history_rows_, kHistoryColumns);
  if (passes_) passes_->load(g.get());
  // The frames the interrupted run wrote up to its checkpoint, from beside the checkpoint.
  std::string why;
  if (fields_->carry_over(opt_.restart.parent_path() / "fields.h5", t_, why) == 0 && rank_ == 0 && log_)
    *log_ << "[macro] warning: no field frames before the restart (" << why << "): fields.h5 starts at t = " << t_
          << std::endl;
  if (log_)
    *log_ << "[macro] restarted from " << opt_.restart.string() << " at step " << steps_ << ", t = " << t_
          << std::endl;
}

void MacroJob::start() {
  if (!opt_.restart.empty()) {
    restart();
    return;
  }
  // Step 0: the state at t = 0 (boundary values at t = 0, usually the unloaded body).
  const Solid::StepResult r = solid_->solve(0.0, dt_);
  FE2DEM_CHECK(r.converged, deck_.file << ": the initial state (t = 0) does not converge (" << r.reason << ")");
  solid_->accept();
  record(0, 0.0, 0.0, r.iterations);
  if (passes_) passes_->step(solid_->drum()->measures(), 0.0);
  fields_->write(*solid_, 0.0);
  next_output_ = deck_.steps.output_interval;
}

bool MacroJob::release_pulled(double t) {
  bool released = false;
  const std::vector<Vec3> reac = solid_->reactions();
  for (std::size_t b = 0; b < deck_.boundary.size(); ++b)
    if (solid_->pulls(b, reac[b])) {
      solid_->release(b);
      released = true;
      if (log_)
        *log_ << "[macro] t = " << t << ": boundary '" << deck_.boundary[b].name
              << "' released (the body no longer pushes on it)" << std::endl;
    }
  return released;
}

Solid::StepResult MacroJob::step(double& dt_try, int& attempt) {
  bool matrix_free = false;  // the assembled Jacobian, then (after two cut-backs) the matrix-free retry
  int cuts = 0;
  for (;;) {
    ++attempts_;
    const Solid::StepResult r = solid_->solve(t_ + dt_try, dt_try, matrix_free);
    if (newton_) {
      for (std::size_t k = 0; k < r.residual_norms.size(); ++k) {
        const std::vector<double> row = {double(steps_ + 1), double(attempt), t_ + dt_try, dt_try, double(k),
                                         r.residual_norms[k]};
        newton_->row(row);
        newton_rows_.insert(newton_rows_.end(), row.begin(), row.end());
      }
      newton_->flush();  // a long run's Newton history can be watched as it goes
    }
    if (r.converged) {
      if (matrix_free) ++matrix_free_steps_;
      // A unilateral platen the body now pulls on is released and the step solved again.
      if (!release_pulled(t_ + dt_try)) return r;
      solid_->reject();
      continue;
    }
    solid_->reject();
    ++attempt;
    // Newton on the assembled Jacobian can stall where the residual is barely smooth (a
    // yielding surface under the drum's edge): once the step has been halved twice, the same
    // step again with the residual's own directional derivatives as the operator,
    // preconditioned by the assembled one.
    if (!matrix_free && cuts >= 2 && solid_->direct_solver() && r.reason.find("DOMAIN") == std::string::npos) {
      matrix_free = true;
      ++matrix_free_retries_;
      if (log_)
        *log_ << "[macro] step " << steps_ + 1 << " at t = " << t_ + dt_try << ": " << r.reason << " after "
              << r.iterations << " iterations; again with the matrix-free operator" << std::endl;
      continue;
    }
    matrix_free = false;
    ++cuts;
    ++cutbacks_;
    if (log_)
      *log_ << "[macro] step " << steps_ + 1 << " at t = " << t_ + dt_try << ": " << r.reason << " after "
            << r.iterations << " iterations; cut back to dt = " << dt_try / 2 << std::endl;
    dt_try /= 2;
    if (dt_try < deck_.steps.dt_min) {
      if (curve_) curve_->flush();
      if (newton_) newton_->flush();
      FE2DEM_FAIL(deck_.file << ": step " << steps_ + 1 << " at t = " << t_
                             << " does not converge with dt >= dt_min = " << deck_.steps.dt_min
                             << " (last: " << r.reason << "); partial outputs in " << stage_dir_.string());
    }
  }
}

void MacroJob::run_steps() {
  const StepControl& sc = deck_.steps;
  while (t_ < sc.end_time - eps_t_) {
    double dt_try = std::min(dt_, sc.end_time - t_);
    if (sc.output_interval > 0 && t_ + dt_try > next_output_ + eps_t_) dt_try = next_output_ - t_;
    const double pass_end = passes_ ? passes_->next_end() : INFINITY;
    if (t_ + dt_try > pass_end + eps_t_) dt_try = pass_end - t_;  // land on the pass's end
    int attempt = 0;
    const Solid::StepResult r = step(dt_try, attempt);
    solid_->accept();
    t_ += dt_try;
    ++steps_;
    total_iterations_ += r.iterations;
    max_step_iterations_ = std::max(max_step_iterations_, r.iterations);
    record(steps_, t_, dt_try, r.iterations);
    bool pass_ended = false;
    if (passes_) {
      passes_->step(solid_->drum()->measures(), dt_try);
      pass_ended = t_ >= pass_end - eps_t_;
      if (pass_ended) {
        passes_->pass_end(*solid_, t_);
        if (log_) log_pass();
      }
    }
    // A frame at every output time and at every pass's end.
    if (pass_ended || sc.output_interval <= 0 || t_ >= next_output_ - eps_t_ || t_ >= sc.end_time - eps_t_) {
      fields_->write(*solid_, t_);
      while (sc.output_interval > 0 && next_output_ <= t_ + eps_t_) next_output_ += sc.output_interval;
    }
    if (attempt == 0 && r.iterations <= sc.easy_iterations) dt_ = std::min(dt_try * sc.grow, sc.dt_max);
    else dt_ = dt_try;
    if (sc.checkpoint_every > 0 && steps_ % sc.checkpoint_every == 0) {
      std::ostringstream name;
      name << "checkpoint_" << std::setw(6) << std::setfill('0') << steps_ << ".h5";
      checkpoint(name.str());
    }
    // Every 10 steps, and every step that comes 10 s or more after the last line (FE2).
    const auto now = std::chrono::steady_clock::now();
    if (log_ && (steps_ % 10 == 0 || t_ >= sc.end_time - eps_t_ || now - t_progress_ >= std::chrono::seconds(10))) {
      *log_ << "[macro] step " << steps_ << "  t = " << std::setprecision(4) << t_ << "  dt = " << dt_try
            << "  iterations " << r.iterations << "  p = " << last_["p_Pa"].get<double>()
            << " Pa  q = " << last_["q_Pa"].get<double>() << " Pa";
      if (last_linearised_ > 0) *log_ << "  linearised " << std::setprecision(2) << last_linearised_;
      *log_ << "  (" << std::setprecision(4) << std::chrono::duration<double>(now - t_start_).count() << " s)"
            << std::endl;
      t_progress_ = now;
    }
  }
}

nlohmann::json MacroJob::summary_json(double wall) {
  // Per rank: material-point time (the load balance of the trials) and assembly time.
  double material = solid_->material_seconds(), material_max = material, material_min = material;
  double assembly = solid_->assembly_seconds(), assembly_max = assembly;
  MPI_Allreduce(MPI_IN_PLACE, &material_max, 1, MPI_DOUBLE, MPI_MAX, comm_);
  MPI_Allreduce(MPI_IN_PLACE, &material_min, 1, MPI_DOUBLE, MPI_MIN, comm_);
  MPI_Allreduce(MPI_IN_PLACE, &assembly_max, 1, MPI_DOUBLE, MPI_MAX, comm_);
  nlohmann::json summary = {
      {"command", "macro"},
      {"deck", deck_.echo},
      {"mesh",
       {{"cells", solid_->global_cells()}, {"dofs", solid_->global_dofs()}, {"dim", solid_->dim()}, {"ranks", size_},
        {"threads_per_rank", solid_->threads()}}},
      {"linear_solver", solid_->linear_solver()},
      {"steps",
       {{"accepted", steps_},
        {"attempts", attempts_},
        {"cutbacks", cutbacks_},
        {"matrix_free_retries", matrix_free_retries_},
        {"matrix_free_steps", matrix_free_steps_},
        {"newton_iterations", total_iterations_},
        {"max_iterations_per_step", max_step_iterations_}}},
      {"final", last_},
      {"peak_compressive_stress_Pa", peak_compression_},
      {"timing_s",
       {{"wall", wall},
        {"material_rank0", material},
        {"material_max_rank", material_max},
        {"material_min_rank", material_min},
        {"assembly_rank0", assembly},
        {"assembly_max_rank", assembly_max},
        {"snes_rank0", solid_->solve_seconds()},
        {"residual_evaluations", solid_->residual_evaluations()},
        {"jacobian_evaluations", solid_->jacobian_evaluations()},
        {"linear_iterations", solid_->linear_iterations()}}}};
  if (const nlohmann::json m = deck_.material->summary(prototypes_, comm_); m.is_object()) summary.update(m);
  if (passes_) summary["passes"] = passes_->summary();
  if (!history_.empty()) {
    nlohmann::json h = nlohmann::json::array();
    for (std::size_t k = 0; k < history_.size(); ++k) {
      const Vec3& c = history_[k].centroid;
      h.push_back({{"point", k}, {"name", deck_.history[k].name}, {"cell_centroid_m", {c[0], c[1], c[2]}}});
    }
    summary["history"] = h;
  }
  return summary;
}

nlohmann::json MacroJob::finish() {
  checkpoint("final.h5");
  const double wall = seconds_since(t_start_);
  const nlohmann::json summary = summary_json(wall);
  if (rank_ == 0) {
    curve_.reset();
    newton_.reset();
    drum_contact_.reset();
    if (passes_) passes_->close();
    fields_.reset();
    write_json(stage_dir_ / "summary.json", summary);
    out_->commit();
    if (log_)
      *log_ << "[macro] " << steps_ << " steps, " << total_iterations_ << " Newton iterations, " << cutbacks_
            << " cut-backs, " << std::setprecision(3) << wall << " s; outputs in " << opt_.out.string()
            << std::endl;
  }
  fields_.reset();
  return summary;
}

}  // namespace

nlohmann::json run_macro(const MacroDeck& deck, const MacroRunOptions& opt, MPI_Comm comm) {
  MacroJob job(deck, opt, comm);
  job.start();
  job.run_steps();
  return job.finish();
}

}  // namespace fe2dem
