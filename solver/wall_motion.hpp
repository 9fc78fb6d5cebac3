#pragma once
// Prescribed motion of walls and supports (docs/scenarios.md, "Moving walls"):
// rigid meshes, planes and the support nodes of shells and solids follow a
// closed-form rigid motion of time. Positions are the formula evaluated at
// each step, never integrated, so that after N steps a wall is exactly where
// the formula puts it at t = N dt, and a restart (which knows the step)
// finds it there too: nothing of it needs storing.
#include <cstdint>
#include <limits>
#include <vector>

#include "solver/node_store.hpp"
#include "solver/plane.hpp"
#include "solver/vec3.hpp"

namespace gfem {

enum class MotionKind { translate, rotate, vibrate, history };

struct WallMotion {
  MotionKind kind = MotionKind::translate;
  Vec3 velocity = Vec3::Zero();    // m/s, translate
  Vec3 axis_point = Vec3::Zero();  // m, rotate: a point of the axis
  Vec3 axis = Vec3::UnitZ();       // unit, rotate (right hand)
  double angular_velocity = 0.0;   // rad/s, rotate
  Vec3 direction = Vec3::UnitZ();  // unit, vibrate
  double amplitude = 0.0;          // m, vibrate
  double frequency = 0.0;          // Hz, vibrate
  double phase = 0.0;              // rad, vibrate
  // history: the displacement (m) at times (s, ascending, the first > 0 or
  // with a zero displacement), linear between them, from (0, 0) to the
  // first, held after the last.
  std::vector<double> times;
  std::vector<Vec3> displacements;
  // s: the motion runs between start and stop; before, the wall is where it
  // was given; after, it stays where the motion left it.
  double start = 0.0;
  double stop = std::numeric_limits<double>::infinity();

  // s: how long the motion has run by time t, clamp(t, start, stop) - start.
  double elapsed(double t_s) const;
  // The rigid motion's displacement at t: x(t) = c + R (X - c) + shift.
  struct Placement {
    Mat3 rotation = Mat3::Identity();
    Vec3 centre = Vec3::Zero();  // m, the fixed point of the rotation
    Vec3 shift = Vec3::Zero();   // m
    double angle = 0.0;          // rad, of the rotation about `axis`
    Vec3 place(const Vec3& reference) const;
  };
  Placement placement(double t_s) const;
  // The velocity field at time t (m/s at x, and the spin in rad/s): zero
  // outside [start, stop).
  Vec3 velocity_at(double t_s, const Vec3& x) const;
  Vec3 spin_at(double t_s) const;
  // m/s: the largest speed of a point within `reach` m of the axis (rotate)
  // or of any point (translate, vibrate, history) while the motion runs.
  double largest_speed(double reach_m) const;
};

// Nodes driven by one motion: a rigid wall's (every DOF) or a support's (the
// DOFs of its mask: translations take the motion's, rotations its spin).
struct MovingNodes {
  WallMotion motion;
  DofMask dofs = kAllDofsFixed;
  std::vector<std::uint32_t> nodes;  // node-store indices, ascending
  std::vector<Vec3> reference;       // m, their positions as given (t = 0)
};

struct MovingPlane {
  WallMotion motion;
  std::uint32_t plane = 0;  // index in Model::planes
  Plane reference;          // as given (t = 0)
};

struct WallMotions {
  std::vector<MovingNodes> node_sets;
  std::vector<MovingPlane> planes;
  bool empty() const { return node_sets.empty() && planes.empty(); }
};

// Puts every driven node and plane where its motion has it at t_to, with the
// velocity that carries it there from t_from: v(n+1/2) = (x(n+1) - x(n)) / dt,
// as the central difference moves free nodes (and the spin of the rotation
// over the step). The update stage leaves their driven DOFs alone (fixed).
void place_moving_walls(const WallMotions& motions, double t_from_s, double t_to_s, NodeStore& nodes,
                        std::vector<Plane>& planes);

// At t = 0, before the first step: the positions as given and the velocity
// of the motion at t = 0 (the first step's v(0)).
void start_moving_walls(const WallMotions& motions, NodeStore& nodes, std::vector<Plane>& planes);

}  // namespace gfem
