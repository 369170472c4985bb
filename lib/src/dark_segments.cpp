#include "dark_segments.h"

#include "make_room.h"

#include <algorithm>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace whycomb::detail {

namespace {

// Bit i set when pixel base + i is dark, for the `count` (<= 64) pixels from `base`.
template <class Pixel>
std::uint64_t dark_mask(const Pixel* row, int base, int count, int threshold) {
    if (threshold <= 0) return 0;
#if defined(__SSE2__)
    if constexpr (std::is_same_v<Pixel, std::uint8_t>) {
        if (count == 64) {
            // p < t <=> p saturating-minus (t - 1) == 0, for t in 1..256 (the caller's range).
            const __m128i t1 = _mm_set1_epi8(static_cast<char>(std::clamp(threshold - 1, 0, 255)));
            const __m128i zero = _mm_setzero_si128();
            std::uint64_t m = 0;
            for (int k = 0; k < 4; ++k) {
                const __m128i px = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + base + 16 * k));
                const __m128i dark = _mm_cmpeq_epi8(_mm_subs_epu8(px, t1), zero);
                m |= static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(dark))) << (16 * k);
            }
            return m;
        }
    }
#endif
    std::uint64_t m = 0;
    for (int i = 0; i < count; ++i) m |= static_cast<std::uint64_t>(int(row[base + i]) < threshold) << i;
    return m;
}

template <class Pixel>
std::uint64_t pixel_sum(const Pixel* row, int x0, int x1) {
    std::uint64_t s = 0;
    for (int x = x0; x <= x1; ++x) s += row[x];
    return s;
}

}  // namespace

void DarkSegments::add_run(int y, int x0, int x1, std::uint64_t sum) {
    const int k = static_cast<int>(runs_.size());
    runs_.push_back(Run{y, x0, x1});
    sums_.push_back(sum);
    parent_.push_back(k);
    above_.push_back(-1);
    below_.push_back(-1);
}

// Joins the runs of row y with those they overlap in row y - 1 (4-connected: a shared column),
// and notes for each run the first run of the other row that ends at or after its start.
void DarkSegments::end_row(int y) {
    if (y == 0) return;
    const int a_begin = row_start_[y - 1], a_end = row_start_[y];
    const int b_begin = row_start_[y], b_end = static_cast<int>(runs_.size());
    for (int i = a_begin, j = b_begin; j < b_end; ++j) {  // row y's first candidates above
        while (i < a_end && runs_[i].x1 < runs_[j].x0) ++i;
        above_[j] = i;
    }
    for (int i = a_begin, j = b_begin; i < a_end; ++i) {  // row y - 1's first candidates below
        while (j < b_end && runs_[j].x1 < runs_[i].x0) ++j;
        below_[i] = j;
    }
    for (int j = b_begin; j < b_end; ++j)
        for (int i = above_[j]; i < a_end && runs_[i].x0 <= runs_[j].x1; ++i) join(i, j);
}

