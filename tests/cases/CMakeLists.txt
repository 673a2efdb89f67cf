# Case tests: the programs run on small cases, then sphCheck measures the result.
#   integration: tutorials end to end at a coarse dp, restart, guard, bad input
#   physics:     still water and dam break against hydrostatics and the experiment
#   long:        the same at the tutorials' full resolution and duration (not in ./Alltest)
add_executable(sphCheck sphCheck.cpp)
target_link_libraries(sphCheck PRIVATE sphIO)

set(T ${PROJECT_SOURCE_DIR}/tutorials)
set(W ${CMAKE_CURRENT_BINARY_DIR}/work)
set(S ${CMAKE_CURRENT_SOURCE_DIR})
# One thread per test: ctest runs two tests at once on the two cores, and OpenMP threads that
# wait on a busy core slow a run many times over. threads_identical checks 1 against 2 threads.
set(ENV_VARS "SPH_BIN=$<TARGET_FILE_DIR:sphFoam>;SPH_CHECK=$<TARGET_FILE:sphCheck>;OMP_NUM_THREADS=1")

function(sph_case_run name labels)
  add_test(NAME ${name} COMMAND ${S}/runCase.sh ${W}/${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" ENVIRONMENT "${ENV_VARS}" FIXTURES_SETUP ${name})
endfunction()
function(sph_case_check name fixture labels)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" ENVIRONMENT "${ENV_VARS}" FIXTURES_REQUIRED ${fixture})
endfunction()

# ---- tutorials end to end at a coarse dp, and ParaView/VTK loads what they wrote
set(PVD_CHECK ${PROJECT_SOURCE_DIR}/scripts/check-pvd.py)
sph_case_run(tutorial_damBreak2D integration ${T}/damBreak/damBreak2D
  system/preProcessDict:dp=0.05 system/controlDict:endTime=0.2 system/controlDict:writeInterval=0.05)
sph_case_check(tutorial_damBreak2D_pvd tutorial_damBreak2D integration python3 ${PVD_CHECK} ${W}/tutorial_damBreak2D)
sph_case_check(tutorial_damBreak2D_inside tutorial_damBreak2D integration
  $<TARGET_FILE:sphCheck> inside ${W}/tutorial_damBreak2D 0 0 4 4)
sph_case_check(tutorial_damBreak2D_mass tutorial_damBreak2D integration
  $<TARGET_FILE:sphCheck> mass ${W}/tutorial_damBreak2D)

sph_case_run(tutorial_damBreak3D integration ${T}/damBreak/damBreak3D
  system/controlDict:endTime=0.05 system/controlDict:writeInterval=0.025)
sph_case_check(tutorial_damBreak3D_pvd tutorial_damBreak3D integration python3 ${PVD_CHECK} ${W}/tutorial_damBreak3D)
sph_case_check(tutorial_damBreak3D_mass tutorial_damBreak3D integration
  $<TARGET_FILE:sphCheck> mass ${W}/tutorial_damBreak3D)

sph_case_run(tutorial_stillWater2D integration ${T}/stillWater/stillWater2D
  system/preProcessDict:dp=0.05 system/controlDict:endTime=0.2 system/controlDict:writeInterval=0.1)
sph_case_check(tutorial_stillWater2D_pvd tutorial_stillWater2D integration python3 ${PVD_CHECK} ${W}/tutorial_stillWater2D)

# ---- restart gives bit-identical particles (symplectic and Verlet)
add_test(NAME restart_symplectic COMMAND ${S}/restart.sh ${W}/restart_symplectic ${T}/damBreak/damBreak2D 0.1 0.2
  system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05)
add_test(NAME restart_verlet COMMAND ${S}/restart.sh ${W}/restart_verlet ${T}/damBreak/damBreak2D 0.1 0.2
  system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05 system/sphSchemes:timeScheme=verlet)
set_tests_properties(restart_symplectic restart_verlet PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")

# ---- the thread count does not change a result (2-D dam break, 3-D dam break)
add_test(NAME threads_identical_2D COMMAND ${S}/threads.sh ${W}/threads_2D ${T}/damBreak/damBreak2D 0.1
  system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05)
add_test(NAME threads_identical_3D COMMAND ${S}/threads.sh ${W}/threads_3D ${T}/damBreak/damBreak3D 0.02
  system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.01)
set_tests_properties(threads_identical_2D threads_identical_3D PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")

# ---- purgeWrite keeps the newest folders (and 0), and the pvd follows
add_test(NAME purgeWrite COMMAND ${S}/purge.sh ${W}/purgeWrite ${T}/damBreak/damBreak2D system/preProcessDict:dp=0.05)
set_tests_properties(purgeWrite PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")

# ---- particles leaving the domain are excluded and accounted for
add_test(NAME exclusion_spillOver2D COMMAND ${S}/exclusion.sh ${W}/exclusion_spillOver2D ${S}/data/spillOver2D)
set_tests_properties(exclusion_spillOver2D PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")

# ---- the stability guard stops a fixed deltaT far above the CFL limit (about 1e-4 s here)
add_test(NAME guard_fixedDeltaT COMMAND ${S}/guard.sh ${W}/guard_fixedDeltaT ${T}/damBreak/damBreak2D
  system/preProcessDict:dp=0.05 system/controlDict:endTime=0.5 system/controlDict:deltaT=0.004)
set_tests_properties(guard_fixedDeltaT PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")

# ---- bad input through the programs: one line on stderr, the case untouched
add_test(NAME badInput_sphFoam_unknownKey COMMAND ${S}/badInput.sh ${W}/bad1 ${T}/damBreak/damBreak2D sphFoam
  system/controlDict:endTme=1)
add_test(NAME badInput_sphPreProcess_negativeDp COMMAND ${S}/badInput.sh ${W}/bad2 ${T}/damBreak/damBreak2D sphPreProcess
  system/preProcessDict:dp=-0.01)
# a system/refinementDict asking for variable resolution, which this version does not have
add_test(NAME badInput_sphFoam_refinement COMMAND ${S}/badInput.sh ${W}/bad3 ${T}/damBreak/damBreak2D sphFoam
  system/refinementDict:enabled=true)
set_tests_properties(badInput_sphFoam_unknownKey badInput_sphPreProcess_negativeDp badInput_sphFoam_refinement PROPERTIES LABELS integration
  ENVIRONMENT "${ENV_VARS}")

# ---- physics: still water for 5 s at the tutorial's dp 0.025 (tens of thousands of steps)
sph_case_run(physics_stillWater2D physics ${T}/stillWater/stillWater2D system/controlDict:writeInterval=1)
# 5 % below the first kernel layer under the surface, speeds under 2 % of sqrt(g H) (issue #2)
sph_case_check(physics_stillWater2D_hydrostatic physics_stillWater2D physics
  $<TARGET_FILE:sphCheck> hydrostatic ${W}/physics_stillWater2D 5 1.0 0.05 0.02)
# the settled tank (t = 5 s): walls and floor carry the weight within 2 %, the side wall takes the
# hydrostatic thrust within 3 % (issue #6)
sph_case_check(physics_stillWater2D_tankForce physics_stillWater2D physics
  ${S}/tankForces.sh ${W}/physics_stillWater2D 5)
sph_case_check(physics_stillWater2D_inside physics_stillWater2D physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_stillWater2D 0 0 2 2)

# ---- physics: dam break at the tutorial's dp 0.02 against Koshizuka & Oka (1996)
sph_case_run(physics_damBreak2D physics ${T}/damBreak/damBreak2D system/controlDict:endTime=0.8
  system/controlDict:writeInterval=0.02)
# The measured front lags an instantaneous release (the experiment's gate takes a finite,
# undocumented time to clear the column), so the experiment is allowed a start lag
# |tau| <= 0.1 s (0.22 sqrt(H/g)), fitted and reported. After the shift the RMS front error
# must stay below 0.05 H = 0.1 m = 5 dp: the tip of a particle front is resolved to a few dp
# and the tabulated points scatter by about 2 cm. Ritter's ideal front is never exceeded.
sph_case_check(physics_damBreak2D_front physics_damBreak2D physics
  $<TARGET_FILE:sphCheck> front ${W}/physics_damBreak2D ${T}/damBreak/damBreak2D/constant/experiments/koshizuka_oka_1996_front.txt 1.0 2.0 0.05 0.1)
sph_case_check(physics_damBreak2D_inside physics_damBreak2D physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_damBreak2D 0 0 4 4)

# ---- long: the dam break at dp 0.01 (20,000 fluid particles), same checks and tolerances
sph_case_run(long_damBreak2D_dp001 long ${T}/damBreak/damBreak2D system/preProcessDict:dp=0.01
  system/controlDict:endTime=0.8 system/controlDict:writeInterval=0.02)
sph_case_check(long_damBreak2D_dp001_front long_damBreak2D_dp001 long
  $<TARGET_FILE:sphCheck> front ${W}/long_damBreak2D_dp001 ${T}/damBreak/damBreak2D/constant/experiments/koshizuka_oka_1996_front.txt 1.0 2.0 0.05 0.1)
sph_case_check(long_damBreak2D_dp001_inside long_damBreak2D_dp001 long
  $<TARGET_FILE:sphCheck> inside ${W}/long_damBreak2D_dp001 0 0 4 4)
