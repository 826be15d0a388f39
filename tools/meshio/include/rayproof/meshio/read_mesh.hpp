// rayproof/meshio/read_mesh.hpp — loading OFF, OBJ, PLY and STL files into TriangleMesh<double>.
//
// Every file is read twice, by two independent parsers that must agree:
//   1. rayproof's own strict validator (tools/meshio/src/*_reader.cpp), line-oriented for the
//      text formats and size-checked for the binary ones, which reports every defect with its
//      file and line (or byte offset) and keeps full double precision;
//   2. OpenMesh's reader for the format (libopenmesh, through a recording importer that keeps
//      every face, also the non-manifold ones OpenMesh's half-edge meshes cannot hold).
// A mesh is returned only if OpenMesh read the same vertices (as floats: OpenMesh 9 parses
// coordinates into float) and the same faces (modulo OpenMesh's documented face filters) as the
// validator; the returned coordinates are the validator's doubles. Nothing is ever half-loaded:
// either the whole file is accepted or MeshError is thrown. See tools/meshio/README.md for the
// accepted grammar of each format and every rejection rule.
//
// Polygons are triangulated as described in triangulate.hpp (fan for convex faces, ear clipping
// otherwise). Degenerate faces are kept; analyze() (mesh_stats.hpp) counts them.
//
// Thread safety: OpenMesh's readers are global singletons with per-file state, so calls into
// OpenMesh are serialised by a mutex; reads from several threads are safe but not parallel.
// OpenMesh's OFF reader on streams relies on that state being the default one: do not read
// OFF files through OpenMesh's own file API in the same process.
#pragma once

#include <istream>
#include <string>
#include <string_view>

#include <rayproof/mesh/triangle_mesh.hpp>

#include "rayproof/meshio/format.hpp"
#include "rayproof/meshio/mesh_error.hpp"

namespace rayproof::meshio {

/// Reads the mesh file at path; the format comes from the extension (case-insensitive) or, if
/// the extension is not one of .off/.obj/.ply/.stl, from the content (sniff_format). Throws
/// MeshError (never anything else, except std::bad_alloc) for a missing file, a directory, an
/// unreadable or empty file, an unknown format, and every malformed file; messages start with
/// the path as given.
TriangleMesh<double> read_mesh(const std::string& path);

/// Reads a whole stream in the given format; name_for_errors replaces the file name in messages.
TriangleMesh<double> read_mesh(std::istream& in, Format format, const std::string& name_for_errors);

/// The same for a file already in memory.
TriangleMesh<double> parse_mesh(std::string_view content, Format format, const std::string& name_for_errors);

} // namespace rayproof::meshio
