// SPDX-License-Identifier: MIT
#pragma once
// Rank-0 gathers and scatters of per-rank arrays (output and checkpoint files are written
// by rank 0), and the gather onto every rank.
#include <mpi.h>

#include <cstdint>
#include <type_traits>
#include <vector>

namespace fe2dem {

template <class T>
MPI_Datatype mpi_type() {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, std::int64_t>);
  return std::is_same_v<T, double> ? MPI_DOUBLE : MPI_INT64_T;
}

/// Concatenation of every rank's `v` on rank 0 (empty elsewhere); `counts` (rank 0) gets
/// each rank's length when given.
template <class T>
std::vector<T> gather(const std::vector<T>& v, MPI_Comm comm, std::vector<std::int64_t>* counts = nullptr) {
  int size, rank;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  int n = static_cast<int>(v.size());
  std::vector<int> c(size), displs(size, 0);
  MPI_Gather(&n, 1, MPI_INT, c.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) {
    displs[r] = total;
    total += c[r];
  }
  std::vector<T> out(rank == 0 ? total : 0);
  MPI_Gatherv(v.data(), n, mpi_type<T>(), out.data(), c.data(), displs.data(), mpi_type<T>(), 0, comm);
  if (counts && rank == 0) counts->assign(c.begin(), c.end());
  return out;
}

/// Concatenation of every rank's `v` (rank order) on every rank.
template <class T>
std::vector<T> all_gather(const std::vector<T>& v, MPI_Comm comm) {
  int size;
  MPI_Comm_size(comm, &size);
  int n = static_cast<int>(v.size());
  std::vector<int> c(size), displs(size, 0);
  MPI_Allgather(&n, 1, MPI_INT, c.data(), 1, MPI_INT, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) {
    displs[r] = total;
    total += c[r];
  }
  std::vector<T> out(static_cast<std::size_t>(total));
  MPI_Allgatherv(v.data(), n, mpi_type<T>(), out.data(), c.data(), displs.data(), mpi_type<T>(), comm);
  return out;
}

/// The inverse of gather: rank r receives counts[r] values of `all` (given on rank 0).
template <class T>
std::vector<T> scatter(const std::vector<T>& all, const std::vector<std::int64_t>& counts, MPI_Comm comm) {
  int size, rank;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  std::vector<int> c(size), displs(size, 0);
  if (rank == 0) {
    int total = 0;
    for (int r = 0; r < size; ++r) {
      c[r] = static_cast<int>(counts[r]);
      displs[r] = total;
      total += c[r];
    }
  }
  int n = 0;
  MPI_Scatter(c.data(), 1, MPI_INT, &n, 1, MPI_INT, 0, comm);
  std::vector<T> out(static_cast<std::size_t>(n));
  MPI_Scatterv(all.data(), c.data(), displs.data(), mpi_type<T>(), out.data(), n, mpi_type<T>(), 0, comm);
  return out;
}

}  // namespace fe2dem
