// SPDX-License-Identifier: MIT
#include "base/output.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <unistd.h>

#include "base/error.h"

namespace fe2dem {

namespace fs = std::filesystem;

OutputDir::OutputDir(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  FE2DEM_CHECK(!ec && fs::is_directory(dir_), "cannot create output folder '" << dir_.string()
                                                                             << "': " << ec.message());
  std::ostringstream name;
  name << ".partial-" << ::getpid() << "-"
       << std::chrono::system_clock::now().time_since_epoch().count();
  staging_ = dir_ / name.str();
  fs::create_directories(staging_, ec);
  FE2DEM_CHECK(!ec, "cannot create staging folder '" << staging_.string() << "'");
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    if (fs::is_empty(staging_, ec)) fs::remove(staging_, ec);
  }
}

void OutputDir::commit() {
  for (const auto& e : fs::directory_iterator(staging_)) {
    const fs::path target = dir_ / e.path().filename();
    std::error_code ec;
    // rename() replaces a file but not a non-empty folder: a folder is replaced whole.
    if (fs::is_directory(target) || fs::is_directory(e.path())) fs::remove_all(target, ec);
    fs::rename(e.path(), target, ec);
    FE2DEM_CHECK(!ec, "cannot move '" << e.path().string() << "' to '" << target.string()
                                      << "': " << ec.message());
  }
  fs::remove(staging_);
  committed_ = true;
  // The staging folders of runs that were killed (their process is gone) are no record of
  // anything once this run has written DIR: a restarted run's folder reads as if the run
  // had never stopped.
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".partial-", 0) != 0 || !e.is_directory()) continue;
    const long pid = std::strtol(name.c_str() + 9, nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
  }
}

CsvWriter::CsvWriter(const fs::path& path, const std::vector<std::string>& columns)
    : n_(columns.size()), path_(path.string()) {
  f_ = std::fopen(path_.c_str(), "w");
  FE2DEM_CHECK(f_, "cannot write '" << path_ << "'");
  for (std::size_t i = 0; i < columns.size(); ++i)
    std::fprintf(f_, "%s%s", i ? "," : "", columns[i].c_str());
  std::fprintf(f_, "\n");
}

CsvWriter::~CsvWriter() {
  if (f_) std::fclose(f_);
}

void CsvWriter::row(const std::vector<double>& values) {
  FE2DEM_ASSERT(values.size() == n_, "CSV row of " << values.size() << " values, header has " << n_);
  for (std::size_t i = 0; i < values.size(); ++i) std::fprintf(f_, "%s%.12g", i ? "," : "", values[i]);
  std::fprintf(f_, "\n");
}

void CsvWriter::flush() { std::fflush(f_); }

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

void write_json(const fs::path& path, const nlohmann::json& j) {
  write_text_atomically(path, j.dump(2) + "\n");
}

std::string xdmf_data_item(const std::string& h5name, const std::string& path, std::size_t n,
                           int cols, const char* type) {
  std::ostringstream o;
  o << "<DataItem Dimensions=\"" << n;
  if (cols > 1) o << " " << cols;
  o << "\" NumberType=\"" << type << "\" Precision=\"8\" Format=\"HDF\">" << h5name << ":/"
    << path << "</DataItem>";
  return o.str();
}

void write_text_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    FE2DEM_CHECK(f, "cannot write '" << tmp.string() << "'");
    f << text;
    FE2DEM_CHECK(f.flush(), "cannot write '" << tmp.string() << "'");
  }
  fs::rename(tmp, path);
}

}  // namespace fe2dem
