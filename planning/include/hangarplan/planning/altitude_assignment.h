#pragma once
// Altitude layer assignment by mission priority (the paper's P_i, DESIGN.md item 10):
//   L_i = length_i / sum_j length_j,  C_i = turning_i / max_j turning_j,  T_i = gamma N_b,i / S_i,
//   G_i = alpha L_i + (1 - alpha) C_i,  P_i = omega G_i + (1 - omega) T_i.
// The highest P gets the highest layer; with more missions than layers, by priority quantile.

#include <vector>

#include "hangarplan/geometry/vec.h"

namespace hp {

class LayerSpace;

struct PriorityWeights {
  double alpha = 0.7;  // length vs turning in G
  double omega = 0.6;  // geometry G vs buildings T in P
  double gamma = 1.0;  // building weight in T
};

// What the priority is computed from: the mission's coarse hangar polyline.
struct PathFeatures {
  double length_m = 0.0;
  double turning_rad = 0.0;       // sum of |heading change|, each wrapped into [0, pi]
  double building_share = 0.0;    // N_b / S: building cells per cell of the bounding box
};

struct Priority {
  double L = 0.0;
  double C = 0.0;
  double T = 0.0;
  double G = 0.0;
  double P = 0.0;
};

// `buildings` is the space whose blocked cells count as buildings (the lowest layer: every building).
PathFeatures path_features(const std::vector<Vec2>& polyline, const LayerSpace& buildings);
Priority combine_priority(double L, double C, double T, const PriorityWeights& w);
std::vector<Priority> mission_priorities(const std::vector<PathFeatures>& missions, const PriorityWeights& w);

// Layer per mission (layers ascending). Ties keep the missions' order.
std::vector<int> assign_layers(const std::vector<Priority>& priorities, const std::vector<int>& layers_m);

}  // namespace hp
