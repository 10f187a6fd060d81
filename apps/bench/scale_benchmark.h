#pragma once
// hangarbench --mesh-scale: the tiled mesh pipeline on the NYC mosaic (hangarplan mosaic) at growing
// sizes, each mosaic written by the parent and planned in a process of its own, so that its peak
// memory is its own (the writing of the mosaic not in it): triangles, a cold build
// (import, voxelize every tile, layers, hangars), a warm plan of the mosaic's 20 missions as a
// fleet (tiles loaded from the cache; the median of warm_runs), octree nodes, capsule checks per second on 5 m segments, and
// the figures per km2, to say how the cost grows with the area; each size under every budget given
// (--max-memory), with the process's peak RSS against it, or the budget's refusal.

#include <ostream>
#include <string>
#include <vector>

namespace hp {

struct ScaleBenchmarkOptions {
  std::vector<int> sizes_km{1, 2, 4, 10};  // sides: 1, 4, 16 and 100 km2
  std::string data;                        // the city data folder (empty: the mosaic's default)
  std::vector<double> max_memory_gib{4.0};  // the whole process's budgets (--max-memory), each size under each
  int warm_runs = 3;                       // warm plans, each from a fresh start: their median is reported
  std::string mosaic_dir;                  // the child's: the folder the parent wrote the mosaic in
};

// The parent: one child per size (argv0 --mesh-scale-one KM ...), then JSON on out and a Markdown
// table on err.
int run_scale_benchmark(const std::string& argv0, const ScaleBenchmarkOptions& options, std::ostream& out, std::ostream& err);
// The child: one size (written in options.mosaic_dir) under the first budget, one JSON object on out.
int run_scale_benchmark_one(int size_km, const ScaleBenchmarkOptions& options, std::ostream& out);

}  // namespace hp
