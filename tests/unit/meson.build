unit_sources = files('test_necklace.cpp', 'test_code_reader.cpp', 'test_dark_segments.cpp', 'test_settings_validation.cpp', 'test_detector.cpp', 'test_appearance.cpp', 'test_comb_lattice.cpp', 'test_print_span.cpp',
  'test_tracker.cpp', 'test_position_buffer.cpp', 'test_court_flow.cpp', 'test_edge_chains.cpp',
  'test_acceptance.cpp', 'test_frame_record.cpp', 'test_track_csv.cpp')
subdir('synth')   # appends synth tests
subdir('eval')    # appends evaluation tests
subdir('gen')     # appends marker generator tests
unit_tests = executable('unit_tests', unit_sources,
  # lib/src: the internal parts tested on their own (dark_segments.h)
  include_directories : include_directories('../../lib/src'),
  dependencies : [whycomb_dep, whycomb_io_dep, gtest_dep, threads_dep])
test('unit', unit_tests, timeout : 900)
