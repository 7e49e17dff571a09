// SPDX-License-Identifier: MIT
#pragma once
// Run outputs. Everything is first written into a staging folder inside DIR and moved
// into DIR only when the run succeeds, so a failed run never overwrites earlier results
// (its partial outputs stay in the staging folder, whose path is reported).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fe2dem {

class OutputDir {
 public:
  explicit OutputDir(const std::filesystem::path& dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path of an output file (inside the staging folder until commit()).
  std::filesystem::path path(const std::string& name) const { return staging_ / name; }
  const std::filesystem::path& dir() const { return dir_; }
  const std::filesystem::path& staging() const { return staging_; }
  /// Moves every staged file into DIR (replacing files of the same name), then removes the
  /// staging folders of runs into DIR whose process is gone (killed runs).
  void commit();

 private:
  std::filesystem::path dir_, staging_;
  bool committed_ = false;
};

/// A CSV time series with a fixed header.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns);
  ~CsvWriter();
  void row(const std::vector<double>& values);
  void flush();

 private:
  std::FILE* f_ = nullptr;
  std::size_t n_ = 0;
  std::string path_;
};

/// The fields of one CSV line (plain commas, no quoting: the files fe2dem reads and writes).
std::vector<std::string> split_csv_line(const std::string& line);

/// Writes JSON atomically (temporary file, then rename).
void write_json(const std::filesystem::path& path, const nlohmann::json& j);
/// An XDMF DataItem naming dataset `path` of HDF5 file `h5name`: n rows of `cols` values
/// (cols = 1: a vector), NumberType `type` ("Float" or "Int"), 8-byte precision.
std::string xdmf_data_item(const std::string& h5name, const std::string& path, std::size_t n,
                           int cols, const char* type);

/// Writes a text file atomically (temporary file, then rename).
void write_text_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace fe2dem
