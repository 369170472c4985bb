#include "whycomb/circle_detector.h"

#include "whycomb/inner_filter.h"
#include "whycomb/marker_geometry.h"
#include "whycomb/appearance.h"
#include "whycomb/marker_profile.h"
#include "bilinear.h"
#include "dark_segments.h"
#include "make_room.h"
#include "pass_pool.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace whycomb {
namespace {

// Label byte: pass number in the high 6 bits, segment colour in the low 2 bits. A pixel whose
// pass number is not the current one is unclassified, so starting a pass clears nothing. One
// byte, not two: half the memory every pass reads and writes, for a full clear every 63 passes.
using Label = std::uint8_t;
constexpr Label kDark = 1, kBright = 2;
constexpr int kEpochShift = 2;
constexpr Label kMaxEpoch = (1u << (8 - kEpochShift)) - 1;

// Pixels tested at once before the pixel-by-pixel walk: most of a frame is bright, or in a
// segment this pass filled already, and one branch-free test over a block skips it.
constexpr int kBlock = 16;

// A block's test: bit k set when its pixel k is unlabelled in the pass (`free_bits`), and when it
// is also of the colour looked for (`hits`).
struct BlockTest {
    unsigned free_bits, hits;
};

// Portable: __builtin_popcount is a library call without -mpopcnt.
inline int popcount16(unsigned v) {
    v = v - ((v >> 1) & 0x5555u);
    v = (v & 0x3333u) + ((v >> 2) & 0x3333u);
    v = (v + (v >> 4)) & 0x0F0Fu;
    return static_cast<int>((v + (v >> 8)) & 0x1Fu);
}

inline int lowest_bit(unsigned v) { return __builtin_ctz(v); }            // v != 0
inline int highest_bit(unsigned v) { return 31 - __builtin_clz(v); }     // v != 0

template <bool Dark, class Pixel>
BlockTest test_block(const Pixel* row, const Label* lrow, int thr, Label ep) {
#if defined(__SSE2__)
    if constexpr (std::is_same_v<Pixel, std::uint8_t>) {
        // row < thr <=> row saturating-minus (thr - 1) == 0, for thr in 1..256.
        const __m128i px = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row));
        const __m128i lb = _mm_loadu_si128(reinterpret_cast<const __m128i*>(lrow));
        const __m128i zero = _mm_setzero_si128();
        const int t1 = std::clamp(thr - 1, 0, 255);
        const __m128i dark = _mm_cmpeq_epi8(_mm_subs_epu8(px, _mm_set1_epi8(static_cast<char>(t1))), zero);
        const __m128i taken = _mm_cmpeq_epi8(_mm_and_si128(lb, _mm_set1_epi8(static_cast<char>(0xFC))),
                                             _mm_set1_epi8(static_cast<char>(ep << kEpochShift)));
        const unsigned taken_bits = static_cast<unsigned>(_mm_movemask_epi8(taken));
        const unsigned dark_bits = thr <= 0 ? 0u : static_cast<unsigned>(_mm_movemask_epi8(dark));
        const unsigned free_bits = ~taken_bits & 0xFFFFu;
        return {free_bits, free_bits & (Dark ? dark_bits : ~dark_bits)};
    }
#endif
    unsigned free_bits = 0, hits = 0;
    for (int k = 0; k < kBlock; ++k) {
        const bool free = (lrow[k] >> kEpochShift) != ep;
        const bool colour = Dark ? int(row[k]) < thr : int(row[k]) >= thr;
        free_bits |= unsigned(free) << k;
        hits |= unsigned(free && colour) << k;
    }
    return {free_bits, hits};
}

struct Box {
    int x0, y0, x1, y1;  // inclusive
};

// Threshold offsets tried around the base threshold when the search fails, in sixteenths of the
// grey range: nearest first, since lighting drifts more often than it jumps. The reference
// detectors sweep 1/2, 1/4, 3/4, 1/8, ... one level per frame; we try several per frame and
// continue the sweep in the next frame where this one stopped. With passes to spare, every frame
// first tries the nearest levels (-1, then +1) and the sweep skips them: a sweep that had run on
// to the far levels left a queen at base - 1/16 unfound in the first frame of a shot (falsepos 11).
constexpr int kSweepSteps = 14;  // +-1 .. +-7
constexpr int kNearSteps = 2;    // -1, +1
int sweep_offset(int n) {
    const int k = n % kSweepSteps;
    return (k / 2 + 1) * (k % 2 ? 1 : -1);
}

// One segmentation context: the label image and scratch of one threshold pass at a time, and
// what the passes it ran found. The detector's own does the local searches and a sequential
// sweep; the full-frame sweep on several threads gives each thread one (PassPool).
struct Scanner {
    DetectorParams p;
    CodeReader reader{2, 1};
    DetectorStats stats;

    std::vector<Label> labels;
    int W = 0, H = 0;
    Label epoch = 0;
    std::vector<Run> runs;
    std::vector<Run> stack;
    std::vector<Detection> found;
    std::vector<std::array<double, 2>> edge_points;  // scratch of the ring split
    std::vector<std::array<double, 2>> seen_rim;     // its edge points before the first fit dropped any
    detail::DarkSegments segments;                   // of a full-frame pass (scan_frame)
    // While scan_frame examines a segment: the segment, and for the ring split, each of its
    // runs' index in `segments` beside their copies in `runs`.
    const detail::DarkSegments::Component* ring_component = nullptr;
    RowBand rows;  // the rows a full-frame pass reads, set by full_pass()
    std::vector<int> ring_index;

    // Set during a full-frame search that the caller lets split rings (the only search that
    // does: near a followed marker the tracker's kernels see through a worker touching it).
    bool splitting = false;
    // The radii of the markers the caller follows (its search hints'), owned by the detector.
    const std::vector<double>* followed_radii = nullptr;
    // A pass of a parallel sweep stops early once an earlier pass has found all that was
    // wanted (its result would be thrown away): the sweep's index of this pass and of the
    // earliest such pass so far.
    int attempt = 0;
    const std::atomic<int>* done_at = nullptr;
    bool abandoned = false;
    // Where such a pass asked whether a segment repeats a marker found already: a pass that
    // ran before it in the sweep and found one near any of these places would have changed it.
    std::vector<std::array<double, 2>> queries;

    void configure(const DetectorParams& params) {
        p = params;
        reader = CodeReader(p.bits, p.min_hamming, p.min_code_confidence);
    }

    void resize(int w, int h) {
        if (w != W || h != H) {
            W = w;
            H = h;
            labels.assign(static_cast<std::size_t>(W) * H, 0);
            epoch = 0;
        }
    }

    bool overtaken() {
        if (done_at && done_at->load(std::memory_order_relaxed) < attempt) abandoned = true;
        return abandoned;
    }

    void begin_pass() {
        if (epoch == kMaxEpoch) {  // wrap: the only full clear, once per 63 passes
            std::fill(labels.begin(), labels.end(), 0);
            epoch = 0;
        }
        ++epoch;
        ++stats.passes;
    }

    static constexpr int kBrightSeedReach = 3;  // px

    // Ring pixels per centre pixel of an ideal marker of the family.
    double ring_to_centre() const {
        const double f_in = inner_area_fraction(p.family);
        return (1.0 - f_in) / f_in;
    }

    double max_radius() const {
        return p.max_radius > 0 ? p.max_radius : 0.5 * std::max(W, H);
    }

    // ---- segmentation ---------------------------------------------------------------------

    template <class Pixel>
    struct Fill {
        Segment seg;
        double value_sum = 0;
    };

