# Separate from unit_tests: it replaces the global operator new to count allocations.
alloc_tests = executable('alloc_tests', 'test_no_allocations.cpp',
  dependencies : [whycomb_dep, gtest_dep])
test('allocations', alloc_tests, timeout : 300)
