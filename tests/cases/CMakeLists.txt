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
function(sph_case_check name fixture labels)   # fixture: one name or a ;-list
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" ENVIRONMENT "${ENV_VARS}" FIXTURES_REQUIRED "${fixture}")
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
# variable resolution with LUST walls: refined particles at the floor and the right wall, whose
# fictitious sums are added per particle after its pair sums (ForceEvaluationVariableH.h)
add_test(NAME threads_identical_VR_lust COMMAND ${S}/threads.sh ${W}/threads_VR_lust ${T}/stillWater/stillWater2D 0.1
  system/sphSchemes:boundary=lust system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05
  system/refinementDict:maxLevel=1 "system/refinementDict:regions={corner: {box: {min: [1.0, -0.1], max: [2.1, 2.0]}, level: 1}}"
  "system/refinementDict:splitting={stencil: square}")
set_tests_properties(threads_identical_VR_lust PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")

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
# a system/refinementDict with an out-of-range maxLevel (1..6)
add_test(NAME badInput_sphFoam_refinement COMMAND ${S}/badInput.sh ${W}/bad3 ${T}/damBreak/damBreak2D sphFoam
  system/refinementDict:maxLevel=9)
set_tests_properties(badInput_sphFoam_unknownKey badInput_sphPreProcess_negativeDp badInput_sphFoam_refinement PROPERTIES LABELS integration
  ENVIRONMENT "${ENV_VARS}")
# (variable resolution with INTEGRAL walls runs since session 6: tutorial_damBreak2DRefined_integral
# and the tests after it at the end of this file; docs/boundary-conditions.md "INTEGRAL with
# variable resolution")

# ---- bad geometry through sphPreProcess (issue 3): an open mesh, a missing surface file, fluid
#      entirely inside a wall, dp = 0; one line naming the file, the case untouched
set(SPH2 ${T}/damBreak/spheric2DamBreak3D)
# drop the last of the obstacle's 12 triangles (binary STL: 80-byte header, count, 50 bytes each)
add_test(NAME badGeometry_openMesh COMMAND ${S}/badGeometry.sh ${W}/badGeo1 ${SPH2}
  "python3 -c \"import struct;p='constant/triSurface/obstacle.stl';b=open(p,'rb').read();n=struct.unpack('<I',b[80:84])[0];open(p,'wb').write(b[:80]+struct.pack('<I',n-1)+b[84:84+50*(n-1)])\""
  obstacle.stl "closed surface" "border edges")
add_test(NAME badGeometry_missingFile COMMAND ${S}/badGeometry.sh ${W}/badGeo2 ${SPH2}
  "rm constant/triSurface/obstacle.stl" preProcessDict walls.obstacle.stl "not found")
add_test(NAME badGeometry_fluidInsideWall COMMAND ${S}/badGeometry.sh ${W}/badGeo3 ${T}/stillWater/wedge2D
  "sed -i 's|water: {fillBelow: 0.6}|water: {box: {min: [0.9, 0.02], max: [1.1, 0.1]}}|' system/preProcessDict"
  preProcessDict "key 'fluid'" "inside a wall")
add_test(NAME badInput_sphPreProcess_zeroDp3D COMMAND ${S}/badInput.sh ${W}/badGeo4 ${SPH2} sphPreProcess
  system/preProcessDict:dp=0)
set_tests_properties(badGeometry_openMesh badGeometry_missingFile badGeometry_fluidInsideWall
  badInput_sphPreProcess_zeroDp3D PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")

# ---- issue 3's geometry tutorials: pre-processing at the coarse default dp, and a short run
sph_case_run(tutorial_spheric2DamBreak3D integration ${SPH2}
  system/controlDict:endTime=0.02 system/controlDict:writeInterval=0.01)
sph_case_check(tutorial_spheric2DamBreak3D_mass tutorial_spheric2DamBreak3D integration
  $<TARGET_FILE:sphCheck> mass ${W}/tutorial_spheric2DamBreak3D)
sph_case_run(tutorial_wedge2D integration ${T}/stillWater/wedge2D
  system/controlDict:endTime=0.2 system/controlDict:writeInterval=0.1)
sph_case_check(tutorial_wedge2D_inside tutorial_wedge2D integration
  $<TARGET_FILE:sphCheck> inside ${W}/tutorial_wedge2D 0 0 2 1.2)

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

# ---- sphPostProcess -compare: two resolutions of the 2-D dam break on one plot per gauge, the
#      joined series and the error measures against Koshizuka & Oka checked (compare.sh)
add_test(NAME postProcess_compare COMMAND ${S}/compare.sh ${W}/postProcess_compare ${T}/damBreak/damBreak2D)
set_tests_properties(postProcess_compare PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}" SKIP_RETURN_CODE 77)

# ---- the output files load in fluidfoam and foamlib with the csv twins' values; skipped (77)
#      without a python that has them ($SPH_READERS_PYTHON or /tmp/foamvenv, see foamReaders.sh)
add_test(NAME postProcess_foamReaders COMMAND ${S}/foamReaders.sh ${W}/postProcess_foamReaders ${T}/damBreak/damBreak2D)
set_tests_properties(postProcess_foamReaders PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}" SKIP_RETURN_CODE 77)

# ---- variable resolution (docs/variable-resolution.md)
# restart with a box region sweeping through the still-water tank at 2 m/s: particles split at
# its front and coalesce behind it on both sides of the restart time; bit-identical at the end
add_test(NAME restart_refinement COMMAND ${S}/restart.sh ${W}/restart_refinement ${T}/stillWater/stillWater2D 0.1 0.2
  system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05
  system/refinementDict:maxLevel=1
  "system/refinementDict:regions={sweep: {box: {min: [0.2, 0.15], max: [0.6, 2.0]}, level: 1, motion: {type: linear, velocity: [2.0, 0]}}}"
  "system/refinementDict:splitting={stencil: square}")
add_test(NAME restart_refinement_verlet COMMAND ${S}/restart.sh ${W}/restart_refinement_verlet ${T}/stillWater/stillWater2D 0.1 0.2
  system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05 system/sphSchemes:timeScheme=verlet
  system/refinementDict:maxLevel=1
  "system/refinementDict:regions={sweep: {box: {min: [0.2, 0.15], max: [0.6, 2.0]}, level: 1, motion: {type: linear, velocity: [2.0, 0]}}}"
  "system/refinementDict:splitting={stencil: square}")
set_tests_properties(restart_refinement restart_refinement_verlet PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")
# the same with LUST walls and the box starting in the left wall and the floor (daughters next to
# both take fictitious particles at their own spacing: boundary/LustFictitiousVariableH.h)
add_test(NAME restart_refinement_lust COMMAND ${S}/restart.sh ${W}/restart_refinement_lust ${T}/stillWater/stillWater2D 0.1 0.2
  system/sphSchemes:boundary=lust system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05
  system/refinementDict:maxLevel=1
  "system/refinementDict:regions={sweep: {box: {min: [-0.1, -0.1], max: [0.4, 2.0]}, level: 1, motion: {type: linear, velocity: [2.0, 0]}}}"
  "system/refinementDict:splitting={stencil: square}")
set_tests_properties(restart_refinement_lust PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")
# INTEGRAL walls: gamma is transported between anchors (boundary/IntegralBoundary.h), so the
# transport state and the anchor phase travel in state.h5 /extra (docs/output-formats.md); the
# restart time 0.1 s is not an anchor evaluation. Uniform, and with the sweeping box (split
# and merged particles take gamma at their own h).
add_test(NAME restart_integral COMMAND ${S}/restart.sh ${W}/restart_integral ${T}/damBreak/damBreak2D 0.1 0.2
  system/sphSchemes:boundary=integral system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05)
add_test(NAME restart_refinement_integral COMMAND ${S}/restart.sh ${W}/restart_refinement_integral ${T}/stillWater/stillWater2D 0.1 0.2
  system/sphSchemes:boundary=integral system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05
  system/refinementDict:maxLevel=1
  "system/refinementDict:regions={sweep: {box: {min: [-0.1, -0.1], max: [0.4, 2.0]}, level: 1, motion: {type: linear, velocity: [2.0, 0]}}}"
  "system/refinementDict:splitting={stencil: square}")
# 3-D (triangles, anchors every 20 evaluations; about 5 s of one core)
add_test(NAME restart_integral3D COMMAND ${S}/restart.sh ${W}/restart_integral3D ${T}/damBreak/damBreak3D 0.05 0.1
  system/sphSchemes:boundary=integral system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.025)
set_tests_properties(restart_integral restart_refinement_integral restart_integral3D PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")
# physics: stillWater2D variant VR1 (one level of refinement in the right part of the tank,
# system/refinementDict.VR1) at dp 0.05 for 5 s (about 17,000 steps, a few minutes on one
# thread): pressure along a coarse vertical line (x = 0.5) and one through both resolutions
# (x = 1.5: coarse below z = 0.15, refined above) within 5 % of hydrostatic, mass conserved
# through the splits, fluid inside the tank. Largest speed below 2 % of sqrt(g H), the issue's
# goal: measured 2.084 % at 5 s (uniform run at this dp: 1.75 %). The physics checks below
# hold the pressure to the issue's 5 % (speed bound 1 = pressure only); the issue's full goal
# (5 % and 2 %) is the label `target`: goals of an open issue not met by this version, which
# fail today and are run with `ctest -L target`, not by ./Alltest (README, docs/variable-
# resolution.md "Still water with refinement"). The bound is the issue's, never loosened.
# Pressure measured: 4.59 % (x = 0.5) and 3.36 % (x = 1.5), within the 5 %.
add_test(NAME physics_stillWater2D_VR1 COMMAND ${S}/runVariant.sh ${W}/physics_stillWater2D_VR1
  ${T}/stillWater/stillWater2D VR1 system/preProcessDict:dp=0.05 system/controlDict:writeInterval=1)
set_tests_properties(physics_stillWater2D_VR1 PROPERTIES LABELS physics ENVIRONMENT "${ENV_VARS}"
  FIXTURES_SETUP physics_stillWater2D_VR1)
sph_case_check(physics_stillWater2D_VR1_coarseLine physics_stillWater2D_VR1 physics
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/physics_stillWater2D_VR1 5 0.5 0.05 1)
sph_case_check(physics_stillWater2D_VR1_mixedLine physics_stillWater2D_VR1 physics
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/physics_stillWater2D_VR1 5 1.5 0.05 1)
sph_case_check(target_stillWater2D_VR1_coarseLine physics_stillWater2D_VR1 target
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/physics_stillWater2D_VR1 5 0.5 0.05 0.02)
sph_case_check(target_stillWater2D_VR1_mixedLine physics_stillWater2D_VR1 target
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/physics_stillWater2D_VR1 5 1.5 0.05 0.02)
# The pressure jump across the refined box's left edge against the uniform run's noise (the
# issue's "no pressure jump at the resolution interface larger than the uniform run's noise";
# sphCheck interfaceJump): the uniform reference is VR0 at the same dp and time. The band is
# centred half a base spacing outside the box (x = 0.975), where the edge row's daughters reach.
# Measured in the seventh session: RMS jump 25.9 Pa over 18 rows (the finer side lower, up to
# 49 Pa, about 0.3 % of the local pressure), the uniform run's noise 14.3 Pa: 1.82 times it, so
# a `target` (an open goal, failing today; 0.31-0.86 at 2-4 s, while the uniform run still rings).
sph_case_run(physics_stillWater2D_VR0_dp005 physics ${T}/stillWater/stillWater2D
  system/preProcessDict:dp=0.05 system/controlDict:writeInterval=1)
# the reference itself holds the uniform still-water bounds at this dp (5 % and 2 % of
# sqrt(g H), as physics_stillWater2D at dp 0.025): measured 2.11 % (x = 1.0) and 1.65 %
sph_case_check(physics_stillWater2D_VR0_dp005_hydrostatic physics_stillWater2D_VR0_dp005 physics
  $<TARGET_FILE:sphCheck> hydrostatic ${W}/physics_stillWater2D_VR0_dp005 5 1.0 0.05 0.02)
sph_case_check(target_stillWater2D_VR1_interfaceJump "physics_stillWater2D_VR1;physics_stillWater2D_VR0_dp005" target
  $<TARGET_FILE:sphCheck> interfaceJump ${W}/physics_stillWater2D_VR1 5 0.975 ${W}/physics_stillWater2D_VR0_dp005)
sph_case_check(physics_stillWater2D_VR1_mass physics_stillWater2D_VR1 physics
  $<TARGET_FILE:sphCheck> massVR ${W}/physics_stillWater2D_VR1)
sph_case_check(physics_stillWater2D_VR1_inside physics_stillWater2D_VR1 physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_stillWater2D_VR1 0 0 2 2)
# The same VR1 run with LUST walls (docs/boundary-conditions.md, "Variable resolution with LUST
# walls"): mass through the splits, fluid inside the tank, the mixed line within the 5 %.
# Measured at 5 s: mixed line (x = 1.5) 2.86 %, coarse line (x = 0.5) 6.58 % (its top two rows,
# 0.17-0.22 m under the surface; 1.4-2.5 % below), largest speed 1.885 % of sqrt(g H). The
# coarse line misses the 5 %, so its check is `target` only (never loosened): the uniform LUST
# run at this dp (no refinement) swings on that line too, 2.79 % at 5 s but 7.79 % at 4 s
# (VR1 + LUST: 7.83, 6.11, 9.36, 6.58 % at 2, 3, 4, 5 s). In VR1 no refined particle reaches a
# wall (the region keeps 0.15 m off them): refinement_lustWalls2D below is the case where they do.
add_test(NAME physics_stillWater2D_VR1_lust COMMAND ${S}/runVariant.sh ${W}/physics_stillWater2D_VR1_lust
  ${T}/stillWater/stillWater2D VR1 system/sphSchemes:boundary=lust system/preProcessDict:dp=0.05
  system/controlDict:writeInterval=1)
set_tests_properties(physics_stillWater2D_VR1_lust PROPERTIES LABELS physics ENVIRONMENT "${ENV_VARS}"
  FIXTURES_SETUP physics_stillWater2D_VR1_lust)
sph_case_check(physics_stillWater2D_VR1_lust_mixedLine physics_stillWater2D_VR1_lust physics
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/physics_stillWater2D_VR1_lust 5 1.5 0.05 1)
sph_case_check(physics_stillWater2D_VR1_lust_mass physics_stillWater2D_VR1_lust physics
  $<TARGET_FILE:sphCheck> massVR ${W}/physics_stillWater2D_VR1_lust)
sph_case_check(physics_stillWater2D_VR1_lust_inside physics_stillWater2D_VR1_lust physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_stillWater2D_VR1_lust 0 0 2 2)
sph_case_check(target_stillWater2D_VR1_lust_coarseLine physics_stillWater2D_VR1_lust target
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/physics_stillWater2D_VR1_lust 5 0.5 0.05 0.02)
sph_case_check(target_stillWater2D_VR1_lust_mixedLine physics_stillWater2D_VR1_lust target
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/physics_stillWater2D_VR1_lust 5 1.5 0.05 0.02)
# Refined particles at LUST walls: one level over the right half of the still tank down to the
# floor and into the right wall (dp 0.05, 2 s, about 40 s on one thread), so daughters next to
# the floor and the right wall take fictitious particles at their own spacing dp/2
# (boundary/LustFictitiousVariableH.h). Checked: no fluid outside the tank, mass through the
# splits, pressure on x = 1.5 (refined from the floor to the surface) within 5 % at 2 s, and the
# forces function objects (tankForces.sh: whole tank and floor carry the weight within 2 %, the
# left wall the hydrostatic thrust within 3 %; offline rows equal to the runtime ones), which
# compute each refined particle's fictitious pairs at its own resolution as the solver does.
# Measured: 2.29 % at 2 s (4.42 % at 1 s; DBC on the same case 1.51 % and 2.04 %); lowest
# refined particle 0.0128 m above the floor at 2 s and the rightmost 0.0128 m from the right
# wall (dp_i/2 = 0.0125; docs/boundary-conditions.md); forces at 2 s: tank -0.115 %, floor
# -0.157 %, left wall +0.518 %, offline difference 0 at 0.5-2 s. (Offline from t = 0.5: the 0
# folder holds the state before the initial refinement, the runtime row at t = 0 the one after.)
add_test(NAME refinement_lustWalls2D COMMAND ${S}/tankForces.sh --run ${W}/refinement_lustWalls2D
  ${T}/stillWater/stillWater2D system/sphSchemes:boundary=lust system/preProcessDict:dp=0.05
  system/controlDict:endTime=2 system/controlDict:writeInterval=0.5 system/refinementDict:enabled=true
  system/refinementDict:maxLevel=1
  "system/refinementDict:regions={corner: {box: {min: [1.0, -0.1], max: [2.1, 2.0]}, level: 1}}"
  "system/refinementDict:splitting={stencil: square}" system/refinementDict:coalescing=true)
set_tests_properties(refinement_lustWalls2D PROPERTIES LABELS physics ENVIRONMENT "${ENV_VARS}"
  FIXTURES_SETUP refinement_lustWalls2D)
sph_case_check(refinement_lustWalls2D_tankForce refinement_lustWalls2D physics
  ${S}/tankForces.sh --runtime ${W}/refinement_lustWalls2D 2 tank floor left)
sph_case_check(refinement_lustWalls2D_offlineMatch refinement_lustWalls2D physics
  ${S}/tankForces.sh --offlineMatch ${W}/refinement_lustWalls2D -noZero)
sph_case_check(refinement_lustWalls2D_inside refinement_lustWalls2D physics
  $<TARGET_FILE:sphCheck> inside ${W}/refinement_lustWalls2D 0 0 2 2)
sph_case_check(refinement_lustWalls2D_mass refinement_lustWalls2D physics
  $<TARGET_FILE:sphCheck> massVR ${W}/refinement_lustWalls2D)
sph_case_check(refinement_lustWalls2D_hydrostatic refinement_lustWalls2D physics
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/refinement_lustWalls2D 2 1.5 0.05 1)
# long: VR1 and VR2 at the tutorial's dp 0.025, 5 s, the same checks.
foreach(v VR1 VR2)
  add_test(NAME long_stillWater2D_${v} COMMAND ${S}/runVariant.sh ${W}/long_stillWater2D_${v}
    ${T}/stillWater/stillWater2D ${v} system/controlDict:writeInterval=1)
  set_tests_properties(long_stillWater2D_${v} PROPERTIES LABELS long ENVIRONMENT "${ENV_VARS}"
    FIXTURES_SETUP long_stillWater2D_${v})
  sph_case_check(long_stillWater2D_${v}_mass long_stillWater2D_${v} long
    $<TARGET_FILE:sphCheck> massVR ${W}/long_stillWater2D_${v})
endforeach()
# VR1 at dp 0.025, measured in the fifth session (462 s of one core): coarse line 4.01 %, largest
# speed 1.834 % of sqrt(g H) (the issue's 5 % and 2 %: met); the mixed line misses 5 % in the
# three rows nearest the surface (5.0 / 5.9 / 7.2 %), so its check is a `target` (an open
# issue's goal, failing today; docs/variable-resolution.md "Still water with refinement").
sph_case_check(long_stillWater2D_VR1_coarseLine long_stillWater2D_VR1 long
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/long_stillWater2D_VR1 5 0.3 0.05 0.02)
sph_case_check(target_stillWater2D_VR1_dp0025_mixedLine long_stillWater2D_VR1 target
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/long_stillWater2D_VR1 5 1.5 0.05 0.02)
# VR2 at dp 0.025 has not been run (about 50 min of one core): pressure to 5 %, speed bound 1
# (report only) until it has been measured (with the tutorial's lattice placement and levelAlpha
# since the sixth session; dp 0.05 below).
sph_case_check(long_stillWater2D_VR2_coarseLine long_stillWater2D_VR2 long
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/long_stillWater2D_VR2 5 0.3 0.05 1)
sph_case_check(long_stillWater2D_VR2_mixedLine long_stillWater2D_VR2 long
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/long_stillWater2D_VR2 5 1.5 0.05 1)
# VR2 at dp 0.05, 5 s (17,602 steps, about 300 s of one core: label long), the tutorial's
# splitting {placement: lattice, levelAlpha: [0.9, 0.96]} (docs/variable-resolution.md, "Why VR2
# failed"). Measured in the sixth session: largest speed 1.73 % of sqrt(g H) (the issue's 2 %:
# met, asserted alone with the pressure bound at 100 %; 9.9 % with the default split), mass to
# 1e-12, no fluid outside the tank; pressure 8.31 % on x = 0.3 and 5.48 % on x = 1.4 (the
# level-0/level-1 interface's kappa ratio, about +2.5 % over the whole depth, plus the rows near
# the surface): the issue's 5 % is an open goal, `target` (failing today, never loosened).
add_test(NAME long_stillWater2D_VR2_dp005 COMMAND ${S}/runVariant.sh ${W}/long_stillWater2D_VR2_dp005
  ${T}/stillWater/stillWater2D VR2 system/preProcessDict:dp=0.05 system/controlDict:writeInterval=1)
set_tests_properties(long_stillWater2D_VR2_dp005 PROPERTIES LABELS long ENVIRONMENT "${ENV_VARS}"
  FIXTURES_SETUP long_stillWater2D_VR2_dp005)
sph_case_check(long_stillWater2D_VR2_dp005_speed long_stillWater2D_VR2_dp005 long
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/long_stillWater2D_VR2_dp005 5 1.4 1 0.02)
sph_case_check(long_stillWater2D_VR2_dp005_mass long_stillWater2D_VR2_dp005 long
  $<TARGET_FILE:sphCheck> massVR ${W}/long_stillWater2D_VR2_dp005)
sph_case_check(long_stillWater2D_VR2_dp005_inside long_stillWater2D_VR2_dp005 long
  $<TARGET_FILE:sphCheck> inside ${W}/long_stillWater2D_VR2_dp005 0 0 2 2)
# The two interfaces' pressure jumps against the uniform run's noise (as VR1's above, half a base
# spacing outside each box): measured at 5 s, level 1|2 (x = 1.075) 0.34 of the noise (RMS 3.7 Pa
# against 10.8 Pa: met), level 0|1 (x = 0.575) 1.16 (25.5 Pa against 22.0 Pa: a `target`).
sph_case_check(long_stillWater2D_VR2_dp005_interfaceJump12
  "long_stillWater2D_VR2_dp005;physics_stillWater2D_VR0_dp005" long
  $<TARGET_FILE:sphCheck> interfaceJump ${W}/long_stillWater2D_VR2_dp005 5 1.075 ${W}/physics_stillWater2D_VR0_dp005)
sph_case_check(target_stillWater2D_VR2_interfaceJump01
  "long_stillWater2D_VR2_dp005;physics_stillWater2D_VR0_dp005" target
  $<TARGET_FILE:sphCheck> interfaceJump ${W}/long_stillWater2D_VR2_dp005 5 0.575 ${W}/physics_stillWater2D_VR0_dp005)
sph_case_check(target_stillWater2D_VR2_coarseLine long_stillWater2D_VR2_dp005 target
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/long_stillWater2D_VR2_dp005 5 0.3 0.05 0.02)
sph_case_check(target_stillWater2D_VR2_mixedLine long_stillWater2D_VR2_dp005 target
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/long_stillWater2D_VR2_dp005 5 1.4 0.05 0.02)
# 3-D: the dam break with an icosahedron-split box region sweeping downstream at 2 m/s for
# 0.1 s (about 3500 refined particles at the start, several hundred merges behind the box):
# the 3-D adapt step and variable-h loop in sphFoam, mass conserved, fluid inside the tank
sph_case_run(refinement_damBreak3D integration ${T}/damBreak/damBreak3D
  system/preProcessDict:dp=0.05 system/controlDict:endTime=0.1 system/controlDict:writeInterval=0.05
  system/refinementDict:maxLevel=1
  "system/refinementDict:regions={front: {box: {min: [0.1, 0.1, 0.05], max: [0.6, 0.56, 0.4]}, level: 1, motion: {type: linear, velocity: [2.0, 0, 0]}}}")
sph_case_check(refinement_damBreak3D_mass refinement_damBreak3D integration
  $<TARGET_FILE:sphCheck> massVR ${W}/refinement_damBreak3D)
sph_case_check(refinement_damBreak3D_inside refinement_damBreak3D integration
  $<TARGET_FILE:sphCheck> inside ${W}/refinement_damBreak3D 0 0 0 1.62 0.66 0.6)
# the same with LUST walls: the 3-D variable-h LUST loop in sphFoam (icosahedron daughters, n = 2
# fictitious lattice, boundary/LustFictitiousVariableH.h), mass conserved, fluid inside the tank
sph_case_run(refinement_damBreak3D_lust integration ${T}/damBreak/damBreak3D
  system/sphSchemes:boundary=lust system/preProcessDict:dp=0.05 system/controlDict:endTime=0.1
  system/controlDict:writeInterval=0.05 system/refinementDict:maxLevel=1
  "system/refinementDict:regions={front: {box: {min: [0.1, 0.1, 0.05], max: [0.6, 0.56, 0.4]}, level: 1, motion: {type: linear, velocity: [2.0, 0, 0]}}}")
sph_case_check(refinement_damBreak3D_lust_mass refinement_damBreak3D_lust integration
  $<TARGET_FILE:sphCheck> massVR ${W}/refinement_damBreak3D_lust)
sph_case_check(refinement_damBreak3D_lust_inside refinement_damBreak3D_lust integration
  $<TARGET_FILE:sphCheck> inside ${W}/refinement_damBreak3D_lust 0 0 0 1.62 0.66 0.6)

# ---- INTEGRAL (semi-analytical) walls (docs/boundary-conditions.md "INTEGRAL")
# physics: still water 0.5 m deep in a 0.6 m tank, dp 0.02, 2 s, h/dp 4 (the case's sphSchemes):
# pressure within 2 % of rho0 g (H - z) over every row below H - 2h (issue #4), speeds < 5 % of
# sqrt(g H), fluid inside the tank.
set(IT ${S}/data/integralTank2D)
sph_case_run(physics_integralTank2D physics ${IT})
sph_case_check(physics_integralTank2D_hydrostatic physics_integralTank2D physics
  $<TARGET_FILE:sphCheck> hydrostaticTank ${W}/physics_integralTank2D 2 0.02 0.05 0 0.6 0)
sph_case_check(physics_integralTank2D_inside physics_integralTank2D physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_integralTank2D 0 0 0.6 0.8)
# At the default h/dp 1.3 the same tank misses the 2 % target (measured 6.1-6.2 % at 2 s, the
# seed's finding); that figure is recorded in docs/boundary-conditions.md, not asserted here:
# a bound set just above a measured error would prove nothing.
# no fluid particle crosses a wall in the dam break with INTEGRAL walls to t = 1 s:
# integration at dp 0.05 (h/dp 1.3), physics at the tutorial's dp 0.02
sph_case_run(integral_damBreak2D integration ${T}/damBreak/damBreak2D system/preProcessDict:dp=0.05
  system/sphSchemes:boundary=integral system/controlDict:writeInterval=0.05)
sph_case_check(integral_damBreak2D_inside integral_damBreak2D integration
  $<TARGET_FILE:sphCheck> inside ${W}/integral_damBreak2D 0 0 4 4)
sph_case_check(integral_damBreak2D_mass integral_damBreak2D integration
  $<TARGET_FILE:sphCheck> mass ${W}/integral_damBreak2D)
sph_case_run(physics_integral_damBreak2D physics ${T}/damBreak/damBreak2D
  system/sphSchemes:boundary=integral system/controlDict:writeInterval=0.05)
sph_case_check(physics_integral_damBreak2D_inside physics_integral_damBreak2D physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_integral_damBreak2D 0 0 4 4)
# SPHERIC 2 with INTEGRAL walls through the impact on the obstacle (issue 4; docs/boundary-conditions.md
# "INTEGRAL", safeguard): spheric2DamBreak3D at dp 0.08 to 0.6 s (the surge reaches the obstacle at
# 0.45 s). The obstacle (0.161 m deep) is thinner than the support (2.6 dp = 0.208 m): the
# impermeability safeguard took its far face (signed distance -0.19 m) as the wall of a particle in
# front of its near face and pushed it through the body (5e6 m/s^2 at dp 0.06); before the fix this run
# stopped at t = 0.4546 s (stability guard, rho 1521 kg/m^3 at step 1130; at dp 0.06, 0.4763 s).
# Checked: the run reaches 0.6 s (runCase.sh fails otherwise), no fluid outside the tank (its faces
# on the dp 0.08 lattice: 3.2 x 0.96 x 0.96), none more than dp/4 = 0.02 m (the safeguard's reach)
# inside the nominal obstacle box at any written time (measured: none inside it at all).
# About 30 s of one core. Unit test: IntegralSafeguard2D/3D (tests/boundary/IntegralSafeguardTest.cpp).
add_executable(checkOutsideBox checkOutsideBox.cpp)
target_link_libraries(checkOutsideBox PRIVATE sphIO)
sph_case_run(physics_integral_spheric2 physics ${T}/damBreak/spheric2DamBreak3D
  system/sphSchemes:boundary=integral system/preProcessDict:dp=0.08 system/controlDict:endTime=0.6
  system/controlDict:writeInterval=0.05)
sph_case_check(physics_integral_spheric2_inside physics_integral_spheric2 physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_integral_spheric2 0 0 0 3.2 0.96 0.96)
sph_case_check(physics_integral_spheric2_obstacle physics_integral_spheric2 physics
  $<TARGET_FILE:checkOutsideBox> ${W}/physics_integral_spheric2 0.6635 0.2955 0 0.8245 0.6985 0.161 0.02)

# ---- physics: LUST walls (docs/boundary-conditions.md): no fluid particle crosses a wall of the
# dam-break tank in the first second (impact on the right wall at t = 0.4 s, run-up, fall-back),
# at the coarse dp 0.05 (a minute on one thread). Checked: positions inside [0, 4]^2, nothing excluded.
sph_case_run(physics_lust_damBreak2D physics ${T}/damBreak/damBreak2D
  system/sphSchemes:boundary=lust system/preProcessDict:dp=0.05 system/controlDict:endTime=1
  system/controlDict:writeInterval=0.05)
sph_case_check(physics_lust_damBreak2D_inside physics_lust_damBreak2D physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_lust_damBreak2D 0 0 4 4)
# LUST still tank, issue 4's test: pressure within 2 % of rho0 g (H - z) at dp 0.02 after 2 s
# (rows below H - 2h on the centre line; speeds under 2 % of sqrt(g H)). h/dp = 1.5, not the
# tutorial's 1.3: at 1.3 the Wendland lattice recovers only 0.974 of a pressure gradient, so the
# column starts 2.6 % out of balance, rings acoustically (+-2.6 % at the floor, undamped at
# alpha 0.01) and settles 2.7 % above hydrostatic with any wall treatment; at 1.5 the lattice
# recovers 0.997 (docs/boundary-conditions.md, "Measured: still water"). 8,418 particles, about
# 100 s on one thread. Measured: 1.63 % at 2 s (0.88 % at 0.5 s, 3.0 % at 1.5 s in the top
# three rows, where the free-surface level still moves by 3 mm).
sph_case_run(physics_lust_stillWater2D physics ${T}/stillWater/stillWater2D
  system/sphSchemes:boundary=lust system/sphSchemes:hOverDp=1.5 system/preProcessDict:dp=0.02
  system/controlDict:endTime=2 system/controlDict:writeInterval=1)
sph_case_check(physics_lust_stillWater2D_hydrostatic physics_lust_stillWater2D physics
  $<TARGET_FILE:sphCheck> hydrostatic ${W}/physics_lust_stillWater2D 2 1.0 0.02 0.02)

# ---- forces with LUST walls (issue #6, docs/postprocessing.md "forces"): the settled still-water
# tank of physics_stillWater2D (dp 0.025, 5 s) with boundary lust, forces sampled at runtime by
# sphFoam. Checked at 5 s: the whole tank and its floor carry the weight within 2 % and its left
# wall takes rho0 g d^2/2 within 3 % (the issue's limits). Measured: -0.95 %, -0.99 %, -1.20 %
# (the floor read -2.93 % while each fluid particle's whole fictitious reaction went to the wall
# particle nearest to it: the floor's support of the bottom-corner particles landed on the side
# walls; now each pair's reaction goes to the wall particle at its fictitious particle). About
# 5 min on one thread (280 s measured). Offline, sphPostProcess recomputes the forces at the
# stored times (0..5 s) from state.h5 and constant/boundaryParticles.h5 with the same code: each
# row equal to the runtime row of that time.
add_test(NAME physics_lust_tankForces2D COMMAND ${S}/tankForces.sh --run ${W}/physics_lust_tankForces2D
  ${T}/stillWater/stillWater2D system/sphSchemes:boundary=lust system/controlDict:writeInterval=1)
set_tests_properties(physics_lust_tankForces2D PROPERTIES LABELS physics ENVIRONMENT "${ENV_VARS}"
  FIXTURES_SETUP physics_lust_tankForces2D)
sph_case_check(physics_lust_tankForces2D_tankForce physics_lust_tankForces2D physics
  ${S}/tankForces.sh --runtime ${W}/physics_lust_tankForces2D 5 tank floor left)
sph_case_check(physics_lust_tankForces2D_offlineMatch physics_lust_tankForces2D physics
  ${S}/tankForces.sh --offlineMatch ${W}/physics_lust_tankForces2D)

# ---- physics: dam break with refinement (issue 5): tutorials/damBreak/damBreak2DRefined, dp 0.04
# with one level (square stencil: daughters of the dp 0.02 mass) in [3, 4] x [0, 1.2], the last
# metre of the bed in front of the right wall, which the front enters at about t = 0.52 s; run to
# 0.8 s as physics_damBreak2D (the uniform dp 0.02 run). The issue's test: the surge front within
# the same tolerance as the uniform fine run (the same checker and bounds as physics_damBreak2D_front:
# fitted lag |tau| <= 0.1 s, RMS <= 0.05 H, Ritter never exceeded), with fewer particles than the
# uniform fine run at every written time (all particles, the cost of a step, and the fluid alone).
# Measured: RMS 0.0202 H (uniform dp 0.02: 0.0206 H; uniform dp 0.04: 0.0217 H); 3275 particles
# (2039 fluid) at 0.8 s against 7436 (5000); mass through the splits to round-off. 14.5 s CPU,
# 55 s wall on one shared core. docs/variable-resolution.md, "Dam break with refinement".
sph_case_run(physics_damBreak2DRefined physics ${T}/damBreak/damBreak2DRefined system/controlDict:endTime=0.8
  system/controlDict:writeInterval=0.02)
sph_case_check(physics_damBreak2DRefined_front physics_damBreak2DRefined physics
  $<TARGET_FILE:sphCheck> front ${W}/physics_damBreak2DRefined ${T}/damBreak/damBreak2DRefined/constant/experiments/koshizuka_oka_1996_front.txt 1.0 2.0 0.05 0.1)
sph_case_check(physics_damBreak2DRefined_fewerParticles physics_damBreak2DRefined physics
  $<TARGET_FILE:sphCheck> fewerParticles ${W}/physics_damBreak2DRefined ${W}/physics_damBreak2D)
set_tests_properties(physics_damBreak2DRefined_fewerParticles PROPERTIES
  FIXTURES_REQUIRED "physics_damBreak2DRefined;physics_damBreak2D")
sph_case_check(physics_damBreak2DRefined_mass physics_damBreak2DRefined physics
  $<TARGET_FILE:sphCheck> massVR ${W}/physics_damBreak2DRefined)
sph_case_check(physics_damBreak2DRefined_inside physics_damBreak2DRefined physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_damBreak2DRefined 0 0 4 4)
# integration: the tutorial end to end at its own dp for 0.2 s (before the front reaches the
# region: the run without splits), and ParaView loads what it wrote
sph_case_run(tutorial_damBreak2DRefined integration ${T}/damBreak/damBreak2DRefined
  system/controlDict:endTime=0.2 system/controlDict:writeInterval=0.05)
sph_case_check(tutorial_damBreak2DRefined_pvd tutorial_damBreak2DRefined integration python3 ${PVD_CHECK} ${W}/tutorial_damBreak2DRefined)

# ---- forces with INTEGRAL walls (issue #6, docs/postprocessing.md "forces"): the settled tank of
# physics_integralTank2D (0.5 m of water in a 0.6 m tank, dp 0.02, h/dp 4, 2 s; about 35 s on one
# thread), the three forces functions sampled by sphFoam every 0.01 s. At 2 s the whole tank and its
# floor carry the fluid weight within 2 % and the left wall takes rho0 g d^2/2 within 3 % (issue 6's
# limits; d from the fluid volume over the tank width 0.6 m: INTEGRAL lets particles nearer a wall
# than dp/2, so the fluid's extent would overstate the width). Measured: -0.81 %, -0.81 %, -0.69 %.
# Then sphPostProcess recomputes the three at every stored time (0, 0.5, ..., 2 s) from state.h5 and
# constant/boundaryElements: each row equal to the runtime row of that time.
add_test(NAME physics_integral_tankForces2D COMMAND ${S}/tankForces.sh --run ${W}/physics_integral_tankForces2D ${IT})
set_tests_properties(physics_integral_tankForces2D PROPERTIES LABELS physics ENVIRONMENT "${ENV_VARS}"
  FIXTURES_SETUP physics_integral_tankForces2D)
sph_case_check(physics_integral_tankForces2D_tankForce physics_integral_tankForces2D physics
  ${S}/tankForces.sh --runtime ${W}/physics_integral_tankForces2D 2 tank floor left@0:0.6)
sph_case_check(physics_integral_tankForces2D_offlineMatch physics_integral_tankForces2D physics
  ${S}/tankForces.sh --offlineMatch ${W}/physics_integral_tankForces2D)

# ---- issue 4's wedge study, small (tutorials/stillWater/wedge2D/Allstudy, scripts/wedge-study.py):
# dp 0.04, 2 s, the three wall methods, the issue's settings (h/dp 1.3, alpha 0.01, no density
# diffusion). Checks: every run reaches 2 s (no stability-guard stop), no fluid particle inside
# a wall (wedge, floor, side walls) for any method, and for DBC the mean relative pressure error
# |bias| = |sum (p - p_ref)| / sum p_ref below 4 %: the Wendland lattice at h/dp 1.3 recovers only
# kappa = 0.974 of a pressure gradient, so the column settles 1/kappa - 1 = 2.7 % steeper than
# hydrostatic (docs/boundary-conditions.md, "Cause 1"), and the remaining 1.3 points are the phase
# of its acoustic ringing. Measured at 2 s: +2.95 % (DBC). LUST and INTEGRAL get no pressure bound:
# at these settings they are far off (docs/boundary-conditions.md, "Wedge convergence study").
# About 15 s of CPU on one thread.
add_test(NAME physics_wedge2D_study COMMAND ${T}/stillWater/wedge2D/Allstudy --studyDir ${W}/physics_wedge2D_study
  --dp 0.04 --endTime 2 --writeInterval 1 -- --no-plots --check-inside --check-complete --check bias:0.04:dbc)
set_tests_properties(physics_wedge2D_study PROPERTIES LABELS physics ENVIRONMENT "${ENV_VARS}")

# ---- forces: runtime and offline sampling of the same stored run agree at the stored times, for
# each wall treatment (issue #6). Short runs (a few seconds each on one thread): the three forces
# functions of tankForces.sh sampled by sphFoam, then recomputed by sphPostProcess from the time
# folders; every offline row equal to the runtime row of the same time (tankForces.sh --offlineMatch).
foreach(b dbc lust)
  add_test(NAME forces_${b}_stillWater2D COMMAND ${S}/tankForces.sh --run ${W}/forces_${b}_stillWater2D
    ${T}/stillWater/stillWater2D system/sphSchemes:boundary=${b} system/preProcessDict:dp=0.05
    system/controlDict:endTime=0.5 system/controlDict:writeInterval=0.25)
  set_tests_properties(forces_${b}_stillWater2D PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}"
    FIXTURES_SETUP forces_${b}_stillWater2D)
  sph_case_check(forces_${b}_stillWater2D_offlineMatch forces_${b}_stillWater2D integration
    ${S}/tankForces.sh --offlineMatch ${W}/forces_${b}_stillWater2D)
endforeach()
add_test(NAME forces_integral_tank2D COMMAND ${S}/tankForces.sh --run ${W}/forces_integral_tank2D ${IT}
  system/controlDict:endTime=0.5 system/controlDict:writeInterval=0.25)
set_tests_properties(forces_integral_tank2D PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}"
  FIXTURES_SETUP forces_integral_tank2D)
sph_case_check(forces_integral_tank2D_offlineMatch forces_integral_tank2D integration
  ${S}/tankForces.sh --offlineMatch ${W}/forces_integral_tank2D)
# integration: distanceTo and freeSurface refinement regions through sphFoam (still water, dp 0.05,
# 0.2 s): the fluid within 0.15 m of the tank's walls and within 0.1 m of the free surface
# refined (the rows against the walls held by the wall clearance), mass conserved to round-off,
# fluid inside the tank, and the log reports splits at the initial refinement
sph_case_run(refinement_regions2D integration ${T}/stillWater/stillWater2D
  system/preProcessDict:dp=0.05 system/controlDict:endTime=0.2 system/controlDict:writeInterval=0.1
  system/refinementDict:maxLevel=1
  "system/refinementDict:regions={walls: {distanceTo: tank, distance: 0.15, level: 1}, top: {freeSurface: true, band: 0.1, level: 1}}"
  "system/refinementDict:splitting={stencil: square}")
sph_case_check(refinement_regions2D_mass refinement_regions2D integration
  $<TARGET_FILE:sphCheck> massVR ${W}/refinement_regions2D)
sph_case_check(refinement_regions2D_inside refinement_regions2D integration
  $<TARGET_FILE:sphCheck> inside ${W}/refinement_regions2D 0 0 2 2)
sph_case_check(refinement_regions2D_split refinement_regions2D integration
  grep -E "Initial refinement: [1-9][0-9]* split" ${W}/refinement_regions2D/log.sphFoam)
# restart with distanceTo and freeSurface regions is bit-identical (the regions are evaluated from
# the current particles only)
add_test(NAME restart_refinement_regions COMMAND ${S}/restart.sh ${W}/restart_refinement_regions ${T}/stillWater/stillWater2D 0.1 0.2
  system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05
  system/refinementDict:maxLevel=1
  "system/refinementDict:regions={walls: {distanceTo: tank, distance: 0.15, level: 1}, top: {freeSurface: true, band: 0.1, level: 1}}"
  "system/refinementDict:splitting={stencil: square}")
set_tests_properties(restart_refinement_regions PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")
# ---- forces on a body (issue #6): a fixed 0.4 x 0.4 m body fully submerged in the stillWater2D
# tank, DBC, dp 0.025, 2 s (about a minute on one thread; tests/cases/data/bodyForces2D). The
# mean vertical force over 1..2 s against Archimedes' rho0 g V: tolerance 6 % = the tank's DBC
# face error (up to 1.5 %, left wall) on the top and bottom face forces taken with opposite
# signs, 1.5 % x (d_top + d_bottom) / (d_bottom - d_top) = 1.5 % x 1.6 / 0.4 (measured +3.4 %;
# +4.8 % at dp 0.05). Tank + body carry the fluid weight (2 %, as the tank tests); runtime and
# offline rows identical; with LUST and INTEGRAL a body is refused (input error).
sph_case_run(physics_bodyForces2D physics ${S}/data/bodyForces2D)
sph_case_check(physics_bodyForces2D_buoyancy physics_bodyForces2D physics
  ${S}/bodyForces.sh --buoyancy ${W}/physics_bodyForces2D 0.06 1)
sph_case_check(physics_bodyForces2D_total physics_bodyForces2D physics
  $<TARGET_FILE:sphCheck> tankForce ${W}/physics_bodyForces2D 2 ${W}/physics_bodyForces2D/postProcessing/allForces/0/forces.csv 0.02)
sph_case_check(physics_bodyForces2D_offlineMatch physics_bodyForces2D physics
  ${S}/bodyForces.sh --offlineMatch ${W}/physics_bodyForces2D)
foreach(b lust integral)
  add_test(NAME forces_body_${b}_refused COMMAND ${S}/bodyForces.sh --refused ${W}/forces_body_${b}_refused ${S}/data/bodyForces2D ${b})
  set_tests_properties(forces_body_${b}_refused PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")
endforeach()
# ---- refinement regions from a closed surface and around a body (issue #5 item 5;
# docs/variable-resolution.md "surface regions", "distanceTo a body"); tests/cases/checkRegionLevels.cpp.
# 3-D: still water in a 0.4 x 0.4 m tank, dp 0.02, a triangulated sphere (R 0.07 m, facets down to
# 0.06882 m from its centre) as `stl:` region of level 1, 0.02 s (63 steps, about 6 s on one
# core). In every written folder: every fluid particle deeper than
# DEPTH = (R - r_facets) + sqrt(3) dp/2 = 0.0012 + 0.0173 -> 0.019 m inside the sphere is at level 1
# (the grid's interpolation bound, adaptivity/RegionMask.h), and no refined particle lies
# farther than OUTER = margin 2h (0.052) + daughter offset eps h (0.45 x 0.026) + 0.0173 -> 0.085 m
# outside it; mass conserved to round-off.
add_executable(checkRegionLevels checkRegionLevels.cpp)
target_link_libraries(checkRegionLevels PRIVATE sphIO)
sph_case_run(refinement_surfaceRegion3D integration ${S}/data/surfaceRegion3D)
sph_case_check(refinement_surfaceRegion3D_levels refinement_surfaceRegion3D integration
  $<TARGET_FILE:checkRegionLevels> ${W}/refinement_surfaceRegion3D sphere 0.2 0.2 0.1 0.07 0.019 0.085 1)
sph_case_check(refinement_surfaceRegion3D_mass refinement_surfaceRegion3D integration
  $<TARGET_FILE:sphCheck> massVR ${W}/refinement_surfaceRegion3D)
sph_case_check(refinement_surfaceRegion3D_grid refinement_surfaceRegion3D integration
  grep -E "refinement region zone: signed-distance grid [0-9]+ x [0-9]+ x [0-9]+ nodes" ${W}/refinement_surfaceRegion3D/log.sphFoam)
# The same sphere given as a transformed surface (docs/variable-resolution.md "surface regions"):
# constant/triSurface/zoneMoved.stl holds zone.stl mapped by the inverse of scale 2, rotate 90
# degrees about [1, 1, 0], translate [0.25, 0.15, 0.05] (a sphere of R 0.035 m about
# (-0.0177, 0.0177, -0.0354)); the region's keys map it back onto zone.stl (to 1e-12 m), so the
# same check, with the same bounds, must pass. Scaling, rotating and translating in any other
# order, or about another axis, puts the sphere elsewhere and the check fails.
sph_case_run(refinement_surfaceRegion3D_transformed integration ${S}/data/surfaceRegion3D
  "system/refinementDict:regions={zone: {stl: constant/triSurface/zoneMoved.stl, level: 1, scale: 2, rotate: {axis: [1, 1, 0], angle: 90}, translate: [0.25, 0.15, 0.05]}}")
sph_case_check(refinement_surfaceRegion3D_transformed_levels refinement_surfaceRegion3D_transformed integration
  $<TARGET_FILE:checkRegionLevels> ${W}/refinement_surfaceRegion3D_transformed sphere 0.2 0.2 0.1 0.07 0.019 0.085 1)
sph_case_check(refinement_surfaceRegion3D_transformed_mass refinement_surfaceRegion3D_transformed integration
  $<TARGET_FILE:sphCheck> massVR ${W}/refinement_surfaceRegion3D_transformed)
# 2-D: the bodyForces2D tank at dp 0.05 with `distanceTo: obstacle` (the fixed 0.4 x 0.4 m body),
# distance 0.1, square stencil, 0.05 s: every fluid particle more than DEPTH = dp/2 inside the
# band (the point cloud of body-particle centres + dp/2 misses the true band by at most 0.01 m
# at the body's corners) is at level 1, no refined particle farther than OUTER = margin 2h
# (0.13) + eps h (0.3 x 0.065) + 0.025 -> 0.18 m outside it; mass conserved.
sph_case_run(refinement_bodyRegion2D integration ${S}/data/bodyForces2D
  system/preProcessDict:dp=0.05 system/controlDict:endTime=0.05 system/controlDict:writeInterval=0.025
  system/refinementDict:maxLevel=1
  "system/refinementDict:regions={wake: {distanceTo: obstacle, distance: 0.1, level: 1}}"
  "system/refinementDict:splitting={stencil: square}")
sph_case_check(refinement_bodyRegion2D_levels refinement_bodyRegion2D integration
  $<TARGET_FILE:checkRegionLevels> ${W}/refinement_bodyRegion2D boxDistance 0.8 0.5 1.2 0.9 0.1 0.025 0.18 1)
sph_case_check(refinement_bodyRegion2D_mass refinement_bodyRegion2D integration
  $<TARGET_FILE:sphCheck> massVR ${W}/refinement_bodyRegion2D)
# a surface region whose file is missing: sphPreProcess (which reads refinementDict too) exits
# with one line naming the file and key, the case unchanged
add_test(NAME badInput_sphPreProcess_surfaceRegionMissing COMMAND ${S}/badInput.sh ${W}/badSurfaceRegion
  ${S}/data/surfaceRegion3D sphPreProcess "system/refinementDict:regions={zone: {stl: constant/triSurface/missing.stl, level: 1}}")
set_tests_properties(badInput_sphPreProcess_surfaceRegionMissing PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")
# ... and one whose scale is not positive (the transform keys, readShapeTransform)
add_test(NAME badInput_sphPreProcess_surfaceRegionScale COMMAND ${S}/badInput.sh ${W}/badSurfaceRegionScale
  ${S}/data/surfaceRegion3D sphPreProcess "system/refinementDict:regions={zone: {stl: constant/triSurface/zoneMoved.stl, level: 1, scale: 0}}")
set_tests_properties(badInput_sphPreProcess_surfaceRegionScale PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")

# ---- issue 4's hydrostatic tank in 3-D, each wall method (docs/boundary-conditions.md
# "Hydrostatic tank, 3-D"): tests/cases/data/tank3D, still water 0.2 m deep in a 0.2 x 0.2 m box,
# dp 0.02 (1000 fluid particles), 2 s (about 4850 steps), h/dp 1.5 (3-D lattice gradient 1.0006 of
# the true one; 0.979 at 1.3, which alone puts the column 2.1 % off), Fourtakas diffusion 0.1.
# Compared: the mean pressure of each dp-thick row of fluid over the whole cross-section (walls and
# corners included) whose mean height is below H - 2h (the first kernel layer under the surface, as
# the 2-D tests), against rho0 g (H - z), H from the fluid volume over the tank's area (sphCheck
# hydrostaticTank). Tolerance 2 %: issue 4's bound. What it must hold: the reference ignores
# compressibility (rho/rho0 - 1 = p / (rho0 c0^2) <= 1 % at the floor with coefSound 10, about
# +0.5 % of p there), the lattice gradient error 0.06 %, the rest is the start's acoustic ringing
# and a slow rise of the whole column's pressure (+0.5 % a second, the same with DBC and LUST and
# uniform over the cross-section: not a wall effect). Speeds under 5 % of sqrt(g H).
set(T3 ${S}/data/tank3D)
# DBC (about 30 s of one core): no pressure bound is asserted (the issue's target is for LUST and
# INTEGRAL); hydrostaticTank prints the error, the 5 % speed bound is asserted (water at rest
# stays at rest). tankGap prints the fluid-wall gap per face (first fluid layer's mean distance
# minus dp/2, in dp) and fails if any fluid particle is at or beyond a wall face; mass and
# particles conserved, fluid in the tank at every written time.
# Measured at 2 s: worst row 1.90 %, mean 1.38 %; gap 0.002 dp (side walls), -0.001 dp (floor).
sph_case_run(physics_tank3D_dbc physics ${T3} system/sphSchemes:boundary=dbc)
sph_case_check(physics_tank3D_dbc_still physics_tank3D_dbc physics
  $<TARGET_FILE:sphCheck> hydrostaticTank ${W}/physics_tank3D_dbc 2 1 0.05 0 0 0.2 0.2 0)
sph_case_check(physics_tank3D_dbc_gap physics_tank3D_dbc physics
  $<TARGET_FILE:sphCheck> tankGap ${W}/physics_tank3D_dbc 2 0 0 0 0.2 0.2 0)
sph_case_check(physics_tank3D_dbc_mass physics_tank3D_dbc physics
  $<TARGET_FILE:sphCheck> mass ${W}/physics_tank3D_dbc)
sph_case_check(physics_tank3D_dbc_inside physics_tank3D_dbc physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_tank3D_dbc 0 0 0 0.2 0.2 0.3)
# LUST (the case's own settings, about 35 s of one core): the issue's 2 %.
# Measured at 2 s: worst row 1.88 % (the top checked row, 13 Pa of 685), mean 1.40 %; 1.13 % at
# 0.5 s, 1.46 % at 1 s: the margin shrinks with time (the rise above). Gap 0.011 dp (side walls),
# 0.004 dp (floor).
sph_case_run(physics_tank3D_lust physics ${T3})
sph_case_check(physics_tank3D_lust_hydrostatic physics_tank3D_lust physics
  $<TARGET_FILE:sphCheck> hydrostaticTank ${W}/physics_tank3D_lust 2 0.02 0.05 0 0 0.2 0.2 0)
sph_case_check(physics_tank3D_lust_gap physics_tank3D_lust physics
  $<TARGET_FILE:sphCheck> tankGap ${W}/physics_tank3D_lust 2 0 0 0 0.2 0.2 0)
sph_case_check(physics_tank3D_lust_inside physics_tank3D_lust physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_tank3D_lust 0 0 0 0.2 0.2 0.3)
# INTEGRAL (h/dp 1.5, about 180 s of one core: label long; h/dp 2 costs 1.4x that, h/dp 4 0.82 s a
# step, 25 min, and leaves 2 rows below H - 2h in this box). The pair loop's wall-lattice
# pressure form (eq. I-9w, physics/IntegralPressureForm.h, the default since this test): with the
# symmetric form of eq. I-9 alone the lattice's sum_j V_j grad W_ij exceeds grad gamma by 3.7 % by
# a face, 5.7 % by an edge, 7.8 % in a corner (h/dp 1.5), times the absolute pressure: the first
# layer sank to the impermeability safeguard (dp/4; it acted 132,028 times) and the rows ended
# 4.07 % low at 2 s (mean 3.10 %; 6.04 % at 1.5 s). I-9w cancels that defect for the particle's
# own pressure (test IntegralTankLattice3D.PressureFormsOnTheInitialLattice: worst row balance
# on the initial lattice 0.65 g -> 0.043 g, sideways 0.30 g -> 0.005 g).
# Measured with I-9w + I-10w (the continuity counterpart) at 2 s: worst row 1.75 %, mean 1.35 %,
# the pressure low (-0.3 % at the floor to -1.3 % interior, -1.7 % by a face, -2.1 % by an edge at
# mid-depth); safeguard 2051 times; at 0.5 / 1 / 1.5 s 1.80 / 0.72 / 1.13 %, and (the case run on)
# 0.48 % at 2.5 s, 2.24 % at 3 s: the column's pressure level swings, uniform over the
# cross-section; only 2 s is the issue's time. Tolerance 2 %: issue 4's bound, the same budget as
# LUST's above (compressibility of the reference, the start's ringing); the margin is 0.25
# points. Also asserted: no fluid particle at or beyond a wall face at 2 s (measured nearest
# 0.30 dp, gap -0.016 to +0.012 dp), none outside the tank at any written time.
sph_case_run(long_tank3D_integral long ${T3} system/sphSchemes:boundary=integral)
sph_case_check(long_tank3D_integral_hydrostatic long_tank3D_integral long
  $<TARGET_FILE:sphCheck> hydrostaticTank ${W}/long_tank3D_integral 2 0.02 0.05 0 0 0.2 0.2 0)
sph_case_check(long_tank3D_integral_gap long_tank3D_integral long
  $<TARGET_FILE:sphCheck> tankGap ${W}/long_tank3D_integral 2 0 0 0 0.2 0.2 0)
sph_case_check(long_tank3D_integral_inside long_tank3D_integral long
  $<TARGET_FILE:sphCheck> inside ${W}/long_tank3D_integral 0 0 0 0.2 0.2 0.3)
# ---- SPHERIC 2 refined (issue #5 item 7; docs/variable-resolution.md "SPHERIC 2, refined"):
# spheric2DamBreak3D with the keys of its system/refinementDict.refined (distanceTo: obstacle,
# icosahedron, coalescing) at dp 0.08 (the coarsest that keeps 2 particle layers in the 0.161 m
# obstacle, 7 in the water) and distance 0.32 (4 coarse dp, as the tutorial's 0.16 at dp 0.04),
# to 0.6 s: the surge enters the band between 0.40 and 0.45 s, 86 mothers split by 0.6 s (30 s of
# one core). Checks: mass conserved to 1e-12 through the splits; no fluid outside the tank (its
# faces on the dp 0.08 lattice: 3.2 x 0.96 x 0.96); in every written folder every fluid particle
# more than DEPTH = dp/2 + 0.01 -> 0.05 m inside the band (the obstacle's wall-particle surface is
# up to dp/2 off the nominal box on this lattice) is at level 1, except within CLEAR of the
# obstacle or the floor (the wall clearance holds a mother whose daughters would come within
# c_1 = 0.017 m of a wall: eps h 0.047 + 0.017 + dp/2 -> 0.11 m) and beside the obstacle (the band
# there reaches the side walls), and no refined particle lies more than OUTER = margin 2h
# (0.208) + eps h (0.047) + dp/2 -> 0.3 m outside the band (measured: 0 at 0.3; 6 beyond 0.05).
sph_case_run(refinement_spheric2Refined integration ${T}/damBreak/spheric2DamBreak3D
  system/preProcessDict:dp=0.08 system/controlDict:endTime=0.6 system/controlDict:writeInterval=0.05
  system/refinementDict:enabled=true system/refinementDict:maxLevel=1
  "system/refinementDict:regions={nearObstacle: {distanceTo: obstacle, distance: 0.32, level: 1}}"
  "system/refinementDict:splitting={stencil: icosahedron}" system/refinementDict:coalescing=true)
sph_case_check(refinement_spheric2Refined_levels refinement_spheric2Refined integration
  $<TARGET_FILE:checkRegionLevels> ${W}/refinement_spheric2Refined boxDistance3D
  0.6635 0.2955 0 0.8245 0.6985 0.161 0.32 0.11 0.05 0.3 1)
sph_case_check(refinement_spheric2Refined_mass refinement_spheric2Refined integration
  $<TARGET_FILE:sphCheck> massVR ${W}/refinement_spheric2Refined)
sph_case_check(refinement_spheric2Refined_inside refinement_spheric2Refined integration
  $<TARGET_FILE:sphCheck> inside ${W}/refinement_spheric2Refined 0 0 0 3.2 0.96 0.96)

# ---- INTEGRAL walls with variable resolution (issues #4 and #5; docs/boundary-conditions.md
# "INTEGRAL with variable resolution"): the variable-h loop with IntegralWalls and the boundary
# pass at each particle's own h. Unit tests: tests/physics/VariableHIntegralTest.cpp.
# The refined dam-break tutorial runs with integral (dp 0.04, to 0.6 s: the front reaches the
# refinement box x > 3 m and 47 mothers split; about 5 s of one core): mass through the splits,
# fluid inside the tank, and level-1 particles in the log (the splits happened).
sph_case_run(tutorial_damBreak2DRefined_integral integration ${T}/damBreak/damBreak2DRefined
  system/sphSchemes:boundary=integral system/controlDict:endTime=0.6 system/controlDict:writeInterval=0.1)
sph_case_check(tutorial_damBreak2DRefined_integral_mass tutorial_damBreak2DRefined_integral integration
  $<TARGET_FILE:sphCheck> massVR ${W}/tutorial_damBreak2DRefined_integral)
sph_case_check(tutorial_damBreak2DRefined_integral_inside tutorial_damBreak2DRefined_integral integration
  $<TARGET_FILE:sphCheck> inside ${W}/tutorial_damBreak2DRefined_integral 0 0 4 4)
sph_case_check(tutorial_damBreak2DRefined_integral_split tutorial_damBreak2DRefined_integral integration
  grep -E "fluid per level: 0: [0-9]+, 1: [1-9]" ${W}/tutorial_damBreak2DRefined_integral/log.sphFoam)
# 3-D: the dam break with the moving icosahedron box of refinement_damBreak3D and INTEGRAL walls
# (6168 triangles; 270 splits at the start, 685 merges behind the box by 0.1 s; about 21 s of one
# core): mass conserved, fluid inside the tank.
sph_case_run(refinement_damBreak3D_integral integration ${T}/damBreak/damBreak3D
  system/sphSchemes:boundary=integral system/preProcessDict:dp=0.05 system/controlDict:endTime=0.1
  system/controlDict:writeInterval=0.05 system/refinementDict:maxLevel=1
  "system/refinementDict:regions={front: {box: {min: [0.1, 0.1, 0.05], max: [0.6, 0.56, 0.4]}, level: 1, motion: {type: linear, velocity: [2.0, 0, 0]}}}")
sph_case_check(refinement_damBreak3D_integral_mass refinement_damBreak3D_integral integration
  $<TARGET_FILE:sphCheck> massVR ${W}/refinement_damBreak3D_integral)
sph_case_check(refinement_damBreak3D_integral_inside refinement_damBreak3D_integral integration
  $<TARGET_FILE:sphCheck> inside ${W}/refinement_damBreak3D_integral 0 0 0 1.62 0.66 0.6)
# Refined particles at INTEGRAL walls: one level over the right half of the still tank down to
# the floor and into the right wall (dp 0.05, 0.1 s), with 1 and 2 threads: bit-identical (the
# boundary pass at each particle's own h is per element and per particle, thread-independent).
add_test(NAME threads_identical_VR_integral COMMAND ${S}/threads.sh ${W}/threads_VR_integral ${T}/stillWater/stillWater2D 0.1
  system/sphSchemes:boundary=integral system/preProcessDict:dp=0.05 system/controlDict:writeInterval=0.05
  system/refinementDict:enabled=true system/refinementDict:maxLevel=1
  "system/refinementDict:regions={corner: {box: {min: [1.0, -0.1], max: [2.1, 2.0]}, level: 1}}"
  "system/refinementDict:splitting={stencil: square}" system/refinementDict:coalescing=true)
set_tests_properties(threads_identical_VR_integral PROPERTIES LABELS integration ENVIRONMENT "${ENV_VARS}")
# The same case for 2 s (about 25 s of one core) with the forces functions: fluid inside the tank,
# mass through the splits, runtime and offline forces identical (functions/ForcesIntegral.cpp: the
# wall pressure with each particle's own h). The column rings (INTEGRAL at h/dp 1.3, any
# resolution): the tank's vertical force over 1-2 s averages the weight (meanTankForce, within
# 2 %: measured 0.67 %; the uniform INTEGRAL run of the case 1.38 %) and its rms deviation is
# 4.39 % of the weight with the wall-lattice terms at h_i (eqs. I-9w, I-10w, the default blend;
# 11.15 % with the symmetric form before them, 3.70 % for the uniform INTEGRAL run): bound 8 %,
# about twice the uniform run's ringing (the symmetric form fails it). The row at 2 s against
# the weight is the issue's 2 % and `target` only: 5.48 % short (13.7 % with the symmetric form),
# the phase of the ringing; the left wall +8.8 % at 2 s (-8.3 % before), +3.8 % on average over
# 1-2 s (docs/boundary-conditions.md "INTEGRAL with variable resolution").
add_test(NAME refinement_integralWalls2D COMMAND ${S}/tankForces.sh --run ${W}/refinement_integralWalls2D
  ${T}/stillWater/stillWater2D system/sphSchemes:boundary=integral system/preProcessDict:dp=0.05
  system/controlDict:endTime=2 system/controlDict:writeInterval=0.5 system/refinementDict:enabled=true
  system/refinementDict:maxLevel=1
  "system/refinementDict:regions={corner: {box: {min: [1.0, -0.1], max: [2.1, 2.0]}, level: 1}}"
  "system/refinementDict:splitting={stencil: square}" system/refinementDict:coalescing=true)
set_tests_properties(refinement_integralWalls2D PROPERTIES LABELS physics ENVIRONMENT "${ENV_VARS}"
  FIXTURES_SETUP refinement_integralWalls2D)
sph_case_check(refinement_integralWalls2D_inside refinement_integralWalls2D physics
  $<TARGET_FILE:sphCheck> inside ${W}/refinement_integralWalls2D 0 0 2 2)
sph_case_check(refinement_integralWalls2D_mass refinement_integralWalls2D physics
  $<TARGET_FILE:sphCheck> massVR ${W}/refinement_integralWalls2D)
sph_case_check(refinement_integralWalls2D_offlineMatch refinement_integralWalls2D physics
  ${S}/tankForces.sh --offlineMatch ${W}/refinement_integralWalls2D -noZero)
sph_case_check(refinement_integralWalls2D_meanTankForce refinement_integralWalls2D physics
  ${S}/meanForces.sh ${W}/refinement_integralWalls2D 1 2 tank 0.08)
sph_case_check(target_refinement_integralWalls2D_tankForce refinement_integralWalls2D target
  ${S}/tankForces.sh --runtime ${W}/refinement_integralWalls2D 2 tank floor left)
# physics: stillWater2D VR1 (refined right part, 0.15 m off the walls) at dp 0.05 for 5 s with
# INTEGRAL walls (about 50 s of one core): mass to 1e-12 through the splits, fluid inside the
# tank, and the pressure on the coarse line (x = 0.5) and the mixed line (x = 1.5). At this
# h/dp (1.3) INTEGRAL rings in the column for any resolution: the uniform INTEGRAL run of the same
# case (no refinementDict, the default wall-lattice form, eqs. I-9w, I-10w, with the coverage guard
# of 3574e7c) is 14.0 % off hydrostatic at 1 s and 11.8 / 7.9 / 8.3 / 8.9 % (x = 1.5) at 2 / 3 / 4 /
# 5 s (worst from 2 s on, both lines: 11.8 %); this VR1 run, with the same form at each particle's
# h, 17.5 / 3.7 / 11.2 / 5.9 / 10.9 % at 1-5 s (x = 1.5) and 11.09 % on x = 0.5 at 5 s (worst from
# 2 s on: 11.5 %; docs/boundary-conditions.md, "INTEGRAL with variable resolution"). With the old
# guard on |d| (session 7): uniform 28.5 % at 1 s, 13.3 / 16.3 / 5.8 / 6.8 % at 2-5 s (worst 16.3 %),
# VR1 30.9 / 6.7 / 13.1 / 3.7 / 15.0 % and 17.84 % on x = 0.5 at 5 s (worst 17.8 %); with the
# symmetric form before: 59 / 11 / 16 / 6 / 19 % and 23.45 %; VR1 + DBC: 4.59 %, 3.36 %. The physics
# bound is 1.5 x the uniform INTEGRAL run's worst error from 2 s on (coverage guard: 11.8 % -> 18 %;
# 25 % with the old guard's 16.3 %, 30 % before): a guard on the ringing, not the issue's goal; the
# issue's 5 % is `target` (fails: 10.9 % at 5 s; 15.0 % with the old guard).
add_test(NAME physics_stillWater2D_VR1_integral COMMAND ${S}/runVariant.sh ${W}/physics_stillWater2D_VR1_integral
  ${T}/stillWater/stillWater2D VR1 system/sphSchemes:boundary=integral system/preProcessDict:dp=0.05
  system/controlDict:writeInterval=1)
set_tests_properties(physics_stillWater2D_VR1_integral PROPERTIES LABELS physics ENVIRONMENT "${ENV_VARS}"
  FIXTURES_SETUP physics_stillWater2D_VR1_integral)
sph_case_check(physics_stillWater2D_VR1_integral_mass physics_stillWater2D_VR1_integral physics
  $<TARGET_FILE:sphCheck> massVR ${W}/physics_stillWater2D_VR1_integral)
sph_case_check(physics_stillWater2D_VR1_integral_inside physics_stillWater2D_VR1_integral physics
  $<TARGET_FILE:sphCheck> inside ${W}/physics_stillWater2D_VR1_integral 0 0 2 2)
sph_case_check(physics_stillWater2D_VR1_integral_coarseLine physics_stillWater2D_VR1_integral physics
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/physics_stillWater2D_VR1_integral 5 0.5 0.18 1)
sph_case_check(physics_stillWater2D_VR1_integral_mixedLine physics_stillWater2D_VR1_integral physics
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/physics_stillWater2D_VR1_integral 5 1.5 0.18 1)
sph_case_check(target_stillWater2D_VR1_integral_mixedLine physics_stillWater2D_VR1_integral target
  $<TARGET_FILE:sphCheck> hydrostaticVR ${W}/physics_stillWater2D_VR1_integral 5 1.5 0.05 0.02)
