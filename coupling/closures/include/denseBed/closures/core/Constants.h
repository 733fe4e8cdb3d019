#pragma once
// Physical and mathematical constants used by the closures (SI).

namespace denseBed::closures {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double standardGravity = 9.81;  // m/s^2, the value of the thesis (models.md §0.2)

// Default gas of the thesis: air at about 293 K and 1 atm (models.md §2.1, §7).
inline constexpr double airDensity = 1.2;        // kg/m^3
inline constexpr double airViscosity = 1.8e-5;   // Pa s, reproduces every U_mf quoted [models.md §2.10]

inline double sphereVolume(double d) { return pi * d * d * d / 6.0; }

}  // namespace denseBed::closures
