// graspkit: the front door, one include for what a user calls. Data flows io -> geometry -> decomposition ->
// grasp -> physics; the headers below include what their types need, internals live in detail/ folders.
#pragma once

// Meshes in and out.
#include "io/mesh_reader.h"
#include "io/mesh_writer.h"
#include "io/scene_writer.h"
// A mesh's validity, repair, exact mass properties and principal axes; the exact plane split.
#include "geometry/mass_properties.h"
#include "geometry/mesh_repair.h"
#include "geometry/mesh_validity.h"
#include "geometry/plane_split.h"
// Decompositions: the inertial one of Algorithm 2, convex parts for physics.
#include "decomposition/convex_decomposition.h"
#include "decomposition/inertial_decomposition.h"
// Grasp quality: force closure and Ferrari–Canny ε of contact sets.
#include "grasp/wrench/contact_sets.h"
#include "grasp/wrench/wrench_space.h"
// Hands and robots: shipped, JSON and URDF.
#include "grasp/descriptions/hand_loading.h"
#include "grasp/descriptions/robot_loading.h"
// Planning: one hand (Algorithm 1), an arm's reach, the hand-over (Algorithm 3), robust quality.
#include "grasp/planning/grasp_planner.h"
#include "grasp/planning/interactive_planner.h"
#include "grasp/planning/robust_quality.h"
#include "grasp/robots/robot_reach.h"
// Whether a grasp holds: the physics test.
#include "physics/grasp_physics.h"
