// graspkit: one include for the whole library. Data flows io -> geometry -> decomposition -> grasp.
#pragma once

#include "common/error.h"
#include "decomposition/inertial_decomposition.h"
#include "geometry/convex_hull_6d.h"
#include "geometry/mass_properties.h"
#include "geometry/mesh_repair.h"
#include "geometry/mesh_validity.h"
#include "geometry/plane_split.h"
#include "geometry/triangle_mesh.h"
#include "grasp/wrench_space.h"
#include "io/mesh_reader.h"
#include "io/mesh_writer.h"
#include "io/units.h"