    // Span flood fill of the 4-connected region of one colour around (sx, sy). Stops early (and
    // marks the segment incomplete) when a run leaves `box` or the size exceeds `max_pixels`;
    // runs are kept only when `keep_runs`.
    template <class Pixel>
    Fill<Pixel> fill(const ImageViewT<Pixel>& img, int sx, int sy, bool dark, int thr, const Box& box,
                     double max_pixels, bool keep_runs) {
        Fill<Pixel> f;
        Segment& s = f.seg;
        s.min_x = s.max_x = sx;
        s.min_y = s.max_y = sy;
        s.run_begin = s.run_end = runs.size();
        const Label stamp = static_cast<Label>((epoch << kEpochShift) | (dark ? kDark : kBright));
        const Label ep = epoch;
        const int t = thr;
        std::int64_t classified = 0;  // kept in a register, added to the stats at the end
        auto fillable = [&](const Pixel* row, const Label* lrow, int x) {
            if ((lrow[x] >> kEpochShift) == ep) return false;
            ++classified;
            return dark ? int(row[x]) < t : int(row[x]) >= t;
        };
        auto test = [&](const Pixel* row, const Label* lrow, int x0) {
            return dark ? test_block<true>(row + x0, lrow + x0, t, ep) : test_block<false>(row + x0, lrow + x0, t, ep);
        };
        // Fills the run through (x, y), known fillable; returns false to abort.
        auto take_run = [&](int x, int y) {
            const Pixel* row = img.row(y);
            Label* lrow = labels.data() + static_cast<std::size_t>(y) * W;
            // A block at a time: the first pixel that is not fillable ends the run (counted
            // when unlabelled, as the pixel-by-pixel test counts it); near the row's ends, one
            // pixel at a time.
            constexpr unsigned kAll = (1u << kBlock) - 1;
            int l = x, r = x;
            for (;;) {
                if (l >= kBlock) {
                    const BlockTest b = test(row, lrow, l - kBlock);  // pixels l-16 .. l-1
                    const unsigned stop = ~b.hits & kAll;
                    if (!stop) {
                        classified += kBlock;
                        l -= kBlock;
                        continue;
                    }
                    const int k = highest_bit(stop);  // l-16+k is the nearest pixel that is not
                    classified += (kBlock - 1 - k) + ((b.free_bits >> k) & 1u);
                    l -= kBlock - 1 - k;
                    break;
                }
                if (l > 0 && fillable(row, lrow, l - 1)) {
                    --l;
                    continue;
                }
                break;
            }
            for (;;) {
                if (r + kBlock < W) {
                    const BlockTest b = test(row, lrow, r + 1);  // pixels r+1 .. r+16
                    const unsigned stop = ~b.hits & kAll;
                    if (!stop) {
                        classified += kBlock;
                        r += kBlock;
                        continue;
                    }
                    const int k = lowest_bit(stop);  // r+1+k is the nearest pixel that is not
                    classified += k + ((b.free_bits >> k) & 1u);
                    r += k;
                    break;
                }
                if (r < W - 1 && fillable(row, lrow, r + 1)) {
                    ++r;
                    continue;
                }
                break;
            }
            std::fill(lrow + l, lrow + r + 1, stamp);
            std::uint64_t vs = 0;  // an integer sum vectorises; it is exact, as the double one was
            for (int i = l; i <= r; ++i) vs += row[i];
            f.value_sum += static_cast<double>(vs);
            const Run run{y, l, r};
            s.m.add_run(run);
            stats.pixels_filled += r - l + 1;
            s.min_x = std::min(s.min_x, l);
            s.max_x = std::max(s.max_x, r);
            s.min_y = std::min(s.min_y, y);
            s.max_y = std::max(s.max_y, y);
            if (keep_runs) runs.push_back(run);
            stack.push_back(run);
            if (l < box.x0 || r > box.x1 || y < box.y0 || y > box.y1 || s.m.n > max_pixels) {
                s.complete = false;
                return false;
            }
            return true;
        };

        stack.clear();
        {
            const Pixel* row = img.row(sy);
            const Label* lrow = labels.data() + static_cast<std::size_t>(sy) * W;
            if (!fillable(row, lrow, sx)) {
                stats.pixels_classified += classified;
                s.m = Moments{};
                return f;
            }
        }
        bool ok = take_run(sx, sy);
        while (ok && !stack.empty()) {
            const Run cur = stack.back();
            stack.pop_back();
            for (int ny = cur.y - 1; ny <= cur.y + 1 && ok; ny += 2) {
                if (ny < 0 || ny >= H) continue;
                const Pixel* row = img.row(ny);
                const Label* lrow = labels.data() + static_cast<std::size_t>(ny) * W;
                for (int x = cur.x0; x <= cur.x1 && ok; ++x) {
                    // Most of a neighbouring row is taken already or of the other colour: jump to
                    // the next fillable pixel a block at a time (the unlabelled ones passed over
                    // are counted as compared).
                    bool seen = false;
                    while (x + kBlock <= W) {
                        const int left = cur.x1 - x + 1;  // pixels of the range from x on
                        const unsigned in_range = left >= kBlock ? (1u << kBlock) - 1 : (1u << left) - 1;
                        const BlockTest b = test(row, lrow, x);
                        const unsigned hits = b.hits & in_range;
                        if (hits) {
                            const int k = lowest_bit(hits);
                            classified += popcount16(b.free_bits & ((1u << k) - 1));
                            x += k;
                            seen = true;
                            break;
                        }
                        classified += popcount16(b.free_bits & in_range);
                        x += left >= kBlock ? kBlock : left;
                        if (x > cur.x1) break;
                    }
                    if (x > cur.x1) break;
                    if (seen) {
                        ++classified;  // the fillable pixel found, as fillable() counts it
                    } else if (!fillable(row, lrow, x)) {
                        continue;
                    }
                    ok = take_run(x, ny);
                    x = stack.empty() ? x : std::max(x, stack.back().x1 + 1);
                }
            }
        }
        if (keep_runs) s.run_end = runs.size();
        stats.pixels_classified += classified;
        return f;
    }

    // ---- candidate examination ------------------------------------------------------------

    static Ellipse ellipse_of(const Moments& m) {
        Eigen::Matrix2d c;
        c << m.cxx(), m.cxy(), m.cxy(), m.cyy();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(c);
        const Eigen::Vector2d l = es.eigenvalues();  // ascending
        const Eigen::Vector2d major = es.eigenvectors().col(1);
        Ellipse e;
        e.x = m.cx();
        e.y = m.cy();
        // A filled ellipse with semi-axes a, b has covariance eigenvalues a^2/4 and b^2/4.
        e.a = 2.0 * std::sqrt(std::max(l(1), 0.0));
        e.b = 2.0 * std::sqrt(std::max(l(0), 0.0));
        e.axis_angle = std::atan2(major(1), major(0));
        return e;
    }

    bool is_duplicate(double x, double y) {
        if (done_at) {
            detail::make_room(queries, queries.size() + 1);
            queries.push_back({x, y});
        }
        for (const Detection& d : found) {
            const double dx = x - d.x, dy = y - d.y;
            if (dx * dx + dy * dy < d.outer.a * d.outer.a) return true;
        }
        return false;
    }

    // On small blurred markers the ring's centroid can miss the few bright core pixels (the code
    // teeth pull it sideways); take the brightest unlabelled pixel within a quarter of the ring's
    // size instead, but no further than a few pixels: a large dark region of the comb would
    // otherwise seed its centre in a nearby marker's white core and take it from the marker's own
    // ring (large markers' centroids fall well inside their cores anyway).
    template <class Pixel>
    bool bright_seed(const ImageViewT<Pixel>& img, int thr, const Segment& o, int& sx, int& sy) {
        auto bright_free = [&](int x, int y) {
            return (labels[static_cast<std::size_t>(y) * W + x] >> kEpochShift) != epoch && int(img.row(y)[x]) >= thr;
        };
        ++stats.pixels_classified;
        if (bright_free(sx, sy)) return true;
        const int r = std::clamp(std::min(o.width(), o.height()) / 8, 1, kBrightSeedReach);
        int best = -1, bx = sx, by = sy;
        for (int y = std::max(o.min_y + 1, sy - r); y <= std::min(o.max_y - 1, sy + r); ++y)
            for (int x = std::max(o.min_x + 1, sx - r); x <= std::min(o.max_x - 1, sx + r); ++x) {
                ++stats.pixels_classified;
                if (!bright_free(x, y)) continue;
                const int v = img.row(y)[x];
                if (v > best) { best = v; bx = x; by = y; }
            }
        if (best < 0) return false;
        sx = bx;
        sy = by;
        return true;
    }

    // Gives back the labels of the runs stored from `mark` on: the bright pixels a rejected
    // candidate filled may be the white core of a marker whose own ring comes later in the scan
    // (a large dark region of the comb around a marker can seed its centre there).
    void give_back(std::size_t mark) {
        for (std::size_t k = mark; k < runs.size(); ++k) {
            Label* lrow = labels.data() + static_cast<std::size_t>(runs[k].y) * W;
            std::fill(lrow + runs[k].x0, lrow + runs[k].x1 + 1, Label{0});
        }
        runs.resize(mark);
    }

    // Examines the dark segment `ring` as a marker's ring; on success fills `out`.
    template <class Pixel>
    bool examine(const ImageViewT<Pixel>& img, const ImageView& any, const Fill<Pixel>& ring, int thr,
                 Detection& out) {
        ++stats.candidates;
        const Segment& o = ring.seg;
        const double min_px = p.min_segment_pixels;
        if (!o.complete || o.m.n < min_px) { ++stats.rejected_size; return false; }
        const double diameter = std::max(o.width(), o.height());
        if (diameter > 2.0 * max_radius() + 2.0) {
            // Too large for a marker as a whole, but a ring merged with a worker touching it is
            // too: its centre is still a hole of the segment, and the split bounds what it finds
            // by max_radius (without that, setting max_radius turned the split off).
            if (p.split_touching_rings && splitting && split(img, any, ring, thr, out)) {
                ++stats.split_rings;
                ++stats.accepted;
                return true;
            }
            ++stats.rejected_size;
            return false;
        }
        if (diameter < 1.6 * p.min_radius) { ++stats.rejected_size; return false; }  // cheap pre-check
        if (o.width() < 3 || o.height() < 3) { ++stats.rejected_size; return false; }

        const double ocx = o.m.cx(), ocy = o.m.cy();
        if (is_duplicate(ocx, ocy)) { ++stats.rejected_duplicate; return false; }

        // The bright centre, filled from the ring's centroid; it must stay inside the ring.
        const std::size_t runs_mark = runs.size();
        std::int64_t* why = &stats.rejected_no_centre;
        bool too_much_ring = false;
        int sx = static_cast<int>(std::lround(ocx)), sy = static_cast<int>(std::lround(ocy));
        if (sx > o.min_x && sx < o.max_x && sy > o.min_y && sy < o.max_y && bright_seed(img, thr, o, sx, sy)) {
            const double expected_ratio = ring_to_centre();
            const Box inside{o.min_x + 1, o.min_y + 1, o.max_x - 1, o.max_y - 1};
            const Fill<Pixel> centre =
                fill(img, sx, sy, false, thr, inside, 2.0 * o.m.n / expected_ratio + 16, true);
            if (centre.seg.m.n > 0 && centre.seg.complete) {
                // A ring of scan_frame's segments is summed here, the few that get this far.
                const double ring_sum = ring_component
                                            ? static_cast<double>(segments.pixel_sum(*ring_component, img))
                                            : ring.value_sum;
                why = verify(img, any, o.m, ring_sum, centre, thr, out);
                too_much_ring = o.m.n > expected_ratio * centre.seg.m.n;
            }
        }
        if (!why) {
            runs.resize(runs_mark);  // the marker keeps its centre
            ++stats.accepted;
            return true;
        }
        give_back(runs_mark);
        // What a ring merged with a dark neighbour fails (with more dark than a ring, not less);
        // the split then looks for its centre.
        const bool merged = why == &stats.rejected_no_centre || (why == &stats.rejected_area_ratio && too_much_ring) ||
                            why == &stats.rejected_concentricity || why == &stats.rejected_circularity;
        if (merged && p.split_touching_rings && splitting && split(img, any, ring, thr, out)) {
            ++stats.split_rings;
            ++stats.accepted;
            return true;
        }
        ++*why;
        return false;
    }

