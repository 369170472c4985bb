gtest_dep = dependency('gtest', main : true)
subdir('unit')
