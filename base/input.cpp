// SPDX-License-Identifier: MIT
#include "base/input.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "base/error.h"

namespace fe2dem {

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  std::ostringstream os;
  const bool has_lo = lo > -1e307, has_hi = hi < 1e307;
  if (has_lo && has_hi) {
    os << "a number in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  } else if (has_lo) {
    os << "a number " << (lo_open ? "> " : ">= ") << lo;
  } else if (has_hi) {
    os << "a number " << (hi_open ? "< " : "<= ") << hi;
  } else {
    os << "a finite number";
  }
  return os.str();
}

namespace {
// Sets root[path] = value for a dotted path with optional [index] parts; `spec` names the
// override in errors.
void set_value(YAML::Node root, const std::string& file, const std::string& path, const YAML::Node& value,
               const std::string& spec) {
  std::vector<std::pair<std::string, int>> parts;  // key, index (-1: none)
  std::size_t start = 0;
  while (start <= path.size()) {
    const auto dot = path.find('.', start);
    std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    int index = -1;
    if (const auto br = part.find('['); br != std::string::npos) {
      char* end = nullptr;
      index = static_cast<int>(std::strtol(part.c_str() + br + 1, &end, 10));
      if (end == part.c_str() + br + 1 || *end != ']' || index < 0)
        FE2DEM_FAIL("override '" << spec << "': '" << part << "' is not KEY[INDEX]");
      part = part.substr(0, br);
    }
    parts.emplace_back(part, index);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node cur = root;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const auto& [key, index] = parts[k];
    const bool last = k + 1 == parts.size();
    if (!cur.IsMap() || (!cur[key].IsDefined() && !(last && index < 0)))
      FE2DEM_FAIL("override '" << spec << "' for " << file << ": key '" << key
                               << "' does not exist in the deck (only the last key of a path may be new)");
    if (last && index < 0) {
      cur[key] = value;  // replaces or adds
      break;
    }
    YAML::Node next = cur[key];
    if (index >= 0) {
      const int size = next.IsSequence() ? static_cast<int>(next.size()) : -1;
      // The last key may name the entry after a list's last one: it is appended.
      if (index > size || (index == size && !last) || size < 0)
        FE2DEM_FAIL("override '" << spec << "': '" << key << "' has no entry [" << index << "]"
                                 << (size >= 0 ? " (it has " + std::to_string(size) + "; [" + std::to_string(size) +
                                                     "] as the last key appends one)"
                                               : std::string()));
      if (last) {
        if (index == size)
          next.push_back(value);
        else
          next[index] = value;
        break;
      }
      next.reset(next[index]);  // yaml-cpp: operator= would overwrite the referenced node
    }
    cur.reset(next);
  }
}

// Applies an override "KEY.PATH=VALUE" (VALUE is YAML).
void apply_override(YAML::Node root, const std::string& file, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    FE2DEM_FAIL("override '" << spec << "' for " << file << ": expected KEY.PATH=VALUE");
  YAML::Node value;
  try {
    value = YAML::Load(spec.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    FE2DEM_FAIL("override '" << spec << "': the value is not valid YAML: " << e.msg);
  }
  set_value(root, file, spec.substr(0, eq), value, spec);
}
}  // namespace

namespace {

// Key paths ("a.b[2].c") where two JSON values differ, with both values.
void differences(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
                 std::vector<std::array<std::string, 3>>& out) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items())
      differences(v, b.contains(k) ? b[k] : nlohmann::json(), path.empty() ? k : path + "." + k, out);
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) differences(nlohmann::json(), v, path.empty() ? k : path + "." + k, out);
  } else if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) differences(a[i], b[i], path + "[" + std::to_string(i) + "]", out);
  } else if (a != b) {
    out.push_back({path, a.dump(), b.dump()});
  }
}

}  // namespace

void check_restart_deck(const nlohmann::json& now, const std::string& saved, const std::string& checkpoint,
                        const std::vector<std::string>& may_differ) {
  std::vector<std::array<std::string, 3>> diff;  // key, checkpoint's value, this deck's
  differences(nlohmann::json::parse(saved), now, "", diff);
  std::ostringstream o;
  int n = 0;
  for (const auto& [k, then, here] : diff) {
    if (std::find(may_differ.begin(), may_differ.end(), k) != may_differ.end()) continue;
    o << (n++ ? "; " : "") << k << " (checkpoint: " << then << ", now: " << here << ")";
  }
  if (n == 0) return;
  std::string allowed;
  for (const std::string& k : may_differ) allowed += (allowed.empty() ? "" : ", ") + k;
  FE2DEM_FAIL("checkpoint '" << checkpoint << "' was written by a deck that differs from this one in " << o.str()
                             << "; restart with the deck that wrote it (only " << allowed << " may change)");
}

