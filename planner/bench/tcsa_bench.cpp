// mmc_tcsa_bench [SAMPLES]: size and build time of TCSA graphs.
//
// For each n = 5..16, SAMPLES random targets (n_red = ⌊n/2⌋, seeds 1..SAMPLES; default 10) and
// then every target of the shapes suite and a 4x4 square: monotone two-cuts of the target, TCSA nodes, edges and
// distinct joins, and the wall-clock build time. Figures, not pass/fail: run it on the machine
// you care about.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "planner/instance_generators.hpp"
#include "planner/shape_library.hpp"
#include "planner/tcsa_graph.hpp"
#include "planner/two_cuts.hpp"

namespace {

struct Figures {
  std::size_t cuts = 0;
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::size_t joins = 0;
  double seconds = 0.0;      // wall clock
  double cpu_seconds = 0.0;  // processor time, less disturbed by other work on the machine
};

Figures measure(const mmc::Polyomino& target) {
  const std::clock_t cpu_start = std::clock();
  const auto start = std::chrono::steady_clock::now();
  const mmc::planner::TcsaGraph graph(target);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return {mmc::planner::monotone_two_cuts(target).size(), graph.node_count(), graph.edge_count(),
          graph.join_count(), elapsed.count(), cpu};
}

template <typename T>
T median(std::vector<T> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int samples = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  std::printf("random targets, n_red = n/2, seeds 1..%d: median and max over the seeds\n", samples);
  std::printf("%3s %9s %9s %11s %11s %9s %10s %10s %10s\n", "n", "nodes_med", "nodes_max",
              "edges_med", "edges_max", "joins_max", "time_med_s", "time_max_s", "cpu_max_s");
  for (int n = 5; n <= 16; ++n) {
    std::vector<std::size_t> nodes;
    std::vector<std::size_t> edges;
    std::vector<double> seconds;
    double cpu_max = 0.0;
    std::size_t joins_max = 0;
    for (int seed = 1; seed <= samples; ++seed) {
      const Figures f = measure(mmc::planner::random_target(n, n / 2, static_cast<std::uint64_t>(seed)));
      nodes.push_back(f.nodes);
      edges.push_back(f.edges);
      seconds.push_back(f.seconds);
      cpu_max = std::max(cpu_max, f.cpu_seconds);
      joins_max = std::max(joins_max, f.joins);
    }
    std::printf("%3d %9zu %9zu %11zu %11zu %9zu %10.4f %10.4f %10.4f\n", n, median(nodes),
                *std::max_element(nodes.begin(), nodes.end()), median(edges),
                *std::max_element(edges.begin(), edges.end()), joins_max, median(seconds),
                *std::max_element(seconds.begin(), seconds.end()), cpu_max);
  }
  std::printf("\nnamed shapes\n%-20s %3s %5s %9s %11s %7s %10s %10s\n", "shape", "n", "cuts",
              "nodes", "edges", "joins", "time_s", "cpu_s");
  std::vector<mmc::Target> shapes = mmc::planner::shapes_suite();
  // The most compact 16-cube target: close to the largest graph at that size.
  shapes.push_back(mmc::planner::named_shape("4x4", mmc::planner::Colouring::kCheckerboard));
  for (const mmc::Target& t : shapes) {
    const Figures f = measure(t.shape);
    std::printf("%-20s %3zu %5zu %9zu %11zu %7zu %10.4f %10.4f\n", t.name.c_str(), t.shape.size(),
                f.cuts, f.nodes, f.edges, f.joins, f.seconds, f.cpu_seconds);
  }
  return 0;
}
