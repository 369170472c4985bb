// The dark segments of a whole frame at one threshold, found in one sweep down the rows: every
// maximal run of pixels below the threshold, joined by union-find with the runs it touches in
// the row above (4-connected, as the detector's flood fill). Internal to the library.
//
// Why not the flood fill: a span fill from each seed reads a run's rows above and below as it
// goes, jumping between rows and re-reading pixels it has classified already, and a full-frame
// pass spends most of its time there (docs/evaluation.md, Speed). This reads each pixel once,
// in memory order, 16 at a time. A segment's moments, bounding box and pixel sum are integer
// sums, so they come out as the fill's whatever the order; the segments are listed in the order
// a raster scan meets their first pixel, which is the order the fill's scan examined them; and
// `fill_order` gives a segment's runs in the order the fill from that pixel took them.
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
        Moments m;
        int min_x, max_x, min_y, max_y;  // inclusive bounding box
        std::uint64_t value_sum;          // sum of the pixel values
        int first_run;                    // index of its first run (its first pixel in raster order)
        int last_run;
    };

    // Segments `image` (pixels < threshold are dark). Scratch is kept between calls and grows
    // by doubling, so a frame like the last allocates nothing.
    template <class Pixel>
    void segment(const ImageViewT<Pixel>& image, int threshold);

    // In raster order of their first pixel.
    const std::vector<Component>& components() const { return comps_; }

    // Calls f(run) for each run of component c, row by row.
    template <class F>
    void for_each_run(const Component& c, F f) const {
        for (int k = c.first_run; k >= 0; k = next_[k]) f(runs_[k]);
    }

    // Appends the runs of component c to `out` in the order the detector's span fill, started
    // at the component's first pixel, takes them (its ring split walks them in that order), and
    // their indices to `index`.
    void append_fill_order(const Component& c, std::vector<Run>& out, std::vector<int>& index);

    // Run k's component, as the index of the component's first run: components compare in
    // raster order of their first pixel as these do.
    int root(int k) const { return parent_[k]; }
    // Run k, and the end of the runs of its row (the runs of a row go left to right).
    const Run& run(int k) const { return runs_[k]; }
    int row_end(int k) const { return row_start_[runs_[k].y + 1]; }

    std::size_t runs() const { return runs_.size(); }
    // Room for this many runs and components (the detector shares the largest need among its
    // threads' scanners, so that no pass allocates in a later frame).
    void reserve(std::size_t runs, std::size_t components);
    std::size_t run_capacity() const { return runs_.capacity(); }
    std::size_t component_capacity() const { return comps_.capacity(); }

private:
    int find(int k) {
        while (parent_[k] != k) {
            parent_[k] = parent_[parent_[k]];  // path halving
            k = parent_[k];
        }
        return k;
    }
    // The root is always the smaller index: the set's first run in raster order.
    void join(int a, int b) {
        a = find(a);
        b = find(b);
        if (a < b) parent_[b] = a;
        else if (b < a) parent_[a] = b;
    }
    void add_run(int y, int x0, int x1, std::uint64_t sum);
    void end_row(int y);

    int height_ = 0;
    std::vector<Run> runs_;               // raster order
    std::vector<std::uint64_t> sums_;     // pixel sum of each run
    std::vector<int> row_start_;          // first run of each row; height + 1 entries
    std::vector<int> parent_;             // union-find over runs, each parent before its child
    std::vector<int> component_;          // index of each root's component
    std::vector<int> above_, below_;      // first run of the row above / below ending at or after x0
    std::vector<int> next_;               // next run of the same component, -1 after its last
    std::vector<Component> comps_;
    std::vector<int> stack_;              // of append_fill_order
    std::vector<std::uint32_t> taken_;    // of append_fill_order: the call that took each run
    std::uint32_t call_ = 0;
};

}  // namespace whycomb::detail
