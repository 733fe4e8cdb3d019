# OpenFOAM side of denseBed (issue 5): run-time-selectable wrappers of the closures library.
# Built only against the v1912 dev overlay (cmake/OpenFOAM1912.cmake); docs/foam-models.md.
if(NOT DENSEBED_HAVE_OPENFOAM)
  return()
endif()

set(_foamSolvers ${DENSEBED_OPENFOAM_SRC}/../applications/solvers/multiphase/twoPhaseEulerFoam)
foreach(l compressibleEulerianInterfacialModels compressibleTwoPhaseSystem phaseCompressibleTurbulenceModels)
  find_library(OF_${l} ${l} PATHS /usr/lib NO_DEFAULT_PATH REQUIRED)
endforeach()

# libdenseFoamModels: drag, radial, granular pressure, viscosity and conductivity models for
# Debian's twoPhaseEulerFoam (libs ("libdenseFoamModels.so") in controlDict).
set(_models ${CMAKE_CURRENT_SOURCE_DIR}/src/denseFoamModels)
add_library(denseFoamModels SHARED
  ${_models}/dragModels/closureDrag/closureDragModels.C
  ${_models}/radialModels/closureRadial/closureRadialModels.C
  ${_models}/granularPressureModels/Nieuwland/NieuwlandPressure.C
  ${_models}/viscosityModels/Nieuwland/NieuwlandViscosity.C
  ${_models}/conductivityModels/Nieuwland/NieuwlandConductivity.C)
target_include_directories(denseFoamModels PUBLIC
  ${_models}/closureFields
  ${_models}/dragModels/closureDrag
  ${_models}/radialModels/closureRadial
  ${_models}/granularPressureModels/Nieuwland
  ${_models}/viscosityModels/Nieuwland
  ${_models}/conductivityModels/Nieuwland)
# twoPhaseEulerFoam's own dirs first: its kineticTheory viscosityModel.H shadows the
# incompressible transport viscosityModel.H (whose lnInclude is therefore not on the path).
target_include_directories(denseFoamModels SYSTEM PUBLIC
  ${_foamSolvers}/twoPhaseSystem/lnInclude
  ${_foamSolvers}/interfacialModels/lnInclude
  ${_foamSolvers}/phaseCompressibleTurbulenceModels/lnInclude
  ${DENSEBED_OPENFOAM_SRC}/transportModels/compressible/lnInclude
  ${DENSEBED_OPENFOAM_SRC}/thermophysicalModels/basic/lnInclude
  ${DENSEBED_OPENFOAM_SRC}/transportModels/incompressible/transportModel
  ${DENSEBED_OPENFOAM_SRC}/TurbulenceModels/turbulenceModels/lnInclude
  ${DENSEBED_OPENFOAM_SRC}/TurbulenceModels/compressible/lnInclude
  ${DENSEBED_OPENFOAM_SRC}/TurbulenceModels/phaseCompressible/lnInclude)
target_link_libraries(denseFoamModels PUBLIC
  OpenFOAM::core denseBed::closures
  ${OF_compressibleEulerianInterfacialModels} ${OF_compressibleTwoPhaseSystem}
  ${OF_phaseCompressibleTurbulenceModels})
# OpenFOAM headers are SYSTEM; the unused-parameter warnings of the virtual interfaces
# (alphaMinFriction, ...) are the only ones left on our own code.
target_compile_options(denseFoamModels PRIVATE -Wno-unused-parameter)

# libdenseBoundaryConditions: boundary conditions of the thesis cases (orificeInletVelocity: the
# chapter-4 background inlet plus a timed orifice jet; johnsonJacksonSlip and johnsonJacksonTheta: the
# solids partial-slip and granular-energy walls of the TFM), linked into the three solvers below.
add_library(denseBoundaryConditions SHARED
  src/boundaryConditions/orificeInletVelocity/orificeInletVelocityFvPatchVectorField.C
  src/boundaryConditions/johnsonJacksonSlip/johnsonJacksonSlipFvPatchVectorField.C
  src/boundaryConditions/johnsonJacksonTheta/johnsonJacksonThetaFvPatchScalarField.C)
target_include_directories(denseBoundaryConditions PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src/boundaryConditions/orificeInletVelocity
  ${CMAKE_CURRENT_SOURCE_DIR}/src/boundaryConditions/tfmWallState
  ${CMAKE_CURRENT_SOURCE_DIR}/src/boundaryConditions/johnsonJacksonSlip
  ${CMAKE_CURRENT_SOURCE_DIR}/src/boundaryConditions/johnsonJacksonTheta)
target_link_libraries(denseBoundaryConditions PUBLIC OpenFOAM::core denseBed::closures)
target_compile_options(denseBoundaryConditions PRIVATE -Wno-unused-parameter -Wno-old-style-cast)

# denseDemFoam: CFD-DEM with LIGGGHTS in the same process.
add_subdirectory(denseDemFoam)
add_subdirectory(denseTfmFoam)
add_subdirectory(denseMfmFoam)

# The thesis boundary conditions are available in every solver without a libs () entry.
foreach(_solver denseDemFoam denseTfmFoam denseMfmFoam)
  target_link_libraries(${_solver} PRIVATE denseBoundaryConditions)
endforeach()
