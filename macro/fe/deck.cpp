// SPDX-License-Identifier: MIT
#include "macro/fe/deck.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "base/error.h"
#include "base/input.h"

namespace fe2dem {

double History::at(double time) const {
  switch (kind) {
    case Kind::Constant:
      return value;
    case Kind::Linear:
      return rate * time;
    case Kind::Sine:
      return amplitude * std::sin(2 * std::numbers::pi * time / period);
    case Kind::Table: {
      if (time <= t.front()) return v.front();
      if (time >= t.back()) return v.back();
      std::size_t i = 1;
      while (t[i] < time) ++i;
      return v[i - 1] + (v[i] - v[i - 1]) * (time - t[i - 1]) / (t[i] - t[i - 1]);
    }
  }
  return 0;
}

namespace {

History read_history(InputMap& m, const std::string& key, Dim d) {
  History h;
  if (m.is_scalar(key)) {
    h.value = m.number(key, d);
    return h;
  }
  InputMap hm = m.map(key);
  const std::string kind = hm.one_of({"table", "rate", "sine"});
  if (kind == "table") {
    h.kind = History::Kind::Table;
    for (const auto& r : hm.rows("table", {dims::none, d})) {
      h.t.push_back(r[0]);
      h.v.push_back(r[1]);
    }
    for (std::size_t i = 1; i < h.t.size(); ++i)
      if (!(h.t[i] > h.t[i - 1]))
        hm.fail("table", "times increasing strictly (row " + std::to_string(i + 1) + " is not)");
  } else if (kind == "rate") {
    h.kind = History::Kind::Linear;
    h.rate = hm.number("rate", d);
  } else {
    h.kind = History::Kind::Sine;
    InputMap s = hm.map("sine");
    h.amplitude = s.number("amplitude", d);
    h.period = s.number("period", dims::none, Range::positive());
    s.finish();
  }
  hm.finish();
  return h;
}

// The `where` of a boundary (or of the drum's surface): a coordinate plane, optionally
// within ranges, or a Gmsh face set.
void read_where(InputMap& w, int dim, BoundarySpec& s) {
  std::string key;
  for (const char* k : {"x", "y", "z", "face_set"})
    if (w.has(k)) {
      if (!key.empty()) w.fail(k, "one of x, y, z, face_set (plus an optional within)");
      key = k;
    }
  if (key.empty())
    w.fail_here("expected one of x, y, z, face_set (plus an optional within)" +
                w.misspelling_hint({"x", "y", "z", "face_set"}));
  if (key == "face_set") {
    s.face_set = static_cast<int>(w.integer("face_set", 0, 1 << 30));
  } else {
    s.axis = key == "x" ? 0 : key == "y" ? 1 : 2;
    if (s.axis >= dim) w.fail(key, "an axis of the " + std::to_string(dim) + "D mesh");
    const std::string v = w.string(key);
    if (v == "min") {
      s.side = BoundarySpec::Side::Min;
    } else if (v == "max") {
      s.side = BoundarySpec::Side::Max;
    } else if (v == "both") {
      s.side = BoundarySpec::Side::Both;
    } else {
      s.side = BoundarySpec::Side::At;
      s.at = w.number(key, dims::length);
    }
  }
  if (auto r = w.optional_map("within")) {
    for (int i = 0; i < dim; ++i) {
      if (!r->has(kAxisNames[i])) continue;
      const std::vector<double> v = r->numbers(kAxisNames[i], 2, dims::length);
      if (!(v[1] > v[0])) r->fail(kAxisNames[i], "[lo, hi] with hi > lo");
      s.within[i] = std::array<double, 2>{v[0], v[1]};
    }
    r->finish();
  }
  w.finish();
}

BoundarySpec read_boundary(InputMap& b, int dim) {
  BoundarySpec s;
  s.name = b.string("name");
  InputMap w = b.map("where");
  read_where(w, dim, s);
  const std::string kind = b.one_of({"displacement", "traction"});
  s.kind = kind == "displacement" ? BoundarySpec::Kind::Displacement : BoundarySpec::Kind::Traction;
  InputMap c = b.map(kind);
  if (kind == "displacement" && c.has("gradient")) {
    // u = s(t) G X on every component (a homogeneous deformation of the boundary).
    s.affine = true;
    s.gradient = c.matrix("gradient", dims::none);
    const History h = c.has("scale") ? read_history(c, "scale", dims::none) : History{History::Kind::Linear, 0, 1.0, 0, 1, {}, {}};
    for (int i = 0; i < dim; ++i) s.component[i] = h;
    c.finish();
    s.unilateral = b.boolean("unilateral", false);
    if (s.unilateral) b.fail("unilateral", "false with a gradient displacement");
    b.finish();
    return s;
  }
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    if (!c.has(kAxisNames[i])) continue;
    if (i >= dim) c.fail(kAxisNames[i], "a component of the " + std::to_string(dim) + "D problem");
    s.component[i] = read_history(c, kAxisNames[i], kind == "displacement" ? dims::length : dims::stress);
    any = true;
  }
  if (!any)
    c.fail_here("no component given; expected some of x, y" + std::string(dim == 3 ? ", z" : "") +
                c.misspelling_hint({"x", "y", "z"}));
  c.finish();
  s.unilateral = b.boolean("unilateral", false);
  if (s.unilateral) {
    bool only_normal = s.axis >= 0;
    for (int i = 0; i < 3; ++i)
      if (s.component[i] && i != s.axis) only_normal = false;
    if (s.kind != BoundarySpec::Kind::Displacement || !only_normal ||
        (s.side != BoundarySpec::Side::Min && s.side != BoundarySpec::Side::Max))
      b.fail("unilateral", "a displacement of a min or max plane along its normal only");
  }
  b.finish();
  return s;
}

DrumSpec read_drum(InputMap& m, const MeshSpec& mesh) {
  DrumSpec d;
  const int dim = mesh.dim;
  d.radius = m.number("radius", dims::length, Range::positive(), 0.6);
  d.surface.name = "drum.surface";
  if (m.has("surface")) {
    InputMap w = m.map("surface");
    read_where(w, dim, d.surface);
  } else {
    d.surface.axis = dim - 1;
    d.surface.side = BoundarySpec::Side::Max;
  }
  // Where the drum goes: passes back and forth, or a position history.
  if (m.has("path") && m.has("position")) m.fail("position", "either path or position, not both");
  double start = 0, passes_end = 0;  // when the first pass starts and the last one ends
  if (auto p = m.optional_map("path")) {
    const double from = p->number("from", dims::length);
    const double to = p->number("to", dims::length);
    if (to == from) p->fail("to", "a position other than from");
    d.passes = static_cast<int>(p->integer("passes", 1, 10000));
    const double speed = p->number("speed", dims::velocity, Range::positive(), 1.0);
    start = p->number("start", dims::none, Range::non_negative(), 0.0);
    p->finish();
    const double duration = std::abs(to - from) / speed;
    passes_end = start + d.passes * duration;
    History& h = d.position;
    h.kind = History::Kind::Table;
    h.t = {0.0};
    h.v = {from};
    if (start > 0) {
      h.t.push_back(start);
      h.v.push_back(from);
    }
    for (int k = 1; k <= d.passes; ++k) {
      h.t.push_back(start + k * duration);
      h.v.push_back(k % 2 ? to : from);
      d.pass_ends.push_back(h.t.back());
    }
    d.path_from = from, d.path_to = to;
  } else {
    d.position = read_history(m, "position", dims::length);
  }
  // The load: force (line_load) or displacement (sinkage) control.
  const std::string control = m.one_of({"line_load", "sinkage"});
  if (control == "sinkage") {
    d.sinkage = read_history(m, "sinkage", dims::length);
    if (d.sinkage->at(0) > 0)
      m.fail("sinkage", "a drum that starts above or on the surface (sinkage(0) <= 0, got " +
                            std::to_string(d.sinkage->at(0)) + " m)");
  } else if (m.is_scalar("line_load")) {
    const double P = m.number("line_load", dims::stiffness, Range::positive());
    // Ramped on over `ramp` (default: until the first pass starts) and, with unload, off
    // again after the last pass.
    const double ramp = m.number("ramp", dims::none, Range::non_negative(), start);
    const bool unload = m.boolean("unload", false);
    History h;
    if (ramp > 0 || unload) {
      h.kind = History::Kind::Table;
      h.t = {0.0, std::max(ramp, 1e-12)};
      h.v = {ramp > 0 ? 0.0 : P, P};
      if (unload) {
        if (d.passes == 0) m.fail("unload", "false unless the drum follows a path of passes");
        if (!(ramp > 0)) m.fail("ramp", "a positive time for the load to come off in, with unload");
        h.t.insert(h.t.end(), {passes_end, passes_end + ramp});
        h.v.insert(h.v.end(), {P, 0.0});
      }
    } else {
      h.value = P;
    }
    d.line_load = h;
  } else {
    d.line_load = read_history(m, "line_load", dims::stiffness);
    for (double v : d.line_load->v)
      if (v < 0) m.fail("line_load", "loads >= 0 (a drum only pushes)");
    if (d.line_load->kind != History::Kind::Table && d.line_load->kind != History::Kind::Constant)
      m.fail("line_load", "a number or a table");
    if (d.line_load->kind == History::Kind::Constant && !(d.line_load->value > 0))
      m.fail("line_load", "a load > 0 (N/m)");
  }
  // The drum's inertia: its mass per m of width and Newmark's parameters.
  d.mass = m.number("mass", Dim{1, -1, 0}, Range::non_negative(), 0.0);
  if (d.mass > 0 && control != "line_load") m.fail("mass", "0 for a drum whose height is prescribed (sinkage)");
  if (auto nm = m.optional_map("newmark")) {
    if (!(d.mass > 0)) nm->fail_here("a drum with a mass (drum.mass > 0)");
    d.newmark_gamma = nm->number("gamma", dims::none, Range{0.5, 1, false, false}, 0.5);
    // Unconditionally stable for beta >= (gamma + 1/2)^2 / 4 (the default: that bound).
    const double beta_min = 0.25 * (d.newmark_gamma + 0.5) * (d.newmark_gamma + 0.5);
    d.newmark_beta = nm->number("beta", dims::none, Range{beta_min, 0.5, false, false}, beta_min);
    nm->finish();
  }
  if (auto v = m.optional_map("vibration")) {
    if (control != "line_load" || !m.is_scalar("line_load"))
      v->fail_here("a drum under a line load given as a number (force control)");
    if (d.passes == 0) v->fail_here("a drum that follows a path of passes");
    const double P = m.number("line_load", dims::stiffness, Range::positive());
    d.vibration_force = v->number("force_amplitude", dims::stiffness, Range::positive());
    d.vibration_frequency = v->number("frequency", dims::rate, Range::positive());
    if (!(d.vibration_force < P) && !(d.mass > 0))
      v->fail("force_amplitude", "an amplitude below the line load (" + std::to_string(P) +
                                     " N/m), or a drum mass (drum.mass): without the drum's inertia the "
                                     "quasi-static model cannot lift off");
    v->finish();
    d.vibration_from = start, d.vibration_to = passes_end;
  }
  if (m.has("rotation") && !m.is_scalar("rotation")) {
    InputMap r = m.map("rotation");
    d.rotation = DrumSpec::Rotation::Torque;
    d.torque = read_history(r, "torque", Dim{1, 1, -2});
    r.finish();
  } else {
    const std::string r = m.choice("rotation", {"towed", "rolling", "fixed"}, "towed");
    d.rotation = r == "towed" ? DrumSpec::Rotation::Towed
                 : r == "rolling" ? DrumSpec::Rotation::Rolling
                                  : DrumSpec::Rotation::Fixed;
  }
  d.friction = m.number("friction", dims::none, Range::non_negative(), 0.0);
  d.penalty = m.optional_number("penalty", dims::none, Range::positive());
  d.tangential_penalty = m.optional_number("tangential_penalty", dims::none, Range::positive());
  if (!d.tangential_penalty) d.tangential_penalty = d.penalty;
  d.abutments = m.boolean("abutments", false);
  d.augmentations = static_cast<int>(m.integer("augmentations", 0, 100, 0));
  d.augmentation_tolerance = m.number("augmentation_tolerance", dims::none, Range::open(0, 1), 1e-3);
  if (d.rotation == DrumSpec::Rotation::Torque && d.friction == 0)
    m.fail("rotation", "towed, rolling or fixed for a frictionless drum (a torque needs friction)");
  m.finish();
  return d;
}

}  // namespace

