// SPDX-License-Identifier: MIT
#include "base/hdf5_file.h"

#include "base/error.h"

namespace fe2dem {

namespace {
struct Silence {  // HDF5 prints its own error stack otherwise; we report our own.
  Silence() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const Silence silence;

template <class T>
hid_t h5_type();
template <>
hid_t h5_type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t h5_type<std::int64_t>() { return H5T_NATIVE_INT64; }

template <class T>
void write_array(hid_t loc, const std::string& where, const std::string& name,
                 const std::vector<T>& v, std::size_t cols) {
  FE2DEM_CHECK(cols > 0 && v.size() % cols == 0, where << ": size " << v.size()
                                                        << " is not a multiple of " << cols);
  hsize_t dims[2] = {v.size() / cols, cols};
  const int rank = cols == 1 ? 1 : 2;
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t set = H5Dcreate2(loc, name.c_str(), h5_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT);
  FE2DEM_CHECK(set >= 0, where << ": cannot create dataset");
  herr_t st = 0;
  if (!v.empty()) st = H5Dwrite(set, h5_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(set);
  H5Sclose(space);
  FE2DEM_CHECK(st >= 0, where << ": cannot write dataset");
}

template <class T>
std::vector<T> read_array(hid_t loc, const std::string& where, const std::string& name,
                          std::size_t cols) {
  const hid_t set = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
  FE2DEM_CHECK(set >= 0, where << ": dataset missing");
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_ndims(space);
  H5Sget_simple_extent_dims(space, dims, nullptr);
  H5Sclose(space);
  const std::size_t got_cols = rank == 2 ? dims[1] : 1;
  if (got_cols != cols) {
    H5Dclose(set);
    FE2DEM_FAIL(where << ": expected " << cols << " columns, found " << got_cols);
  }
  std::vector<T> v(static_cast<std::size_t>(dims[0]) * got_cols);
  herr_t st = 0;
  if (!v.empty()) st = H5Dread(set, h5_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(set);
  FE2DEM_CHECK(st >= 0, where << ": cannot read dataset");
  return v;
}
}  // namespace

H5File::H5File(const std::string& path, Mode mode) : path_(path) {
  id_ = mode == Mode::Create ? H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)
                             : H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  FE2DEM_CHECK(id_ >= 0, "cannot " << (mode == Mode::Create ? "create" : "open")
                                   << " HDF5 file '" << path << "'");
}

H5File::~H5File() {
  if (id_ >= 0) H5Fclose(id_);
}

H5Group H5File::root() { return H5Group(id_, path_, "", false); }

H5Group::H5Group(hid_t id, std::string file, std::string name, bool owned)
    : id_(id), file_(std::move(file)), name_(std::move(name)), owned_(owned) {}

H5Group::~H5Group() {
  if (owned_ && id_ >= 0) H5Gclose(id_);
}

H5Group::H5Group(H5Group&& o) noexcept
    : id_(o.id_), file_(std::move(o.file_)), name_(std::move(o.name_)), owned_(o.owned_) {
  o.owned_ = false;
}

std::string H5Group::where(const std::string& name) const {
  return file_ + ":" + name_ + "/" + name;
}

H5Group H5Group::create_group(const std::string& name) {
  const hid_t g = H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  FE2DEM_CHECK(g >= 0, where(name) << ": cannot create group");
  return H5Group(g, file_, name_ + "/" + name, true);
}

H5Group H5Group::open_group(const std::string& name) const {
  const hid_t g = H5Gopen2(id_, name.c_str(), H5P_DEFAULT);
  FE2DEM_CHECK(g >= 0, where(name) << ": group missing (not a fe2dem file of this kind?)");
  return H5Group(g, file_, name_ + "/" + name, true);
}

bool H5Group::has(const std::string& name) const {
  return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> H5Group::children() const {
  std::vector<std::string> names;
  const auto add = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->push_back(name);
    return 0;
  };
  FE2DEM_CHECK(H5Literate(id_, H5_INDEX_NAME, H5_ITER_INC, nullptr, add, &names) >= 0,
               where("") << ": cannot list the group");
  return names;
}

void H5Group::copy_from(const H5Group& from, const std::string& name) {
  FE2DEM_CHECK(H5Ocopy(from.id_, name.c_str(), id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT) >= 0,
               from.where(name) << ": cannot copy it to " << where(name));
}

void H5Group::write(const std::string& name, const std::vector<double>& v, std::size_t cols) {
  write_array(id_, where(name), name, v, cols);
}
void H5Group::write(const std::string& name, const std::vector<std::int64_t>& v,
                    std::size_t cols) {
  write_array(id_, where(name), name, v, cols);
}
void H5Group::write_scalar(const std::string& name, double v) { write(name, std::vector<double>{v}); }
void H5Group::write_scalar(const std::string& name, std::int64_t v) {
  write(name, std::vector<std::int64_t>{v});
}

void H5Group::write_string(const std::string& name, const std::string& v) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, v.empty() ? 1 : v.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t set = H5Dcreate2(id_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = set >= 0 ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.empty() ? "" : v.data()) : -1;
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  H5Tclose(type);
  FE2DEM_CHECK(st >= 0, where(name) << ": cannot write string");
}

std::vector<double> H5Group::read_doubles(const std::string& name, std::size_t cols) const {
  return read_array<double>(id_, where(name), name, cols);
}
std::vector<std::int64_t> H5Group::read_ints(const std::string& name, std::size_t cols) const {
  return read_array<std::int64_t>(id_, where(name), name, cols);
}
double H5Group::read_double(const std::string& name) const {
  const auto v = read_doubles(name);
  FE2DEM_CHECK(v.size() == 1, where(name) << ": expected one value");
  return v[0];
}
std::int64_t H5Group::read_int(const std::string& name) const {
  const auto v = read_ints(name);
  FE2DEM_CHECK(v.size() == 1, where(name) << ": expected one value");
  return v[0];
}
std::string H5Group::read_string(const std::string& name) const {
  const hid_t set = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
  FE2DEM_CHECK(set >= 0, where(name) << ": dataset missing");
  const hid_t type = H5Dget_type(set);
  const std::size_t n = H5Tget_size(type);
  std::string v(n, '\0');
  const herr_t st = H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Tclose(type);
  H5Dclose(set);
  FE2DEM_CHECK(st >= 0, where(name) << ": cannot read string");
  while (!v.empty() && v.back() == '\0') v.pop_back();
  return v;
}

}  // namespace fe2dem
