test('cli_synth_track_eval', find_program('synth_track_eval.sh'), args : [whycomb_exe],
  timeout : 300)
test('cli_marker_detect', find_program('marker_detect.sh'), args : [whycomb_exe], timeout : 120)
test('cli_bad_options', find_program('bad_options.sh'), args : [whycomb_exe], timeout : 60)
