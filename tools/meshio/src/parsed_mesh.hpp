// tools/meshio/src/parsed_mesh.hpp — what a format validator hands on (internal): the mesh as
// the file states it, and what OpenMesh must read from the same bytes.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <rayproof/vec.hpp>

#include "rayproof/meshio/format.hpp"
#include "rayproof/meshio/mesh_error.hpp"

namespace rayproof::meshio::detail {

/// Where something is in the file, for messages: a line (text) or a byte offset (binary).
struct Position {
    bool is_line = true;
    std::uint64_t value = 0;
};

inline MeshError error_at(const std::string& file, Position p, const std::string& message)
{
    return p.is_line ? MeshError::at_line(file, p.value, message) : MeshError::at_byte(file, p.value, message);
}

/// How OpenMesh's reader for the format filters faces (its documented deviations from the file).
enum class OpenMeshFaceFilter {
    none,             ///< OFF, PLY: every face passed on as written
    obj_unique,       ///< OBJ: repeated indices removed (first occurrence kept), faces left with < 3 dropped
    stl_nondegenerate ///< STL: faces whose merged vertices are not pairwise distinct dropped
};

struct ParsedMesh {
    // ---- the mesh as the file states it (authoritative) ----
    std::vector<Vec3<double>> vertices;
    std::vector<std::uint32_t> face_indices; ///< all faces' indices, concatenated
    std::vector<std::uint32_t> face_start{0}; ///< face f is face_indices[face_start[f], face_start[f+1])
    std::vector<Position> vertex_where, face_where;

    // ---- what OpenMesh must read ----
    /// Each vertex's coordinates as OpenMesh's float parse gives them (strtof of the token, or
    /// the file's float), in OpenMesh's vertex order (for STL: after OpenMesh's merging).
    std::vector<std::array<float, 3>> vertices_f;
    OpenMeshFaceFilter face_filter = OpenMeshFaceFilter::none;
    /// The bytes given to OpenMesh: the file, minus what OpenMesh misreads (see each reader).
    std::string openmesh_input;
    bool openmesh_binary = false; ///< STL only: OpenMesh's stream reader must be told
    const char* openmesh_extension = ".off";

    std::size_t face_count() const noexcept { return face_start.size() - 1; }
    void add_vertex(const Vec3<double>& v, const std::array<float, 3>& f, Position where)
    {
        vertices.push_back(v);
        vertices_f.push_back(f);
        vertex_where.push_back(where);
    }
    void end_face(Position where)
    {
        face_start.push_back(static_cast<std::uint32_t>(face_indices.size()));
        face_where.push_back(where);
    }
};

// Validators: parse the whole content or throw MeshError naming the first defect.
ParsedMesh parse_off(std::string_view content, const std::string& name);
ParsedMesh parse_obj(std::string_view content, const std::string& name);
ParsedMesh parse_ply(std::string_view content, const std::string& name);
ParsedMesh parse_stl(std::string_view content, const std::string& name);

/// Runs OpenMesh's reader on parsed.openmesh_input and throws MeshError unless it read the same
/// vertices and faces as the validator.
void check_with_openmesh(const ParsedMesh& parsed, Format format, const std::string& name);

/// Upper bound on how many items of at least min_bytes bytes each fit in the content: how much
/// to reserve for a declared count without trusting it.
inline std::size_t plausible_count(std::uint64_t declared, std::size_t content_size, std::size_t min_bytes)
{
    const std::uint64_t cap = content_size / (min_bytes == 0 ? 1 : min_bytes) + 1;
    return static_cast<std::size_t>(declared < cap ? declared : cap);
}

} // namespace rayproof::meshio::detail
