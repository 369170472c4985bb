// Room in a scratch vector, grown by doubling. Internal to the library.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace whycomb::detail {

// Capacity for at least `n` elements: twice the old capacity when that is more, so a need
// that creeps up frame by frame (the window of a lost marker) allocates a few times, not in
// every frame, as reserving exactly what resize() needs would.
template <class T>
void make_room(std::vector<T>& v, std::size_t n) {
    if (v.capacity() < n) v.reserve(std::max(n, 2 * v.capacity()));
}

}  // namespace whycomb::detail
