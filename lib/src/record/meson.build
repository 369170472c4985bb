# The recorded form of a frame's result (lib/include/whycomb/frame_record.h): KLV and JSON.
whycomb_sources += files('frame_record_klv.cpp', 'frame_record_json.cpp')
