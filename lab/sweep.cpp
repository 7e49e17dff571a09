// SPDX-License-Identifier: MIT
#include "lab/sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "base/error.h"
#include "base/input.h"

namespace fe2dem {

namespace {

namespace fs = std::filesystem;

std::string where(const std::string& file, const YAML::Node& n) {
  return file + ":" + std::to_string(n.Mark().line + 1);
}

// The YAML text of a scalar or a flow sequence/map, for --set and for folder names.
std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string label_of(const std::string& keys) {
  const std::string key = keys.substr(0, keys.find(','));
  const auto dot = key.rfind('.');
  std::string leaf = dot == std::string::npos ? key : key.substr(dot + 1);
  const auto br = leaf.find('[');
  return br == std::string::npos ? leaf : leaf.substr(0, br);
}

}  // namespace

std::string folder_safe(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' || c == '=')) c = '_';
  return s;
}

std::string deck_path(InputMap& m, const std::filesystem::path& base) {
  const std::string given = m.string("deck");
  fs::path p = given;
  if (p.is_relative()) p = (base / p).lexically_normal();
  if (!fs::exists(p)) m.fail("deck", "a deck file (" + p.string() + " does not exist)");
  return p.string();
}

SweepSpec read_sweep(const std::string& file, const std::vector<std::string>& extra) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    FE2DEM_FAIL(file << ": cannot read the sweep: " << e.what());
  }
  if (!root.IsMap()) FE2DEM_FAIL(file << ": a sweep is a YAML map (deck, grid, collect, ...)");
  refuse_duplicate_keys(root, file);
  const std::set<std::string> known = {"command", "deck", "set", "grid", "labels", "collect", "plot", "jobs"};
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (!known.count(k))
      FE2DEM_FAIL(where(file, kv.first) << ": unknown key '" << k
                                        << "' (valid: collect, command, deck, grid, jobs, labels, plot, set)");
  }
  SweepSpec spec;
  spec.file = file;
  if (const YAML::Node c = root["command"]) {
    spec.command = c.IsScalar() ? c.as<std::string>() : "";
    if (spec.command != "dem" && spec.command != "macro")
      FE2DEM_FAIL(where(file, c) << ": command = '" << yaml_text(c) << "': expected dem or macro");
  }
  const fs::path base = fs::path(file).parent_path();
  const auto deck_path = [&](const YAML::Node& n) {
    if (!n.IsScalar()) FE2DEM_FAIL(where(file, n) << ": deck: expected a file name");
    fs::path p = n.as<std::string>();
    if (p.is_relative()) p = base / p;
    if (!fs::exists(p)) FE2DEM_FAIL(where(file, n) << ": deck '" << n.as<std::string>() << "': no such file (" << p.string() << ")");
    return p.string();
  };

  // Common overrides.
  std::vector<std::string> common;
  if (const YAML::Node s = root["set"]) {
    if (!s.IsMap()) FE2DEM_FAIL(where(file, s) << ": set: expected a map KEY.PATH: VALUE");
    for (const auto& kv : s) common.push_back(kv.first.as<std::string>() + "=" + yaml_text(kv.second));
  }

  // Grid axes, in file order; "deck" may be one of them.
  std::vector<std::pair<std::string, std::vector<YAML::Node>>> axes;
  std::vector<std::string> decks;
  if (const YAML::Node d = root["deck"]) decks.push_back(deck_path(d));
  if (const YAML::Node g = root["grid"]) {
    if (!g.IsMap()) FE2DEM_FAIL(where(file, g) << ": grid: expected a map KEY.PATH: [values]");
    for (const auto& kv : g) {
      const std::string key = kv.first.as<std::string>();
      if (!kv.second.IsSequence() || kv.second.size() == 0)
        FE2DEM_FAIL(where(file, kv.second) << ": grid." << key << ": expected a non-empty list of values");
      std::vector<YAML::Node> values(kv.second.begin(), kv.second.end());
      if (key == "deck") {
        if (!decks.empty()) FE2DEM_FAIL(where(file, kv.first) << ": give the deck either as deck: or as grid.deck, not both");
        for (const YAML::Node& v : values) decks.push_back(deck_path(v));
      }
      axes.emplace_back(key, values);
    }
  }
  if (decks.empty()) FE2DEM_FAIL(file << ": expected deck: FILE (or grid.deck: [FILES])");

  std::map<std::string, std::string> labels;
  if (const YAML::Node l = root["labels"]) {
    if (!l.IsMap()) FE2DEM_FAIL(where(file, l) << ": labels: expected a map KEY.PATH: label");
    for (const auto& kv : l) labels[kv.first.as<std::string>()] = kv.second.as<std::string>();
  }
  const auto label = [&](const std::string& key) {
    const auto it = labels.find(key);
    return it != labels.end() ? it->second : label_of(key);
  };

  // Cartesian product, the first axis outermost.
  std::size_t total = 1;
  for (const auto& ax : axes) total *= ax.second.size();
  std::set<std::string> names;
  for (std::size_t n = 0; n < total; ++n) {
    SweepCase c;
    c.deck = decks.front();
    c.overrides = common;
    c.parameters = nlohmann::json::object();
    std::string name;
    std::size_t rest = n, stride = total;
    for (const auto& [key, values] : axes) {
      stride /= values.size();
      const std::size_t i = rest / stride;
      rest %= stride;
      std::string text = yaml_text(values[i]);
      nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
      if (key == "deck") {
        c.deck = decks[i];
        text = fs::path(c.deck).stem().string();
        value = text;
      } else {
        // "a.b,c.d": several deck values that take the same value (linked parameters).
        std::size_t from = 0;
        for (;;) {
          const auto comma = key.find(',', from);
          c.overrides.push_back(key.substr(from, comma - from) + "=" + text);
          if (comma == std::string::npos) break;
          from = comma + 1;
        }
      }
      c.parameters[label(key)] = value.is_discarded() ? nlohmann::json(text) : value;
      name += (name.empty() ? "" : "_") + label(key) + "=" + text;
    }
    c.overrides.insert(c.overrides.end(), extra.begin(), extra.end());
    c.name = folder_safe(name.empty() ? "case" : name);
    if (!names.insert(c.name).second)
      FE2DEM_FAIL(file << ": two cases share the name '" << c.name << "'; set labels: for the grid keys");
    spec.cases.push_back(std::move(c));
  }

  if (const YAML::Node c = root["collect"]) {
    if (!c.IsMap()) FE2DEM_FAIL(where(file, c) << ": collect: expected a map column: summary.path");
    for (const auto& kv : c) spec.collect.emplace_back(kv.first.as<std::string>(), kv.second.as<std::string>());
  }
  if (const YAML::Node p = root["plot"]) {
    if (!p.IsMap() || !p["file"] || !p["x"] || !p["y"])
      FE2DEM_FAIL(where(file, p) << ": plot: expected {file: CSV in each case, x: column, y: column}");
    spec.plot = nlohmann::json::object();
    for (const auto& kv : p) spec.plot[kv.first.as<std::string>()] = kv.second.as<std::string>();
  }
  if (const YAML::Node j = root["jobs"]) {
    try {
      spec.jobs = j.as<int>();
    } catch (const YAML::Exception&) {
      spec.jobs = -1;
    }
    if (spec.jobs < 0) FE2DEM_FAIL(where(file, j) << ": jobs = '" << yaml_text(j) << "': expected a count >= 0 (0: all cores)");
  }
  return spec;
}

nlohmann::json summary_value(const nlohmann::json& summary, const std::string& path) {
  const nlohmann::json* cur = &summary;
  std::size_t start = 0;
  while (start <= path.size()) {
    const auto dot = path.find('.', start);
    std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    std::string index;
    if (const auto br = part.find('['); br != std::string::npos && part.back() == ']') {
      index = part.substr(br + 1, part.size() - br - 2);
      part = part.substr(0, br);
    }
    if (!cur->is_object() || !cur->contains(part)) return nullptr;
    cur = &(*cur)[part];
    if (!index.empty()) {
      if (!cur->is_array()) return nullptr;
      char* end = nullptr;
      const long k = std::strtol(index.c_str(), &end, 10);
      if (*end == '\0') {
        const long n = static_cast<long>(cur->size());
        const long i = k < 0 ? n + k : k;
        if (i < 0 || i >= n) return nullptr;
        cur = &(*cur)[static_cast<std::size_t>(i)];
      } else {
        const auto it = std::find_if(cur->begin(), cur->end(), [&](const nlohmann::json& e) {
          return e.is_object() && e.value("name", "") == index;
        });
        if (it == cur->end()) return nullptr;
        cur = &*it;
      }
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return *cur;
}

}  // namespace fe2dem
