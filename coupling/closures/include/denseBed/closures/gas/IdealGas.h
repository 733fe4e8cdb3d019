#pragma once
// Equation of state of the gas (models.md §2.1): the thesis gas is an isothermal ideal gas,
// rho_g = P M/(R T) [thesis L1559, L825]. P is the absolute pressure.

namespace denseBed::closures::gas {

inline constexpr double universalGasConstant = 8.314462618;  // R [J/(mol K)], CODATA 2018 (exact SI)
inline constexpr double airMolarMass = 28.9647e-3;           // M_air [kg/mol], dry air (US Standard Atmosphere 1976)
inline constexpr double roomTemperature = 293.15;            // T [K], the 20 C assumed in models.md §2.1

// psi = d rho_g/d P = M/(R T) [s^2/m^2] of an isothermal ideal gas.
double idealGasCompressibility(double molarMass, double temperature);

// rho_g = P M/(R T) [kg/m^3]; pressure absolute [Pa], > 0.
double idealGasDensity(double pressure, double molarMass, double temperature);

}  // namespace denseBed::closures::gas
