// The whycomb plugin (libgstwhycomb.so): the tracker element and the two elements that record
// its result with the video and read it back.
#include "gstwhycomb.h"
#include "metadec.h"
#include "metaenc.h"

static gboolean plugin_init(GstPlugin* plugin) {
    gboolean ok = GST_ELEMENT_REGISTER(whycomb, plugin);
    ok &= GST_ELEMENT_REGISTER(whycombmetaenc, plugin);
    ok &= GST_ELEMENT_REGISTER(whycombmetadec, plugin);
    return ok;
}

GST_PLUGIN_DEFINE(GST_VERSION_MAJOR, GST_VERSION_MINOR, whycomb,
                  "WhyComb: real-time tracking of honeybee-queen markers (WhyCode/WhyCon)", plugin_init,
                  VERSION, "LGPL", PACKAGE, PACKAGE_ORIGIN)
