# Unit tests: one GoogleTest executable per lib/ folder (tests/ mirrors lib/), label "unit".
# Integration and physics tests run the programs on small cases: labels "integration",
# "physics"; long variants carry the label "long" and are excluded from ./Alltest by default.
find_package(GTest REQUIRED)
include(GoogleTest)

foreach(dir core kernels neighbours physics boundary adaptivity bodies integration io geometry functions)
  file(GLOB src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(src)
    add_executable(test_${dir} ${src})
    # VTK: the tests read particles.vtp back with VTK's own XML reader.
    target_link_libraries(test_${dir} PRIVATE sphCore sphIO sphGeometry sphFunctions GTest::gtest_main ${VTK_LIBRARIES})
    target_compile_definitions(test_${dir} PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_include_directories(test_${dir} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})   # tests/support
    gtest_discover_tests(test_${dir} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

if(SPH_BUILD_PROGRAMS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cases/CMakeLists.txt)
  add_subdirectory(cases)
endif()
if(SPH_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
