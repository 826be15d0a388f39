// rayproof/meshio/format.hpp — the mesh file formats and how a file's format is chosen.
#pragma once

#include <optional>
#include <string_view>

namespace rayproof::meshio {

/// The readable formats. PLY and STL come in ASCII and binary flavours; the flavour is read
/// from the file itself (PLY: its header; STL: see sniff_format), never from the extension.
enum class Format { off, obj, ply, stl };

/// "OFF", "OBJ", "PLY", "STL".
const char* format_name(Format format) noexcept;

/// The format named by a path's extension, compared case-insensitively: .off, .obj, .ply, .stl.
std::optional<Format> format_from_extension(std::string_view path) noexcept;

/// The format recognised from a file's content, or nothing:
///   PLY: the first line is "ply" (or "PLY");
///   OFF: the first line that is neither blank nor a '#' comment starts with [ST][C][N][4][n]OFF;
///   STL: binary when the size is exactly 84 + 50·n with n the little-endian count at byte 80
///        (OpenMesh's rule), ASCII when the content starts with "solid" and has no NUL byte;
///   OBJ: the first line that is neither blank nor a comment starts with an OBJ statement
///        (v, vt, vn, f, o, g, s, l, p, mtllib, usemtl).
std::optional<Format> sniff_format(std::string_view content) noexcept;

} // namespace rayproof::meshio
