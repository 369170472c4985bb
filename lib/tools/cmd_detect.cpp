// whycomb detect: markers in still images, one CSV row per detection.
#include "args.h"
#include "commands.h"
#include "detector_options.h"
#include "frame_source.h"

#include "whycomb/circle_detector.h"
#include "whycomb/print_span.h"

#include <cstdio>

namespace whycomb::cli {

int cmd_detect(int argc, char** argv) {
    auto with_value = detector_option_names();
    Args args(argc, argv, with_value, {"no-header", "no-filter"});
    if (args.help() || args.positional().empty()) {
        std::FILE* f = args.help() ? stdout : stderr;
        std::fprintf(f,
                     "usage: whycomb detect [options] IMAGE...\n\n"
                     "Detects markers in PNG/JPEG/TIFF images (8/16-bit grey or colour) and prints CSV:\n"
                     "file,id,x,y,angle,radius,a,b,axis_angle,threshold,inner_d,contrast,id_confidence,code_purity,\n"
                     "code_residual,edge_rms,appearance,rim_step,print_span (x, y: pixel-centre convention, the centre of\n"
                     "pixel (0,0) is (0,0); angle in radians, x right, y down; id 0 = no code read; appearance, rim_step\n"
                     "and print_span are what the tracker's --min-appearance, --min-rim and --min-print-span compare,\n"
                     "NaN near the image border).\n\noptions:\n%s"
                     "  --no-header           omit the CSV header line\n",
                     detector_option_help().c_str());
        return args.help() ? 0 : 2;
    }
    DetectorParams p = detector_params_from(args);
    if (!args.has("max-markers")) p.max_markers = 64;
    CircleDetector detector(p);
    if (!args.flag("no-header"))
        std::printf(
            "file,id,x,y,angle,radius,a,b,axis_angle,threshold,inner_d,contrast,id_confidence,code_purity,"
            "code_residual,edge_rms,appearance,rim_step,print_span\n");
    int status = 0;
    std::vector<Detection> found;
    for (const std::string& path : args.positional()) {
        cv::Mat img;
        try {
            img = io::read_gray(path);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "whycomb detect: %s\n", e.what());
            status = 1;
            continue;
        }
        const ImageView view = io::view_of(img);
        detector.detect(view, {}, found);
        for (const Detection& d : found)
            std::printf("%s,%d,%.4f,%.4f,%.5f,%.3f,%.3f,%.3f,%.5f,%d,%.4f,%.3f,%.3f,%.3f,%.4f,%.4f,%.3f,%.3f,%.3f\n",
                        path.c_str(), d.id, d.x, d.y, d.angle, d.radius(), d.outer.a, d.outer.b, d.outer.axis_angle,
                        d.threshold, d.inner_d, d.contrast, d.id_confidence, d.code_purity, d.code_residual, d.edge_rms,
                        d.appearance, d.rim_step, print_span(view, d));
    }
    return status;
}

}  // namespace whycomb::cli
