// SPDX-License-Identifier: MIT
#pragma once
// A thin RAII layer over the HDF5 C API: files, groups and contiguous datasets of doubles
// and integers with up to two dimensions. Errors throw fe2dem::Error naming the file and
// the dataset.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace fe2dem {

class H5Group;

class H5File {
 public:
  enum class Mode { Create, Read };
  H5File(const std::string& path, Mode mode);
  ~H5File();
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  H5Group root();
  void flush() { H5Fflush(id_, H5F_SCOPE_GLOBAL); }
  const std::string& path() const { return path_; }

 private:
  hid_t id_ = -1;
  std::string path_;
};

class H5Group {
 public:
  H5Group(hid_t id, std::string file, std::string name, bool owned);
  ~H5Group();
  H5Group(H5Group&& o) noexcept;
  H5Group(const H5Group&) = delete;
  H5Group& operator=(const H5Group&) = delete;

  H5Group create_group(const std::string& name);
  H5Group open_group(const std::string& name) const;
  bool has(const std::string& name) const;
  /// The names of the links in this group, in name order.
  std::vector<std::string> children() const;
  /// Copies `name` (a group with everything under it, or a dataset) from `from` to here.
  void copy_from(const H5Group& from, const std::string& name);

  /// Writes rows x cols values (cols = 1 for a vector).
  void write(const std::string& name, const std::vector<double>& v, std::size_t cols = 1);
  void write(const std::string& name, const std::vector<std::int64_t>& v, std::size_t cols = 1);
  void write_scalar(const std::string& name, double v);
  void write_scalar(const std::string& name, std::int64_t v);
  void write_string(const std::string& name, const std::string& v);

  std::vector<double> read_doubles(const std::string& name, std::size_t cols = 1) const;
  std::vector<std::int64_t> read_ints(const std::string& name, std::size_t cols = 1) const;
  double read_double(const std::string& name) const;
  std::int64_t read_int(const std::string& name) const;
  std::string read_string(const std::string& name) const;

 private:
  std::string where(const std::string& name) const;
  hid_t id_ = -1;
  std::string file_, name_;
  bool owned_ = false;
};

}  // namespace fe2dem
