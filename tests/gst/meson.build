# Tests of the whycomb element. The plugin is found through GST_PLUGIN_PATH (the build tree's gst/
# directory) and each test keeps its own registry file in the build tree. Tests in the suite
# 'external' drive programs of the system (gst-launch-1.0, gst-inspect-1.0, python3), which
# cannot load a plugin built with the sanitizers; tests/sanitize.sh runs all the others.
gstcheck_dep = dependency('gstreamer-check-1.0', version : '>= 1.22')
gstapp_dep = dependency('gstreamer-app-1.0', version : '>= 1.22')

gst_plugin_dir = meson.project_build_root() / 'gst'
gst_test_env = {
  'GST_PLUGIN_PATH' : gst_plugin_dir,
  'GST_DEBUG' : '*:1,whycomb:2',
}

test_frames_lib = static_library('whycomb_test_frames', 'frames.cpp',
  dependencies : [whycomb_dep, gstvideo_dep])
test_frames_dep = declare_dependency(link_with : test_frames_lib, dependencies : [whycomb_dep, gstvideo_dep])

gst_element_tests = executable('gst_element_tests', 'test_element.cpp', 'test_pipeline.cpp', 'test_record_elements.cpp',
  dependencies : [test_frames_dep, gstwhycombmeta_dep, gstcheck_dep, gstapp_dep, gtest_dep, threads_dep])
test('gst-element', gst_element_tests,
  env : gst_test_env + {'GST_REGISTRY' : meson.current_build_dir() / 'registry-element.bin'},
  depends : [gstwhycomb],
  timeout : 300)

make_frames = executable('make_frames', 'make_frames.cpp',
  dependencies : [test_frames_dep, opencv_dep])

test('gst-inspect', find_program('inspect_test.sh'),
  env : gst_test_env + {'GST_REGISTRY' : meson.current_build_dir() / 'registry-inspect.bin'},
  depends : [gstwhycomb],
  suite : 'external',
  timeout : 60)

test('gst-sidecar-interrupt', find_program('sidecar_interrupt_test.sh'),
  args : [make_frames],
  env : gst_test_env + {'GST_REGISTRY' : meson.current_build_dir() / 'registry-interrupt.bin'},
  depends : [gstwhycomb],
  suite : 'external',
  timeout : 120)

# PyGObject lives in the Debian Python, not necessarily in the python3 on PATH.
system_python = find_program('/usr/bin/python3', required : false)
if system_python.found()
  test('gst-python', system_python,
    args : [files('test_python.py'), make_frames],
    env : gst_test_env + {'GST_REGISTRY' : meson.current_build_dir() / 'registry-python.bin'},
    depends : [gstwhycomb],
    suite : 'external',
    timeout : 180)
  # Recording the result as a timed metadata stream (TS, MKV, MP4) and reading it back.
  test('gst-recording', system_python,
    args : [files('test_recording.py'), make_frames],
    env : gst_test_env + {'GST_REGISTRY' : meson.current_build_dir() / 'registry-recording.bin'},
    depends : [gstwhycomb],
    suite : 'external',
    timeout : 180)
endif

# The issue's "done when": the PNG pipeline tracks as `whycomb track` does on the same frames.
test('gst-cli-parity', find_program('cli_parity_test.sh'),
  args : [make_frames, whycomb_exe],
  env : gst_test_env + {'GST_REGISTRY' : meson.current_build_dir() / 'registry-parity.bin'},
  depends : [gstwhycomb],
  suite : 'external',
  timeout : 120)

# A plain C application against the public header and libgstwhycombmeta.
c_reader = executable('c_reader', 'c_reader.c', dependencies : [gstwhycombmeta_dep])
test('gst-c-reader', c_reader,
  env : gst_test_env + {'GST_REGISTRY' : meson.current_build_dir() / 'registry-c.bin'},
  depends : [gstwhycomb],
  timeout : 60)
