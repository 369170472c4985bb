test('cli_synth_track_eval', find_program('synth_track_eval.sh'), args : [whycomb_exe],
  timeout : 300)
