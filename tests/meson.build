gtest_dep = dependency('gtest', main : true)
subdir('unit')
subdir('alloc')
subdir('cli')
if gst_dep.found()
  subdir('gst')
  subdir('integration')
endif
subdir('fuzz')   # after gst: its element target uses the element tests' dependencies
if get_option('benchmarks')
  subdir('bench')
endif
