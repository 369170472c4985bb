// A GigE Vision camera on loopback that films a queen: Aravis's fake GV camera with our own fill
// pattern, a comb-like background with a WhyCode marker on a known trajectory.
//
//   fake_hive_camera [-i 127.0.0.1] [-s WHY01] [-t trajectory.csv] [-d SECONDS]
//
// It prints "ready" once the camera answers on the interface, then serves frames to one client
// at a time (aravissrc camera-name=127.0.0.1) until SIGINT/SIGTERM or the duration ends.
// Every frame it fills is appended to the trajectory file:  frame,timestamp_ns,x,y,angle
// where `frame` counts the frames it has filled and the position is the marker's exact centre
// (pixel-centre convention), so a tracker's output can be checked against it.
//
// The trajectory is a deterministic function of that frame count (marker_position()), a
// Lissajous path of period 600 frames at up to 3 px per frame.
#include <arv.h>
#include <glib-unix.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>

#include "whycomb/marker_renderer.h"
#include "whycomb/necklace.h"

namespace {

struct Position {
    double x, y, angle;
};

Position marker_position(std::uint64_t k, int width, int height) {
    const double t = static_cast<double>(k);
    return {0.5 * width + 0.27 * width * std::cos(2 * M_PI * t / 300.0) + 0.31,
            0.5 * height + 0.2 * height * std::sin(2 * M_PI * t / 200.0) + 0.17, 0.01 * t};
}

// Comb: a hexagonal lattice of dark cells with bright walls and a little fixed texture.
whycomb::Canvas comb_background(int width, int height) {
    const double s = 26.0;  // cell spacing, px
    const double h = s * std::sqrt(3.0) / 2;
    whycomb::Canvas c(width, height, 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int j0 = static_cast<int>(std::floor(y / h));
            double d1 = 1e9, d2 = 1e9;
            for (int j = j0 - 1; j <= j0 + 2; ++j) {
                const double off = (j & 1) ? 0.5 * s : 0;
                const int i0 = static_cast<int>(std::floor((x - off) / s));
                for (int i = i0 - 1; i <= i0 + 2; ++i) {
                    const double d = std::hypot(x - (i * s + off), y - j * h);
                    if (d < d1) {
                        d2 = d1;
                        d1 = d;
                    } else if (d < d2) {
                        d2 = d;
                    }
                }
            }
            const double wall = std::clamp((2.5 - (d2 - d1)) / 2.5, 0.0, 1.0);
            const double cell = 85 + 45 * (d1 / (0.5 * s));
            const std::uint32_t hash =
                (static_cast<std::uint32_t>(x) * 73856093u) ^ (static_cast<std::uint32_t>(y) * 19349663u);
            const double noise = static_cast<double>(hash % 17) - 8;
            c.at(x, y) = static_cast<float>(std::clamp(cell + (190 - cell) * wall + noise, 0.0, 255.0));
        }
    return c;
}

struct Scene {
    std::mutex mutex;
    int width = 0, height = 0;
    whycomb::Canvas background;
    whycomb::Canvas canvas;
    std::uint64_t frames = 0;
    std::FILE* log = nullptr;
    whycomb::MarkerLook look;
};

void fill(ArvBuffer* buffer, void* data, guint32, guint32, ArvPixelFormat pixel_format) {
    auto* scene = static_cast<Scene*>(data);
    std::lock_guard<std::mutex> lock(scene->mutex);
    const int w = arv_buffer_get_image_width(buffer), h = arv_buffer_get_image_height(buffer);
    auto* out = static_cast<std::uint8_t*>(const_cast<void*>(arv_buffer_get_data(buffer, nullptr)));
    if (out == nullptr || w <= 0 || h <= 0) return;
    if (w != scene->width || h != scene->height) {
        scene->width = w;
        scene->height = h;
        scene->background = comb_background(w, h);
    }
    const std::uint64_t k = scene->frames++;
    const Position p = marker_position(k, w, h);
    scene->canvas = scene->background;
    whycomb::MarkerPose pose;
    pose.x = p.x;
    pose.y = p.y;
    pose.radius = 16;
    pose.angle = p.angle;
    whycomb::draw_marker(scene->canvas, pose, scene->look);

    // arv_fake_camera_fill_buffer() only calls us when the buffer holds the full payload (and
    // reports size 0 until the fill is done), so the whole image can be written.
    const bool sixteen = pixel_format == ARV_PIXEL_FORMAT_MONO_16;
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i) {
        const double v = std::clamp(std::round(scene->canvas.v[i]), 0.0f, 255.0f);
        if (sixteen)
            reinterpret_cast<std::uint16_t*>(out)[i] = static_cast<std::uint16_t>(v * 257);
        else
            out[i] = static_cast<std::uint8_t>(v);
    }
    if (scene->log != nullptr) {
        std::fprintf(scene->log, "%llu,%llu,%.4f,%.4f,%.4f\n", static_cast<unsigned long long>(k),
                     static_cast<unsigned long long>(arv_buffer_get_timestamp(buffer)), p.x, p.y, p.angle);
        std::fflush(scene->log);
    }
}

