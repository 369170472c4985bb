# More OpenCV-based I/O: marker PNG writing, plots.
whycomb_io_sources += files()