    // Largest bounding box of a dark segment searched for holes, px^2: a worker (about five
    // marker diameters long) with the ring she touches fits well inside; larger dark regions of
    // the comb are not worth the scan.
    static constexpr double kSplitMaxBox = 500.0 * 500.0;

    // A ring that touches a dark neighbour (a worker leaving the marker) fills into it: its
    // centroid leaves the white centre, and its area the expected ratio. The centre is still a
    // hole of that segment. Each hole of a plausible size is tried as the centre (try_hole), and
    // the usual checks decide.
    template <class Pixel>
    bool split(const ImageViewT<Pixel>& img, const ImageView& any, const Fill<Pixel>& ring, int thr,
               Detection& out) {
        const Segment& o = ring.seg;
        if (double(o.width()) * o.height() > kSplitMaxBox) return false;
        const double f_in = inner_area_fraction(p.family);
        const double expected_ratio = ring_to_centre();
        const double min_core = std::max({3.0, p.min_segment_pixels * 0.3, 0.5 * f_in * M_PI * p.min_radius * p.min_radius});
        double max_core = o.m.n / expected_ratio * 2 + 16;
        // The largest marker's centre, with room for blur and the threshold.
        if (p.max_radius > 0) max_core = std::min(max_core, 1.5 * f_in * M_PI * p.max_radius * p.max_radius + 16);
        if (o.m.n < expected_ratio * min_core) return false;  // too small to hold a ring
        const Box inside{o.min_x + 1, o.min_y + 1, o.max_x - 1, o.max_y - 1};
        const Label dark_stamp = static_cast<Label>((epoch << kEpochShift) | kDark);
        // A ring of scan_frame's segments gets its runs here, the few that reach this far.
        std::size_t ring_begin = o.run_begin, ring_end = o.run_end;
        if (ring_component) {
            ring_begin = runs.size();
            ring_index.clear();
            segments.append_fill_order(*ring_component, runs, ring_index);
            ring_end = runs.size();
        }
        const std::size_t mark = runs.size();
        // A hole's pixels on each row begin right after a run of the ring. Hole fills keep their
        // labels until the end, so no pixel is filled twice.
        for (std::size_t k = ring_begin; k < ring_end; ++k) {
            const Run r = runs[k];  // a copy: the hole fills append to the run store
            const int x = r.x1 + 1, y = r.y;
            // A centre is at least three pixels wide on some row; narrower gaps are noise.
            if (y < inside.y0 || y > inside.y1 || x + 2 > inside.x1) continue;
            const Pixel* row = img.row(y);
            const Label* lrow = labels.data() + static_cast<std::size_t>(y) * W;
            if ((lrow[x] >> kEpochShift) == epoch) continue;
            stats.pixels_classified += 3;
            if (int(row[x]) < thr || int(row[x + 1]) < thr || int(row[x + 2]) < thr) continue;
            // Inside a hole the row meets the ring again to the right; a gap open to the edge of
            // the box is the outside (filling it would only leak out). The ring, or any dark
            // segment examined before it: in scan_frame's segments, the first run to the right
            // of a segment not later than the ring's, as the labels of scan() tell it.
            int xe = x + 3;
            if (ring_component) {
                const int ring_root = ring_component->first_run;
                const int end = segments.row_end(ring_index[k - ring_begin]);
                int j = ring_index[k - ring_begin] + 1;
                while (j < end && segments.run(j).x0 <= inside.x1 && segments.root(j) > ring_root) ++j;
                xe = j < end && segments.run(j).x0 <= inside.x1 ? segments.run(j).x0 : inside.x1 + 1;
            } else {
                while (xe <= inside.x1 && lrow[xe] != dark_stamp) ++xe;
            }
            stats.pixels_classified += xe - x - 3;
            if (xe > inside.x1) continue;
            const std::size_t hole_begin = runs.size();
            const Fill<Pixel> hole = fill(img, x, y, false, thr, inside, max_core, true);
            if (!hole.seg.complete || hole.seg.m.n < min_core) continue;
            if (is_duplicate(hole.seg.m.cx(), hole.seg.m.cy())) continue;
            if (try_hole(img, any, hole, thr, out)) {
                // The marker keeps its centre; the other holes are given back.
                runs.resize(hole_begin);
                give_back(mark);
                return true;
            }
        }
        give_back(mark);
        return false;
    }

    static constexpr double kUnit8[8][2] = {{1, 0}, {M_SQRT1_2, M_SQRT1_2}, {0, 1}, {-M_SQRT1_2, M_SQRT1_2},
                                            {-1, 0}, {-M_SQRT1_2, -M_SQRT1_2}, {0, -1}, {M_SQRT1_2, -M_SQRT1_2}};

