#include "denseBed/closures/kineticTheory/KineticTheoryModels.h"

#include "denseBed/closures/kineticTheory/Conductivity.h"
#include "denseBed/closures/kineticTheory/Dissipation.h"
#include "denseBed/closures/kineticTheory/SolidsPressure.h"
#include "denseBed/closures/kineticTheory/Viscosity.h"

namespace denseBed::closures::kineticTheory {

namespace {
// The thesis's viscosity and conductivity carry the Chapman-Cowling factors (GranularState.h).
double nieuwlandShearViscosity(const GranularState& s) { return solidsShearViscosity(s); }
double nieuwlandConductivity(const GranularState& s) { return granularConductivity(s); }

template <class Entry>
std::string namesOf(const std::vector<Entry>& table) {
    std::string names;
    for (const auto& m : table) names += (names.empty() ? "" : ", ") + std::string(m.name);
    return names;
}

template <class Entry>
Entry find(const std::vector<Entry>& table, const std::string& name, const char* family) {
    for (const auto& m : table)
        if (name == m.name) return m;
    throw ClosureError(std::string("kineticTheory: unknown ") + family + " '" + name + "' (valid: " +
                       namesOf(table) + ")");
}
}  // namespace

std::vector<SolidsPressureModel> solidsPressureTable() {
    return {{"Nieuwland", "Lun et al. (1984) / Nieuwland et al. (1996); models.md §3.2", &solidsPressure},
            {"SyamlalRogersOBrien", "Syamlal, Rogers & O'Brien (1993), MFIX theory guide",
             &syamlalRogersOBrienSolidsPressure}};
}

std::vector<ShearViscosityModel> shearViscosityTable() {
    return {{"Nieuwland", "Nieuwland et al. (1996), c_mu = 1.016; models.md §3.2", &nieuwlandShearViscosity},
            {"Gidaspow", "Gidaspow (1994), ch. 9 (c_mu = 1)", &gidaspowShearViscosity},
            {"Syamlal", "Syamlal, Rogers & O'Brien (1993), MFIX theory guide", &syamlalShearViscosity}};
}

std::vector<ConductivityModel> conductivityTable() {
    return {{"Nieuwland", "Nieuwland et al. (1996), c_kappa = 1.02513; models.md §3.2", &nieuwlandConductivity},
            {"Gidaspow", "Gidaspow (1994), ch. 9 (c_kappa = 1)", &gidaspowGranularConductivity},
            {"Syamlal", "Syamlal, Rogers & O'Brien (1993), MFIX theory guide", &syamlalGranularConductivity}};
}

std::vector<DissipationModel> dissipationTable() {
    return {{"Nieuwland", "Lun et al. (1984), with the div(u_s) term; models.md §3.2", &collisionalDissipationRate,
             &collisionalDissipationDivergenceCoefficient},
            {"JenkinsSavage", "Jenkins & Savage (1983), no div(u_s) term", &collisionalDissipationRate,
             &jenkinsSavageDivergenceCoefficient}};
}

SolidsPressureModel findSolidsPressureModel(const std::string& name) {
    return find(solidsPressureTable(), name, "solidsPressureModel");
}
ShearViscosityModel findShearViscosityModel(const std::string& name) {
    return find(shearViscosityTable(), name, "viscosityModel");
}
ConductivityModel findConductivityModel(const std::string& name) {
    return find(conductivityTable(), name, "conductivityModel");
}
DissipationModel findDissipationModel(const std::string& name) {
    return find(dissipationTable(), name, "dissipationModel");
}

std::string solidsPressureModelNames() { return namesOf(solidsPressureTable()); }
std::string shearViscosityModelNames() { return namesOf(shearViscosityTable()); }
std::string conductivityModelNames() { return namesOf(conductivityTable()); }
std::string dissipationModelNames() { return namesOf(dissipationTable()); }

}  // namespace denseBed::closures::kineticTheory