gboolean quit(gpointer loop) {
    g_main_loop_quit(static_cast<GMainLoop*>(loop));
    return G_SOURCE_REMOVE;
}

}  // namespace

int main(int argc, char** argv) {
    gchar* interface_name = nullptr;
    gchar* serial = nullptr;
    gchar* trajectory = nullptr;
    gint duration = 120;
    const GOptionEntry entries[] = {
        {"interface", 'i', 0, G_OPTION_ARG_STRING, &interface_name, "Interface address (default 127.0.0.1)",
         "ADDR"},
        {"serial", 's', 0, G_OPTION_ARG_STRING, &serial, "Serial number (default WHY01)", "SERIAL"},
        {"trajectory", 't', 0, G_OPTION_ARG_FILENAME, &trajectory, "Write the served trajectory to FILE",
         "FILE"},
        {"duration", 'd', 0, G_OPTION_ARG_INT, &duration, "Stop after SECONDS (default 120, 0 = never)",
         "SECONDS"},
        {nullptr, 0, 0, G_OPTION_ARG_NONE, nullptr, nullptr, nullptr},
    };
    GOptionContext* context = g_option_context_new("- a fake GigE Vision camera filming a queen marker");
    g_option_context_add_main_entries(context, entries, nullptr);
    GError* error = nullptr;
    if (!g_option_context_parse(context, &argc, &argv, &error)) {
        std::fprintf(stderr, "fake_hive_camera: %s\n", error->message);
        g_error_free(error);
        return 2;
    }
    g_option_context_free(context);

    Scene scene;
    scene.look.family = whycomb::MarkerFamily::WhyCode;
    scene.look.bits = 2;
    scene.look.word = whycomb::Necklace(2).word(1);
    if (trajectory != nullptr) {
        scene.log = std::fopen(trajectory, "w");
        if (scene.log == nullptr) {
            std::perror(trajectory);
            return 1;
        }
        std::fprintf(scene.log, "frame,timestamp_ns,x,y,angle\n");
        std::fflush(scene.log);
    }

    const char* address = interface_name != nullptr ? interface_name : "127.0.0.1";
    ArvGvFakeCamera* camera = arv_gv_fake_camera_new(address, serial != nullptr ? serial : "WHY01");
    if (camera == nullptr || !arv_gv_fake_camera_is_running(camera)) {
        std::fprintf(stderr,
                     "fake_hive_camera: the fake camera does not run on %s (is the address on an interface, "
                     "is another fake camera holding GVCP port 3956?)\n",
                     address);
        if (camera != nullptr) g_object_unref(camera);
        return 1;
    }
    arv_fake_camera_set_fill_pattern(arv_gv_fake_camera_get_fake_camera(camera), fill, &scene);

    GMainLoop* loop = g_main_loop_new(nullptr, FALSE);
    g_unix_signal_add(SIGINT, quit, loop);
    g_unix_signal_add(SIGTERM, quit, loop);
    if (duration > 0) g_timeout_add_seconds(static_cast<guint>(duration), quit, loop);
    std::printf("ready %s\n", address);
    std::fflush(stdout);
    g_main_loop_run(loop);

    g_object_unref(camera);  // stops the camera threads before the scene goes away
    g_main_loop_unref(loop);
    if (scene.log != nullptr) std::fclose(scene.log);
    std::fprintf(stderr, "fake_hive_camera: served %llu frames\n",
                 static_cast<unsigned long long>(scene.frames));
    g_free(interface_name);
    g_free(serial);
    g_free(trajectory);
    return 0;
}
