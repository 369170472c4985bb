unit_tests = executable('unit_tests',
  files('test_necklace.cpp', 'test_detector.cpp'),
  dependencies : [whycomb_dep, gtest_dep, threads_dep])
test('unit', unit_tests, timeout : 600)
