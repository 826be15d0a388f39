// rayproof/meshio/meshio.hpp — everything of rayproof_meshio.
#pragma once

#include "rayproof/meshio/format.hpp"
#include "rayproof/meshio/mesh_error.hpp"
#include "rayproof/meshio/mesh_stats.hpp"
#include "rayproof/meshio/read_mesh.hpp"
#include "rayproof/meshio/triangulate.hpp"
