project('whycomb', 'cpp', 'c',
  version : '0.1.0',
  license : 'LGPL-2.1-or-later',
  meson_version : '>= 1.0',
  default_options : ['cpp_std=c++17', 'warning_level=3', 'buildtype=debugoptimized', 'b_ndebug=if-release'])

cxx = meson.get_compiler('cpp')

eigen_dep = dependency('eigen3', include_type : 'system')
threads_dep = dependency('threads')

# Debian splits OpenCV into per-module -dev packages; only the umbrella libopencv-dev ships
# opencv4.pc, and it drags in hundreds of packages. Take the modules we use directly.
opencv_dep = dependency('opencv4', required : false)
if not opencv_dep.found()
  opencv_libs = []
  foreach m : ['core', 'imgproc', 'imgcodecs', 'videoio']
    opencv_libs += cxx.find_library('opencv_' + m)
  endforeach
  opencv_dep = declare_dependency(dependencies : opencv_libs,
    compile_args : ['-isystem', '/usr/include/opencv4'])
endif

gst_dep = dependency('gstreamer-1.0', version : '>= 1.22', required : get_option('gst'))

subdir('lib')
if gst_dep.found()
  subdir('gst')
endif
if get_option('tests')
  subdir('tests')
endif
