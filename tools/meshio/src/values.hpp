// tools/meshio/src/values.hpp — checked conversion of text tokens to mesh values (internal).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <rayproof/vec.hpp>

#include "parsed_mesh.hpp"

namespace rayproof::meshio::detail {

/// A coordinate token: a decimal number (text.hpp's grammar) that is finite in double and in
/// float (OpenMesh 9 parses coordinates into float; a larger value makes it fail). Returns the
/// correctly rounded double and stores the correctly rounded float in as_float. `what` names
/// the value in messages ("x coordinate of vertex 3").
double coordinate_value(std::string_view token, float& as_float, const std::string& file, std::uint64_t line,
                        const std::string& what);

/// Three coordinate tokens into a vertex.
Vec3<double> vertex_value(const std::string_view* tokens, std::array<float, 3>& as_float, const std::string& file,
                          std::uint64_t line, std::uint64_t vertex_number);

/// Any other real number (normals, colours, texture coordinates): a finite decimal.
double real_value(std::string_view token, const std::string& file, std::uint64_t line, const std::string& what);

/// A non-negative integer count <= max.
std::uint64_t count_value(std::string_view token, std::uint64_t max, const std::string& file, std::uint64_t line,
                          const std::string& what);

/// The largest finite float, as a double.
double float_max() noexcept;

} // namespace rayproof::meshio::detail