void refuse_duplicate_keys(const YAML::Node& n, const std::string& file) {
  if (n.IsSequence()) {
    for (const YAML::Node& c : n) refuse_duplicate_keys(c, file);
    return;
  }
  if (!n.IsMap()) return;
  std::map<std::string, int> seen;  // key -> its first line
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (it->first.IsScalar()) {
      const std::string k = it->first.Scalar();
      const int line = it->first.Mark().line + 1;
      const auto [at, fresh] = seen.emplace(k, line);
      if (!fresh)
        FE2DEM_FAIL(file << ":" << line << ": key '" << k << "' is given twice (first at line " << at->second
                         << "); expected each key once");
    }
    refuse_duplicate_keys(it->second, file);
  }
}

InputMap InputMap::load(const std::string& file, const std::vector<std::string>& overrides,
                        const std::vector<InputOverride>& typed) {
  FE2DEM_CHECK(std::filesystem::exists(file), "input file '" << file << "' does not exist");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    FE2DEM_FAIL(file << ":" << e.mark.line + 1 << ":" << e.mark.column + 1
                     << ": malformed YAML: " << e.msg);
  }
  if (!root.IsMap()) FE2DEM_FAIL(file << ": expected a YAML map of keys at the top level");
  refuse_duplicate_keys(root, file);
  for (const std::string& o : overrides) apply_override(root, file, o);
  for (const InputOverride& o : typed) set_value(root, file, o.path, o.value, o.path + " (set by the program)");
  auto echo = std::make_shared<nlohmann::json>(nlohmann::json::object());
  InputMap m(root, file, "", echo.get());
  m.root_echo_ = echo;
  return m;
}

InputMap::InputMap(YAML::Node node, std::string file, std::string path, nlohmann::json* echo)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), echo_(echo) {
  if (echo_ && !echo_->is_object()) *echo_ = nlohmann::json::object();
}

std::string InputMap::where(const YAML::Node& n) const {
  std::ostringstream os;
  os << file_;
  const YAML::Mark m = n.Mark();
  if (m.line >= 0) os << ":" << m.line + 1 << ":" << m.column + 1;
  return os.str();
}

std::string InputMap::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool InputMap::has(const std::string& key) const {
  asked_->insert(key);
  return node_[key].IsDefined() && !node_[key].IsNull();
}

namespace {

// Edit distance of two keys (insertions, deletions, substitutions).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

// A key of the map (none of `valid`) spelt close to `key` - one holds the other, or a few
// letters differ: what a user who wrote it meant by `key`. Empty if none.
std::string near_key(const YAML::Node& map, const std::string& key, const std::vector<std::string>& valid) {
  std::string few_letters_off;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const std::string k = it->first.Scalar();
    if (std::count(valid.begin(), valid.end(), k)) continue;
    if (k.find(key) != std::string::npos || key.find(k) != std::string::npos) return k;
    // A few letters off counts only for keys long enough that this says something, and
    // only where no key holds the other.
    if (few_letters_off.empty() && std::min(k.size(), key.size()) >= 3 &&
        edit_distance(k, key) <= std::max<std::size_t>(1, key.size() / 4))
      few_letters_off = k;
  }
  return few_letters_off;
}

}  // namespace

YAML::Node InputMap::child(const std::string& key) const {
  asked_->insert(key);
  const YAML::Node c = node_[key];
  if (!c.IsDefined() || c.IsNull())
    FE2DEM_FAIL(where(node_) << ": missing required key '" << key_path(key) << "'" << misspelling_hint({key}));
  return c;
}

std::string InputMap::misspelling_hint(const std::vector<std::string>& keys) const {
  if (!node_.IsMap()) return "";
  for (const std::string& key : keys) {
    const std::string near = near_key(node_, key, keys);
    if (!near.empty()) return "; the map has '" + near + "', which is not a key here: misspelt?";
  }
  return "";
}

void InputMap::fail(const std::string& key, const std::string& expected) const {
  const YAML::Node c = node_[key];
  std::string value = "<missing>";
  if (c.IsDefined()) {
    if (c.IsScalar()) {
      value = c.Scalar();
    } else {
      YAML::Emitter e;
      e << YAML::Flow << c;
      value = e.c_str();
    }
  }
  FE2DEM_FAIL((c.IsDefined() ? where(c) : where(node_)) << ": key '" << key_path(key)
              << "': value '" << value << "' is invalid; expected " << expected);
}

void InputMap::fail_here(const std::string& message) const {
  FE2DEM_FAIL(where(node_) << ": " << (path_.empty() ? "" : "'" + path_ + "': ") << message);
}

InputMap InputMap::map(const std::string& key) {
  const YAML::Node c = child(key);
  if (!c.IsMap()) fail(key, "a map of keys");
  InputMap m(c, file_, key_path(key), echo_ ? &(*echo_)[key] : nullptr);
  m.units_ = units_;
  return m;
}

