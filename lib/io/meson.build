# More OpenCV-based I/O: marker PNG writing, plots.
whycomb_io_sources += files()
whycomb_io_sources += files('truth_csv.cpp', 'plot.cpp')
