// SPDX-License-Identifier: MIT
#pragma once
// Rate-dependent mastic: a Maxwell element (spring k_m in series with a dashpot of
// relaxation time tau, viscosity k_m tau) acting along the contact normal in parallel with
// the elasto-plastic Luding law (thesis sections 2.4 and 5.4: the stiffer, slower binder
// film between stones). Its force obeys df/dt = k_m d(delta)/dt - f/tau, integrated
// exactly over a step at constant overlap rate:
//   f_{n+1} = f_n e^{-dt/tau} + k_m tau (1 - e^{-dt/tau}) d(delta)/dt.
// Under a constant overlap rate the force tends to k_m tau d(delta)/dt (a dashpot) when
// tau << loading time, and to k_m delta (a spring) when tau >> loading time, so the
// stress rises with the strain rate between these limits.
// The binder's relaxation time follows the time-temperature superposition of bitumen,
// tau(T) = tau_ref a_T(T), here with the Arrhenius shift ln a_T = E_a / R (1/T - 1/T_ref).
#include <cmath>
#include <cstddef>

namespace fe2dem {

struct MasticParams {
  double k = 0;    ///< Maxwell spring stiffness k_m, N/m
  double tau = 0;  ///< relaxation time, s
  bool active() const { return k > 0 && tau > 0; }
};

struct MasticHistory {
  double force = 0;  ///< Maxwell force, N, positive = repulsive
  /// As doubles, for checkpoints and packed states.
  static constexpr std::size_t packed_size = 1;
  void pack(double* out) const { out[0] = force; }
  void unpack(const double* in) { force = in[0]; }
};

/// Advances the Maxwell force over dt at overlap rate `delta_dot` (m/s); returns it.
[[gnu::always_inline]] inline double maxwell_force(const MasticParams& p, double delta_dot,
                                                   double dt, MasticHistory& h) {
  const double decay = std::exp(-dt / p.tau);
  h.force = h.force * decay + p.k * p.tau * (1.0 - decay) * delta_dot;
  return h.force;
}

/// Arrhenius time-temperature shift factor a_T = tau(T) / tau(T_ref); temperatures in K,
/// activation energy in J/mol.
inline double arrhenius_shift(double temperature, double reference_temperature,
                              double activation_energy) {
  constexpr double gas_constant = 8.314462618;  // J/(mol K)
  return std::exp(activation_energy / gas_constant *
                  (1.0 / temperature - 1.0 / reference_temperature));
}

}  // namespace fe2dem
