# Sources of the synthetic comb and hive renderer (lib/include/whycomb/synth_*.h).
whycomb_sources += files()
