add_executable(sphPreProcess sphPreProcess.cpp)
target_link_libraries(sphPreProcess PRIVATE sphGeometry sphIO sphCore)
target_compile_definitions(sphPreProcess PRIVATE SPH_VERSION="${PROJECT_VERSION}")
