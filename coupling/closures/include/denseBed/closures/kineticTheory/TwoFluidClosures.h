#pragma once
// Every TFM kinetic-theory closure (Nieuwland/Kuipers KTGF, models.md §3.2-3.3), one include.
// Convention (mixture-volume) and units: GranularState.h. docs/models/kinetic-theory.md has the table.
#include "denseBed/closures/kineticTheory/Conductivity.h"
#include "denseBed/closures/kineticTheory/Dissipation.h"
#include "denseBed/closures/kineticTheory/FrictionalStress.h"
#include "denseBed/closures/kineticTheory/GranularState.h"
#include "denseBed/closures/kineticTheory/KineticTheoryModels.h"
#include "denseBed/closures/kineticTheory/MaxPacking.h"
#include "denseBed/closures/kineticTheory/MixtureRadialDistribution.h"
#include "denseBed/closures/kineticTheory/RadialDistributions.h"
#include "denseBed/closures/kineticTheory/SolidsPressure.h"
#include "denseBed/closures/kineticTheory/Viscosity.h"
