unit_sources += files('test_synth_comb.cpp', 'test_synth_hive.cpp')
