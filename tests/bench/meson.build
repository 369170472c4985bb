# Benchmarks print numbers for docs/; they are run by hand, not by meson test.
executable('detector_accuracy', 'detector_accuracy.cpp',
  include_directories : include_directories('../unit'),
  dependencies : [whycomb_dep])
executable('tracker_speed', 'tracker_speed.cpp', dependencies : [whycomb_io_dep])
