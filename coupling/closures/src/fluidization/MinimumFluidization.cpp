#include "denseBed/closures/fluidization/MinimumFluidization.h"

#include <cmath>

#include "denseBed/closures/core/ClosureError.h"

namespace denseBed::closures::fluidization {

double archimedesNumber(double d, double rhoP, double rhoG, double muG, double g) {
    requirePositive("fluidization::archimedesNumber", "diameter", d);
    requirePositive("fluidization::archimedesNumber", "gasDensity", rhoG);
    requirePositive("fluidization::archimedesNumber", "gasViscosity", muG);
    requirePositive("fluidization::archimedesNumber", "gravity", g);
    if (!(rhoP > rhoG))
        throwOutOfRange("fluidization::archimedesNumber", "particleDensity", rhoP, "(gasDensity, inf)");
    return rhoG * (rhoP - rhoG) * g * d * d * d / (muG * muG);
}

double ergunMinimumFluidizationVelocity(const ErgunUmfInput& in) {
    const char* where = "fluidization::ergunMinimumFluidizationVelocity";
    requireInRange(where, "voidageAtUmf", in.voidageAtUmf, 0.2, 0.99, "[0.2, 0.99]");
    requireInRange(where, "sphericity", in.sphericity, 0.1, 1.0, "[0.1, 1]");
    const double Ar = archimedesNumber(in.diameter, in.particleDensity, in.gasDensity, in.gasViscosity, in.gravity);
    const double e3 = in.voidageAtUmf * in.voidageAtUmf * in.voidageAtUmf;
    const double a = 1.75 / (in.sphericity * e3);
    const double b = 150.0 * (1.0 - in.voidageAtUmf) / (in.sphericity * in.sphericity * e3);
    // Positive root of a Re^2 + b Re - Ar = 0, written to avoid cancellation for small Ar.
    const double Re = 2.0 * Ar / (b + std::sqrt(b * b + 4.0 * a * Ar));
    return requireFinite(where, "U_mf", Re * in.gasViscosity / (in.gasDensity * in.diameter));
}

double cheungMixtureUmf(double umfSmall, double umfLarge, double xLarge) {
    const char* where = "fluidization::cheungMixtureUmf";
    requirePositive(where, "umfSmall", umfSmall);
    requirePositive(where, "umfLarge", umfLarge);
    requireInRange(where, "massFractionLarge", xLarge, 0.0, 1.0, "[0, 1]");
    return umfSmall * std::pow(umfLarge / umfSmall, xLarge * xLarge);
}

double geometricMeanMixtureUmf(const double* umf, const double* x, std::size_t n) {
    const char* where = "fluidization::geometricMeanMixtureUmf";
    if (n == 0) throwOutOfRange(where, "number of species", 0.0, "[1, inf)");
    double sum = 0.0, logMean = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        requirePositive(where, "umf", umf[i]);
        requireInRange(where, "massFraction", x[i], 0.0, 1.0, "[0, 1]");
        sum += x[i];
        logMean += x[i] * std::log(umf[i]);
    }
    if (std::abs(sum - 1.0) > 1e-6) throwOutOfRange(where, "sum of massFractions", sum, "1 (within 1e-6)");
    return std::exp(logMean);
}

}  // namespace denseBed::closures::fluidization
