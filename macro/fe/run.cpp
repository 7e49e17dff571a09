// SPDX-License-Identifier: MIT
#include "macro/fe/run.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>

#include "macro/fe/fields.h"
#include "macro/fe/solid.h"
#include "macro/material/cam_clay.h"
#include "base/clock.h"
#include "base/error.h"
#include "base/hdf5_file.h"
#include "base/output.h"

namespace fe2dem {

nlohmann::json run_macro(const MacroDeck& deck, const MacroRunOptions& opt, MPI_Comm comm) {
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::ostream* log = rank == 0 ? opt.log : nullptr;
  const auto t_start = std::chrono::steady_clock::now();

  const Prototypes prototypes = deck.material->make_prototypes(comm, log);
  Solid solid(deck, prototypes, comm, opt.petsc_options);
  const int dim = solid.dim();
  if (log)
    *log << "[macro] " << deck.file << ": " << solid.global_cells() << " "
         << (dim == 3 ? "hexahedra" : "plane-strain quadrilaterals") << ", " << solid.global_dofs()
         << " dofs, " << size << " rank" << (size > 1 ? "s" : "") << ", material "
         << deck.material->name()
         << ", linear solver "
         << solid.linear_solver() << std::endl;

  // Outputs (rank 0 writes; the staging folder's name travels to the other ranks).
  std::unique_ptr<OutputDir> out;
  std::string staging;
  if (rank == 0) {
    out = std::make_unique<OutputDir>(opt.out);
    staging = out->staging().string();
  }
  int len = static_cast<int>(staging.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, comm);
  staging.resize(static_cast<std::size_t>(len));
  MPI_Bcast(staging.data(), len, MPI_CHAR, 0, comm);
  const std::filesystem::path stage_dir(staging);
  if (rank == 0) deck.material->write_outputs(prototypes, stage_dir);

  std::vector<std::string> cols = {"step", "time", "dt", "iterations"};
  // Per boundary: the mean displacement of its nodes (the components it names), the
  // prescribed traction, and the reaction force of displacement boundaries.
  for (const BoundarySpec& b : deck.boundary) {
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
  if (deck.initial_volume_fraction) cols.push_back("volume_fraction");
  std::unique_ptr<CsvWriter> curve, newton;
  std::unique_ptr<FieldWriter> fields;
  if (rank == 0) {
    curve = std::make_unique<CsvWriter>(stage_dir / "curve.csv", cols);
    newton = std::make_unique<CsvWriter>(
        stage_dir / "newton.csv",
        std::vector<std::string>{"step", "attempt", "time", "dt", "iteration", "residual_norm"});
  }
  fields = std::make_unique<FieldWriter>(solid, stage_dir / "fields.h5", stage_dir / "fields.xmf",
                                         deck.initial_volume_fraction, comm);

  const StepControl& sc = deck.steps;
  double peak_compression = 0;
  long total_iterations = 0, cutbacks = 0, steps = 0, attempts = 0;
  int max_step_iterations = 0;
  nlohmann::json last;
  std::vector<double> curve_rows;  // every row so far (they travel in checkpoints)
  const auto record = [&](long step, double t, double dt, int its) {
    const std::vector<Vec3> reac = solid.reactions();
    const Solid::Averages a = solid.averages();
    std::vector<double> row = {double(step), t, dt, double(its)};
    for (std::size_t b = 0; b < deck.boundary.size(); ++b) {
      const BoundarySpec& s = deck.boundary[b];
      const Vec3 u = solid.boundary_displacement(b), v = solid.boundary_value(b, t);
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
    if (deck.initial_volume_fraction) row.push_back(*deck.initial_volume_fraction / (1 - ev));
    if (curve) {
      curve->row(row);
      curve->flush();
    }
    curve_rows.insert(curve_rows.end(), row.begin(), row.end());
    peak_compression = std::max(peak_compression, -S(dim - 1, dim - 1));
    last = {{"time", t},
            {"sigma_Pa", {S(0, 0), S(1, 1), S(2, 2), S(1, 2), S(0, 2), S(0, 1)}},
            {"p_Pa", p},
            {"q_Pa", q},
            {"eps_vol", ev},
            {"eps_vol_plastic", a.plastic_volumetric_strain}};
    nlohmann::json rj = nlohmann::json::object();
    for (std::size_t b = 0; b < deck.boundary.size(); ++b)
      if (deck.boundary[b].kind == BoundarySpec::Kind::Displacement)
        rj[deck.boundary[b].name] = {reac[b][0], reac[b][1], reac[b][2]};
    last["reactions_N"] = rj;
  };

  double t = 0, dt = sc.dt;
  double next_output = 0;
  const double eps_t = 1e-12 * sc.end_time;
  // Checkpoints: the solid's committed state, the step controls and the curve so far.
  const auto checkpoint = [&](const std::string& name) {
    std::unique_ptr<H5File> f;
    std::unique_ptr<H5Group> g;
    if (rank == 0) {
      f = std::make_unique<H5File>((stage_dir / (name + ".tmp")).string(), H5File::Mode::Create);
      g = std::make_unique<H5Group>(f->root().create_group("macro"));
      g->write("controls", std::vector<double>{t, dt, next_output, peak_compression, double(steps),
                                               double(attempts), double(cutbacks), double(total_iterations),
                                               double(max_step_iterations)});
      g->write("curve", curve_rows, cols.size());
    }
    solid.save_state(g.get());
    if (rank == 0) {
      g.reset();
      f.reset();
      std::filesystem::rename(stage_dir / (name + ".tmp"), stage_dir / name);
    }
  };
  if (!opt.restart.empty()) {
    std::unique_ptr<H5File> f;
    std::unique_ptr<H5Group> g;
    std::vector<double> c(9), rows;
    if (rank == 0) {
      f = std::make_unique<H5File>(opt.restart.string(), H5File::Mode::Read);
      g = std::make_unique<H5Group>(f->root().open_group("macro"));
      c = g->read_doubles("controls");
      FE2DEM_CHECK(c.size() == 9, opt.restart.string() << ": not a macro checkpoint");
      rows = g->read_doubles("curve", cols.size());
    }
    solid.load_state(g.get());
    MPI_Bcast(c.data(), 9, MPI_DOUBLE, 0, comm);
    t = c[0], dt = c[1], next_output = c[2], peak_compression = c[3];
    steps = long(c[4]), attempts = long(c[5]), cutbacks = long(c[6]), total_iterations = long(c[7]);
    max_step_iterations = int(c[8]);
    if (curve)
      for (std::size_t i = 0; i < rows.size(); i += cols.size())
        curve->row(std::vector<double>(rows.begin() + long(i), rows.begin() + long(i + cols.size())));
    curve_rows = rows;
    if (log) *log << "[macro] restarted from " << opt.restart.string() << " at step " << steps << ", t = " << t << std::endl;
  } else {
    // Step 0: the state at t = 0 (boundary values at t = 0, usually the unloaded body).
    const Solid::StepResult r = solid.solve(0.0, dt);
    FE2DEM_CHECK(r.converged, deck.file << ": the initial state (t = 0) does not converge ("
                                        << r.reason << ")");
    solid.accept();
    record(0, 0.0, 0.0, r.iterations);
    fields->write(solid, 0.0);
    next_output = sc.output_interval;
  }
  while (t < sc.end_time - eps_t) {
    double dt_try = std::min(dt, sc.end_time - t);
    if (sc.output_interval > 0 && t + dt_try > next_output + eps_t) dt_try = next_output - t;
    int attempt = 0;
    Solid::StepResult r;
    for (;;) {
      ++attempts;
      r = solid.solve(t + dt_try, dt_try);
      if (newton)
        for (std::size_t k = 0; k < r.residual_norms.size(); ++k)
          newton->row({double(steps + 1), double(attempt), t + dt_try, dt_try, double(k),
                       r.residual_norms[k]});
      if (r.converged) {
        // A unilateral platen the body now pulls on is released and the step solved again.
        bool released = false;
        const std::vector<Vec3> reac = solid.reactions();
        for (std::size_t b = 0; b < deck.boundary.size(); ++b)
          if (solid.pulls(b, reac[b])) {
            solid.release(b);
            released = true;
            if (log)
              *log << "[macro] t = " << t + dt_try << ": boundary '" << deck.boundary[b].name
                   << "' released (the body no longer pushes on it)" << std::endl;
          }
        if (!released) break;
        solid.reject();
        continue;
      }
      solid.reject();
      ++cutbacks;
      ++attempt;
      if (log)
        *log << "[macro] step " << steps + 1 << " at t = " << t + dt_try << ": " << r.reason
             << " after " << r.iterations << " iterations; cut back to dt = " << dt_try / 2
             << std::endl;
      dt_try /= 2;
      if (dt_try < sc.dt_min) {
        if (curve) curve->flush();
        if (newton) newton->flush();
        FE2DEM_FAIL(deck.file << ": step " << steps + 1 << " at t = " << t
                              << " does not converge with dt >= dt_min = " << sc.dt_min
                              << " (last: " << r.reason << "); partial outputs in " << staging);
      }
    }
    solid.accept();
    t += dt_try;
    ++steps;
    total_iterations += r.iterations;
    max_step_iterations = std::max(max_step_iterations, r.iterations);
    record(steps, t, dt_try, r.iterations);
    if (sc.output_interval <= 0 || t >= next_output - eps_t || t >= sc.end_time - eps_t) {
      fields->write(solid, t);
      while (sc.output_interval > 0 && next_output <= t + eps_t) next_output += sc.output_interval;
    }
    if (attempt == 0 && r.iterations <= sc.easy_iterations) dt = std::min(dt_try * sc.grow, sc.dt_max);
    else dt = dt_try;
    if (sc.checkpoint_every > 0 && steps % sc.checkpoint_every == 0) {
      std::ostringstream name;
      name << "checkpoint_" << std::setw(6) << std::setfill('0') << steps << ".h5";
      checkpoint(name.str());
    }
    if (log && (steps % 10 == 0 || t >= sc.end_time - eps_t))
      *log << "[macro] step " << steps << "  t = " << std::setprecision(4) << t << "  dt = " << dt_try
           << "  iterations " << r.iterations << "  p = " << last["p_Pa"].get<double>()
           << " Pa  q = " << last["q_Pa"].get<double>() << " Pa" << std::endl;
  }

  checkpoint("final.h5");
  const double wall = seconds_since(t_start);
  // Per rank: material-point time (the load balance of the trials) and assembly time.
  double material = solid.material_seconds(), material_max = material, material_min = material;
  double assembly = solid.assembly_seconds(), assembly_max = assembly;
  MPI_Allreduce(MPI_IN_PLACE, &material_max, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(MPI_IN_PLACE, &material_min, 1, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(MPI_IN_PLACE, &assembly_max, 1, MPI_DOUBLE, MPI_MAX, comm);
  nlohmann::json summary = {
      {"command", "macro"},
      {"deck", deck.echo},
      {"mesh",
       {{"cells", solid.global_cells()}, {"dofs", solid.global_dofs()}, {"dim", dim}, {"ranks", size}}},
      {"linear_solver", solid.linear_solver()},
      {"steps",
       {{"accepted", steps},
        {"attempts", attempts},
        {"cutbacks", cutbacks},
        {"newton_iterations", total_iterations},
        {"max_iterations_per_step", max_step_iterations}}},
      {"final", last},
      {"peak_compressive_stress_Pa", peak_compression},
      {"timing_s",
       {{"wall", wall},
        {"material_rank0", material},
        {"material_max_rank", material_max},
        {"material_min_rank", material_min},
        {"assembly_rank0", assembly},
        {"assembly_max_rank", assembly_max},
        {"snes_rank0", solid.solve_seconds()},
        {"residual_evaluations", solid.residual_evaluations()},
        {"jacobian_evaluations", solid.jacobian_evaluations()},
        {"linear_iterations", solid.linear_iterations()}}}};
  if (const nlohmann::json m = deck.material->summary(prototypes, comm); m.is_object()) summary.update(m);
  if (rank == 0) {
    curve.reset();
    newton.reset();
    fields.reset();
    write_json(stage_dir / "summary.json", summary);
    out->commit();
    if (log) *log << "[macro] " << steps << " steps, " << total_iterations << " Newton iterations, "
                  << cutbacks << " cut-backs, " << std::setprecision(3) << wall << " s; outputs in "
                  << opt.out.string() << std::endl;
  }
  fields.reset();
  return summary;
}

}  // namespace fe2dem