std::optional<InputMap> InputMap::optional_map(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return map(key);
}

std::vector<InputMap> InputMap::map_list(const std::string& key) {
  const YAML::Node c = child(key);
  if (!c.IsSequence() || c.size() == 0) fail(key, "a non-empty list of maps");
  nlohmann::json* arr = nullptr;
  if (echo_) {
    (*echo_)[key] = nlohmann::json::array();
    for (std::size_t i = 0; i < c.size(); ++i) (*echo_)[key].push_back(nlohmann::json::object());
    arr = &(*echo_)[key];
  }
  std::vector<InputMap> out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c[i].IsMap()) fail(key, "a list of maps (entry " + std::to_string(i) + " is not a map)");
    InputMap m(c[i], file_, key_path(key) + "[" + std::to_string(i) + "]",
               arr ? &(*arr)[i] : nullptr);
    m.units_ = units_;
    out.push_back(std::move(m));
  }
  return out;
}

double InputMap::scalar_number(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(key, "a number");
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "a number");
  }
  return v;
}

double InputMap::number(const std::string& key, Dim d, Range r) {
  const double v = scalar_number(child(key), key);
  if (!r.contains(v)) fail(key, r.describe() + " (" + si_unit_name(d) + (units_->system == "SI" ? "" : ", in thesis units") + ")");
  if (echo_) (*echo_)[key] = v;
  return v * units_->to_si(d);
}

double InputMap::number(const std::string& key, Dim d, Range r, double fallback) {
  if (!has(key)) {
    if (echo_) (*echo_)[key] = fallback;
    return fallback * units_->to_si(d);
  }
  return number(key, d, r);
}

std::optional<double> InputMap::optional_number(const std::string& key, Dim d, Range r) {
  if (!has(key)) return std::nullopt;
  return number(key, d, r);
}

long long InputMap::integer(const std::string& key, long long lo, long long hi) {
  const YAML::Node c = child(key);
  long long v;
  std::ostringstream exp;
  exp << "an integer in [" << lo << ", " << hi << "]";
  if (!c.IsScalar()) fail(key, exp.str());
  try {
    v = c.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, exp.str());
  }
  if (v < lo || v > hi) fail(key, exp.str());
  if (echo_) (*echo_)[key] = v;
  return v;
}

long long InputMap::integer(const std::string& key, long long lo, long long hi, long long fallback) {
  if (!has(key)) {
    if (echo_) (*echo_)[key] = fallback;
    return fallback;
  }
  return integer(key, lo, hi);
}

bool InputMap::boolean(const std::string& key, bool fallback) {
  if (!has(key)) {
    if (echo_) (*echo_)[key] = fallback;
    return fallback;
  }
  const YAML::Node c = child(key);
  bool v;
  if (!c.IsScalar()) fail(key, "true or false");
  try {
    v = c.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "true or false");
  }
  if (echo_) (*echo_)[key] = v;
  return v;
}

namespace {

// The length of the valid UTF-8 sequence at s[i] (1-4), or 0 when the bytes there are not
// one (stray continuation bytes, overlong forms, surrogates, beyond U+10FFFF, cut short).
std::size_t utf8_sequence(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  const std::size_t n = c < 0xC2 ? 0 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : c <= 0xF4 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((b(i + k) & 0xC0) != 0x80) return 0;
  if (n == 3 && ((c == 0xE0 && b(i + 1) < 0xA0) || (c == 0xED && b(i + 1) >= 0xA0))) return 0;
  if (n == 4 && ((c == 0xF0 && b(i + 1) < 0x90) || (c == 0xF4 && b(i + 1) >= 0x90))) return 0;
  return n;
}

}  // namespace

std::string InputMap::string(const std::string& key) {
  const YAML::Node c = child(key);
  if (!c.IsScalar()) fail(key, "a string");
  // Text goes into JSON summaries and CSV headers: it must be UTF-8. The message shows the
  // bytes that are not as \xNN.
  const std::string& v = c.Scalar();
  std::string shown;
  bool bad = false;
  for (std::size_t i = 0; i < v.size();) {
    const std::size_t n = utf8_sequence(v, i);
    if (n == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned char>(v[i]));
      shown += hex;
      bad = true;
      ++i;
    } else {
      shown += v.substr(i, n);
      i += n;
    }
  }
  if (bad)
    FE2DEM_FAIL(where(c) << ": key '" << key_path(key) << "': value '" << shown
                         << "' is invalid; expected UTF-8 text (the file's encoding is another)");
  if (echo_) (*echo_)[key] = v;
  return v;
}