    // Conic through edge points (x, y relative to the centre (cx, cy), scaled by `scale`):
    // A x^2 + B xy + C y^2 + D x + E y = 1 by least squares; false unless it is an ellipse.
    static bool fit_ellipse(const std::vector<std::array<double, 2>>& pts, double cx, double cy, double scale,
                            Ellipse& e) {
        if (pts.size() < 6) return false;
        Eigen::Matrix<double, 5, 5> n = Eigen::Matrix<double, 5, 5>::Zero();
        Eigen::Matrix<double, 5, 1> r = Eigen::Matrix<double, 5, 1>::Zero();
        for (const auto& q : pts) {
            const double x = (q[0] - cx) / scale, y = (q[1] - cy) / scale;
            Eigen::Matrix<double, 5, 1> row;
            row << x * x, x * y, y * y, x, y;
            n += row * row.transpose();
            r += row;
        }
        const Eigen::Matrix<double, 5, 1> k = n.ldlt().solve(r);
        if (!k.allFinite()) return false;
        Eigen::Matrix2d m;
        m << k(0), 0.5 * k(1), 0.5 * k(1), k(2);
        const Eigen::Vector2d c0 = m.ldlt().solve(Eigen::Vector2d(-0.5 * k(3), -0.5 * k(4)));
        const double f0 = 1.0 + c0.dot(m * c0);  // the conic is (p - c0)' M (p - c0) = f0
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m);
        const Eigen::Vector2d l = es.eigenvalues();  // ascending: the major axis first
        if (!(l(0) > 0 && f0 > 0) || !c0.allFinite()) return false;
        e.x = cx + scale * c0(0);
        e.y = cy + scale * c0(1);
        e.a = scale * std::sqrt(f0 / l(0));
        e.b = scale * std::sqrt(f0 / l(1));
        const Eigen::Vector2d major = es.eigenvectors().col(0);
        e.axis_angle = std::atan2(major(1), major(0));
        return true;
    }

    // Circle through edge points (the Kasa fit, x^2 + y^2 + D x + E y + F = 0 by least squares,
    // in the same scaled frame as fit_ellipse); false unless it has a radius.
    static bool fit_circle(const std::vector<std::array<double, 2>>& pts, double cx, double cy, double scale,
                           Ellipse& e) {
        if (pts.size() < 3) return false;
        Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
        Eigen::Vector3d r = Eigen::Vector3d::Zero();
        for (const auto& q : pts) {
            const double x = (q[0] - cx) / scale, y = (q[1] - cy) / scale;
            const Eigen::Vector3d row(x, y, 1.0);
            n += row * row.transpose();
            r -= row * (x * x + y * y);
        }
        const Eigen::Vector3d k = n.ldlt().solve(r);
        const double xc = -0.5 * k(0), yc = -0.5 * k(1), rr = xc * xc + yc * yc - k(2);
        if (!k.allFinite() || !(rr > 0)) return false;
        e.x = cx + scale * xc;
        e.y = cy + scale * yc;
        e.a = e.b = scale * std::sqrt(rr);
        e.axis_angle = 0;
        return true;
    }

    // The widest turn around (cx, cy) with no edge point, radians.
    static double widest_gap(const std::vector<std::array<double, 2>>& pts, double cx, double cy) {
        std::array<double, kMaxEdgePoints> t{};
        const std::size_t n = std::min(pts.size(), t.size());
        for (std::size_t i = 0; i < n; ++i) t[i] = std::atan2(pts[i][1] - cy, pts[i][0] - cx);
        std::sort(t.begin(), t.begin() + n);
        double gap = n ? t[0] + 2 * M_PI - t[n - 1] : 2 * M_PI;
        for (std::size_t i = 1; i < n; ++i) gap = std::max(gap, t[i] - t[i - 1]);
        return gap;
    }

    // The outer edge of a split ring. Seen only part of the way round, a conic fit is ill-posed:
    // on an arc of half a turn the ellipse's long axis runs off along the hidden side (1.2-1.6
    // times the radius on unseen `falsepos` seed 61, a worker over the left of the marker). A
    // marker seen about face-on is close to a circle, so such a rim is tried as one too
    // (`AMarkerHalfUnderAWorkerIsSplitAsACircle`).
    static bool fit_rim(const std::vector<std::array<double, 2>>& pts, double cx, double cy, double scale,
                        bool as_circle, Ellipse& e) {
        return as_circle ? fit_circle(pts, cx, cy, scale, e) : fit_ellipse(pts, cx, cy, scale, e);
    }

    // The ring of the centre `hole`: the dark pixels inside the outer edge, which is found on
    // rays from the centre where they leave the ring into the paper; rays that run on into the
    // dark neighbour find no edge, and the ellipse through the others bounds the ring.
    static constexpr int kRays = 32;
    static constexpr std::size_t kMaxEdgePoints = kRays;  // one per ray at most

    // The rays' directions, computed once (every hole of every pass casts them).
    static const std::array<std::array<double, 2>, kRays>& ray_dirs() {
        static const auto dirs = [] {
            std::array<std::array<double, 2>, kRays> d{};
            for (int k = 0; k < kRays; ++k) {
                const double t = 2 * M_PI * k / kRays;
                d[k] = {std::cos(t), std::sin(t)};
            }
            return d;
        }();
        return dirs;
    }

    template <class Pixel>
    bool try_hole(const ImageViewT<Pixel>& img, const ImageView& any, const Fill<Pixel>& hole, int thr,
                  Detection& out) {
        const Moments& cm = hole.seg.m;
        const double r0 = std::sqrt(cm.n / (M_PI * inner_area_fraction(p.family)));
        const double cx = cm.cx(), cy = cm.cy();
        // The ring itself first, on eight points at 0.7 of the implied radius (inside the ring
        // for an area off by up to 20 %): half of them must be dark. A comb cell's interior,
        // a hole between thin walls, is bright there.
        int dark = 0;
        for (int k = 0; k < 8; ++k) {
            const int x = static_cast<int>(std::lround(cx + 0.7 * r0 * kUnit8[k][0]));
            const int y = static_cast<int>(std::lround(cy + 0.7 * r0 * kUnit8[k][1]));
            if (x >= 0 && y >= 0 && x < W && y < H && int(img.row(y)[x]) < thr) ++dark;
        }
        stats.pixels_classified += 8;
        if (dark < 4) return false;
        edge_points.clear();
        const double step = 0.25;
        std::int64_t samples = 0;
        for (int i = 0; i < kRays; ++i) {
            // Bit-reversed order spreads the first rays around: after eight, a hole with almost
            // no ring around it (a comb cell between thin walls) is given up.
            const int k = ((i & 1) << 4) | ((i & 2) << 2) | (i & 4) | ((i & 8) >> 2) | ((i & 16) >> 4);
            if (i == 8 && edge_points.size() < 3) break;
            const double dx = ray_dirs()[k][0], dy = ray_dirs()[k][1];
            double prev = -1, dark_from = -1;
            for (double f = 0.5 * r0; f <= 1.8 * r0; f += step) {
                double v;
                ++samples;
                if (!detail::bilinear(img, cx + f * dx, cy + f * dy, v)) break;
                if (v < thr && dark_from < 0) dark_from = f;
                if (dark_from >= 0 && prev >= 0 && prev < thr && v >= thr) {
                    // The ring is 0.4 R wide: a thinner dark line is a cell wall or a leg.
                    if (f - dark_from >= 0.2 * r0) {
                        const double rr = f - step + step * (thr - prev) / (v - prev);
                        edge_points.push_back({cx + rr * dx, cy + rr * dy});
                    }
                    break;
                }
                prev = v;
            }
        }
        stats.pixels_classified += samples;
        if (static_cast<int>(edge_points.size()) < kRays / 2) return false;
        // A rim seen only part of the way round is fitted as an ellipse first, and as a circle
        // when that fails with more than a quarter turn hidden in one piece (fit_circle()).
        const bool may_be_circle = widest_gap(edge_points, cx, cy) > 0.5 * M_PI;
        if (may_be_circle) seen_rim = edge_points;  // the ellipse's refit drops some
        if (try_rim(img, any, hole, thr, cx, cy, r0, false, out)) return true;
        if (!may_be_circle) return false;
        edge_points = seen_rim;
        if (!try_rim(img, any, hole, thr, cx, cy, r0, true, out)) return false;
        ++stats.circle_rims;
        return true;
    }

    // The marker of centre `hole` with its outer edge fitted on edge_points (as a circle or an
    // ellipse), through the checks; edge_points keeps the points near the fit.
    template <class Pixel>
    bool try_rim(const ImageViewT<Pixel>& img, const ImageView& any, const Fill<Pixel>& hole, int thr, double cx,
                 double cy, double r0, bool as_circle, Detection& out) {
        Ellipse e;
        if (!fit_rim(edge_points, cx, cy, r0, as_circle, e)) return false;
        // Once more without the points off the first fit by more than a pixel (the shade of the
        // neighbour can end inside the paper).
        const double c = std::cos(e.axis_angle), s = std::sin(e.axis_angle);
        std::size_t kept = 0;
        for (const auto& q : edge_points) {
            const double dx = q[0] - e.x, dy = q[1] - e.y;
            const double u = (c * dx + s * dy) / e.a, v = (-s * dx + c * dy) / e.b;
            const double rho = std::sqrt(u * u + v * v);
            if (std::abs(rho - 1.0) * std::hypot(dx, dy) / std::max(rho, 1e-9) <= 1.0) edge_points[kept++] = q;
        }
        edge_points.resize(kept);
        if (static_cast<int>(kept) < kRays / 2 || !fit_rim(edge_points, cx, cy, r0, as_circle, e)) return false;
        if (!(e.a < 1.5 * r0 && e.b > 0.5)) return false;
        if (p.max_radius > 0 && e.a > p.max_radius + 1) return false;  // as examine()'s size test

        Moments rm;
        double rsum = 0;
        const double ec = std::cos(e.axis_angle), es = std::sin(e.axis_angle);
        const double reach = e.a + 1;
        const int y0 = std::max(0, static_cast<int>(std::floor(e.y - reach)));
        const int y1 = std::min(H - 1, static_cast<int>(std::ceil(e.y + reach)));
        const int x0 = std::max(0, static_cast<int>(std::floor(e.x - reach)));
        const int x1 = std::min(W - 1, static_cast<int>(std::ceil(e.x + reach)));
        for (int y = y0; y <= y1; ++y) {
            const Pixel* row = img.row(y);
            const double dy = y - e.y;
            int run_x0 = -1;
            for (int x = x0; x <= x1 + 1; ++x) {
                bool in = false;
                if (x <= x1 && int(row[x]) < thr) {
                    const double dx = x - e.x;
                    const double u = (ec * dx + es * dy) / e.a, v = (-es * dx + ec * dy) / e.b;
                    in = u * u + v * v <= 1.0;
                }
                if (in) {
                    if (run_x0 < 0) run_x0 = x;
                    rsum += row[x];
                } else if (run_x0 >= 0) {
                    rm.add_run(Run{y, run_x0, x - 1});
                    run_x0 = -1;
                }
            }
        }
        stats.pixels_classified += static_cast<std::int64_t>(x1 - x0 + 1) * (y1 - y0 + 1);
        if (rm.n < 1) return false;
        if (verify(img, any, rm, rsum, hole, thr, out)) {
            return p.accept_partly_covered && verify_partly_covered(img, any, hole, rsum / rm.n, e, thr, out);
        }
        out.x = e.x;
        out.y = e.y;
        return true;
    }

    // A ring split from a neighbour that also covers part of its white centre: verify()'s ring
    // and centre tests count the neighbour in. The outer edge fitted on the rays that reach the
    // paper is the marker's, though, so the rest is checked against it: the visible centre lies
    // within the printed white zone and fills part of it, the code reads cleanly, and where the
    // rim was seen (Detection::visible_rays) the marker looks whole: a round edge, a full-width
    // ring, the print and the sticker's edge. With half of the evidence hidden, the code and
    // print must read better than a whole marker's need to (detector_params.h).
    template <class Pixel>
    bool verify_partly_covered(const ImageViewT<Pixel>& img, const ImageView& any, const Fill<Pixel>& hole,
                               double mean_dark, const Ellipse& e, int thr, Detection& out) {
        const Segment& in = hole.seg;
        if (p.family != MarkerFamily::WhyCode || e.a < p.min_radius) return false;
        const InnerRange zone = effective_inner_range(p);
        const double d = inner_segment_d(runs, in, e);
        if (d < zone.min || d > zone.max) return false;
        const double fill = in.m.n / (M_PI * e.a * e.b * inner_area_fraction(p.family));
        if (fill < 0.4 || fill > 1.2) return false;
        const MarkerProfile profile = measure_profile(any, e, p.family, thr);
        if (profile.ring_dark < p.min_profile) return false;
        const double mean_bright = hole.value_sum / in.m.n;
        CodeReading cr = reader.read(any, e, mean_dark, mean_bright);
        const bool whole_code =
            cr.id != 0 && cr.confidence >= p.covered_min_code_confidence && cr.purity >= p.covered_min_code_purity;
        if (!whole_code && !(p.read_visible_code && of_followed_size(e.a))) return false;
        // Where the rim is seen, the ring must show its full width (0.6-1 R) inside it.
        std::uint32_t rays = 0;
        int full_width = 0;
        double sq = 0;
        const double ec = std::cos(e.axis_angle), es = std::sin(e.axis_angle);
        for (const auto& q : edge_points) {
            const double dx = q[0] - e.x, dy = q[1] - e.y;
            const double u = (ec * dx + es * dy) / e.a, w = (-es * dx + ec * dy) / e.b;
            sq += std::pow(std::sqrt(u * u + w * w) - 1.0, 2);
            rays |= 1u << visible_ray(std::atan2(dy, dx));
            bool dark = true;
            for (const double f : {0.72, 0.8, 0.88}) {
                double v;
                dark = dark && detail::bilinear(img, e.x + f * dx, e.y + f * dy, v) && v < thr;
            }
            full_width += dark;
        }
        stats.pixels_classified += 3 * static_cast<std::int64_t>(edge_points.size());
        if (full_width < 0.9 * static_cast<double>(edge_points.size())) return false;
        // And its edge as round there as a whole marker's must be all round (verify()).
        const double rms = std::sqrt(sq / static_cast<double>(edge_points.size()));
        if (!(rms <= p.edge_rms_abs + p.edge_rms_px / e.a)) return false;
        // The cover may lie over the teeth that tell the whole code apart (`falsepos` seed 37:
        // the upper half of the marker under a worker): then read those where the rim shows.
        if (!whole_code) {
            cr = reader.read(any, e, mean_dark, mean_bright, rays);
            if (cr.id == 0 || cr.confidence < p.covered_min_visible_code_confidence ||
                cr.purity < p.covered_min_code_purity)
                return false;
        }
        const Appearance a =
            appearance_match(any, e, cr.angle, p.family, p.bits, reader.necklace().word(cr.id), rays);
        // The rays that reached the paper must also find the sticker's cut edge beyond it.
        if (!(a.print >= p.covered_min_print && a.teeth >= p.covered_min_print && a.rim >= p.covered_min_rim))
            return false;

        out = Detection{};
        out.outer = e;
        out.x = e.x;
        out.y = e.y;
        out.id = p.decode_id ? cr.id : 0;
        out.angle = cr.angle;
        out.id_confidence = cr.confidence;
        out.code_purity = cr.purity;
        out.threshold = static_cast<int>(std::lround(0.5 * (mean_dark + mean_bright)));
        out.inner_d = d;
        out.area_ratio = out.circularity = out.centre_offset = out.code_residual = NAN;  // the cover counts in
        out.core_bright = profile.core_bright;
        out.ring_dark = profile.ring_dark;
        out.edge_rms = rms;
        out.contrast = (mean_bright - mean_dark) / any.max_value();
        out.appearance = a.print;
        out.teeth_appearance = a.teeth;
        out.rim_step = a.rim;
        out.visible_rays = rays;
        out.code_read_where_seen = !whole_code;
        out.inner_pixels = static_cast<std::int64_t>(in.m.n);
        ++stats.partly_covered;
        if (!whole_code) ++stats.visible_code;
        return true;
    }

    // A code read where the rim shows tells a followed marker's angle, not a marker from a
    // look-alike (Detection::code_read_where_seen), so it is tried only at the size of a marker
    // the caller follows, within what the tracker's association allows.
    bool of_followed_size(double a) const {
        if (!followed_radii) return false;
        for (const double r : *followed_radii)
            if (std::abs(a / r - 1.0) <= kFollowedSizeTolerance) return true;
        return false;
    }
    static constexpr double kFollowedSizeTolerance = 0.3;

    // The checks shared by every candidate: ring `rm` (pixel sum `ring_sum`) around the bright
    // centre `centre`, whose runs are the last in the run store. Returns the counter of the
    // failed check, nullptr when `out` holds an accepted marker.
    template <class Pixel>
    std::int64_t* verify(const ImageViewT<Pixel>& img, const ImageView& any, const Moments& rm, double ring_sum,
                         const Fill<Pixel>& centre, int thr, Detection& out) {
        const Segment& in = centre.seg;
        const double min_px = p.min_segment_pixels;
        const double expected_ratio = ring_to_centre();
        if (in.m.n < std::max(3.0, min_px * 0.3)) return &stats.rejected_size;

        const double q = rm.n / (expected_ratio * in.m.n);
        if (std::abs(q - 1.0) > p.area_ratio_tolerance) return &stats.rejected_area_ratio;

        Moments disc = rm;
        disc += in.m;
        const Ellipse e = ellipse_of(disc);
        if (!(e.b > 0.5)) return &stats.rejected_size;

        const double tol = p.concentricity_abs_px + p.concentricity_ratio * 2.0 * e.a;
        if (std::abs(in.m.cx() - e.x) > tol || std::abs(in.m.cy() - e.y) > tol)
            return &stats.rejected_concentricity;

        const double kappa = M_PI * e.a * e.b / disc.n;
        if (std::abs(kappa - 1.0) > p.circularity_tolerance) return &stats.rejected_circularity;

        const double d = inner_segment_d(runs, in, e);
        if (p.inner_filter) {
            const FilterVerdict v = apply_inner_filter(p, d, e);
            if (v == FilterVerdict::RadiusTooSmall) return &stats.rejected_radius;
            if (v != FilterVerdict::Accepted) return &stats.rejected_inner_filter;
        } else if (e.a < p.min_radius) {
            return &stats.rejected_radius;
        }

        const double mean_dark = ring_sum / rm.n;
        const double mean_bright = centre.value_sum / in.m.n;
        const MarkerProfile profile = measure_profile(any, e, p.family, thr);
        stats.pixels_classified += 65;
        if (profile.core_bright < p.min_profile || profile.ring_dark < p.min_profile ||
            !(profile.edge_rms <= p.edge_rms_abs + p.edge_rms_px / e.a)) {  // NaN: no paper around it
            return &stats.rejected_profile;
        }

        out = Detection{};
        out.core_bright = profile.core_bright;
        out.ring_dark = profile.ring_dark;
        out.edge_rms = profile.edge_rms;
        out.outer = e;
        out.x = e.x;
        out.y = e.y;
        out.inner_d = d;
        out.area_ratio = q;
        out.circularity = kappa;
        out.centre_offset = std::hypot(in.m.cx() - e.x, in.m.cy() - e.y) / e.a;
        out.outer_pixels = static_cast<std::int64_t>(rm.n);
        out.inner_pixels = static_cast<std::int64_t>(in.m.n);
        out.contrast = (mean_bright - mean_dark) / any.max_value();
        out.threshold = static_cast<int>(std::lround(0.5 * (mean_dark + mean_bright)));
        if (p.subpixel_refine) refine_centre(img, mean_dark, mean_bright, out);
        if (p.family == MarkerFamily::WhyCode && (p.decode_id || p.require_code)) {
            Ellipse centred = e;
            centred.x = out.x;
            centred.y = out.y;
            const CodeReading cr = reader.read(any, centred, mean_dark, mean_bright);
            if (p.require_code && cr.id == 0) {
                return &stats.rejected_code;
            }
            out.code_residual =
                std::hypot(in.m.cx() - e.x - cr.centre_dx, in.m.cy() - e.y - cr.centre_dy) / e.a;
            if (p.require_code &&
                out.code_residual * e.a > p.code_residual_abs_px + p.code_residual_ratio * e.a) {
                return &stats.rejected_code;
            }
            out.code_purity = cr.purity;
            if (p.require_code && (cr.purity < required_purity(p, e.b) ||
                                   (p.bits <= 3 && cr.purity < p.weak_code_purity &&
                                    cr.confidence < p.weak_code_confidence))) {
                return &stats.rejected_code;
            }
            out.id = p.decode_id ? cr.id : 0;
            out.angle = cr.angle;
            out.id_confidence = cr.confidence;
            out.appearance = out.teeth_appearance = out.rim_step = NAN;
            if (cr.id != 0 && p.measure_appearance) {
                const Appearance a =
                    appearance_match(any, centred, cr.angle, p.family, p.bits, reader.necklace().word(cr.id));
                out.appearance = a.print;
                out.teeth_appearance = a.teeth;
                out.rim_step = a.rim;
            }
        } else {
            out.angle = e.axis_angle;
            out.appearance = out.teeth_appearance = out.rim_step = NAN;
            if (p.measure_appearance) {
                Ellipse centred = e;
                centred.x = out.x;
                centred.y = out.y;
                const Appearance a = appearance_match(any, centred, out.angle, p.family, p.bits, 0);
                out.appearance = a.print;
                out.teeth_appearance = a.teeth;
                out.rim_step = a.rim;
            }
        }
        return nullptr;
    }

    // Edge-weighted centroid: pixels well inside the disc weigh 1, pixels in a band around its
    // edge weigh their estimated dark coverage, pixels outside 0. Removes most of the
    // binarisation noise of the plain centroid; skipped when it disagrees (occluded edge).
    template <class Pixel>
    void refine_centre(const ImageViewT<Pixel>& img, double dark, double bright, Detection& det) {
        const Ellipse& e = det.outer;
        const double span = bright - dark;
        if (!(span > 0)) return;
        const double band = 1.5;  // px either side of the edge
        const double c = std::cos(e.axis_angle), s = std::sin(e.axis_angle);
        const double reach = e.a + band + 1;
        const int x0 = std::max(0, static_cast<int>(std::floor(e.x - reach)));
        const int x1 = std::min(W - 1, static_cast<int>(std::ceil(e.x + reach)));
        const int y0 = std::max(0, static_cast<int>(std::floor(e.y - reach)));
        const int y1 = std::min(H - 1, static_cast<int>(std::ceil(e.y + reach)));
        if (x0 > e.x - e.a - band || x1 < e.x + e.a + band || y0 > e.y - e.a - band ||
            y1 < e.y + e.a + band)
            return;  // the edge band leaves the image
        const double inv_span = 1.0 / span;
        double sw = 0, swx = 0, swy = 0;
        for (int y = y0; y <= y1; ++y) {
            const Pixel* row = img.row(y);
            const double dy = y - e.y;
            for (int x = x0; x <= x1; ++x) {
                const double dx = x - e.x;
                const double u = (c * dx + s * dy) / e.a, v = (-s * dx + c * dy) / e.b;
                const double rho = std::sqrt(u * u + v * v);
                // Distance to the edge along the local radius, approximated in px.
                const double r_px = rho > 1e-9 ? std::hypot(dx, dy) / rho : e.b;
                const double dist = (rho - 1.0) * r_px;
                double w;
                if (dist < -band) w = 1.0;
                else if (dist > band) continue;
                else w = std::clamp((bright - row[x]) * inv_span, 0.0, 1.0);
                sw += w;
                swx += w * x;
                swy += w * y;
            }
        }
        if (!(sw > 0)) return;
        const double rx = swx / sw, ry = swy / sw;
        if (std::hypot(rx - e.x, ry - e.y) > 0.1 * e.b + 0.3) return;
        det.x = rx;
        det.y = ry;
        stats.pixels_classified += static_cast<std::int64_t>(x1 - x0 + 1) * (y1 - y0 + 1);
    }

    // ---- searches ---------------------------------------------------------------------------

    template <class Pixel>
    bool try_seed(const ImageViewT<Pixel>& img, const ImageView& any, int x, int y, int thr, const Box& box,
                  Detection& out) {
        // A ring that may be split keeps its runs while it is examined: the split looks for
        // holes beside them.
        const std::size_t mark = runs.size();
        const Fill<Pixel> ring = fill(img, x, y, true, thr, box, 1e18, splitting);
        const bool ok = ring.seg.m.n > 0 && examine(img, any, ring, thr, out);
        runs.resize(mark);
        return ok;
    }

    // One pass at `thr` over `box`: the row walk from (hx, hy) first, then a raster scan.
    template <class Pixel>
    int scan(const ImageViewT<Pixel>& img, const ImageView& any, int thr, const Box& box, int step,
             bool walk, double hx, double hy, double walk_len, int wanted) {
        begin_pass();
        int got = 0;
        Detection det;
        if (walk) {
            const int y = static_cast<int>(std::lround(hy));
            const int xs = static_cast<int>(std::lround(hx));
            if (y >= box.y0 && y <= box.y1) {
                const Pixel* row = img.row(y);
                const Label* lrow = labels.data() + static_cast<std::size_t>(y) * W;
                const int xe = std::min(box.x1, xs + static_cast<int>(walk_len));
                for (int x = std::max(xs, box.x0); x <= xe; ++x) {
                    ++stats.pixels_classified;
                    if (int(row[x]) >= thr || (lrow[x] >> kEpochShift) == epoch) continue;
                    if (try_seed(img, any, x, y, thr, box, det)) {
                        found.push_back(det);
                        if (++got >= wanted) return got;
                    }
                    break;  // the first dark pixel belongs to the ring if the marker is there
                }
            }
        }
        for (int y = box.y0; y <= box.y1; y += step) {
            if (overtaken()) return got;
            const Pixel* row = img.row(y);
            const Label* lrow = labels.data() + static_cast<std::size_t>(y) * W;
            for (int x = box.x0; x <= box.x1; x += step) {
                if (step == 1) {
                    // To the next unlabelled dark pixel a block at a time (each pixel passed over
                    // counts as compared, as in the pixel-by-pixel walk).
                    const int x0 = x;
                    while (x + kBlock <= W && x <= box.x1) {
                        const int left = box.x1 - x + 1;
                        const unsigned in_range = left >= kBlock ? (1u << kBlock) - 1 : (1u << left) - 1;
                        const unsigned hits = test_block<true>(row + x, lrow + x, thr, epoch).hits & in_range;
                        if (hits) {
                            x += lowest_bit(hits);
                            break;
                        }
                        x += left >= kBlock ? kBlock : left;
                    }
                    stats.pixels_classified += x - x0;
                    if (x > box.x1) break;
                }
                ++stats.pixels_classified;
                if (int(row[x]) >= thr || (lrow[x] >> kEpochShift) == epoch) continue;
                if (try_seed(img, any, x, y, thr, box, det)) {
                    found.push_back(det);
                    if (++got >= wanted) return got;
                }
            }
        }
        return got;
    }

    // One pass at `thr` over the whole frame, every pixel a seed: the frame's dark segments,
    // examined as rings in the order the raster scan of scan() meets them. The segmentation
    // reads each pixel once (dark_segments.h) instead of filling from each seed; what each
    // examination sees is what it saw there: the segment's moments, box and pixel sum and, for
    // the ring split, the runs in the fill's order and which dark segments came before it
    // (scan() labelled them; here their order in `segments` tells, and no dark pixel is
    // labelled). The result is scan()'s; the work counters differ (a pixel is classified once
    // here, and the bright fills classify the dark pixels they meet, which are unlabelled).
    template <class Pixel>
    int scan_frame(const ImageViewT<Pixel>& img, const ImageView& any, int thr, int wanted) {
        begin_pass();
        // The centre and hole fills' stack: the dark fills of the frame no longer grow it in
        // the first frames, so give it room for a large bright region once.
        detail::make_room(stack, static_cast<std::size_t>(W) * H / 64);
        struct Examiner final : detail::DarkSegments::Visitor {
            Scanner& s;
            const ImageViewT<Pixel>& img;
            const ImageView& any;
            int thr, wanted, got = 0, count = 0;
            Detection det;
            Examiner(Scanner& s, const ImageViewT<Pixel>& img, const ImageView& any, int thr, int wanted)
                : s(s), img(img), any(any), thr(thr), wanted(wanted) {}
            bool visit(const detail::DarkSegments::Component& c) override {
                if ((++count & 1023) == 0 && s.overtaken()) return false;
                s.stats.pixels_filled += static_cast<std::int64_t>(c.seg.m.n);
                Fill<Pixel> ring;
                ring.seg = c.seg;
                ring.value_sum = NAN;  // summed by examine() if it gets that far
                const std::size_t mark = s.runs.size();
                ring.seg.run_begin = ring.seg.run_end = mark;  // a split takes them from ring_component
                s.ring_component = &c;
                const bool ok = s.examine(img, any, ring, thr, det);
                s.ring_component = nullptr;
                s.runs.resize(mark);
                if (!ok) return true;
                s.found.push_back(det);
                return ++got < wanted;  // enough: the rest of the frame is not read
            }
        } examiner(*this, img, any, thr, wanted);
        const int read = segments.segment(img, thr, examiner, rows.begin, rows.end);
        stats.pixels_classified += static_cast<std::int64_t>(W) * read;
        return examiner.got;
    }

    int full_step() const {
        if (p.scan_step > 0) return p.scan_step;
        // The ring of the smallest accepted marker is 0.4 * min_radius wide; a grid finer than
        // that always lands in it.
        return std::max(1, static_cast<int>(std::floor(0.3 * p.min_radius)));
    }

    template <class Pixel>
    bool near(const ImageViewT<Pixel>& img, const ImageView& any, const SearchHint& h, int global_threshold) {
        // A hint comes from the caller: off the frame (or not a number) it finds nothing, and a
        // size or a threshold that no marker in this frame can have counts as unknown.
        if (!(h.x >= 0 && h.y >= 0 && h.x < W && h.y < H)) return false;
        const double frame_size = std::max(W, H);
        const double hint_radius = std::isfinite(h.radius) && h.radius > 0 ? std::min(h.radius, frame_size) : 0;
        const double r = std::max(hint_radius, p.min_radius);
        const double half = std::min(p.local_window_radii * r + 2, frame_size);
        const Box box{std::max(0, static_cast<int>(std::floor(h.x - half))),
                      std::max(0, static_cast<int>(std::floor(h.y - half))),
                      std::min(W - 1, static_cast<int>(std::ceil(h.x + half))),
                      std::min(H - 1, static_cast<int>(std::ceil(h.y + half)))};
        if (box.x0 > box.x1 || box.y0 > box.y1) return false;
        int thr = h.threshold >= 0 && h.threshold <= any.max_value() ? h.threshold : global_threshold;
        if (thr < 0) thr = (any.max_value() + 1) / 2;
        if (scan(img, any, thr, box, 1, true, h.x, h.y, 2.0 * r + 2, 1)) return true;
        // Other thresholds from the window's own range: lighting may have changed locally.
        int lo = any.max_value(), hi = 0;
        for (int y = box.y0; y <= box.y1; ++y) {
            const Pixel* row = img.row(y);
            for (int x = box.x0; x <= box.x1; ++x) {
                lo = std::min(lo, int(row[x]));
                hi = std::max(hi, int(row[x]));
            }
        }
        stats.pixels_classified += static_cast<std::int64_t>(box.x1 - box.x0 + 1) * (box.y1 - box.y0 + 1);
        static constexpr double kFractions[] = {0.5, 0.35, 0.65, 0.25, 0.75};
        for (int k = 0; k < std::min(p.threshold_attempts, 5); ++k) {
            const int t = lo + static_cast<int>(std::lround(kFractions[k] * (hi - lo)));
            if (t == thr || hi - lo < 8) continue;
            if (scan(img, any, t, box, 1, true, h.x, h.y, 2.0 * r + 2, 1)) return true;
        }
        return false;
    }
};

}  // namespace

