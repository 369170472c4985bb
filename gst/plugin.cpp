// The whycomb plugin (libgstwhycomb.so): registers the whycomb element.
#include "gstwhycomb.h"

static gboolean plugin_init(GstPlugin* plugin) {
    return GST_ELEMENT_REGISTER(whycomb, plugin);
}

GST_PLUGIN_DEFINE(GST_VERSION_MAJOR, GST_VERSION_MINOR, whycomb,
                  "WhyComb: real-time tracking of honeybee-queen markers (WhyCode/WhyCon)", plugin_init,
                  VERSION, "LGPL", PACKAGE, PACKAGE_ORIGIN)
