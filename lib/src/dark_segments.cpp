#include "dark_segments.h"

#include "make_room.h"

#include <algorithm>
#include <functional>
#include <limits>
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

}  // namespace

void DarkSegments::Slot::add(const Run& r) {
    Segment& g = c.seg;
    g.m.add_run(r);
    g.min_x = std::min(g.min_x, r.x0);
    g.max_x = std::max(g.max_x, r.x1);
    g.max_y = std::max(g.max_y, r.y);
}

void DarkSegments::Slot::absorb(const Slot& o) {
    Segment& g = c.seg;
    const Segment& h = o.c.seg;
    g.m += h.m;
    g.min_x = std::min(g.min_x, h.min_x);
    g.max_x = std::max(g.max_x, h.max_x);
    g.min_y = std::min(g.min_y, h.min_y);
    g.max_y = std::max(g.max_y, h.max_y);
}

// Joins run j of the current row with run i of the row above, which it overlaps.
void DarkSegments::join(int i, int j) {
    const int a = find(i), b = find(j);
    if (a == b) return;
    if (b == j) {  // j's first overlap: it joins a's segment (its moments are added after)
        parent_[j] = a;
        return;
    }
    // j joined another segment already: the two merge into the one that starts first. Both
    // have runs in the row above, so neither has been handed on.
    const int win = std::min(a, b), lose = std::max(a, b);
    parent_[lose] = win;
    Slot& w = slots_[slot_[win]];
    const Slot& l = slots_[slot_[lose]];
    w.absorb(l);
    next_[w.last_run] = l.c.first_run;  // one list of runs: the winner's, then the loser's
    w.last_run = l.last_run;
}

// Row y's runs are in: joins them with row y - 1 and adds each to its segment, or opens one.
// Returns the first run of the first segment still open (one with a run in row y).
int DarkSegments::open_row(int y) {
    const int b_begin = row_start(y), b_end = static_cast<int>(runs_.size());
    for (int j = b_begin; j < b_end; ++j) parent_[j] = j;
    if (y > y_begin_) {
        const int a_begin = row_start(y - 1), a_end = row_start(y);
        for (int i = a_begin, j = b_begin; j < b_end; ++j) {
            while (i < a_end && runs_[i].x1 < runs_[j].x0) ++i;  // row y's first candidate above
            above_[j] = i;
            for (int k = i; k < a_end && runs_[k].x0 <= runs_[j].x1; ++k) join(k, j);
        }
        for (int i = a_begin, j = b_begin; i < a_end; ++i) {  // row y - 1's first candidate below
            while (j < b_end && runs_[j].x1 < runs_[i].x0) ++j;
            below_[i] = j;
        }
    }
    int first_open = std::numeric_limits<int>::max();
    for (int j = b_begin; j < b_end; ++j) {
        const Run& r = runs_[j];
        const int root = find(j);
        first_open = std::min(first_open, root);
        if (root == j) {
            Slot s{};
            s.c.seg.min_x = r.x0;
            s.c.seg.max_x = r.x1;
            s.c.seg.min_y = s.c.seg.max_y = y;
            s.c.first_run = s.last_run = j;
            s.add(r);
            next_[j] = -1;
            slot_[j] = static_cast<int>(slots_.size());
            slots_.push_back(s);
            continue;
        }
        Slot& s = slots_[slot_[root]];
        s.add(r);
        next_[s.last_run] = j;
        next_[j] = -1;
        s.last_run = j;
    }
    return first_open;
}

// The segments with runs in row y - 1 and none in row y are complete: queued in root order.
void DarkSegments::close_row(int y) {
    for (int i = row_start(y - 1); i < row_start(y); ++i) {
        const int root = find(i);
        Slot& s = slots_[slot_[root]];
        if (s.c.seg.max_y == y - 1 && !s.queued) {
            s.queued = true;
            ready_.push_back(root);
            std::push_heap(ready_.begin(), ready_.end(), std::greater<int>());
        }
    }
}

// Hands on the complete segments that start before `limit`, the first run of the first
// segment still open: every segment before them is complete and handed on already.
bool DarkSegments::emit_before(int limit, Visitor& v) {
    while (!ready_.empty() && ready_.front() < limit) {
        std::pop_heap(ready_.begin(), ready_.end(), std::greater<int>());
        const int root = ready_.back();
        ready_.pop_back();
        if (!v.visit(slots_[slot_[root]].c)) return false;
    }
    return true;
}

