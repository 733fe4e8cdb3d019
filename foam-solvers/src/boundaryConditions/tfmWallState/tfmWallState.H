/*---------------------------------------------------------------------------*\
  denseBed: what the Johnson-Jackson solids wall conditions read from a
  denseTfmFoam case (constant/tfmProperties, with the keys and defaults of
  tfmModels.H), and the granular state of one wall face.
\*---------------------------------------------------------------------------*/
#ifndef tfmWallState_H
#define tfmWallState_H

#include "fvPatch.H"
#include "IOdictionary.H"
#include "objectRegistry.H"

#include "denseBed/closures/kineticTheory/GranularState.h"
#include "denseBed/closures/kineticTheory/KineticTheoryModels.h"
#include "denseBed/closures/kineticTheory/RadialDistributions.h"

namespace Foam
{

struct tfmWallState
{
    scalar diameter, density, restitution, maxPacking;
    ::denseBed::closures::kineticTheory::RadialDistributionModel rdf;
    ::denseBed::closures::kineticTheory::ShearViscosityModel viscosity;
    ::denseBed::closures::kineticTheory::ConductivityModel conductivity;

    //- Read for the condition `type` on patch p (a FatalError if the case is not a denseTfmFoam one)
    tfmWallState(const objectRegistry& db, const fvPatch& p, const word& type)
    :
        rdf(::denseBed::closures::kineticTheory::defaultRadialDistributionModel()),
        viscosity(::denseBed::closures::kineticTheory::shearViscosityTable().front()),
        conductivity(::denseBed::closures::kineticTheory::conductivityTable().front())
    {
        namespace kt = ::denseBed::closures::kineticTheory;
        if (!db.foundObject<IOdictionary>("tfmProperties"))
        {
            FatalErrorInFunction
                << type << " on patch " << p.name()
                << " needs constant/tfmProperties (a denseTfmFoam case)" << exit(FatalError);
        }
        const dictionary& props = db.lookupObject<IOdictionary>("tfmProperties");
        const dictionary& particles = props.subDict("particles");
        diameter = particles.get<scalar>("diameter");
        density = particles.get<scalar>("density");
        restitution = props.get<scalar>("restitution");
        maxPacking = props.get<scalar>("maxPacking");
        rdf = kt::findRadialDistribution(props.get<word>("radialDistribution"));
        viscosity = kt::findShearViscosityModel(props.getOrDefault<word>("viscosityModel", viscosity.name));
        conductivity = kt::findConductivityModel
        (
            props.getOrDefault<word>("conductivityModel", conductivity.name)
        );
    }

    //- The state at a face, as the solver's closures see it: alpha within [0, 0.999 maxPacking], theta >= 0
    ::denseBed::closures::kineticTheory::GranularState at(const scalar alpha, const scalar theta) const
    {
        const scalar a = min(max(alpha, 0.0), 0.999*maxPacking);
        return ::denseBed::closures::kineticTheory::granularState
        (
            a, diameter, density, max(theta, 0.0), restitution, maxPacking, rdf
        );
    }
};

} // End namespace Foam

#endif
