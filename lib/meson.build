whycomb_inc = include_directories('include')

whycomb_sources = files(
  'src/marker_geometry.cpp',
  'src/necklace.cpp',
  'src/inner_filter.cpp',
  'src/code_reader.cpp',
  'src/circle_detector.cpp',
  'src/marker_renderer.cpp',
)

# The tracking library: plain C++17, no GStreamer, no OpenCV in its core.
libwhycomb = static_library('whycomb', whycomb_sources,
  include_directories : whycomb_inc,
  dependencies : [eigen_dep],
  cpp_args : ['-D_USE_MATH_DEFINES'],
  pic : true)

whycomb_dep = declare_dependency(link_with : libwhycomb, include_directories : whycomb_inc,
  dependencies : [eigen_dep])