struct CircleDetector::Impl {
    DetectorParams p;
    Scanner main;  // local searches, a sweep on one thread, and the merged result
    int global_threshold = -1;  // -1: not yet known
    RowBand rows;               // of this call's full-frame passes, within the frame
    int sweep_index = 0;
    PixelFormat last_format = PixelFormat::Gray8;

    // The sweep on several threads: one scanner per worker, one result per threshold pass.
    struct PassResult {
        std::vector<Detection> found;
        DetectorStats stats;
        std::vector<std::array<double, 2>> queries;
        int got = 0;
        bool complete = false;
    };
    int threads = 1;  // of a full-frame sweep: the parameter, or one per core; at most its passes
    std::unique_ptr<PassPool> pool;
    std::vector<std::unique_ptr<Scanner>> workers;
    std::vector<PassResult> results;
    std::vector<Detection> prior;
    std::vector<double> followed_radii;  // this call's hints' radii (Scanner::followed_radii)

    // One planned pass of the sweep: its threshold and where the sweep stands after it.
    struct PlannedPass {
        int threshold;
        int sweep_index;
    };
    std::array<PlannedPass, 32> plan{};

    explicit Impl(const DetectorParams& params) { configure(params); }

    void configure(const DetectorParams& params) {
        const std::string err = validate(params);
        if (!err.empty()) throw std::invalid_argument(err);
        p = params;
        main.configure(p);
        main.found.reserve(p.max_markers);
        main.followed_radii = &followed_radii;
        followed_radii.reserve(static_cast<std::size_t>(p.max_markers));
        for (auto& w : workers) w->configure(p);
        const int cores = static_cast<int>(std::thread::hardware_concurrency());  // 0: unknown
        threads = std::clamp(p.threads > 0 ? p.threads : cores, 1, p.threshold_attempts);
        if (pool && pool->size() != threads) {
            pool.reset();
            workers.clear();
        }
        results.clear();  // set up again for the new max_markers at the next parallel sweep
    }

