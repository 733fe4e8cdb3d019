# denseTfmFoam: Two-Fluid Model (KTGF) solver; closures from the closures library (docs/tfm.md).
add_executable(denseTfmFoam denseTfmFoam.C)
target_include_directories(denseTfmFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/../src/fvTools
                           ${CMAKE_CURRENT_SOURCE_DIR}/../src/denseFoamModels/closureFields
                           ${CMAKE_CURRENT_SOURCE_DIR}/../src/densePhaseSystem)
target_link_libraries(denseTfmFoam PRIVATE OpenFOAM::core denseBed::closures)
target_compile_options(denseTfmFoam PRIVATE -Wno-unused-parameter -Wno-old-style-cast)
