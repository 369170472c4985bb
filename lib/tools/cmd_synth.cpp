// whycomb synth: a synthetic observation-hive sequence with ground truth, as PNG frames or a
// video, and truth.csv.
#include "args.h"
#include "commands.h"
#include "progress.h"

#include "whycomb/necklace.h"
#include "whycomb/synth_hive.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace whycomb::cli {
namespace {

const char* kUsage =
    "usage: whycomb synth --preset occluded|falsepos|clean -o DIR [options]\n\n"
    "Renders a synthetic infrared observation-hive sequence: a comb with larvae and debris, walking\n"
    "workers, the queen with a WhyCode marker on her thorax and her court crawling over it, fog,\n"
    "smudges, defocus and noise. Writes DIR/00000.png, DIR/00001.png, ... (8-bit grey) or a video,\n"
    "and DIR/truth.csv: frame,x,y,visible,angle,radius, one row per frame. x, y: the marker centre\n"
    "(pixel-centre convention, the centre of pixel (0,0) is (0,0)), given even when bees hide it;\n"
    "empty when the queen or her marker is not in the frame. visible: fraction of the marker's disc\n"
    "that no bee covers (0..1). angle: the marker's +x axis, radians; radius: outer black radius, px.\n\n"
    "presets:\n"
    "  occluded   875 frames, a court crawling over the marker (the paper's Occluded set)\n"
    "  falsepos   635 frames, a comb full of larvae and debris, cut into shots, some without the\n"
    "             queen or her marker (the paper's FalsePos set)\n"
    "  clean      500 frames, few occlusions, clear glass\n\n"
    "options:\n"
    "  --preset NAME         scene preset (required)\n"
    "  -o, --output DIR      output directory, created if missing (required)\n"
    "  --frames N            frame count (default: the preset's)\n"
    "  --width W --height H  image size, 64..8192 (default 1600x1200)\n"
    "  --seed S              random seed, 0..4294967295 (default 1)\n"
    "  --bits N              WhyCode bits of the queen's marker, 2..8 (default 2)\n"
    "  --id K                marker ID, 1..IDs of N bits (default 1)\n"
    "  --px-per-mm X         scene scale, 2..50 (default 8: half a comb in 1600x1200)\n"
    "  --marker-px P         marker outer diameter, px, 8..400 (default 2.75 mm at the scale: 22 px)\n"
    "  --motion-blur         smear moving bees over the exposure\n"
    "  --court-rides         court bees keep crawling over and standing on the queen while she\n"
    "                        walks (a stress case: she walks far with the marker hidden)\n"
    "  --video FILE          write a video (.avi or .mkv, MJPG) instead of PNG frames\n"
    "  --fps F               video frame rate (default 10)\n"
    "  --quiet               no progress bar\n";

long ranged(const Args& args, const std::string& name, long def, long lo, long hi) {
    const long v = args.integer(name, def);
    if (v < lo || v > hi)
        throw std::invalid_argument("option --" + name + ": " + std::to_string(v) + " is outside " +
                                    std::to_string(lo) + ".." + std::to_string(hi));
    return v;
}

synth::HiveConfig config_from(const Args& args) {
    if (!args.has("preset"))
        throw std::invalid_argument("option --preset is required (occluded, falsepos or clean)");
    synth::HivePreset preset;
    if (!synth::parse_preset(args.str("preset"), preset))
        throw std::invalid_argument("option --preset: '" + args.str("preset") +
                                    "' is not occluded, falsepos or clean");
    synth::HiveConfig c = synth::preset_config(preset);
    c.frames = static_cast<int>(ranged(args, "frames", c.frames, 1, 10000000));
    c.width = static_cast<int>(ranged(args, "width", c.width, 64, 8192));
    c.height = static_cast<int>(ranged(args, "height", c.height, 64, 8192));
    c.seed = static_cast<std::uint32_t>(ranged(args, "seed", c.seed, 0, 4294967295L));
    c.bits = static_cast<int>(ranged(args, "bits", c.bits, 2, 8));
    c.id = static_cast<int>(ranged(args, "id", c.id, 1, Necklace(c.bits).count()));
    c.px_per_mm = args.num("px-per-mm", c.px_per_mm);
    if (!(c.px_per_mm >= 2 && c.px_per_mm <= 50))
        throw std::invalid_argument("option --px-per-mm must be 2..50");
    c.marker_px = args.num("marker-px", c.marker_px);
    if (args.has("marker-px") && !(c.marker_px >= 8 && c.marker_px <= 400))
        throw std::invalid_argument("option --marker-px must be 8..400");
    c.scenario.motion_blur = args.flag("motion-blur");
    c.scenario.court_rides_walking_queen = args.flag("court-rides");
    const std::string err = synth::validate(c);
    if (!err.empty()) throw std::invalid_argument(err);
    return c;
}

// Frames go either to numbered PNGs in a directory or into one video file.
class FrameWriter {
public:
    FrameWriter(const std::filesystem::path& dir, const std::string& video, double fps, int width, int height)
        : dir_(dir) {
        if (video.empty()) return;
        writer_.open(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(width, height), false);
        if (!writer_.isOpened())
            throw std::runtime_error("cannot open video " + video + " for writing (MJPG)");
    }
    void write(int frame, const Image8& img) {
        const cv::Mat mat(img.height, img.width, CV_8U, const_cast<std::uint8_t*>(img.pixels.data()));
        if (writer_.isOpened()) {
            writer_.write(mat);
            return;
        }
        char name[32];
        std::snprintf(name, sizeof name, "%05d.png", frame);
        const std::string path = (dir_ / name).string();
        // Low compression: writing must not take longer than rendering.
        if (!cv::imwrite(path, mat, {cv::IMWRITE_PNG_COMPRESSION, 1}))
            throw std::runtime_error("cannot write " + path);
    }

private:
    std::filesystem::path dir_;
    cv::VideoWriter writer_;
};

void write_truth_row(std::FILE* f, const synth::FrameTruth& t) {
    if (!t.marker_present)
        std::fprintf(f, "%d,,,0,,\n", t.frame);
    else
        std::fprintf(f, "%d,%.4f,%.4f,%.4f,%.5f,%.3f\n", t.frame, t.x, t.y, t.visible, t.angle, t.radius);
}

}  // namespace

