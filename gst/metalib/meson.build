# libgstwhycombmeta.so from ../whycomb-meta.c (see ../meson.build).
# The meta library: registration, transform (copy, rescale under videoscale) and C readers.
# Applications link it to read results without parsing structures; the plugin links it so the
# meta has one implementation in a process.
gstwhycombmeta = shared_library('gstwhycombmeta', files('../whycomb-meta.c'),
  dependencies : [gst_dep, gstvideo_dep, libm_dep],
  c_args : ['-DG_LOG_DOMAIN="whycomb-meta"'],
  version : meson.project_version(),
  soversion : '0',
  install : true)
install_headers('../whycomb-meta.h', subdir : 'whycomb-1.0')
gstwhycombmeta_dep = declare_dependency(link_with : gstwhycombmeta,
  include_directories : include_directories('..'),
  dependencies : [gst_dep])

pkg = import('pkgconfig')
pkg.generate(gstwhycombmeta,
  name : 'gstwhycombmeta',
  description : 'Reads the whycomb GStreamer element\'s WhycombMeta from buffers',
  subdirs : ['whycomb-1.0'],
  requires : ['gstreamer-1.0'],
  requires_private : ['gstreamer-video-1.0'])

