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
  LIBS shearband_cases)
# `shearband converge` (issue 14): error measures, knob and reference rules,
# the scenes' observed orders, a small ladder of the quick case.
shearband_test(test_converge test_converge.cpp LIBS shearband_cases)
# `shearband stability` (issue 14): the hard scenes at their fast sizes and
# the checks they rely on. Its own executable: ctest -L test_stability.
shearband_test(test_stability test_stability.cpp LIBS shearband_cases)