    void prepare(int w, int h, PixelFormat format) {
        if (format != last_format) {  // thresholds are in the format's grey units
            last_format = format;
            global_threshold = -1;
            sweep_index = 0;
        }
        main.resize(w, h);
    }

    // The thresholds of the sweep, in the order they are tried, as a sequential search that
    // runs all `passes` would try them.
    void plan_sweep(int passes, int range, int marker_threshold) {
        const int base = global_threshold >= 0 ? global_threshold : range / 2;
        // Look-alikes found while the marker is away move the start to their own level (61 on
        // 1920x1080 falsepos seed 33, where the queen read at 93-127 after the cut back to her
        // and was found two frames late): her own level goes second then.
        const int own = marker_threshold >= 0 && passes >= 2 &&
                                std::abs(marker_threshold - base) >= 2 * range / 16
                            ? 1 : 0;
        const int near = std::clamp(passes - 2 - own, 0, kNearSteps);  // leaves the sweep one pass
        int sweep = sweep_index;
        for (int attempt = 0; attempt < passes; ++attempt) {
            int thr;
            if (own && attempt == 1) {
                thr = std::clamp(marker_threshold, 1, range - 1);
            } else {
                const int k = attempt > own ? attempt - own : attempt;  // index in the usual order
                int offset = 0;
                if (k > 0 && k <= near) {
                    offset = sweep_offset(k - 1);
                } else if (k > near) {
                    // The sweep's own turn at the near levels tried above is skipped.
                    if (sweep < near) sweep = near;
                    offset = sweep_offset(sweep);
                    sweep = (sweep + 1) % kSweepSteps;
                }
                thr = std::clamp(base + offset * range / 16, 1, range - 1);
            }
            plan[attempt] = {thr, sweep};
        }
    }

