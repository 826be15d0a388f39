// rayproof/rayproof.hpp — everything.
#pragma once

#include "rayproof/bounding_sphere.hpp"
#include "rayproof/camera.hpp"
#include "rayproof/config.hpp"
#include "rayproof/hit.hpp"
#include "rayproof/ray.hpp"
#include "rayproof/scene/sphereflake.hpp"
#include "rayproof/sphere/intersect.hpp"
#include "rayproof/sphere/sphere.hpp"
