test('cli_synth_track_eval', find_program('synth_track_eval.sh'), args : [whycomb_exe],
  timeout : 300)
test('cli_marker_detect', find_program('marker_detect.sh'), args : [whycomb_exe], timeout : 120)
