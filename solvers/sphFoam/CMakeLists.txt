add_executable(sphFoam sphFoam.cpp Simulation.cpp RunLog.cpp)
target_link_libraries(sphFoam PRIVATE sphFunctions sphCore sphIO sphGeometry)   # sphGeometry: refinement surface regions
