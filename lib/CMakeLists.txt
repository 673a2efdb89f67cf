# libsph, split by concern (DESIGN.md section 1). Dependencies point one way:
#   sphCore (core, kernels, neighbours, physics, boundary, adaptivity, bodies, integration)
#     uses no file formats and no geometry library;
#   sphIO (io) and sphGeometry (geometry) are used by the programs to build and save state.

function(sph_sources out)
  set(files)
  foreach(dir ${ARGN})
    file(GLOB f CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND files ${f})
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

sph_sources(core_src core kernels neighbours physics boundary adaptivity bodies integration)
add_library(sphCore STATIC ${core_src})
target_include_directories(sphCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphCore PUBLIC Eigen3::Eigen)
if(SPH_ENABLE_OPENMP)
  target_link_libraries(sphCore PUBLIC OpenMP::OpenMP_CXX)
endif()

sph_sources(io_src io)
add_library(sphIO STATIC ${io_src})
# HDF5 is PUBLIC so that test_io can read state files back with HDF5's own reader. The
# programs do not link VTK: particles.vtp is streamed by io/VtpWriter.cpp; the tests read it
# back with VTK's reader (tests/CMakeLists.txt).
target_link_libraries(sphIO PUBLIC sphCore ${HDF5_C_LIBRARIES} PRIVATE yaml-cpp)
target_include_directories(sphIO PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})

# A concern whose folder holds only headers (so far) is an interface library.
function(sph_library name)
  sph_sources(src ${ARGN})
  if(src)
    add_library(${name} STATIC ${src})
    set(${name}_scope PUBLIC PARENT_SCOPE)
  else()
    add_library(${name} INTERFACE)
    set(${name}_scope INTERFACE PARENT_SCOPE)
  endif()
endfunction()

sph_library(sphGeometry geometry)
target_link_libraries(sphGeometry ${sphGeometry_scope} sphCore)

sph_library(sphFunctions functions)
target_link_libraries(sphFunctions ${sphFunctions_scope} sphCore sphIO)
