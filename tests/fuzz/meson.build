# Fuzz targets (see fuzz_target.h). Each is a plain replay test in every build; with
# -Dfuzzing=true (clang only) also a libFuzzer binary, which tests/fuzz.sh runs (it builds
# everything with -fsanitize=fuzzer-no-link, so the library's branches guide the search).
if get_option('fuzzing') and meson.get_compiler('cpp').get_id() != 'clang'
  error('-Dfuzzing=true needs clang (libFuzzer): set CXX=clang++ CC=clang, as tests/fuzz.sh does')
endif
fuzz_targets = {
  'tracker' : {'sources' : files('fuzz_tracker.cpp'), 'deps' : [whycomb_dep]},
  'truth_csv' : {'sources' : files('fuzz_truth_csv.cpp'), 'deps' : [whycomb_io_dep]},
  'record' : {'sources' : files('fuzz_record.cpp'), 'deps' : [whycomb_dep]},
}
fuzz_env = {}
gst_targets = ['element', 'metadec']  # the plugin under GstHarness
if gst_dep.found()
  fuzz_targets += {'element' : {'sources' : files('fuzz_element.cpp'),
                                'deps' : [gstwhycombmeta_dep, gstcheck_dep, gstvideo_dep]}}
  fuzz_targets += {'metadec' : {'sources' : files('fuzz_metadec.cpp'),
                                'deps' : [whycomb_io_dep, gstcheck_dep]}}
  fuzz_env = gst_test_env + {'GST_REGISTRY' : meson.current_build_dir() / 'registry-fuzz.bin'}
endif
foreach name, t : fuzz_targets
  replay = executable('fuzz_' + name + '_replay', t['sources'] + files('replay_main.cpp'),
    dependencies : t['deps'] + [threads_dep])
  test('fuzz_' + name + '_replay', replay,
    args : [meson.current_source_dir() / 'regressions' / name],
    env : name in gst_targets ? fuzz_env : {},
    depends : name in gst_targets ? [gstwhycomb] : [],
    timeout : 300)
  if get_option('fuzzing')
    executable('fuzz_' + name, t['sources'],
      dependencies : t['deps'] + [threads_dep],
      link_args : ['-fsanitize=fuzzer'])
  endif
endforeach
