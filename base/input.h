// SPDX-License-Identifier: MIT
#pragma once
// A validating reader over a YAML map. Every error names the file, line, key path, the
// value found and what was expected. Keys a reader never asked for are errors too
// ("unknown key"), listed with the keys that are valid there. Every value read (defaults
// included) is echoed into a JSON tree, so a run can record the deck as it understood it.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "base/types.h"
#include "base/units.h"

namespace fe2dem {

/// Bounds a number must respect; open or closed at each end.
struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0, 1e308, true, false}; }
  static Range non_negative() { return {0, 1e308, false, false}; }
  static Range open(double a, double b) { return {a, b, true, true}; }
  static Range at_least(double a) { return {a, 1e308, false, false}; }
  static Range any() { return {}; }
  bool contains(double x) const;
  std::string describe() const;
};

/// A value a program sets in an input, by key path ("a.b[2].c", as for --set): the value as
/// a YAML node built from typed values, so that nothing is formatted and parsed again by
/// the caller; it is then read and validated as if the file said it.
struct InputOverride {
  std::string path;
  YAML::Node value;
};

/// A restart continues the run that wrote `checkpoint` only with the deck that wrote it:
/// throws fe2dem::Error naming every key whose value differs between `saved` (the deck as
/// read, JSON text, stored in the checkpoint) and `now`, with both values, unless the key
/// is one of `may_differ` (controls that do not change the physics, e.g. an end time).
void check_restart_deck(const nlohmann::json& now, const std::string& saved, const std::string& checkpoint,
                        const std::vector<std::string>& may_differ);

/// Throws fe2dem::Error naming the file and both lines when a map of `n` (at any depth)
/// gives a key twice: YAML keeps both and a lookup finds the first, so the second (a block
/// appended at the end of a deck) would be silently ignored.
void refuse_duplicate_keys(const YAML::Node& n, const std::string& file);

class InputMap {
 public:
  /// Parses `file`, then applies overrides "a.b[2].c=VALUE" (VALUE is YAML; "a.b[N]=VALUE"
  /// with N the list's length appends an entry) and then the typed ones; throws
  /// fe2dem::Error on unreadable or malformed YAML or an override that does not fit.
  static InputMap load(const std::string& file, const std::vector<std::string>& overrides = {},
                       const std::vector<InputOverride>& typed = {});
  InputMap(YAML::Node node, std::string file, std::string path, nlohmann::json* echo);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;

  /// Sub-map (required / optional).
  InputMap map(const std::string& key);
  std::optional<InputMap> optional_map(const std::string& key);
  /// A list of maps.
  std::vector<InputMap> map_list(const std::string& key);

  /// Number converted to SI with the units in force; `fallback` is in input units.
  double number(const std::string& key, Dim d, Range r = Range::any());
  double number(const std::string& key, Dim d, Range r, double fallback);
  std::optional<double> optional_number(const std::string& key, Dim d, Range r = Range::any());
  long long integer(const std::string& key, long long lo, long long hi);
  long long integer(const std::string& key, long long lo, long long hi, long long fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  /// A list of strings.
  std::vector<std::string> strings(const std::string& key);
  /// One of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback);
  /// A list of exactly n numbers.
  std::vector<double> numbers(const std::string& key, std::size_t n, Dim d,
                              Range r = Range::any());
  /// A table: a non-empty list of rows of dims.size() numbers, column j of dimension dims[j].
  std::vector<std::vector<double>> rows(const std::string& key, const std::vector<Dim>& dims);
  /// Whether the value at `key` is a scalar (as opposed to a map or a list).
  bool is_scalar(const std::string& key) const;
  /// Whether `key` holds a list.
  bool is_list(const std::string& key) const;
  /// The file `key` names, a relative path taken from the folder of the file the key is
  /// in; refused naming the key and the path looked at when it cannot be opened (`what`:
  /// "CSV file", "sample file", ...).
  std::filesystem::path readable_file(const std::string& key, const std::string& what);
  /// A 3x3 matrix given as [[a,b,c],[d,e,f],[g,h,i]].
  Mat3 matrix(const std::string& key, Dim d);
  /// The name of the only key present among `keys` (error when none or several).
  std::string one_of(const std::vector<std::string>& keys);
  /// For an error about keys that are missing: "; the map has 'K', which is not a key
  /// here: misspelt?" where the map holds a key K spelt close to one of `keys`; else "".
  std::string misspelling_hint(const std::vector<std::string>& keys) const;

  /// The values read so far, in input units (defaults filled in).
  const nlohmann::json& echo() const { return *echo_; }
  /// Throws if the map holds keys nobody asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  [[noreturn]] void fail_here(const std::string& message) const;

  /// Sets the units of this map and of every map sharing its tree.
  void set_units(const Units& u) { *units_ = u; }
  const Units& units() const { return *units_; }

 private:
  YAML::Node child(const std::string& key) const;
  std::string where(const YAML::Node& n) const;
  std::string key_path(const std::string& key) const;
  double scalar_number(const YAML::Node& n, const std::string& key) const;

  YAML::Node node_;
  std::string file_, path_;
  nlohmann::json* echo_;
  std::shared_ptr<std::set<std::string>> asked_ = std::make_shared<std::set<std::string>>();
  std::shared_ptr<Units> units_ = std::make_shared<Units>();
  std::shared_ptr<nlohmann::json> root_echo_;  // owns the tree for maps made by load()
};

}  // namespace fe2dem
