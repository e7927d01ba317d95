#pragma once
// Building a world spec's layout graph node by node, for the samplers
// (worlds/layout_sample.cpp, the sweep's families): every node starts as a
// dead end; GenerateWorld infers junction kinds from the edges.

#include "worlds/world.h"

namespace hallway {

struct SpecBuilder {
  WorldSpec spec;

  // A new node at p; returns its id.
  int Node(const Vec2& p);
  // A corridor of `width` between nodes a and b.
  void Edge(int a, int b, double width);
  // An arm from node `from` in direction `angle` (rad), `length` long: a new dead end.
  int Arm(int from, double angle, double length, double width);
};

}  // namespace hallway
