#pragma once
// The ONE source of truth for the flow/DEM step ratio (models.md §2.6: the DEM sub-cycles
// Delta t_flow / Delta t_DEM steps per flow step with the gas frozen).
#include <stdexcept>
#include <string>

namespace denseBed::cfdDem {

class CouplingError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class CouplingClock {
public:
    // Throws CouplingError naming both values unless flowStep is an integer multiple (>= 1) of demStep
    // to 1e-9 relative.
    CouplingClock(double flowStep, double demStep);

    double flowStep() const { return flowStep_; }
    double demStep() const { return demStep_; }
    int demStepsPerFlowStep() const { return ratio_; }

private:
    double flowStep_, demStep_;
    int ratio_;
};

}  // namespace denseBed::cfdDem
