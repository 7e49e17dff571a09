// SPDX-License-Identifier: MIT
#include "micro/io/snapshots.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "base/error.h"
#include "base/hdf5_file.h"
#include "base/output.h"
#include "micro/system.h"

namespace fe2dem {

namespace fs = std::filesystem;

struct SnapshotWriter::Impl {
  explicit Impl(const fs::path& p) : file(p.string(), H5File::Mode::Create), root(file.root()) {}
  H5File file;
  H5Group root;
};

SnapshotWriter::SnapshotWriter(const fs::path& h5, const fs::path& xdmf)
    : h5_(h5), xdmf_(xdmf), impl_(std::make_unique<Impl>(h5)) {}

SnapshotWriter::~SnapshotWriter() = default;

void SnapshotWriter::write(const System& s) {
  const Particles& P = s.particles;
  std::ostringstream gname;
  gname << "step_" << std::setw(10) << std::setfill('0') << s.step;
  H5Group g = impl_->root.create_group(gname.str());
  const auto flat3 = [](const std::vector<Vec3>& v) {
    std::vector<double> out;
    out.reserve(3 * v.size());
    for (const Vec3& x : v) out.insert(out.end(), {x[0], x[1], x[2]});
    return out;
  };
  g.write_scalar("time", s.time);
  g.write("position", flat3(P.x), 3);
  g.write("radius", P.radius);
  g.write("velocity", flat3(P.v), 3);
  g.write("angular_velocity", flat3(P.omega), 3);
  g.write("force", flat3(P.f), 3);
  // The particle's index: the polyvertex connectivity (without it ParaView's XDMF3 reader
  // gives the points no cells) and the id that follows a particle from frame to frame.
  std::vector<std::int64_t> id(P.size());
  for (std::size_t i = 0; i < id.size(); ++i) id[i] = static_cast<std::int64_t>(i);
  g.write("id", id, 1);

  // Contacts as segments from a centre to the (image) partner centre, or to the wall.
  std::vector<double> points, fn, delta, delta_rel;
  std::vector<std::int64_t> conn;
  std::int64_t k = 0;
  for (const ParticlePair& p : s.pairs()) {
    if (!p.touching) continue;
    const Vec3 a = P.x[p.i], b = P.x[p.i] - s.branch(p);
    points.insert(points.end(), {a[0], a[1], a[2], b[0], b[1], b[2]});
    conn.insert(conn.end(), {2 * k, 2 * k + 1});
    fn.push_back(p.fn);
    delta.push_back(p.delta);
    delta_rel.push_back(p.delta / s.particle_law.normal.delta_star(P.radius[p.i], P.radius[p.j]));
    ++k;
  }
  if (s.walls) {
    for (const WallPair& p : s.wall_pairs()) {
      if (!p.touching) continue;
      const Vec3 a = P.x[p.i], b = a + s.wall_lever(p);
      points.insert(points.end(), {a[0], a[1], a[2], b[0], b[1], b[2]});
      conn.insert(conn.end(), {2 * k, 2 * k + 1});
      fn.push_back(p.fn);
      delta.push_back(p.delta);
      delta_rel.push_back(p.delta / s.wall_law.normal.delta_star(P.radius[p.i], HUGE_VAL));
      ++k;
    }
  }
  g.write("contact_points", points, 3);
  g.write("contact_connectivity", conn, 2);
  g.write("contact_normal_force", fn);
  g.write("contact_overlap", delta);
  g.write("contact_overlap_over_delta_star", delta_rel);
  impl_->file.flush();  // ParaView can open the snapshots while the run goes on
  entries_.push_back({gname.str(), s.time, P.size(), static_cast<std::size_t>(k)});
  write_xdmf();
}

int SnapshotWriter::carry_over(const fs::path& previous, std::int64_t last_step, std::string& why) {
  if (!fs::exists(previous)) {
    why = previous.string() + " does not exist";
    return 0;
  }
  std::vector<Entry> copied;
  try {
    H5File from(previous.string(), H5File::Mode::Read);
    H5Group src = from.root();
    for (const std::string& name : src.children()) {  // step_NNNNNNNNNN: name order is step order
      if (name.rfind("step_", 0) != 0 || std::stoll(name.substr(5)) > last_step) continue;
      const H5Group g = src.open_group(name);
      copied.push_back({name, g.read_double("time"), g.read_doubles("radius").size(),
                        g.read_doubles("contact_normal_force").size()});
    }
    for (const Entry& e : copied) impl_->root.copy_from(src, e.group);
  } catch (const Error& e) {
    why = e.what();
    return 0;
  }
  impl_->file.flush();
  entries_.insert(entries_.begin(), copied.begin(), copied.end());
  write_xdmf();
  return static_cast<int>(copied.size());
}

void SnapshotWriter::write_xdmf() const {
  const std::string h5name = h5_.filename().string();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
  const auto item = [&](const std::string& path, std::size_t n, int cols, const char* type) {
    return xdmf_data_item(h5name, path, n, cols, type);
  };
  // A frame without contacts has no contact grid: both of ParaView's XDMF readers refuse an
  // empty topology, and show no contacts at a time the collection does not hold.
  const bool any_contacts =
      std::any_of(entries_.begin(), entries_.end(), [](const Entry& e) { return e.n_contacts > 0; });
  for (const char* which : {"particles", "contacts"}) {
    const bool particles = std::string(which) == "particles";
    if (!particles && !any_contacts) continue;
    x << "  <Grid Name=\"" << which << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const Entry& e : entries_) {
      if (!particles && e.n_contacts == 0) continue;
      x << "   <Grid Name=\"" << which << "_" << e.group << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << std::setprecision(12) << e.time << "\"/>\n";
      if (particles) {
        x << "    <Topology TopologyType=\"Polyvertex\" NodesPerElement=\"1\" NumberOfElements=\"" << e.n_particles
          << "\">" << item(e.group + "/id", e.n_particles, 1, "Int") << "</Topology>\n"
          << "    <Geometry GeometryType=\"XYZ\">" << item(e.group + "/position", e.n_particles, 3, "Float") << "</Geometry>\n"
          << "    <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">"
          << item(e.group + "/id", e.n_particles, 1, "Int") << "</Attribute>\n";
        for (auto [name, cols] : {std::pair{"radius", 1}, std::pair{"velocity", 3},
                                  std::pair{"angular_velocity", 3}, std::pair{"force", 3}})
          x << "    <Attribute Name=\"" << name << "\" AttributeType=\"" << (cols == 1 ? "Scalar" : "Vector")
            << "\" Center=\"Node\">" << item(e.group + "/" + name, e.n_particles, cols, "Float") << "</Attribute>\n";
      } else {
        x << "    <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << e.n_contacts << "\">"
          << item(e.group + "/contact_connectivity", e.n_contacts, 2, "Int") << "</Topology>\n"
          << "    <Geometry GeometryType=\"XYZ\">" << item(e.group + "/contact_points", 2 * e.n_contacts, 3, "Float") << "</Geometry>\n";
        for (const char* name : {"contact_normal_force", "contact_overlap", "contact_overlap_over_delta_star"})
          x << "    <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Cell\">"
            << item(e.group + "/" + name, e.n_contacts, 1, "Float") << "</Attribute>\n";
      }
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n";
  }
  x << " </Domain>\n</Xdmf>\n";
  write_text_atomically(xdmf_, x.str());
}

}  // namespace fe2dem