int cmd_synth(int argc, char** argv) {
    Args args(argc, argv,
              {"preset", "output", "frames", "width", "height", "seed", "bits", "id", "px-per-mm",
               "marker-px", "video", "fps"},
              {"motion-blur", "court-rides", "quiet"});
    if (args.help()) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    if (!args.positional().empty())
        throw std::invalid_argument("unexpected argument '" + args.positional().front() + "' (see --help)");
    const synth::HiveConfig config = config_from(args);
    if (!args.has("output")) throw std::invalid_argument("option -o/--output DIR is required");
    const double fps = args.num("fps", 10);
    if (!(fps > 0 && fps <= 1000)) throw std::invalid_argument("option --fps must be in (0, 1000]");
    const std::string video = args.str("video");
    const std::string ext = std::filesystem::path(video).extension().string();
    if (args.has("video") && ext != ".avi" && ext != ".mkv")
        throw std::invalid_argument("option --video: '" + video + "' must end in .avi or .mkv");

    const std::filesystem::path dir = args.str("output");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create directory " + dir.string() + ": " + ec.message());
    FrameWriter frames(dir, video, fps, config.width, config.height);
    const std::string truth_path = (dir / "truth.csv").string();
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> truth(std::fopen(truth_path.c_str(), "w"), &std::fclose);
    if (!truth) throw std::runtime_error("cannot write " + truth_path);
    std::fprintf(truth.get(), "frame,x,y,visible,angle,radius\n");

    synth::HiveSequence sequence(config);
    io::Progress progress("synth " + args.str("preset"), sequence.frames(), !args.flag("quiet"));
    for (int i = 0; i < sequence.frames(); ++i) {
        synth::FrameTruth t;
        const Image8 img = sequence.render(i, &t);
        frames.write(i, img);
        write_truth_row(truth.get(), t);
        progress.update(i + 1);
    }
    progress.finish();
    if (std::fclose(truth.release()) != 0) throw std::runtime_error("cannot finish writing " + truth_path);
    return 0;
}

}  // namespace whycomb::cli
