# libdenseFoamModels (docs/foam-models.md): parity with the closures inside OpenFOAM, and Debian's
# twoPhaseEulerFoam running the fluidisedBed tutorials with our models loaded through libs (...).
if(NOT DENSEBED_HAVE_OPENFOAM)
  return()
endif()
find_package(MPI REQUIRED COMPONENTS C)

set(_run ${CMAKE_CURRENT_SOURCE_DIR}/runFluidisedBed.sh)
set(_lib $<TARGET_FILE:denseFoamModels>)
set(_env "WM_PROJECT_DIR=/usr/share/openfoam;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Parity: every wrapped model against its closure to 1e-12, on the tutorial's mesh.
add_executable(foamModelsParityTests FoamModelsParityTest.cpp)
target_link_libraries(foamModelsParityTests PRIVATE denseFoamModels MPI::MPI_C GTest::gtest)
target_compile_options(foamModelsParityTests PRIVATE -Wno-unused-parameter)
target_compile_definitions(foamModelsParityTests PRIVATE OMPI_SKIP_MPICXX)
set(_parityCase ${CMAKE_CURRENT_BINARY_DIR}/parityCase)
add_test(NAME foam.models.prepareParityCase COMMAND ${_run} prepare ${_lib} ${_parityCase})
set_tests_properties(foam.models.prepareParityCase PROPERTIES FIXTURES_SETUP foamParityCase
  LABELS foam ENVIRONMENT "${_env}" PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL \\(" TIMEOUT 60)
add_test(NAME foam.models.parity COMMAND foamModelsParityTests -case ${_parityCase})
set_tests_properties(foam.models.parity PROPERTIES FIXTURES_REQUIRED foamParityCase
  LABELS foam ENVIRONMENT "${_env}" TIMEOUT 120)

# Debian's /usr/bin/twoPhaseEulerFoam with libs ("libdenseFoamModels.so"), 50 steps each.
foreach(mode drag kineticTheory unknownDrag badLibs)
  add_test(NAME foam.twoPhaseEulerFoam.fluidisedBed.${mode}
           COMMAND ${_run} ${mode} ${_lib} ${CMAKE_CURRENT_BINARY_DIR}/fluidisedBed-${mode})
  set_tests_properties(foam.twoPhaseEulerFoam.fluidisedBed.${mode} PROPERTIES
    LABELS foam ENVIRONMENT "${_env}" PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL \\("
    TIMEOUT 300)
endforeach()