MacroDeck load_macro_deck(const std::string& file, const std::vector<std::string>& overrides) {
  InputMap root = InputMap::load(file, overrides);
  MacroDeck d;
  d.file = file;
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  d.title = root.string("title", "");

  InputMap mesh = root.map("mesh");
  MeshSpec& ms = d.mesh;
  ms.kind = mesh.one_of({"box", "layer", "gmsh"});
  if (ms.kind == "gmsh") {
    InputMap g = mesh.map("gmsh");
    ms.file = (dir / g.string("file")).string();
    ms.dim = static_cast<int>(g.integer("dim", 2, 3, 3));
    if (!std::filesystem::exists(ms.file)) g.fail("file", "an existing Gmsh .msh file");
    g.finish();
  } else {
    InputMap b = mesh.map(ms.kind);
    ms.dim = static_cast<int>(b.integer("dim", 2, 3, 3));
    const std::size_t n = static_cast<std::size_t>(ms.dim);
    const std::vector<double> lo = b.numbers("lower", n, dims::length);
    const std::vector<double> hi = b.numbers("upper", n, dims::length);
    const std::vector<double> cells = b.numbers("cells", n, dims::none, Range{1, 1e7});
    for (std::size_t i = 0; i < n; ++i) {
      ms.lower[i] = lo[i];
      ms.upper[i] = hi[i];
      ms.cells[i] = static_cast<int>(cells[i]);
      if (cells[i] != std::floor(cells[i])) b.fail("cells", "whole numbers of cells");
      if (!(hi[i] > lo[i])) b.fail("upper", "each coordinate above the lower corner's");
      if (hi[i] - lo[i] > 1e5)
        b.fail("upper", "a box at most 1e5 m long in each direction (was a length given in another unit?)");
    }
    // Cells far from cubic are degenerate elements: most often one corner in another unit.
    double h_min = 1e300, h_max = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double h = (hi[i] - lo[i]) / cells[i];
      h_min = std::min(h_min, h);
      h_max = std::max(h_max, h);
    }
    if (h_max > 1e4 * h_min) {
      std::ostringstream sizes;
      for (std::size_t i = 0; i < n; ++i) sizes << (i ? " x " : "") << (hi[i] - lo[i]) / cells[i];
      b.fail("upper", "cells at most 1e4 times longer in one direction than in another (these are " + sizes.str() +
                          " m: was a length given in another unit?)");
    }
    if (ms.kind == "layer") ms.grading = b.number("grading", dims::none, Range::positive(), 1.0);
    b.finish();
  }
  mesh.finish();
  if (root.has("element") && !root.is_scalar("element")) {
    InputMap e = root.map("element");
    ms.fbar = e.number("fbar", dims::none, Range{0, 1, true, false});
    e.finish();
  } else {
    ms.fbar = root.choice("element", {"standard", "fbar"}, "standard") == "fbar" ? 1.0 : 0.0;
  }

  InputMap mat = root.map("material");
  d.material = read_material(mat, dir);

  for (InputMap& b : root.map_list("boundary")) d.boundary.push_back(read_boundary(b, ms.dim));
  for (std::size_t i = 0; i < d.boundary.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (d.boundary[i].name == d.boundary[j].name)
        FE2DEM_FAIL(file << ": boundary[" << i << "].name '" << d.boundary[i].name
                         << "' is used twice; expected unique names (they label the outputs)");

  if (auto dm = root.optional_map("drum")) d.drum = read_drum(*dm, ms);

  InputMap st = root.map("steps");
  StepControl& s = d.steps;
  s.end_time = st.number("end_time", dims::none, Range::positive());
  s.dt = st.number("dt", dims::none, Range::positive());
  s.dt_min = st.number("dt_min", dims::none, Range::positive(), s.dt * 1e-4);
  s.dt_max = st.number("dt_max", dims::none, Range::positive(), s.dt);
  s.grow = st.number("grow", dims::none, Range{1, 10}, 1.5);
  s.easy_iterations = static_cast<int>(st.integer("easy_iterations", 1, 100, 4));
  s.max_iterations = static_cast<int>(st.integer("max_iterations", 1, 1000, 25));
  s.output_interval = st.number("output_interval", dims::none, Range::non_negative(), 0.0);
  s.checkpoint_every = static_cast<int>(st.integer("checkpoint_every", 0, 1 << 30, 0));
  s.force_tolerance = st.optional_number("force_tolerance", dims::none, Range{0, 0.1});
  if (s.dt_min > s.dt) st.fail("dt_min", "at most dt");
  if (d.drum && d.drum->vibration_frequency > 0 && s.dt_max > 0.125 / d.drum->vibration_frequency)
    st.fail(st.has("dt_max") ? "dt_max" : "dt",
            "steps of at most 1/8 of the drum's vibration period (" + std::to_string(0.125 / d.drum->vibration_frequency) +
                " s at " + std::to_string(d.drum->vibration_frequency) + " Hz)");
  st.finish();

  if (root.has("history"))
    for (InputMap& h : root.map_list("history")) {
      HistoryPoint hp;
      hp.name = h.string("name");
      const std::vector<double> at = h.numbers("at", std::size_t(ms.dim), dims::length);
      for (int i = 0; i < ms.dim; ++i) hp.at[i] = at[std::size_t(i)];
      for (const HistoryPoint& o : d.history)
        if (o.name == hp.name) h.fail("name", "a name no other history point has ('" + hp.name + "' is used twice)");
      h.finish();
      d.history.push_back(hp);
    }
  d.petsc_options = root.string("petsc_options", "");
  d.initial_volume_fraction =
      root.optional_number("initial_volume_fraction", dims::none, Range::open(0, 1));
  root.finish();
  d.echo = root.echo();
  return d;
}

}  // namespace fe2dem
