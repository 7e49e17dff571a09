// SPDX-License-Identifier: MIT
#pragma once
// Unit systems of input decks (thesis sections 5.1-5.2). Inside, everything is SI.
// `SI`: numbers are SI. `thesis`: numbers are in the non-dimensional units of the thesis,
// with fundamental units x_u (m), m_u (kg) and t_u (s); a quantity of dimension
// M^a L^b T^c is multiplied by m_u^a x_u^b t_u^c. Outputs are always SI.
#include <string>

namespace fe2dem {

/// Dimension exponents of mass, length and time.
struct Dim {
  int mass = 0, length = 0, time = 0;
};

namespace dims {
inline constexpr Dim none{0, 0, 0};
inline constexpr Dim mass{1, 0, 0};
inline constexpr Dim length{0, 1, 0};
inline constexpr Dim time{0, 0, 1};
inline constexpr Dim rate{0, 0, -1};          // 1/s
inline constexpr Dim velocity{0, 1, -1};      // m/s
inline constexpr Dim acceleration{0, 1, -2};  // m/s^2
inline constexpr Dim density{1, -3, 0};       // kg/m^3
inline constexpr Dim stiffness{1, 0, -2};     // N/m
inline constexpr Dim viscosity{1, 0, -1};     // kg/s
inline constexpr Dim stress{1, -1, -2};       // Pa
}  // namespace dims

struct Units {
  std::string system = "SI";
  double length_unit = 1, mass_unit = 1, time_unit = 1;
  /// Factor turning an input number of dimension d into SI.
  double to_si(Dim d) const;
};

/// "N/m", "kg/s", ... for messages.
std::string si_unit_name(Dim d);

}  // namespace fe2dem