    template <class Pixel>
    int full_pass(Scanner& s, const ImageViewT<Pixel>& img, const ImageView& any, int thr, bool split_rings,
                  int wanted) {
        ++s.stats.full_frame_passes;
        s.splitting = split_rings;
        s.rows = rows;
        const int step = s.full_step();
        const int got = step == 1 ? s.scan_frame(img, any, thr, wanted)
                                  : s.scan(img, any, thr, Box{0, rows.begin, s.W - 1, rows.end - 1}, step, false, 0, 0,
                                           0, wanted);
        s.splitting = false;
        return got;
    }

    template <class Pixel>
    void full(const ImageViewT<Pixel>& img, const ImageView& any, int wanted, int max_passes, bool split_rings,
              int marker_threshold) {
        const int passes = std::min(p.threshold_attempts, max_passes);
        plan_sweep(passes, any.max_value() + 1, marker_threshold);
        const int round = threads > 1 && passes > 1 ? start_workers() : 1;
        // Rounds of as many passes as there are threads, each from what the rounds before found;
        // a round is merged up to its first pass that the merged ones would have changed, and the
        // next round starts there (a round's first pass is always exact). One thread: rounds of one.
        int first = 0;
        while (first < passes && wanted > 0) {
            const int count = std::min(round, passes - first);
            if (count > 1) {
                first = parallel_round(img, any, first, count, wanted, split_rings);
                continue;
            }
            sweep_index = plan[first].sweep_index;
            wanted -= full_pass(main, img, any, plan[first].threshold, split_rings, wanted);
            ++first;
        }
    }

    // The pool, a scanner per thread and a result per pass, made once; returns the threads.
    int start_workers() {
        if (!pool) pool = std::make_unique<PassPool>(threads);
        while (static_cast<int>(workers.size()) < pool->size()) {
            workers.push_back(std::make_unique<Scanner>());
            workers.back()->configure(p);
            workers.back()->followed_radii = &followed_radii;
        }
        if (results.empty()) {
            results.resize(plan.size());
            for (PassResult& r : results) r.found.reserve(p.max_markers);
            prior.reserve(p.max_markers);
            for (auto& w : workers) w->found.reserve(p.max_markers);
            share_scratch();
        }
        return pool->size();
    }

    // Passes first .. first+count-1 at once, each from what was found before them, merged in
    // sweep order for as long as each is the pass the sequential sweep runs (same_as_sequential):
    // the result, the statistics and where the sweep stands are the sequential search's. Returns
    // the first pass not merged.
    template <class Pixel>
    int parallel_round(const ImageViewT<Pixel>& img, const ImageView& any, int first, int count, int& wanted,
                       bool split_rings) {
        std::atomic<int> done_at{first + count};
        struct Round final : PassPool::Job {
            Impl& d;
            const ImageViewT<Pixel>& img;
            const ImageView& any;
            int first, wanted;
            bool split_rings;
            std::atomic<int>& done_at;
            Round(Impl& d, const ImageViewT<Pixel>& img, const ImageView& any, int first, int wanted,
                  bool split_rings, std::atomic<int>& done_at)
                : d(d), img(img), any(any), first(first), wanted(wanted), split_rings(split_rings), done_at(done_at) {}
            void run(int worker, int index) override {
                const int attempt = first + index;
                PassResult& r = d.results[attempt];
                r.complete = false;
                if (done_at.load(std::memory_order_relaxed) < attempt) return;
                Scanner& s = *d.workers[worker];
                s.resize(d.main.W, d.main.H);
                s.found = d.prior;
                s.stats.clear();
                s.queries.clear();
                s.attempt = attempt;
                s.done_at = &done_at;
                s.abandoned = false;
                r.got = d.full_pass(s, img, any, d.plan[attempt].threshold, split_rings, wanted);
                s.done_at = nullptr;
                if (s.abandoned) return;
                r.complete = true;
                r.found = s.found;
                r.stats = s.stats;
                r.queries = s.queries;
                if (r.got >= wanted) {
                    int seen = done_at.load();
                    while (attempt < seen && !done_at.compare_exchange_weak(seen, attempt)) {
                    }
                }
            }
        };
        prior = main.found;
        Round job(*this, img, any, first, wanted, split_rings, done_at);
        pool->run(job, count);
        share_scratch();
        int attempt = first;
        for (; attempt < first + count && wanted > 0; ++attempt) {
            const PassResult& r = results[attempt];
            if (!(r.complete && same_as_sequential(r, wanted))) break;
            sweep_index = plan[attempt].sweep_index;
            main.found.insert(main.found.end(), r.found.begin() + prior.size(), r.found.end());
            main.stats += r.stats;
            wanted -= r.got;
        }
        return attempt;
    }

    // Whether a pass run from what was found before its round is the pass the sequential sweep
    // runs, now that the passes before it have been merged. It is while they found nothing. After
    // they found some, the pass stops at fewer markers (run again: it ends the sweep anyway),
    // and its duplicate tests would have met the new markers (run again where any came near).
    bool same_as_sequential(const PassResult& r, int wanted) const {
        if (main.found.size() == prior.size()) return true;
        if (r.got >= wanted) return false;
        for (std::size_t k = prior.size(); k < main.found.size(); ++k) {
            const Detection& d = main.found[k];
            for (const auto& q : r.queries) {
                const double dx = q[0] - d.x, dy = q[1] - d.y;
                if (dx * dx + dy * dy < d.outer.a * d.outer.a) return false;
            }
        }
        return true;
    }

    // Each scanner's scratch grows to what its passes needed; the next sweep may give any
    // scanner any threshold, so all get the room the largest needed (once, not per frame).
    void share_scratch() {
        std::size_t runs = main.runs.capacity(), stack = main.stack.capacity(), edge = main.edge_points.capacity();
        std::size_t queries = 0;
        std::size_t seg_runs = main.segments.run_capacity(), seg_comps = main.segments.component_capacity();
        for (const auto& w : workers) {
            seg_runs = std::max(seg_runs, w->segments.run_capacity());
            seg_comps = std::max(seg_comps, w->segments.component_capacity());
            runs = std::max(runs, w->runs.capacity());
            stack = std::max(stack, w->stack.capacity());
            edge = std::max(edge, w->edge_points.capacity());
            queries = std::max(queries, w->queries.capacity());
        }
        const auto reserve = [&](Scanner& s) {
            s.runs.reserve(runs);
            s.stack.reserve(stack);
            s.edge_points.reserve(edge);
            s.segments.reserve(seg_runs, seg_comps);
            s.ring_index.reserve(runs);  // never longer than the run store
        };
        reserve(main);
        for (auto& w : workers) {
            reserve(*w);
            w->queries.reserve(queries);
        }
        for (PassResult& r : results) r.queries.reserve(queries);
    }

