gtest_dep = dependency('gtest', main : true)
subdir('unit')
if gst_dep.found()
  subdir('gst')
  subdir('integration')
endif
if get_option('benchmarks')
  subdir('bench')
endif
