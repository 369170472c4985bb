# Fuzz targets (see fuzz_target.h). Each is a plain replay test in every build; with
# -Dfuzzing=true (clang only) also a libFuzzer binary, which tests/fuzz.sh runs (it builds
# everything with -fsanitize=fuzzer-no-link, so the library's branches guide the search).
if get_option('fuzzing') and meson.get_compiler('cpp').get_id() != 'clang'
  error('-Dfuzzing=true needs clang (libFuzzer): set CXX=clang++ CC=clang, as tests/fuzz.sh does')
endif
fuzz_targets = {
  'tracker' : {'sources' : files('fuzz_tracker.cpp'), 'deps' : [whycomb_dep]},
  'truth_csv' : {'sources' : files('fuzz_truth_csv.cpp'), 'deps' : [whycomb_io_dep]},
}
foreach name, t : fuzz_targets
  replay = executable('fuzz_' + name + '_replay', t['sources'] + files('replay_main.cpp'),
    dependencies : t['deps'] + [threads_dep])
  test('fuzz_' + name + '_replay', replay,
    args : [meson.current_source_dir() / 'regressions' / name], timeout : 300)
  if get_option('fuzzing')
    executable('fuzz_' + name, t['sources'],
      dependencies : t['deps'] + [threads_dep],
      link_args : ['-fsanitize=fuzzer'])
  endif
endforeach
