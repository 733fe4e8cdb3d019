// The ideal-gas equation of state against tabulated air densities.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/gas/IdealGas.h"

using namespace denseBed::closures::gas;
using ::testing::HasSubstr;

// ICAO / US Standard Atmosphere 1976 sea level: 1.2250 kg/m^3 at 101325 Pa, 288.15 K.
TEST(ClosuresIdealGas, StandardAtmosphereSeaLevel) {
    EXPECT_NEAR(idealGasDensity(101325.0, airMolarMass, 288.15), 1.2250, 5e-5);
}

// Dry air at 20 C, 1 atm: 1.2041 kg/m^3 (CRC Handbook), the thesis' rho_g of about 1.2 (models.md §2.1).
TEST(ClosuresIdealGas, RoomAir) {
    EXPECT_NEAR(idealGasDensity(101325.0, airMolarMass, roomTemperature), 1.2041, 5e-5);
}

// rho = psi P exactly: linear in P, through zero.
TEST(ClosuresIdealGas, CompressibilityIsTheSlope) {
    const double psi = idealGasCompressibility(airMolarMass, roomTemperature);
    EXPECT_NEAR(psi * 2e5, idealGasDensity(2e5, airMolarMass, roomTemperature), 1e-15);
    EXPECT_NEAR(psi, 1.1883e-5, 5e-9);  // 1.2041 / 101325
}

TEST(ClosuresIdealGas, RejectsGaugeOrZeroPressure) {
    try {
        idealGasDensity(-50.0, airMolarMass, roomTemperature);
        FAIL() << "no error for a negative pressure";
    } catch (const denseBed::ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("pressure (absolute) = -50 is outside (0, inf) Pa"));
    }
    EXPECT_THROW(idealGasCompressibility(airMolarMass, 0.0), denseBed::ClosureError);
    EXPECT_THROW(idealGasCompressibility(-1.0, roomTemperature), denseBed::ClosureError);
}
