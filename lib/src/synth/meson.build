# Sources of the synthetic comb and hive renderer (lib/include/whycomb/synth_*.h).
whycomb_sources += files(
  'smooth_noise.cpp',
  'comb_layout.cpp',
  'comb_render.cpp',
  'bee_body.cpp',
  'occlusion.cpp',
  'ir_optics.cpp',
  'hive_simulation.cpp',
  'hive_presets.cpp',
  'hive_sequence.cpp',
)
