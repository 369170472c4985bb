# The plugin arrives with the element issue; the build already requires GStreamer.
