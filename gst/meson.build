# The whycomb GStreamer plugin (libgstwhycomb.so) and the small C library that reads its
# metadata (libgstwhycombmeta.so, header whycomb-meta.h, pkg-config gstwhycombmeta).
gstbase_dep = dependency('gstreamer-base-1.0', version : '>= 1.22')
gstvideo_dep = dependency('gstreamer-video-1.0', version : '>= 1.22')
libm_dep = meson.get_compiler('c').find_library('m', required : false)

# The meta library is built one directory down so that the plugin directory of the build tree
# (GST_PLUGIN_PATH in the tests) holds only the plugin.
subdir('metalib')

plugins_install_dir = get_option('libdir') / 'gstreamer-1.0'

gstwhycomb = shared_module('gstwhycomb',
  'plugin.cpp',
  'gstwhycomb.cpp',
  'result_format.cpp',
  'luma.cpp',
  'overlay.cpp',
  'sidecar.cpp',
  'metaenc.cpp',
  'metadec.cpp',
  dependencies : [whycomb_dep, whycomb_io_dep, opencv_dep, gst_dep, gstbase_dep, gstvideo_dep, gstwhycombmeta_dep],
  cpp_args : [
    '-DPACKAGE="whycomb"',
    '-DVERSION="@0@"'.format(meson.project_version()),
    '-DPACKAGE_ORIGIN="Unknown package origin"',
  ],
  gnu_symbol_visibility : 'hidden',
  install : true,
  install_dir : plugins_install_dir)
