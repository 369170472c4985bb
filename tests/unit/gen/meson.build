# Marker generator tests; the rasteriser test runs rsvg-convert (Debian package librsvg2-bin).
unit_sources += files('test_marker_image.cpp', 'test_marker_svg.cpp', 'test_marker_rsvg.cpp')
