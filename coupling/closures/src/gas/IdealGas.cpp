#include "denseBed/closures/gas/IdealGas.h"

#include "denseBed/closures/core/ClosureError.h"

namespace denseBed::closures::gas {

double idealGasCompressibility(double molarMass, double temperature) {
    requirePositive("gas::idealGas", "molarMass", molarMass);
    requirePositive("gas::idealGas", "temperature", temperature);
    return molarMass / (universalGasConstant * temperature);  // ideal-gas law, models.md §2.1
}

double idealGasDensity(double pressure, double molarMass, double temperature) {
    if (!(pressure > 0.0) || !std::isfinite(pressure))
        throwOutOfRange("gas::idealGas", "pressure (absolute)", pressure, "(0, inf) Pa");
    return pressure * idealGasCompressibility(molarMass, temperature);
}

}  // namespace denseBed::closures::gas
