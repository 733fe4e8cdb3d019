#pragma once
// The TFM kinetic-theory closure families, each selectable by name (denseTfmFoam's tfmProperties keys
// solidsPressureModel, viscosityModel, conductivityModel, dissipationModel; docs/tfm.md). Every entry
// is a plain function pointer of GranularState.h's convention, chosen once outside the cell loops, and
// homogeneous in theta (P_s ~ theta, mu_s and kappa_s ~ theta^1/2, gamma0 ~ theta^3/2, gamma1 ~ theta),
// which the solver's theta scaling relies on. The first entry of each table is the thesis's
// (Nieuwland/Kuipers KTGF, models.md §3.2) and the default.
#include <string>
#include <vector>

#include "denseBed/closures/kineticTheory/GranularState.h"

namespace denseBed::closures::kineticTheory {

using GranularClosure = double (*)(const GranularState&);

struct SolidsPressureModel {
    const char* name;
    const char* citation;
    GranularClosure pressure;  // P_s [Pa]
};
struct ShearViscosityModel {
    const char* name;
    const char* citation;
    GranularClosure shearViscosity;  // mu_s [Pa s] (the bulk viscosity is Lun's in every set)
};
struct ConductivityModel {
    const char* name;
    const char* citation;
    GranularClosure conductivity;  // kappa_s [kg/m/s]
};
struct DissipationModel {
    const char* name;
    const char* citation;
    GranularClosure rate;                   // gamma0 [W/m^3]
    GranularClosure divergenceCoefficient;  // gamma1 [Pa], gamma_s = gamma0 - gamma1 div(u_s)
};

std::vector<SolidsPressureModel> solidsPressureTable();
std::vector<ShearViscosityModel> shearViscosityTable();
std::vector<ConductivityModel> conductivityTable();
std::vector<DissipationModel> dissipationTable();

// The entry called `name` (exact spelling); ClosureError listing the valid names if there is none.
SolidsPressureModel findSolidsPressureModel(const std::string& name);
ShearViscosityModel findShearViscosityModel(const std::string& name);
ConductivityModel findConductivityModel(const std::string& name);
DissipationModel findDissipationModel(const std::string& name);

// "Nieuwland, SyamlalRogersOBrien" etc., for messages.
std::string solidsPressureModelNames();
std::string shearViscosityModelNames();
std::string conductivityModelNames();
std::string dissipationModelNames();

}  // namespace denseBed::closures::kineticTheory