std::vector<std::string> InputMap::strings(const std::string& key) {
  const YAML::Node c = child(key);
  if (!c.IsSequence()) fail(key, "a list of strings");
  std::vector<std::string> out;
  for (const YAML::Node& e : c) {
    if (!e.IsScalar()) fail(key, "a list of strings");
    out.push_back(e.Scalar());
  }
  if (echo_) (*echo_)[key] = out;
  return out;
}

std::string InputMap::string(const std::string& key, const std::string& fallback) {
  if (!has(key)) {
    if (echo_) (*echo_)[key] = fallback;
    return fallback;
  }
  return string(key);
}

std::string InputMap::choice(const std::string& key, const std::vector<std::string>& choices,
                             const std::string& fallback) {
  const std::string v = string(key, fallback);
  for (const auto& c : choices)
    if (c == v) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "one of: " + list);
}

std::vector<double> InputMap::numbers(const std::string& key, std::size_t n, Dim d, Range r) {
  const YAML::Node c = child(key);
  const std::string exp = "a list of " + std::to_string(n) + " numbers, each " + r.describe();
  if (!c.IsSequence() || c.size() != n) fail(key, exp);
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!c[i].IsScalar()) fail(key, exp);
    double v;
    try {
      v = c[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, exp);
    }
    if (!r.contains(v)) fail(key, exp);
    out.push_back(v);
  }
  if (echo_) (*echo_)[key] = out;
  for (double& v : out) v *= units_->to_si(d);
  return out;
}

std::vector<std::vector<double>> InputMap::rows(const std::string& key,
                                                const std::vector<Dim>& dims) {
  const YAML::Node c = child(key);
  const std::string exp =
      "a non-empty list of rows of " + std::to_string(dims.size()) + " numbers, e.g. [[0, 1], [2, 3]]";
  if (!c.IsSequence() || c.size() == 0) fail(key, exp);
  std::vector<std::vector<double>> out;
  nlohmann::json echo = nlohmann::json::array();
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c[i].IsSequence() || c[i].size() != dims.size())
      fail(key, exp + " (row " + std::to_string(i + 1) + " is not)");
    std::vector<double> row;
    for (std::size_t j = 0; j < dims.size(); ++j) {
      if (!c[i][j].IsScalar()) fail(key, exp);
      double v;
      try {
        v = c[i][j].as<double>();
      } catch (const YAML::Exception&) {
        fail(key, exp + " (row " + std::to_string(i + 1) + " has a non-number)");
      }
      row.push_back(v);
    }
    echo.push_back(row);
    for (std::size_t j = 0; j < dims.size(); ++j) row[j] *= units_->to_si(dims[j]);
    out.push_back(std::move(row));
  }
  if (echo_) (*echo_)[key] = echo;
  return out;
}

bool InputMap::is_scalar(const std::string& key) const { return child(key).IsScalar(); }
bool InputMap::is_list(const std::string& key) const { return child(key).IsSequence(); }

std::filesystem::path InputMap::readable_file(const std::string& key, const std::string& what) {
  std::filesystem::path path = string(key);
  if (path.is_relative()) path = std::filesystem::path(file()).parent_path() / path;
  if (!std::ifstream(path))
    fail(key, "a readable " + what + " (" + path.string() +
                  " cannot be opened; a relative path is taken from the deck's folder)");
  return path;
}

Mat3 InputMap::matrix(const std::string& key, Dim d) {
  const YAML::Node c = child(key);
  const std::string exp = "a 3x3 matrix written as [[a, b, c], [d, e, f], [g, h, i]]";
  if (!c.IsSequence() || c.size() != 3) fail(key, exp);
  Mat3 m;
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    if (!c[i].IsSequence() || c[i].size() != 3) fail(key, exp);
    std::vector<double> row;
    for (int j = 0; j < 3; ++j) {
      try {
        m(i, j) = c[i][j].as<double>();
      } catch (const YAML::Exception&) {
        fail(key, exp);
      }
      if (!std::isfinite(m(i, j))) fail(key, exp);
      row.push_back(m(i, j));
    }
    rows.push_back(row);
  }
  if (echo_) (*echo_)[key] = rows;
  return m * units_->to_si(d);
}

std::string InputMap::one_of(const std::vector<std::string>& keys) {
  std::string found, list;
  int count = 0;
  for (const auto& k : keys) {
    list += (list.empty() ? "" : ", ") + k;
    if (has(k)) {
      found = k;
      ++count;
    }
  }
  if (count != 1)
    fail_here("expected exactly one of the keys {" + list + "}, found " + std::to_string(count) +
              (count == 0 ? misspelling_hint(keys) : std::string()));
  return found;
}

void InputMap::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (asked_->count(k)) continue;
    std::string valid;
    for (const auto& a : *asked_) valid += (valid.empty() ? "" : ", ") + a;
    FE2DEM_FAIL(where(it->first) << ": unknown key '" << key_path(k) << "'; valid keys here: "
                                 << valid);
  }
}

}  // namespace fe2dem
