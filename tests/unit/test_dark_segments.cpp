// The full-frame pass's segmentation (lib/src/dark_segments.h) against the plainest reference:
// a pixel-by-pixel breadth-first labelling of the 4-connected dark regions, in raster order of
// their first pixel, with moments summed pixel by pixel; and, for the order a ring split walks
// a segment's runs, a span fill written out as the detector's (one pixel at a time: extend the
// run left and right, push it, pop the last, search the row above then below, left to right).
#include "dark_segments.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstddef>
#include <limits>
#include <deque>
#include <random>
#include <vector>

using namespace whycomb;
using detail::DarkSegments;

namespace {

template <class Pixel>
struct Frame {
    int w, h;
    std::vector<Pixel> px;
    ImageViewT<Pixel> view() const { return ImageViewT<Pixel>(px.data(), w, h, w * static_cast<int>(sizeof(Pixel))); }
    bool dark(int x, int y, int t) const { return int(px[static_cast<std::size_t>(y) * w + x]) < t; }
};

// Blobs and noise: runs that cross 64-pixel blocks and row ends, single pixels, rings.
template <class Pixel>
Frame<Pixel> random_frame(int w, int h, unsigned seed, int scale) {
    std::mt19937 rng(seed);
    Frame<Pixel> f{w, h, std::vector<Pixel>(static_cast<std::size_t>(w) * h)};
    std::uniform_int_distribution<int> level(0, 255);
    std::uniform_real_distribution<double> u(0, 1);
    const double cx = u(rng) * w, cy = u(rng) * h, r = 0.2 * std::min(w, h) + 1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double d = std::hypot(x - cx, y - cy);
            int v = level(rng);
            if (d < r && d > 0.5 * r) v /= 3;  // a dark ring
            if (u(rng) < 0.3) v = (v + 255) / 2;
            f.px[static_cast<std::size_t>(y) * w + x] = static_cast<Pixel>(v * scale);
        }
    return f;
}

struct RefComponent {
    Moments m;
    int min_x, max_x, min_y, max_y;
    std::uint64_t value_sum = 0;
};

template <class Pixel>
std::vector<RefComponent> reference_components(const Frame<Pixel>& f, int t) {
    std::vector<int> label(f.px.size(), -1);
    std::vector<RefComponent> out;
    for (int y = 0; y < f.h; ++y)
        for (int x = 0; x < f.w; ++x) {
            if (!f.dark(x, y, t) || label[static_cast<std::size_t>(y) * f.w + x] >= 0) continue;
            RefComponent c{{}, x, x, y, y, 0};
            std::deque<std::pair<int, int>> q{{x, y}};
            label[static_cast<std::size_t>(y) * f.w + x] = static_cast<int>(out.size());
            while (!q.empty()) {
                const auto [px, py] = q.front();
                q.pop_front();
                c.m.add_run(Run{py, px, px});  // one pixel at a time
                c.value_sum += f.px[static_cast<std::size_t>(py) * f.w + px];
                c.min_x = std::min(c.min_x, px);
                c.max_x = std::max(c.max_x, px);
                c.min_y = std::min(c.min_y, py);
                c.max_y = std::max(c.max_y, py);
                const int nb[4][2] = {{px - 1, py}, {px + 1, py}, {px, py - 1}, {px, py + 1}};
                for (const auto& n : nb) {
                    if (n[0] < 0 || n[1] < 0 || n[0] >= f.w || n[1] >= f.h || !f.dark(n[0], n[1], t)) continue;
                    int& l = label[static_cast<std::size_t>(n[1]) * f.w + n[0]];
                    if (l >= 0) continue;
                    l = static_cast<int>(out.size());
                    q.push_back({n[0], n[1]});
                }
            }
            out.push_back(c);
        }
    return out;
}

