// The dark segments of a whole frame at one threshold, found in one sweep down the rows: every
// maximal run of pixels below the threshold, joined by union-find with the runs it touches in
// the row above (4-connected, as the detector's flood fill). Internal to the library.
//
// Why not the flood fill: a span fill from each seed reads a run's rows above and below as it
// goes, jumping between rows and re-reading pixels it has classified already, and a full-frame
// pass spent most of its time there (docs/evaluation.md, Speed). This reads each pixel once,
// in memory order, 64 at a time. A segment's moments and bounding box are integer sums, so
// they come out as the fill's whatever the order (its pixel sum is taken on demand); a
// segment is handed on as soon as the sweep has passed it and every segment before it, in the
// order a raster scan meets their first pixels (the order the fill's scan examined them), so
// a pass that finds what it wants stops reading the frame there; and `append_fill_order`
// gives a segment's runs in the order the fill from its first pixel took them.
#pragma once

#include "whycomb/image_view.h"
#include "whycomb/segment.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace whycomb::detail {

class DarkSegments {
public:
    struct Component {
        Segment seg;    // moments and bounding box (its run range is not used here)
        int first_run;  // index of its first run (its first pixel in raster order)
    };

    // Receives each segment; returns false to end the sweep there.
    struct Visitor {
        virtual bool visit(const Component& c) = 0;

    protected:
        ~Visitor() = default;
    };

    // Segments rows y_begin .. y_end - 1 of `image` (pixels < threshold are dark; y_end -1 =
    // the last row), handing each segment to `v` in raster order of its first pixel. A band of
    // rows is segmented as if it were the whole image, in the image's coordinates. Scratch is
    // kept between calls and has room for the whole image from the first, so a frame like the
    // last allocates nothing. Returns the number of rows read.
    template <class Pixel>
    int segment(const ImageViewT<Pixel>& image, int threshold, Visitor& v, int y_begin = 0, int y_end = -1);

    // For the segment being visited: its runs appended to `out` in the order the detector's
    // span fill, started at its first pixel, takes them (its ring split walks them in that
    // order), and their indices to `index`.
    void append_fill_order(const Component& c, std::vector<Run>& out, std::vector<int>& index);
    // For the segment being visited: the sum of its pixel values in `image`, the image it was
    // segmented from (summed only for the few segments that need it, not for every run).
    template <class Pixel>
    std::uint64_t pixel_sum(const Component& c, const ImageViewT<Pixel>& image);

    // Run k's segment, as the index of the segment's first run: segments compare in raster
    // order of their first pixel as these do. A segment the sweep has not passed yet may still
    // join one before it, but both come after the one being visited.
    int root(int k) { return find(k); }
    // Run k, and the end of the runs of its row (the runs of a row go left to right).
    const Run& run(int k) const { return runs_[k]; }
    int row_end(int k) const { return row_start(runs_[k].y + 1); }

    // Room for this many runs and segments (the detector shares the largest need among its
    // threads' scanners, so that no pass allocates in a later frame).
    void reserve(std::size_t runs, std::size_t components);
    std::size_t run_capacity() const { return runs_.capacity(); }
    std::size_t component_capacity() const { return slots_.capacity(); }

private:
    // A segment while the sweep builds it. Its moments are sums of integers, exact in a
    // double at any frame size (< 2^53), so they equal the fill's in any order of the runs.
    struct Slot {
        Component c;
        bool queued;   // closed, waiting for the segments before it
        int last_run;  // the end of its list of runs (next_), which starts at c.first_run
        void add(const Run& r);
        void absorb(const Slot& o);
    };

    int find(int k) {
        while (parent_[k] != k) {
            parent_[k] = parent_[parent_[k]];  // path halving
            k = parent_[k];
        }
        return k;
    }
    int row_start(int y) const { return row_start_[y - y_begin_]; }
    void resize_run_arrays(std::size_t n);
    void join(int above, int run);
    int open_row(int y);
    void close_row(int y);
    bool emit_before(int limit, Visitor& v);

    int y_begin_ = 0, y_end_ = 0;         // the rows of the last segment() call
    std::vector<Run> runs_;               // raster order
    std::vector<int> row_start_;          // first run of each row from y_begin_; one more entry
    std::vector<int> parent_;             // union-find over runs; a root is its set's first run
    std::vector<int> slot_;               // a root's segment in slots_ (set for roots only)
    std::vector<int> above_, below_;      // first run of the row above / below ending at or after x0
    std::vector<int> next_;               // the next run of the same segment, -1 after its last
    // These five are sized, not pushed to: open_row writes a row's entries by index.
    std::vector<Slot> slots_;
    std::vector<int> ready_;              // min-heap of closed segments' roots
    std::vector<int> stack_;              // of append_fill_order
    std::vector<std::uint32_t> taken_;    // of append_fill_order: the call that took each run
    std::uint32_t call_ = 0;
};

}  // namespace whycomb::detail
