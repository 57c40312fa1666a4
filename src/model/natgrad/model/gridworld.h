// A W×H gridworld as a FiniteMdp, for references at scale: four actions (north, east, south,
// west) that move one cell, or with probability `slip` one of the two perpendicular moves
// (half each); moves into a wall stay put. Every step costs 1 except in the absorbing goal
// cell (the top-right corner), which costs 0. Start: uniform over all cells. State s = y·W + x.
#ifndef NATGRAD_MODEL_GRIDWORLD_H_
#define NATGRAD_MODEL_GRIDWORLD_H_

#include "natgrad/model/finite_mdp.h"

namespace natgrad {

// @throws std::invalid_argument if W or H < 1, slip ∉ [0, 1] or γ ∉ (0, 1).
FiniteMdp Gridworld(Eigen::Index width, Eigen::Index height, double slip, double gamma);

// Gibbs features for the gridworld: per action, an indicator and the cell's x/W and y/H
// (12 features), so that θ can point every cell towards the goal.
Eigen::MatrixXd GridworldFeatures(Eigen::Index width, Eigen::Index height);

}  // namespace natgrad

#endif  // NATGRAD_MODEL_GRIDWORLD_H_