// The detector's span fill from (sx, sy), pixel by pixel: the runs in the order it takes them.
template <class Pixel>
std::vector<Run> reference_fill_order(const Frame<Pixel>& f, int t, int sx, int sy) {
    std::vector<char> taken(f.px.size(), 0);
    auto fillable = [&](int x, int y) { return f.dark(x, y, t) && !taken[static_cast<std::size_t>(y) * f.w + x]; };
    std::vector<Run> order, stack;
    auto take = [&](int x, int y) {
        int l = x, r = x;
        while (l > 0 && fillable(l - 1, y)) --l;
        while (r < f.w - 1 && fillable(r + 1, y)) ++r;
        for (int i = l; i <= r; ++i) taken[static_cast<std::size_t>(y) * f.w + i] = 1;
        order.push_back(Run{y, l, r});
        stack.push_back(Run{y, l, r});
    };
    take(sx, sy);
    while (!stack.empty()) {
        const Run cur = stack.back();
        stack.pop_back();
        for (int ny = cur.y - 1; ny <= cur.y + 1; ny += 2) {
            if (ny < 0 || ny >= f.h) continue;
            for (int x = cur.x0; x <= cur.x1; ++x) {
                if (!fillable(x, ny)) continue;
                take(x, ny);
                x = stack.back().x1 + 1;
            }
        }
    }
    return order;
}

// Collects what the sweep hands on; during each visit, as the detector's ring split does, the
// segment's runs in the fill's order.
struct Collect final : DarkSegments::Visitor {
    DarkSegments& seg;
    ImageViewT<std::uint8_t> image8;    // the image segmented, for the pixel sums (one of the two)
    ImageViewT<std::uint16_t> image16;
    std::vector<DarkSegments::Component> got;
    std::vector<std::uint64_t> sums;
    std::vector<std::vector<Run>> order;
    std::vector<std::vector<int>> index;
    std::vector<int> roots_agree;  // 1 when every run's root() named the segment during the visit
    std::size_t stop_after = std::numeric_limits<std::size_t>::max();
    explicit Collect(DarkSegments& s, ImageViewT<std::uint8_t> im) : seg(s), image8(im) {}
    explicit Collect(DarkSegments& s, ImageViewT<std::uint16_t> im) : seg(s), image16(im) {}
    bool visit(const DarkSegments::Component& c) override {
        got.push_back(c);
        sums.push_back(image16.empty() ? seg.pixel_sum(c, image8) : seg.pixel_sum(c, image16));
        order.emplace_back();
        index.emplace_back();
        seg.append_fill_order(c, order.back(), index.back());
        int agree = 1;
        for (const int k : index.back()) agree &= seg.root(k) == c.first_run;
        roots_agree.push_back(agree);
        return got.size() < stop_after;
    }
};

