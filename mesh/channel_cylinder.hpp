#pragma once
// The Schäfer–Turek benchmark channel: rectangle [0, length] x [0, height] minus a disc.
// Case files set these fields directly ([mesh.channel_cylinder] in cases/KEYS.md).

#include "mesh/mesh.hpp"

#include <array>

namespace valvefsi::mesh {

struct ChannelCylinderGeometry {
  double length = 2.2;                        // m
  double height = 0.41;                       // m
  std::array<double, 2> center = {0.2, 0.2};  // m
  double radius = 0.05;                       // m
  double h_far = 0.02;                        // element size far from the cylinder [m]
  double h_cylinder = 0.004;                  // element size on the cylinder [m]
  double h_wake = 0.01;                       // element size in the wake box [m]
  double wake_length = 0.8;                   // wake box length behind the cylinder [m]
  double refine_distance = 0.1;               // h grows from h_cylinder to h_far over this [m]
  bool operator==(const ChannelCylinderGeometry&) const = default;
};

// Physical tags, as in the peer meshes (fluid 1, inlet 2, outlet 3, walls 4, cylinder 5).
enum ChannelCylinderTag : int { kFluid = 1, kInlet = 2, kOutlet = 3, kWalls = 4, kCylinder = 5 };

// Checks the parameters: positive and finite, the cylinder strictly inside the channel,
// h_cylinder <= radius, h_far and h_wake <= height. Throws GeometryError
// (mesh/geometry_error.hpp) naming the parameter.
void check_channel_cylinder(const ChannelCylinderGeometry& g);

// Meshes the channel with curved 6-node triangles (mid nodes on the circle lie on it).
// Boundary groups: "inlet" (x = 0), "outlet" (x = length), "walls" (y = 0 and y = height),
// "cylinder". Throws std::runtime_error naming the bad parameter, or Gmsh's failure.
Mesh mesh_channel_cylinder(const ChannelCylinderGeometry& g);

}  // namespace valvefsi::mesh
