# A real GigE Vision camera in the tests: Aravis's fake GV camera on 127.0.0.1 serving a marker
# on a known trajectory (fake_hive_camera), read by aravissrc through the whycomb element.
# Building the fixture needs libaravis-dev and libusb-1.0-0-dev (aravis-0.8.pc requires it).
aravis_dep = dependency('aravis-0.8', required : get_option('aravis'))
if aravis_dep.found()
  fake_hive_camera = executable('fake_hive_camera', 'fake_hive_camera.cpp',
    dependencies : [aravis_dep, whycomb_dep])

  # One fake camera at a time: it owns the GVCP port 3956 on loopback.
  test('fake-gige-camera', find_program('fakecam_test.sh'),
    args : [fake_hive_camera, files('check_trajectory.py')],
    env : gst_test_env + {'GST_REGISTRY' : meson.current_build_dir() / 'registry-fakecam.bin'},
    depends : [gstwhycomb],
    is_parallel : false,
    suite : 'external',  # gst-launch-1.0 (tests/gst/meson.build)
    timeout : 240)
endif

# Camera nodes streaming to a central recorder over SRT on 127.0.0.1 (pipelines/node.sh and
# pipelines/recorder.sh): the result arrives embedded as KLV and reads back from the stored file.
test('camera-node-stream', find_program('stream_test.sh'),
  args : [make_frames],
  env : gst_test_env + {'GST_REGISTRY' : meson.current_build_dir() / 'registry-stream.bin'},
  depends : [gstwhycomb],
  suite : 'external',  # gst-launch-1.0 (tests/gst/meson.build)
  timeout : 180)
