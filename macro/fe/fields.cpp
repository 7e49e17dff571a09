// SPDX-License-Identifier: MIT
#include "macro/fe/fields.h"

#include <iomanip>
#include <sstream>

#include "macro/fe/gather.h"
#include "macro/fe/petsc_check.h"
#include "base/error.h"
#include "base/hdf5_file.h"
#include "base/output.h"

namespace fe2dem {

namespace fs = std::filesystem;

namespace {

/// Owned nodes of the solid: global node id and the local vertex point.
void owned_nodes(const Solid& s, std::vector<std::int64_t>& ids, std::vector<PetscInt>& points) {
  PetscSection gsec;
  FE2DEM_PETSC(DMGetGlobalSection(s.dm(), &gsec));
  PetscInt vs, ve;
  FE2DEM_PETSC(DMPlexGetDepthStratum(s.dm(), 0, &vs, &ve));
  for (PetscInt v = vs; v < ve; ++v) {
    PetscInt off;
    FE2DEM_PETSC(PetscSectionGetOffset(gsec, v, &off));
    if (off < 0) continue;
    ids.push_back(off / s.dim());
    points.push_back(v);
  }
}

/// Values of rank-0-gathered per-node data put in node-id order.
std::vector<double> by_id(const std::vector<std::int64_t>& ids, const std::vector<double>& v,
                          long nodes, int cols) {
  std::vector<double> out(static_cast<std::size_t>(nodes * cols), 0.0);
  for (std::size_t k = 0; k < ids.size(); ++k)
    for (int c = 0; c < cols; ++c) out[ids[k] * cols + c] = v[k * cols + c];
  return out;
}

}  // namespace

FieldWriter::FieldWriter(const Solid& s, const fs::path& h5, const fs::path& xdmf,
                         std::optional<double> nu0, MPI_Comm comm, bool linearised_fraction)
    : h5_(h5), xdmf_(xdmf), nu0_(nu0), linearised_(linearised_fraction), comm_(comm), dim_(s.dim()),
      nodes_per_cell_(s.nodes_per_cell()) {
  MPI_Comm_rank(comm_, &rank_);
  nodes_ = s.global_dofs() / dim_;
  cells_ = s.global_cells();
  // Mesh: coordinates of owned nodes, connectivity of local cells in VTK order.
  std::vector<std::int64_t> ids;
  std::vector<PetscInt> points;
  owned_nodes(s, ids, points);
  PetscSection gsec;
  FE2DEM_PETSC(DMGetGlobalSection(s.dm(), &gsec));
  std::vector<double> xyz;
  {
    const VertexCoordinates coords(s.dm());
    for (PetscInt v : points)
      for (int i = 0; i < 3; ++i) xyz.push_back(i < dim_ ? coords(v)[i] : 0.0);
  }
  const auto& ref = ReferenceElement::get(dim_);
  std::vector<std::int64_t> conn;
  const auto& cv = s.cell_vertices();
  for (int c = 0; c < s.local_cells(); ++c)
    for (int a : ref.vtk_order) {
      PetscInt off;
      FE2DEM_PETSC(PetscSectionGetOffset(gsec, cv[c * nodes_per_cell_ + a], &off));
      conn.push_back((off >= 0 ? off : -(off + 1)) / dim_);
    }
  const std::vector<std::int64_t> all_ids = gather(ids, comm_);
  const std::vector<double> all_xyz = gather(xyz, comm_);
  const std::vector<std::int64_t> all_conn = gather(conn, comm_);
  if (rank_ == 0) {
    file_ = std::make_unique<H5File>(h5_.string(), H5File::Mode::Create);
    H5Group m = file_->root().create_group("mesh");
    m.write("coordinates", by_id(all_ids, all_xyz, nodes_, 3), 3);
    m.write("topology", all_conn, static_cast<std::size_t>(nodes_per_cell_));
  }
}

FieldWriter::~FieldWriter() = default;

void FieldWriter::write(const Solid& s, double time) {
  std::vector<std::int64_t> ids;
  std::vector<PetscInt> points;
  owned_nodes(s, ids, points);
  PetscSection gsec;
  FE2DEM_PETSC(DMGetGlobalSection(s.dm(), &gsec));
  PetscInt rstart, rend;
  FE2DEM_PETSC(VecGetOwnershipRange(s.solution(), &rstart, &rend));
  const PetscScalar* xa;
  FE2DEM_PETSC(VecGetArrayRead(s.solution(), &xa));
  std::vector<double> u;
  for (PetscInt v : points) {
    PetscInt off;
    FE2DEM_PETSC(PetscSectionGetOffset(gsec, v, &off));
    for (int i = 0; i < 3; ++i) u.push_back(i < dim_ ? xa[off - rstart + i] : 0.0);
  }
  FE2DEM_PETSC(VecRestoreArrayRead(s.solution(), &xa));
  const Solid::CellFields f = s.cell_fields();
  std::vector<double> nu;
  if (nu0_)
    for (double e : f.eps_vol) nu.push_back(*nu0_ / (1 - e));
  const auto all_ids = gather(ids, comm_);
  const auto all_u = gather(u, comm_);
  const auto sigma = gather(f.sigma, comm_), p = gather(f.p, comm_), q = gather(f.q, comm_),
             ev = gather(f.eps_vol, comm_), evp = gather(f.eps_vol_plastic, comm_),
             all_nu = gather(nu, comm_), lin = gather(f.linearised_fraction, comm_);
  if (rank_ != 0) return;
  std::ostringstream name;
  name << "step_" << std::setw(5) << std::setfill('0') << times_.size();
  H5Group g = file_->root().create_group(name.str());
  g.write_scalar("time", time);
  g.write("displacement", by_id(all_ids, all_u, nodes_, 3), 3);
  g.write("stress", sigma, 6);
  g.write("p", p);
  g.write("q", q);
  g.write("eps_vol", ev);
  g.write("eps_vol_plastic", evp);
  if (nu0_) g.write("volume_fraction", all_nu);
  if (linearised_) g.write("linearised_fraction", lin);
  file_->flush();
  times_.push_back(time);
  write_xdmf();
}

int FieldWriter::carry_over(const fs::path& previous, double last_time, std::string& why) {
  if (rank_ != 0) return 0;
  if (!fs::exists(previous)) {
    why = previous.string() + " does not exist";
    return 0;
  }
  std::vector<std::string> names;
  std::vector<double> times;
  try {
    H5File from(previous.string(), H5File::Mode::Read);
    H5Group src = from.root();
    FE2DEM_CHECK(src.open_group("mesh").read_doubles("coordinates", 3).size() == std::size_t(3 * nodes_),
                 previous.string() << ": another mesh");
    for (const std::string& name : src.children()) {  // step_NNNNN: name order is output order
      if (name.rfind("step_", 0) != 0) continue;
      const double t = src.open_group(name).read_double("time");
      if (t > last_time * (1 + 1e-12)) break;
      names.push_back(name);
      times.push_back(t);
    }
    for (const std::string& name : names) file_->root().copy_from(src, name);
  } catch (const Error& e) {
    why = e.what();
    return 0;
  }
  file_->flush();
  times_.insert(times_.begin(), times.begin(), times.end());
  write_xdmf();
  return static_cast<int>(times.size());
}

void FieldWriter::write_xdmf() const {
  const std::string h5name = h5_.filename().string();
  const auto item = [&](const std::string& path, long n, int cols, const char* type) {
    return xdmf_data_item(h5name, path, static_cast<std::size_t>(n), cols, type);
  };
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"macro\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < times_.size(); ++k) {
    std::ostringstream gname;
    gname << "step_" << std::setw(5) << std::setfill('0') << k;
    const std::string gn = gname.str();
    x << "   <Grid Name=\"" << gn << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << std::setprecision(12) << times_[k] << "\"/>\n"
      << "    <Topology TopologyType=\"" << (dim_ == 3 ? "Hexahedron" : "Quadrilateral")
      << "\" NumberOfElements=\"" << cells_ << "\">"
      << item("mesh/topology", cells_, nodes_per_cell_, "Int") << "</Topology>\n"
      << "    <Geometry GeometryType=\"XYZ\">" << item("mesh/coordinates", nodes_, 3, "Float")
      << "</Geometry>\n"
      << "    <Attribute Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\">"
      << item(gn + "/displacement", nodes_, 3, "Float") << "</Attribute>\n"
      << "    <Attribute Name=\"stress\" AttributeType=\"Tensor6\" Center=\"Cell\">"
      << item(gn + "/stress", cells_, 6, "Float") << "</Attribute>\n";
    std::vector<std::string> scalars = {"p", "q", "eps_vol", "eps_vol_plastic"};
    if (nu0_) scalars.push_back("volume_fraction");
    if (linearised_) scalars.push_back("linearised_fraction");
    for (const std::string& s : scalars)
      x << "    <Attribute Name=\"" << s << "\" AttributeType=\"Scalar\" Center=\"Cell\">"
        << item(gn + "/" + s, cells_, 1, "Float") << "</Attribute>\n";
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_text_atomically(xdmf_, x.str());
}

}  // namespace fe2dem
