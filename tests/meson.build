gtest_dep = dependency('gtest', main : true)
subdir('unit')
subdir('alloc')
subdir('cli')
subdir('fuzz')
if gst_dep.found()
  subdir('gst')
  subdir('integration')
endif
if get_option('benchmarks')
  subdir('bench')
endif