    template <class Pixel>
    void detect(const ImageViewT<Pixel>& img, const ImageView& any, const std::vector<SearchHint>& hints,
                bool full_frame, int max_passes, bool split_rings, int marker_threshold) {
        followed_radii.clear();
        for (const SearchHint& h : hints)
            if (h.radius > 0) followed_radii.push_back(h.radius);
        for (const SearchHint& h : hints) {
            if (static_cast<int>(main.found.size()) >= p.max_markers) break;
            main.near(img, any, h, global_threshold);  // checks the hint itself
        }
        const int missing = p.max_markers - static_cast<int>(main.found.size());
        if (missing > 0 && full_frame) full(img, any, missing, max_passes, split_rings, marker_threshold);
        if (!main.found.empty()) {
            // The next full search starts from the threshold that worked.
            global_threshold = main.found.front().threshold;
            sweep_index = 0;
        }
    }
};

DetectorStats& DetectorStats::operator+=(const DetectorStats& o) {
    pixels_classified += o.pixels_classified;
    pixels_filled += o.pixels_filled;
    passes += o.passes;
    full_frame_passes += o.full_frame_passes;
    candidates += o.candidates;
    rejected_size += o.rejected_size;
    rejected_no_centre += o.rejected_no_centre;
    rejected_area_ratio += o.rejected_area_ratio;
    rejected_concentricity += o.rejected_concentricity;
    rejected_circularity += o.rejected_circularity;
    rejected_inner_filter += o.rejected_inner_filter;
    rejected_radius += o.rejected_radius;
    rejected_profile += o.rejected_profile;
    rejected_code += o.rejected_code;
    rejected_duplicate += o.rejected_duplicate;
    accepted += o.accepted;
    split_rings += o.split_rings;
    partly_covered += o.partly_covered;
    visible_code += o.visible_code;
    circle_rims += o.circle_rims;
    return *this;
}

double required_purity(const DetectorParams& p, double semi_minor) {
    const double cap = 0.7;  // what the smallest markers of the sweep still reach (docs/method.md)
    return std::min(cap, std::max(p.min_code_purity, 1.0 - p.code_purity_px / std::max(semi_minor, 1e-9)));
}

std::string validate(const DetectorParams& p) {
    // NaN passes every `x < limit` test below, and an infinity some: refuse both first.
    const std::pair<const char*, double> numbers[] = {
        {"max_radius", p.max_radius},
        {"area_ratio_tolerance", p.area_ratio_tolerance},
        {"concentricity_abs_px", p.concentricity_abs_px},
        {"concentricity_ratio", p.concentricity_ratio},
        {"circularity_tolerance", p.circularity_tolerance},
        {"inner_d_min", p.inner_d_min},
        {"inner_d_max", p.inner_d_max},
        {"min_radius", p.min_radius},
        {"min_profile", p.min_profile},
        {"edge_rms_abs", p.edge_rms_abs},
        {"edge_rms_px", p.edge_rms_px},
        {"min_code_confidence", p.min_code_confidence},
        {"code_residual_abs_px", p.code_residual_abs_px},
        {"code_residual_ratio", p.code_residual_ratio},
        {"min_code_purity", p.min_code_purity},
        {"code_purity_px", p.code_purity_px},
        {"weak_code_purity", p.weak_code_purity},
        {"weak_code_confidence", p.weak_code_confidence},
        {"covered_min_print", p.covered_min_print},
        {"covered_min_rim", p.covered_min_rim},
        {"covered_min_code_confidence", p.covered_min_code_confidence},
        {"covered_min_code_purity", p.covered_min_code_purity},
        {"covered_min_visible_code_confidence", p.covered_min_visible_code_confidence},
        {"local_window_radii", p.local_window_radii},
    };
    for (const auto& [name, v] : numbers)
        if (!std::isfinite(v)) return std::string(name) + " must be a finite number, got " + std::to_string(v);
    if (p.bits < geometry::kMinBits || p.bits > geometry::kMaxBits)
        return "bits must be " + std::to_string(geometry::kMinBits) + ".." + std::to_string(geometry::kMaxBits) +
               ", got " + std::to_string(p.bits);
    if (p.min_hamming < 1 || p.min_hamming > p.bits) return "min_hamming must be 1..bits";
    if (p.max_markers < 1 || p.max_markers > 1024) return "max_markers must be 1..1024";
    if (p.min_segment_pixels < 1) return "min_segment_pixels must be >= 1";
    const std::string radius_range = "0.." + std::to_string(static_cast<int>(kMaxRadiusPx)) + " px";
    if (p.max_radius < 0 || p.max_radius > kMaxRadiusPx) return "max_radius must be " + radius_range + " (0: no limit)";
    if (!(p.area_ratio_tolerance > 0)) return "area_ratio_tolerance must be > 0";
    if (p.concentricity_abs_px < 0 || p.concentricity_ratio < 0) return "concentricity tolerances must be >= 0";
    if (!(p.circularity_tolerance > 0)) return "circularity_tolerance must be > 0";
    if (p.inner_d_min < 0 || p.inner_d_max < 0 || (p.inner_d_max > 0 && p.inner_d_min > p.inner_d_max))
        return "inner range must satisfy 0 <= min <= max";
    if (p.min_radius < 0 || p.min_radius > kMaxRadiusPx) return "min_radius must be " + radius_range;
    if (!(p.min_profile >= 0 && p.min_profile <= 1)) return "min_profile must be 0..1";
    if (p.code_residual_abs_px < 0 || p.code_residual_ratio < 0) return "code residual tolerances must be >= 0";
    if (p.edge_rms_abs < 0 || p.edge_rms_px < 0) return "edge roundness tolerances must be >= 0";
    if (!(p.min_code_purity >= 0 && p.min_code_purity <= 1) || p.code_purity_px < 0)
        return "code purity settings must be 0..1 and >= 0";
    if (!(p.min_code_confidence >= 0 && p.min_code_confidence <= 1)) return "min_code_confidence must be 0..1";
    if (!(p.weak_code_purity >= 0 && p.weak_code_purity <= 1) ||
        !(p.weak_code_confidence >= 0 && p.weak_code_confidence <= 1))
        return "weak_code_purity and weak_code_confidence must be 0..1";
    if (p.threshold_attempts < 1 || p.threshold_attempts > 32) return "threshold_attempts must be 1..32";
    if (p.threads < 0 || p.threads > 64) return "threads must be 0..64 (0: one per core)";
    if (!(p.local_window_radii >= 1.0 && p.local_window_radii <= 100)) return "local_window_radii must be 1..100";
    if (p.scan_step < 0) return "scan_step must be >= 0";
    if (!(p.covered_min_print >= -1 && p.covered_min_print <= 1)) return "covered_min_print must be -1..1";
    if (!(p.covered_min_rim >= 0 && p.covered_min_rim <= 2)) return "covered_min_rim must be 0..2";
    if (!(p.covered_min_code_confidence >= 0 && p.covered_min_code_confidence <= 1) ||
        !(p.covered_min_code_purity >= 0 && p.covered_min_code_purity <= 1) ||
        !(p.covered_min_visible_code_confidence >= 0 && p.covered_min_visible_code_confidence <= 1))
        return "covered code settings must be 0..1";
    return {};
}

CircleDetector::CircleDetector(const DetectorParams& params) : impl_(std::make_unique<Impl>(params)) {}
CircleDetector::~CircleDetector() = default;
CircleDetector::CircleDetector(CircleDetector&&) noexcept = default;
CircleDetector& CircleDetector::operator=(CircleDetector&&) noexcept = default;

const DetectorParams& CircleDetector::params() const { return impl_->p; }
void CircleDetector::set_params(const DetectorParams& params) { impl_->configure(params); }
const DetectorStats& CircleDetector::stats() const { return impl_->main.stats; }
int CircleDetector::global_threshold() const { return impl_->global_threshold; }

void CircleDetector::detect(const ImageView& image, const std::vector<SearchHint>& hints,
                            std::vector<Detection>& out, bool full_frame) {
    detect(image, hints, out, full_frame, impl_->p.threshold_attempts);
}

void CircleDetector::detect(const ImageView& image, const std::vector<SearchHint>& hints,
                            std::vector<Detection>& out, bool full_frame, int max_passes, bool split_rings,
                            int marker_threshold, RowBand rows) {
    Impl& m = *impl_;
    m.main.stats.clear();
    m.main.found.clear();
    out.clear();
    if (image.empty() || image.width < 3 || image.height < 3) return;
    m.prepare(image.width, image.height, image.format);
    m.rows.end = rows.end < 0 ? image.height : std::min(rows.end, image.height);
    m.rows.begin = std::clamp(rows.begin, 0, m.rows.end);
    if (m.rows.begin == m.rows.end) full_frame = false;  // no row to read
    max_passes = std::max(1, max_passes);
    if (image.format == PixelFormat::Gray8)
        m.detect(image.as8(), image, hints, full_frame, max_passes, split_rings, marker_threshold);
    else
        m.detect(image.as16(), image, hints, full_frame, max_passes, split_rings, marker_threshold);
    out = m.main.found;
}

std::vector<Detection> CircleDetector::detect(const ImageView& image, const std::vector<SearchHint>& hints) {
    std::vector<Detection> out;
    detect(image, hints, out);
    return out;
}

bool CircleDetector::detect_near(const ImageView& image, const SearchHint& hint, Detection& out) {
    Impl& m = *impl_;
    m.main.stats.clear();
    m.main.found.clear();
    if (image.empty() || image.width < 3 || image.height < 3) return false;
    m.prepare(image.width, image.height, image.format);
    bool ok;
    if (image.format == PixelFormat::Gray8) ok = m.main.near(image.as8(), image, hint, m.global_threshold);
    else ok = m.main.near(image.as16(), image, hint, m.global_threshold);
    if (ok) out = m.main.found.front();
    return ok;
}

}  // namespace whycomb
