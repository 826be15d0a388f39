// rayproof/rayproof.hpp — everything.
#pragma once

#include "rayproof/bounding_sphere.hpp"
#include "rayproof/box/intersect.hpp"
#include "rayproof/camera.hpp"
#include "rayproof/config.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/mesh/bounding_box.hpp"
#include "rayproof/mesh/intersect.hpp"
#include "rayproof/plane/intersect.hpp"
#include "rayproof/polygon/intersect.hpp"
#include "rayproof/polygon/make_polygon.hpp"
#include "rayproof/polyhedron/intersect.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/scene/sphereflake.hpp"
#include "rayproof/sphere/intersect.hpp"
#include "rayproof/sphere/sphere.hpp"
#include "rayproof/triangle/intersect.hpp"
