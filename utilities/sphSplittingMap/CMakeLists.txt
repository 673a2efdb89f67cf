add_executable(sphSplittingMap sphSplittingMap.cpp)
target_link_libraries(sphSplittingMap PRIVATE sphCore)
# The plotting script scripts/plot-splitting-map.py is found in the source tree.
target_compile_definitions(sphSplittingMap PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
