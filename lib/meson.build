whycomb_inc = include_directories('include')

# The tracking library: plain C++17 over caller-owned pixels; Eigen for the small linear
# algebra, no GStreamer and no OpenCV.
whycomb_sources = files(
  'src/marker_geometry.cpp',
  'src/necklace.cpp',
  'src/inner_filter.cpp',
  'src/code_reader.cpp',
  'src/circle_detector.cpp',
  'src/dark_segments.cpp',
  'src/pass_pool.cpp',
  'src/marker_profile.cpp',
  'src/appearance.cpp',
  'src/body_tracker.cpp',
  'src/court_flow.cpp',
  'src/marker_renderer.cpp',
  'src/conv_tracker.cpp',
  'src/edge_tracker.cpp',
  'src/edge_chains.cpp',
  'src/comb_lattice.cpp',
  'src/print_span.cpp',
  'src/tracker.cpp',
  'src/marker_generator.cpp',
)
subdir('src/synth')   # appends the synthetic comb and hive renderer
subdir('src/eval')    # appends the evaluation metrics
subdir('src/record')  # appends the recorded form of a result (KLV, JSON)

libwhycomb = static_library('whycomb', whycomb_sources,
  include_directories : whycomb_inc,
  dependencies : [eigen_dep, threads_dep],
  pic : true)

whycomb_dep = declare_dependency(link_with : libwhycomb, include_directories : whycomb_inc,
  dependencies : [eigen_dep, threads_dep])

# File and plot I/O for the tools and tests (OpenCV).
whycomb_io_sources = files('io/frame_source.cpp', 'io/track_csv.cpp')
subdir('io')          # appends more I/O sources
libwhycomb_io = static_library('whycomb_io', whycomb_io_sources,
  include_directories : [whycomb_inc, include_directories('io')],
  dependencies : [whycomb_dep, opencv_dep],
  pic : true)
whycomb_io_dep = declare_dependency(link_with : libwhycomb_io,
  include_directories : include_directories('io'),
  dependencies : [whycomb_dep, opencv_dep])

whycomb_tool_sources = files(
  'tools/whycomb_main.cpp',
  'tools/detector_options.cpp',
  'tools/cmd_detect.cpp',
  'tools/cmd_track.cpp',
  'tools/cmd_filter_study.cpp',
  'tools/cmd_marker.cpp',
  'tools/cmd_synth.cpp',
  'tools/cmd_eval.cpp',
)
whycomb_exe = executable('whycomb', whycomb_tool_sources,
  include_directories : include_directories('tools'),
  dependencies : [whycomb_io_dep, threads_dep],
  install : true)
