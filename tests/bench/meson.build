# Benchmarks print numbers for docs/; they are run by hand, not by meson test.
executable('detector_accuracy', 'detector_accuracy.cpp',
  include_directories : include_directories('../unit'),
  dependencies : [whycomb_dep])
executable('tracker_speed', 'tracker_speed.cpp', dependencies : [whycomb_io_dep])
# The segmentation alone: an internal part (lib/src), as the unit tests include it.
executable('segment_speed', 'segment_speed.cpp',
  include_directories : include_directories('../../lib/src'),
  dependencies : [whycomb_dep])

# WhyCode against AprilTag and ArUco (docs/evaluation.md). Built when both are installed:
# apt-get install libapriltag-dev libopencv-contrib-dev (not in tests/deps.sh: the contrib
# modules pull in about 90 packages, Qt and VTK among them, for this one program).
apriltag_dep = dependency('apriltag', required : false)
aruco_lib = cxx.find_library('opencv_aruco', required : false)
if apriltag_dep.found() and aruco_lib.found() and cxx.has_header('opencv2/aruco.hpp',
    args : ['-isystem', '/usr/include/opencv4'])
  executable('detector_comparison', 'detector_comparison.cpp',
    dependencies : [whycomb_dep, opencv_dep, apriltag_dep, aruco_lib])
endif
