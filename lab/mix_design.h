// SPDX-License-Identifier: MIT
#pragma once
// From an asphalt mix recipe to the physically based DEM parameters (thesis section 2.5):
// the density of the solid phase, the number of stone particles (aggregate above a sieve
// size), the stone radius a_s and the mastic shell delta*_max around it (eqs. 2-4), the
// plasticity range phi = delta*_max / a, the reference pressure of the stamp (eq. 5) and
// the experimental strain rate (eq. 1). Plus the check of a printed table of these
// values (the thesis's Table 4) that explains a mismatch instead of copying it.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace fe2dem {

/// A density value some source gives for a component (a data sheet, a handbook).
struct DensityReference {
  std::string source;
  double value = 0;  ///< kg/m^3
};

struct MixComponent {
  std::string name;
  std::string role;             ///< "binder", "filler" or "aggregate"
  double mass = 0;              ///< kg
  double density = 0;           ///< kg/m^3, as printed in the recipe's source
  std::optional<double> sieve_min, sieve_max;  ///< aggregate size class, m
  std::vector<DensityReference> density_references;
};

struct MixRecipe {
  std::string file, name, source;
  std::vector<MixComponent> components;
  double stone_min_size = 2e-3;          ///< aggregate from this sieve up are DEM particles, m
  std::optional<long long> particle_count;  ///< N used for a_s (default: the estimate)
  std::optional<double> printed_total_mass;  ///< kg, the total line of the source table
  double mold_diameter = 0;              ///< m
  double stamp_mass = 0;                 ///< kg
  double gravity = 9.81;                 ///< m/s^2
  std::optional<double> press_speed;     ///< m/s
  std::optional<double> sample_height;   ///< initial sample height l0, m
};

/// Reads a recipe (YAML, SI; docs/lab.md); throws fe2dem::Error naming file, key, value.
MixRecipe read_recipe(const std::string& file);

struct SieveClassCount {
  std::string name;
  double mass = 0;   ///< kg
  double count = 0;  ///< stones, diameters uniform in [sieve_min, sieve_max]
};

struct MixDesign {
  double total_mass = 0;     ///< kg
  double solid_volume = 0;   ///< m^3, sum of mass/density
  double rho_solid = 0;      ///< kg/m^3
  double stone_volume = 0;   ///< m^3, aggregate >= stone_min_size
  double mastic_volume = 0;  ///< m^3, binder + fillers + fine aggregate
  std::vector<SieveClassCount> classes;
  double particle_count_estimate = 0;
  long long particle_count = 0;  ///< N used below
  double stone_radius = 0;       ///< a_s, m (eq. 4 with V_a = stone volume / N)
  double particle_radius = 0;    ///< a = a_s + delta*_max, m (eq. 3)
  double delta_star = 0;         ///< delta*_max, m
  double phi = 0;                ///< delta*_max / a
  double mold_area = 0;          ///< m^2
  double p_ref = 0;              ///< (m_stamp + m_mixture) g / A (eq. 5), Pa
  std::optional<double> strain_rate;  ///< v_press / l0 (eq. 1), 1/s
  std::vector<std::string> findings;  ///< inconsistencies of the recipe's own source
};

MixDesign design_mix(const MixRecipe& r);

/// One printed row of a table in the form of Table 4 (rho_solid and phi per mixture).
struct PrintedMixRow {
  std::string mixture;
  double rho_solid = 0, phi = 0;
  int rho_decimals = 0, phi_decimals = 4;  ///< printed precision (the rounding interval)
};

/// Reads a CSV with columns mixture,rho_solid_kg_m3,phi ('#' lines are comments).
std::vector<PrintedMixRow> read_mix_table(const std::string& file);

/// The densities of one component that would make each printed value come out alone.
struct DensityExplanation {
  std::string component;
  double printed_density = 0;
  std::optional<std::array<double, 2>> rho_interval, phi_interval;  ///< kg/m^3
  bool explains_both = false;  ///< the two intervals overlap
};

/// The table recomputed with a component's density taken from one of its references.
struct ReferenceSubstitution {
  std::string component, source;
  double printed_density = 0, density = 0;
  double rho_solid = 0, phi = 0;
  bool rho_consistent = false, phi_consistent = false;
};

struct MixTableCheck {
  std::string mixture;
  double rho_printed = 0, rho_computed = 0;
  double phi_printed = 0, phi_computed = 0;
  bool rho_consistent = true, phi_consistent = true;
  /// For an inconsistent row: per component, the density intervals reproducing each
  /// printed value; and every reference density substituted, best first.
  std::vector<DensityExplanation> explanations;
  std::vector<ReferenceSubstitution> substitutions;
  std::string explanation;  ///< in words
};

MixTableCheck check_mix_row(const MixRecipe& r, const PrintedMixRow& printed);

}  // namespace fe2dem