template <class Pixel>
void expect_reference(const Frame<Pixel>& f, int t, DarkSegments& seg) {
    Collect v(seg, f.view());
    EXPECT_EQ(seg.segment(f.view(), t, v), f.h) << "all rows are read";
    const std::vector<RefComponent> ref = reference_components(f, t);
    ASSERT_EQ(v.got.size(), ref.size()) << f.w << "x" << f.h << " at " << t;
    for (std::size_t k = 0; k < ref.size(); ++k) {
        const auto& g = v.got[k];
        const RefComponent& r = ref[k];
        // Integer sums: equal whatever the order they were added in.
        EXPECT_EQ(g.seg.m.n, r.m.n);
        EXPECT_EQ(g.seg.m.sx, r.m.sx);
        EXPECT_EQ(g.seg.m.sy, r.m.sy);
        EXPECT_EQ(g.seg.m.sxx, r.m.sxx);
        EXPECT_EQ(g.seg.m.sxy, r.m.sxy);
        EXPECT_EQ(g.seg.m.syy, r.m.syy);
        EXPECT_EQ(v.sums[k], r.value_sum);
        EXPECT_EQ(g.seg.min_x, r.min_x);
        EXPECT_EQ(g.seg.max_x, r.max_x);
        EXPECT_EQ(g.seg.min_y, r.min_y);
        EXPECT_EQ(g.seg.max_y, r.max_y);
        EXPECT_TRUE(v.roots_agree[k]);
        // The fill starts at the first pixel of the segment in raster order.
        const Run& first = seg.run(g.first_run);
        EXPECT_EQ(first.y, g.seg.min_y);
        const std::vector<Run> want = reference_fill_order(f, t, first.x0, first.y);
        const std::vector<Run>& order = v.order[k];
        ASSERT_EQ(order.size(), want.size());
        ASSERT_EQ(v.index[k].size(), order.size());
        double n = 0;
        for (std::size_t i = 0; i < want.size(); ++i) {
            EXPECT_EQ(order[i].y, want[i].y);
            EXPECT_EQ(order[i].x0, want[i].x0);
            EXPECT_EQ(order[i].x1, want[i].x1);
            // The index names the same run.
            EXPECT_EQ(seg.run(v.index[k][i]).x0, order[i].x0);
            EXPECT_EQ(seg.run(v.index[k][i]).y, order[i].y);
            n += order[i].x1 - order[i].x0 + 1;
        }
        EXPECT_EQ(n, r.m.n);
    }
}

}  // namespace

TEST(DarkSegments, MatchAPixelByPixelLabellingAndTheSpanFillsOrder) {
    DarkSegments seg;  // one, reused: its scratch carries over from frame to frame
    const int sizes[][2] = {{1, 1}, {64, 3}, {65, 7}, {130, 40}, {200, 37}, {3, 90}, {127, 128}};
    unsigned seed = 1;
    for (const auto& s : sizes)
        for (const int t : {0, 1, 60, 128, 200, 256}) {
            expect_reference(random_frame<std::uint8_t>(s[0], s[1], seed, 1), t, seg);
            ++seed;
        }
}

TEST(DarkSegments, SixteenBitPixelsSegmentAsEightBitOnes) {
    DarkSegments seg8, seg16;
    for (unsigned seed = 1; seed <= 4; ++seed) {
        const Frame<std::uint8_t> f8 = random_frame<std::uint8_t>(150, 60, seed, 1);
        const Frame<std::uint16_t> f16 = random_frame<std::uint16_t>(150, 60, seed, 256);
        expect_reference(f16, 100 * 256, seg16);
        Collect v8(seg8, f8.view()), v16(seg16, f16.view());
        seg8.segment(f8.view(), 100, v8);
        seg16.segment(f16.view(), 100 * 256, v16);
        ASSERT_EQ(v8.got.size(), v16.got.size());
        for (std::size_t k = 0; k < v8.got.size(); ++k) EXPECT_EQ(v8.got[k].seg.m.sxy, v16.got[k].seg.m.sxy);
    }
}

// A frame with no dark pixel and one that is all dark: nothing, and one segment of every pixel.
TEST(DarkSegments, EmptyAndFullFrames) {
    Frame<std::uint8_t> f{100, 20, std::vector<std::uint8_t>(2000, 50)};
    DarkSegments seg;
    Collect none(seg, f.view());
    seg.segment(f.view(), 50, none);
    EXPECT_TRUE(none.got.empty());
    Collect all(seg, f.view());
    seg.segment(f.view(), 51, all);
    ASSERT_EQ(all.got.size(), 1u);
    EXPECT_EQ(all.got[0].seg.m.n, 2000);
    EXPECT_EQ(all.sums[0], 2000u * 50);
    EXPECT_EQ(all.order[0].size(), 20u);
}

