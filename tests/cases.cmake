shearband_test(test_cases
  test_case_reader.cpp
  test_runs.cpp
  test_samples.cpp
  test_biaxial.cpp
  test_outputs.cpp
  test_checkpoint_cases.cpp
  test_csl.cpp
  test_compare_plot.cpp
  test_sample_random.cpp
  test_quick_case.cpp
  test_outputs_bands.cpp
  test_resume.cpp
  LIBS shearband_cases)
# Issue 17: the VTK writer against known bytes, the states' timeline, the
# keys output.vtk and fields.every_strain (the files read back by VTK:
# tests/test_vtk.py; the movie: tests/test_movie.sh).
shearband_test(test_vtk test_vtk.cpp LIBS shearband_cases)
# `shearband converge` (issue 14): error measures, knob and reference rules,
# the scenes' observed orders, a small ladder of the quick case.
shearband_test(test_converge test_converge.cpp LIBS shearband_cases)
# `shearband stability` (issue 14): the hard scenes at their fast sizes and
# the checks they rely on. Its own executable: ctest -L test_stability.
shearband_test(test_stability test_stability.cpp LIBS shearband_cases)
# Issue 13: the imperfect specimen's jammed regions, the shaken reading
# kept, the hexagonal specimens' size dispersity, their case keys.
shearband_test(test_imperfect_jammed test_imperfect_jammed.cpp LIBS shearband_cases)
# 003 Eq. 1 as written (issue 13): f_r in the tangential contact force,
# beside the default form (core/rolling_laws.h, RollingFrictionRolling).
shearband_test(test_rolling_friction_literal test_rolling_friction_literal.cpp LIBS shearband_cases)
# `shearband report` (issue 13): paper differences, orderings, variants.
shearband_test(test_report test_report.cpp LIBS shearband_cases)
# The orderings the papers state, on the quick case (issue 13): release only.
shearband_test(test_orderings test_orderings.cpp LIBS shearband_cases)
# Issue 16: the same case twice at 1 and 2 threads, 1 against 2 threads
# column by column, the bodies' storage order.
shearband_test(test_determinism test_determinism.cpp LIBS shearband_cases)
# `shearband sweep` (issue 15): the sweep file, sweep.csv, the Slurm
# script, and the local pool with the real executable on tiny runs.
shearband_test(test_sweep test_sweep.cpp LIBS shearband_cases)
target_compile_definitions(test_sweep PRIVATE SHEARBAND_EXE="$<TARGET_FILE:shearband>")
add_dependencies(test_sweep shearband)
# Issue 17: the key reference (`shearband keys`) is what the readers check,
# reaches every key the shipped cases read, and has a source for each.
shearband_test(test_keys test_keys.cpp LIBS shearband_cases)
