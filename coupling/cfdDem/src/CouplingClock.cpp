#include "denseBed/cfdDem/CouplingClock.h"

#include <cmath>
#include <sstream>

namespace denseBed::cfdDem {

CouplingClock::CouplingClock(double flowStep, double demStep) : flowStep_(flowStep), demStep_(demStep), ratio_(0) {
    std::ostringstream msg;
    msg.precision(12);
    if (!(flowStep > 0.0) || !(demStep > 0.0)) {
        msg << "coupling: the flow time step (" << flowStep << " s) and the DEM time step (" << demStep
            << " s) must both be positive";
        throw CouplingError(msg.str());
    }
    const double ratio = flowStep / demStep;
    const double nearest = std::round(ratio);
    if (nearest < 1.0 || std::abs(ratio - nearest) > 1e-9 * ratio) {
        msg << "coupling: the flow time step (" << flowStep << " s) is not an integer multiple of the DEM time step ("
            << demStep << " s): ratio " << ratio << "; choose deltaT = N x the LIGGGHTS timestep";
        throw CouplingError(msg.str());
    }
    ratio_ = static_cast<int>(nearest);
}

}  // namespace denseBed::cfdDem