// A pass that has what it wants stops reading: segments are handed on as soon as the sweep has
// passed them, so after the second of a column of dots the rows below are never read.
TEST(DarkSegments, AVisitorThatStopsEndsTheSweep) {
    Frame<std::uint8_t> f{50, 100, std::vector<std::uint8_t>(5000, 200)};
    for (int y = 5; y < 100; y += 10) f.px[static_cast<std::size_t>(y) * 50 + 20] = 10;  // dots at rows 5, 15, ...
    DarkSegments seg;
    Collect v(seg, f.view());
    v.stop_after = 2;
    const int rows = seg.segment(f.view(), 100, v);
    ASSERT_EQ(v.got.size(), 2u);
    EXPECT_EQ(v.got[1].seg.min_y, 15);
    EXPECT_EQ(rows, 17) << "the dot of row 15 is complete once row 16 is read";
}

// A band of rows is segmented as the image cut to those rows would be, in the whole image's
// coordinates: the cut image is checked against the reference above, and the band against it.
TEST(DarkSegments, ABandOfRowsSegmentsAsTheImageCutToIt) {
    const Frame<std::uint8_t> f = random_frame<std::uint8_t>(130, 90, 7, 1);
    DarkSegments whole, cut;
    const int bands[][2] = {{0, 90}, {0, 1}, {13, 47}, {60, 90}, {89, 90}, {30, 30}};
    for (const auto& b : bands) {
        const int y0 = b[0], y1 = b[1];
        Frame<std::uint8_t> c{f.w, y1 - y0, std::vector<std::uint8_t>(f.px.begin() + y0 * f.w, f.px.begin() + y1 * f.w)};
        if (c.h > 0) expect_reference(c, 100, cut);
        Collect in_band(whole, f.view()), in_cut(cut, c.view());
        EXPECT_EQ(whole.segment(f.view(), 100, in_band, y0, y1), y1 - y0);
        if (c.h > 0) cut.segment(c.view(), 100, in_cut);
        ASSERT_EQ(in_band.got.size(), in_cut.got.size()) << "rows " << y0 << ".." << y1;
        for (std::size_t k = 0; k < in_cut.got.size(); ++k) {
            const Moments& g = in_band.got[k].seg.m;
            const Moments& r = in_cut.got[k].seg.m;
            // The same pixels, y0 rows further down: exact integer sums, shifted.
            EXPECT_EQ(g.n, r.n);
            EXPECT_EQ(g.sx, r.sx);
            EXPECT_EQ(g.sxx, r.sxx);
            EXPECT_EQ(g.sy, r.sy + r.n * y0);
            EXPECT_EQ(g.sxy, r.sxy + r.sx * y0);
            EXPECT_EQ(g.syy, r.syy + 2.0 * y0 * r.sy + r.n * y0 * y0);
            EXPECT_EQ(in_band.sums[k], in_cut.sums[k]);
            EXPECT_EQ(in_band.got[k].seg.min_y, in_cut.got[k].seg.min_y + y0);
            EXPECT_EQ(in_band.got[k].seg.max_y, in_cut.got[k].seg.max_y + y0);
            EXPECT_EQ(in_band.got[k].seg.min_x, in_cut.got[k].seg.min_x);
            EXPECT_EQ(in_band.got[k].seg.max_x, in_cut.got[k].seg.max_x);
            EXPECT_TRUE(in_band.roots_agree[k]);
            ASSERT_EQ(in_band.order[k].size(), in_cut.order[k].size());
            for (std::size_t i = 0; i < in_cut.order[k].size(); ++i) {
                EXPECT_EQ(in_band.order[k][i].y, in_cut.order[k][i].y + y0);
                EXPECT_EQ(in_band.order[k][i].x0, in_cut.order[k][i].x0);
                EXPECT_EQ(in_band.order[k][i].x1, in_cut.order[k][i].x1);
                const int j = in_band.index[k][i];
                EXPECT_EQ(whole.run(j).y, in_band.order[k][i].y);
                EXPECT_GE(whole.row_end(j), j + 1);
            }
        }
    }
    // And the whole image again after the bands: the scratch carries nothing over.
    expect_reference(f, 100, whole);
}
