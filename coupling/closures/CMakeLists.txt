# libdenseClosures: every closure of the thesis, plain C++17, SI units, no OpenFOAM/LIGGGHTS/MPI headers.
file(GLOB_RECURSE closure_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(denseClosures SHARED ${closure_sources})
add_library(denseBed::closures ALIAS denseClosures)
target_include_directories(denseClosures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(denseClosures PUBLIC Eigen3::Eigen)
