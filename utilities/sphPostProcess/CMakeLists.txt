add_executable(sphPostProcess sphPostProcess.cpp PlotRunner.cpp)
target_link_libraries(sphPostProcess PRIVATE sphFunctions sphIO sphCore)
# The plotting script is found next to the build tree (or via $SPH_PLOT_SCRIPT); the source
# tree is the last resort.
target_compile_definitions(sphPostProcess PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