template <class Pixel>
int DarkSegments::segment(const ImageViewT<Pixel>& image, int threshold, Visitor& v, int y_begin, int y_end) {
    const int w = image.width;
    if (y_end < 0 || y_end > image.height) y_end = image.height;
    y_begin = std::clamp(y_begin, 0, y_end);
    y_begin_ = y_begin;
    y_end_ = y_end;
    const int h = image.height;  // the room below is the whole frame's, whatever the band
    // Room for a run per 16 pixels from the first frame on (a hive frame has one per 27 at its
    // worst threshold), so that a later pass at a new threshold does not grow it mid-track.
    const std::size_t room = static_cast<std::size_t>(w) * h / 16 + 64;
    if (runs_.capacity() < room) reserve(room, room / 8);
    make_room(row_start_, static_cast<std::size_t>(h) + 1);
    runs_.clear();
    slots_.clear();
    ready_.clear();
    row_start_.resize(static_cast<std::size_t>(y_end - y_begin) + 1);  // each entry is set as its row is read

    for (int y = y_begin; y < y_end; ++y) {
        row_start_[y - y_begin] = static_cast<int>(runs_.size());
        const Pixel* row = image.row(y);
        // The runs alone as they are found: the union-find's arrays are written row by row
        // (open_row), which keeps this loop to one store per run.
        const auto add = [&](int x0, int x1) { runs_.push_back(Run{y, x0, x1}); };
        int open = -1;  // start of a run that continues past the last block, or -1
        for (int base = 0; base < w; base += 64) {
            const int count = std::min(64, w - base);
            std::uint64_t m = dark_mask(row, base, count, threshold);
            if (open >= 0) {
                if (count == 64 && m == ~std::uint64_t{0}) continue;  // the run goes on
                const int e = __builtin_ctzll(~m);  // < count where the run ends in this block
                if (e >= count) continue;
                add(open, base + e - 1);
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
                add(base + s, base + e - 1);
                m &= ~std::uint64_t{0} << e;
            }
        }
        if (open >= 0) add(open, w - 1);
        row_start_[y + 1 - y_begin] = static_cast<int>(runs_.size());
        if (parent_.size() < runs_.size()) {  // beyond the room reserved: grow by doubling
            resize_run_arrays(runs_.capacity());
        }
        const int first_open = open_row(y);
        if (y == y_begin) continue;
        close_row(y);
        if (!emit_before(first_open, v)) return y + 1 - y_begin;
    }
    if (y_end > y_begin) {
        close_row(y_end);  // the segments reaching the last row
        emit_before(std::numeric_limits<int>::max(), v);
    }
    return y_end - y_begin;
}

// Written by index, so sized, not only reserved.
void DarkSegments::resize_run_arrays(std::size_t n) {
    parent_.resize(n);
    slot_.resize(n);
    above_.resize(n);
    below_.resize(n);
    next_.resize(n);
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
            if (ny < y_begin_ || ny >= y_end_) continue;
            const int end = row_start(ny + 1);
            for (int j = ny < cur.y ? above_[k] : below_[k]; j < end && runs_[j].x0 <= cur.x1; ++j)
                if (taken_[j] != call_) take(j);
        }
    }
}

template <class Pixel>
std::uint64_t DarkSegments::pixel_sum(const Component& c, const ImageViewT<Pixel>& image) {
    std::uint64_t sum = 0;
    for (int k = c.first_run; k >= 0; k = next_[k]) {
        const Run& r = runs_[k];
        const Pixel* row = image.row(r.y);
        for (int x = r.x0; x <= r.x1; ++x) sum += row[x];
    }
    return sum;
}

void DarkSegments::reserve(std::size_t runs, std::size_t components) {
    runs_.reserve(runs);
    if (parent_.size() < runs) resize_run_arrays(runs);
    taken_.reserve(runs);
    slots_.reserve(components);
    ready_.reserve(components);
}

template int DarkSegments::segment(const ImageViewT<std::uint8_t>&, int, Visitor&, int, int);
template int DarkSegments::segment(const ImageViewT<std::uint16_t>&, int, Visitor&, int, int);
template std::uint64_t DarkSegments::pixel_sum(const Component&, const ImageViewT<std::uint8_t>&);
template std::uint64_t DarkSegments::pixel_sum(const Component&, const ImageViewT<std::uint16_t>&);

}  // namespace whycomb::detail
