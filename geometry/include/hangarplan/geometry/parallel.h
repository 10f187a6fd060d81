#pragma once
// Work that is parallel by nature (tiles, rasters), on every core.

#include <cstddef>
#include <functional>

namespace hp {

// f(k) for every k in [0, n), `workers` threads at once (0: one per core), each taking the next k
// in turn. The first exception stops the workers taking more and is thrown once all have stopped.
// f must allow calls from several threads for different k.
void parallel_for(std::size_t n, unsigned workers, const std::function<void(std::size_t)>& f);

}  // namespace hp
