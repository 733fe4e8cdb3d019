#include "denseBed/closures/contact/SpringDashpot.h"

#include <cmath>
#include <limits>

#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/core/Constants.h"

namespace denseBed::closures::contact {

namespace {
// pi^2 + ln^2 e, the factor that recurs in T1-3, T1-4 and T1-11 to T1-13.
double periodFactor(double e) {
    const double l = std::log(e);
    return pi * pi + l * l;
}
void checkRestitution(const char* where, const char* argument, double e) {
    requireInRange(where, argument, e, 0.0, 1.0, "[0, 1]");
}
}  // namespace

double reducedMass(double massA, double massB) {
    requirePositive("contact::reducedMass", "massA", massA);
    requirePositive("contact::reducedMass", "massB", massB);
    return massA * massB / (massA + massB);
}

double reducedMassWithWall(double massA) {
    requirePositive("contact::reducedMassWithWall", "massA", massA);
    return massA;
}

double normalDamping(double en, double kn, double mab) {
    checkRestitution("contact::normalDamping", "normalRestitution", en);
    requirePositive("contact::normalDamping", "normalStiffness", kn);
    requirePositive("contact::normalDamping", "reducedMass", mab);
    if (en == 0.0) return 2.0 * std::sqrt(mab * kn);
    return 2.0 * std::fabs(std::log(en)) * std::sqrt(mab * kn) / std::sqrt(periodFactor(en));  // ln e <= 0
}

double tangentialDamping(double et, double kt, double mab) {
    checkRestitution("contact::tangentialDamping", "tangentialRestitution", et);
    requirePositive("contact::tangentialDamping", "tangentialStiffness", kt);
    requirePositive("contact::tangentialDamping", "reducedMass", mab);
    const double effectiveMass = 2.0 / 7.0 * mab;
    if (et == 0.0) return 2.0 * std::sqrt(effectiveMass * kt);
    return 2.0 * std::fabs(std::log(et)) * std::sqrt(effectiveMass * kt) / std::sqrt(periodFactor(et));
}

double tangentialStiffness(double kn, double en, double et) {
    requirePositive("contact::tangentialStiffness", "normalStiffness", kn);
    // e = 0 would make ln^2 e infinite: the ratio of periods is then undefined.
    requireInRange("contact::tangentialStiffness", "normalRestitution", en, std::numeric_limits<double>::min(), 1.0, "(0, 1]");
    requireInRange("contact::tangentialStiffness", "tangentialRestitution", et, std::numeric_limits<double>::min(), 1.0, "(0, 1]");
    return 2.0 / 7.0 * kn * periodFactor(et) / periodFactor(en);
}

double normalContactTime(double kn, double en, double mab) {
    requirePositive("contact::normalContactTime", "normalStiffness", kn);
    requireInRange("contact::normalContactTime", "normalRestitution", en, std::numeric_limits<double>::min(), 1.0, "(0, 1]");
    requirePositive("contact::normalContactTime", "reducedMass", mab);
    return std::sqrt(periodFactor(en) * mab / kn);
}

double tangentialContactTime(double kt, double et, double mab) {
    requirePositive("contact::tangentialContactTime", "tangentialStiffness", kt);
    requireInRange("contact::tangentialContactTime", "tangentialRestitution", et, std::numeric_limits<double>::min(), 1.0, "(0, 1]");
    requirePositive("contact::tangentialContactTime", "reducedMass", mab);
    return std::sqrt(periodFactor(et) * 2.0 * mab / (7.0 * kt));
}

double recommendedTimeStep(double contactTime, double stepsPerContact) {
    requirePositive("contact::recommendedTimeStep", "contactTime", contactTime);
    requireInRange("contact::recommendedTimeStep", "stepsPerContact", stepsPerContact, 1.0, 1e6, "[1, 1e6]");
    return contactTime / stepsPerContact;
}

double maximumOverlap(double kn, double mab, double approachSpeed) {
    requirePositive("contact::maximumOverlap", "normalStiffness", kn);
    requirePositive("contact::maximumOverlap", "reducedMass", mab);
    requireNonNegative("contact::maximumOverlap", "approachSpeed", approachSpeed);
    return approachSpeed * std::sqrt(mab / kn);
}

SpringDashpotParameters springDashpot(double kn, double en, double et, double friction, double mab) {
    requireNonNegative("contact::springDashpot", "friction", friction);
    const double kt = tangentialStiffness(kn, en, et);
    return {kn,
            kt,
            normalDamping(en, kn, mab),
            tangentialDamping(et, kt, mab),
            friction,
            normalContactTime(kn, en, mab),
            tangentialContactTime(kt, et, mab)};
}

}  // namespace denseBed::closures::contact
