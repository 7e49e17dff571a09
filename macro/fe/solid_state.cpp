// SPDX-License-Identifier: MIT
// Solid: the committed state in a checkpoint (displacements in PETSc's global order, the
// predictor's step, released boundaries, every material point packed in rank order).
#include <algorithm>

#include "base/error.h"
#include "macro/fe/gather.h"
#include "macro/fe/petsc_check.h"
#include "macro/fe/solid.h"

namespace fe2dem {

void Solid::save_state(H5Group* g) const {
  int size;
  MPI_Comm_size(comm_, &size);
  // Displacements (committed and the one before, for the predictor) in PETSc's order.
  VecScatter sc;
  Vec X0;
  FE2DEM_PETSC(VecScatterCreateToZero(Xn_, &sc, &X0));
  for (const auto& [name, v] : {std::pair{"displacement", Xn_}, std::pair{"previous_displacement", Xprev_}}) {
    FE2DEM_PETSC(VecScatterBegin(sc, v, X0, INSERT_VALUES, SCATTER_FORWARD));
    FE2DEM_PETSC(VecScatterEnd(sc, v, X0, INSERT_VALUES, SCATTER_FORWARD));
    if (!g) continue;
    PetscInt n;
    const PetscScalar* a;
    FE2DEM_PETSC(VecGetLocalSize(X0, &n));
    FE2DEM_PETSC(VecGetArrayRead(X0, &a));
    g->write(name, std::vector<double>(a, a + n));
    FE2DEM_PETSC(VecRestoreArrayRead(X0, &a));
  }
  if (g) {
    g->write_scalar("last_dt", dt_last_);
    g->write_scalar("ranks", std::int64_t(size));
    g->write_scalar("cells", std::int64_t(mesh_->global_cells()));
    const std::vector<char>& released = bnd_->released_flags();
    g->write("released", std::vector<std::int64_t>(released.begin(), released.end()));
  }
  FE2DEM_PETSC(VecScatterDestroy(&sc));
  FE2DEM_PETSC(VecDestroy(&X0));
  // Material points, packed one after the other (their sizes may differ), in rank order.
  std::vector<double> st;
  for (const auto& m : integrator_->material_points()) m->pack(st);
  std::vector<std::int64_t> counts;
  const std::vector<double> all = gather(st, comm_, &counts);
  if (g) {
    g->write("material_state", all);
    g->write("material_counts", counts);
  }
  if (drum_) {
    std::vector<double> ds;
    drum_->pack(ds);
    std::vector<std::int64_t> dcounts;
    const std::vector<double> dall = gather(ds, comm_, &dcounts);
    if (g) {
      g->write("drum_state", dall);
      g->write("drum_counts", dcounts);
    }
  }
}

void Solid::load_state(const H5Group* g) {
  int size;
  MPI_Comm_size(comm_, &size);
  std::int64_t meta[2] = {0, 0};
  if (g) {
    meta[0] = g->read_int("ranks");
    meta[1] = g->read_int("cells");
  }
  MPI_Bcast(meta, 2, MPI_INT64_T, 0, comm_);
  FE2DEM_CHECK(meta[0] == size, "the checkpoint was written by " << meta[0] << " ranks; restart it on "
                                                                 << meta[0] << " (mpirun -np " << meta[0] << ")");
  FE2DEM_CHECK(meta[1] == mesh_->global_cells(),
               "the checkpoint has " << meta[1] << " cells, the deck's mesh " << mesh_->global_cells());
  VecScatter sc;
  Vec X0;
  FE2DEM_PETSC(VecScatterCreateToZero(Xn_, &sc, &X0));
  for (const auto& [name, v] : {std::pair{"displacement", Xn_}, std::pair{"previous_displacement", Xprev_}}) {
    if (g) {
      const std::vector<double> u = g->read_doubles(name);
      PetscInt n;
      FE2DEM_PETSC(VecGetLocalSize(X0, &n));
      FE2DEM_CHECK(PetscInt(u.size()) == n, "checkpoint " << name << " has " << u.size() << " values, expected " << n);
      PetscScalar* a;
      FE2DEM_PETSC(VecGetArray(X0, &a));
      std::copy(u.begin(), u.end(), a);
      FE2DEM_PETSC(VecRestoreArray(X0, &a));
    }
    FE2DEM_PETSC(VecScatterBegin(sc, X0, v, INSERT_VALUES, SCATTER_REVERSE));
    FE2DEM_PETSC(VecScatterEnd(sc, X0, v, INSERT_VALUES, SCATTER_REVERSE));
  }
  double last_dt = g ? g->read_double("last_dt") : 0.0;
  MPI_Bcast(&last_dt, 1, MPI_DOUBLE, 0, comm_);
  dt_last_ = last_dt;
  FE2DEM_PETSC(VecScatterDestroy(&sc));
  FE2DEM_PETSC(VecDestroy(&X0));
  FE2DEM_PETSC(VecCopy(Xn_, X_));
  // Rank 0 reads; the count travels first, so that a mismatch stops every rank.
  std::vector<std::int64_t> rel;
  if (g) rel = g->read_ints("released");
  std::int64_t nb = std::int64_t(rel.size());
  MPI_Bcast(&nb, 1, MPI_INT64_T, 0, comm_);
  FE2DEM_CHECK(nb == std::int64_t(bnd_->size()), "checkpoint has " << nb << " boundaries, the deck " << bnd_->size());
  rel.resize(bnd_->size());
  MPI_Bcast(rel.data(), static_cast<int>(rel.size()), MPI_INT64_T, 0, comm_);
  std::vector<char> flags(rel.size());
  for (std::size_t b = 0; b < rel.size(); ++b) flags[b] = rel[b] != 0;
  bnd_->set_released(flags);
  std::vector<double> all;
  std::vector<std::int64_t> counts;
  if (g) {
    all = g->read_doubles("material_state");
    counts = g->read_ints("material_counts");
  }
  const std::vector<double> st = scatter(all, counts, comm_);
  const double* in = st.data();
  const double* end = st.data() + st.size();
  auto& mp = integrator_->material_points();
  for (auto& m : mp) in = m->unpack(in, end);
  FE2DEM_CHECK(in == end, "checkpoint material state has " << st.size() << " values on this rank, "
                              << (end - in) << " more than its " << mp.size() << " material points read");
  if (drum_) {
    std::vector<double> dall;
    std::vector<std::int64_t> dcounts;
    if (g) {
      FE2DEM_CHECK(g->has("drum_state"), "the checkpoint has no drum state, the deck has a drum");
      dall = g->read_doubles("drum_state");
      dcounts = g->read_ints("drum_counts");
    }
    const std::vector<double> ds = scatter(dall, dcounts, comm_);
    drum_->unpack(ds.data(), ds.data() + ds.size());
  }
  cache_ok_ = false;
}

}  // namespace fe2dem