template <class Pixel>
void DarkSegments::segment(const ImageViewT<Pixel>& image, int threshold) {
    const int w = image.width, h = image.height;
    height_ = h;
    // Room for a run per 16 pixels from the first frame on (a hive frame has one per 27 at its
    // worst threshold), so that a later pass at a new threshold does not grow it mid-track.
    const std::size_t room = static_cast<std::size_t>(w) * h / 16 + 64;
    if (runs_.capacity() < room) reserve(room, room / 8);
    runs_.clear();
    sums_.clear();
    parent_.clear();
    above_.clear();
    below_.clear();
    comps_.clear();
    make_room(row_start_, static_cast<std::size_t>(h) + 1);
    row_start_.resize(static_cast<std::size_t>(h) + 1);

    for (int y = 0; y < h; ++y) {
        row_start_[y] = static_cast<int>(runs_.size());
        const Pixel* row = image.row(y);
        int open = -1;  // start of a run that continues past the last block, or -1
        for (int base = 0; base < w; base += 64) {
            const int count = std::min(64, w - base);
            std::uint64_t m = dark_mask(row, base, count, threshold);
            if (open >= 0) {
                if (count == 64 && m == ~std::uint64_t{0}) continue;  // the run goes on
                const int e = __builtin_ctzll(~m);  // < count where the run ends in this block
                if (e >= count) continue;
                add_run(y, open, base + e - 1, pixel_sum(row, open, base + e - 1));
                open = -1;
                m &= ~std::uint64_t{0} << e;
            }
            while (m) {
                const int s = __builtin_ctzll(m);
                const std::uint64_t after = ~m & (~std::uint64_t{0} << s);  // bright from s on
                const int e = after ? __builtin_ctzll(after) : 64;
                if (e >= count) {
                    open = base + s;
                    break;
                }
                add_run(y, base + s, base + e - 1, pixel_sum(row, base + s, base + e - 1));
                m &= ~std::uint64_t{0} << e;
            }
        }
        if (open >= 0) add_run(y, open, w - 1, pixel_sum(row, open, w - 1));
        end_row(y);
    }
    row_start_[h] = static_cast<int>(runs_.size());

    // One component per root, in the order of the roots: the raster order of first pixels.
    // Every parent has a smaller index, so in increasing order a run's parent already points at
    // its root, and one step more reaches it.
    const std::size_t n = runs_.size();
    make_room(next_, n);
    next_.resize(n);
    make_room(component_, n);
    component_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const int root = parent_[parent_[k]];
        parent_[k] = root;
        const Run& r = runs_[k];
        next_[k] = -1;
        if (root == static_cast<int>(k)) {
            Component c;
            c.min_x = r.x0;
            c.max_x = r.x1;
            c.min_y = c.max_y = r.y;
            c.value_sum = sums_[k];
            c.first_run = c.last_run = static_cast<int>(k);
            c.m.add_run(r);
            component_[k] = static_cast<int>(comps_.size());
            comps_.push_back(c);
            continue;
        }
        Component& c = comps_[component_[root]];
        c.min_x = std::min(c.min_x, r.x0);
        c.max_x = std::max(c.max_x, r.x1);
        c.max_y = r.y;
        c.value_sum += sums_[k];
        c.m.add_run(r);
        next_[c.last_run] = static_cast<int>(k);
        c.last_run = static_cast<int>(k);
    }
}

void DarkSegments::append_fill_order(const Component& c, std::vector<Run>& out, std::vector<int>& index) {
    if (++call_ == 0) {  // wrapped: forget every earlier call's marks
        std::fill(taken_.begin(), taken_.end(), 0u);
        call_ = 1;
    }
    make_room(taken_, runs_.size());
    taken_.resize(runs_.size());
    stack_.clear();
    const auto take = [&](int k) {
        taken_[k] = call_;
        out.push_back(runs_[k]);
        index.push_back(k);
        stack_.push_back(k);
    };
    // As the span fill: the run popped last is searched next, the row above before the row
    // below, each from left to right.
    take(c.first_run);
    while (!stack_.empty()) {
        const int k = stack_.back();
        const Run cur = runs_[k];
        stack_.pop_back();
        for (int ny = cur.y - 1; ny <= cur.y + 1; ny += 2) {
            if (ny < 0 || ny >= height_) continue;
            const int end = row_start_[ny + 1];
            for (int j = ny < cur.y ? above_[k] : below_[k]; j < end && runs_[j].x0 <= cur.x1; ++j)
                if (taken_[j] != call_) take(j);
        }
    }
}

void DarkSegments::reserve(std::size_t runs, std::size_t components) {
    runs_.reserve(runs);
    sums_.reserve(runs);
    parent_.reserve(runs);
    above_.reserve(runs);
    taken_.reserve(runs);
    below_.reserve(runs);
    next_.reserve(runs);
    component_.reserve(runs);
    comps_.reserve(components);
}

template void DarkSegments::segment(const ImageViewT<std::uint8_t>&, int);
template void DarkSegments::segment(const ImageViewT<std::uint16_t>&, int);

}  // namespace whycomb::detail
