// tools/meshio/src/read_mesh.cpp — read_mesh(): file handling, format choice, validation,
// OpenMesh's cross-check, triangulation.
#include "rayproof/meshio/read_mesh.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "parsed_mesh.hpp"
#include "text.hpp"
#include "rayproof/meshio/triangulate.hpp"

namespace rayproof::meshio {

namespace {

} // namespace

TriangleMesh<double> parse_mesh(std::string_view content, Format format, const std::string& name)
{
    if (content.empty()) throw MeshError::in_file(name, "the file is empty");
    detail::ParsedMesh parsed;
    switch (format) {
    case Format::off:
        detail::reject_control_characters(content, name);
        parsed = detail::parse_off(content, name);
        break;
    case Format::obj:
        detail::reject_control_characters(content, name);
        parsed = detail::parse_obj(content, name);
        break;
    case Format::ply: parsed = detail::parse_ply(content, name); break;
    case Format::stl: parsed = detail::parse_stl(content, name); break;
    }
    detail::check_with_openmesh(parsed, format, name);

    TriangleMesh<double> mesh;
    mesh.vertices = std::move(parsed.vertices);
    mesh.triangles.reserve(parsed.face_indices.size() >= 2 * parsed.face_count()
                               ? parsed.face_indices.size() - 2 * parsed.face_count()
                               : parsed.face_count());
    for (std::size_t f = 0; f < parsed.face_count(); ++f)
        triangulate_polygon(mesh.vertices, parsed.face_indices.data() + parsed.face_start[f],
                            parsed.face_start[f + 1] - parsed.face_start[f], mesh.triangles);
    return mesh;
}

TriangleMesh<double> read_mesh(std::istream& in, Format format, const std::string& name_for_errors)
{
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw MeshError::in_file(name_for_errors, "read error");
    return parse_mesh(content, format, name_for_errors);
}

TriangleMesh<double> read_mesh(const std::string& path)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) {
        const std::string why = ec && ec != std::errc::no_such_file_or_directory ? ec.message() : "no such file";
        throw MeshError::in_file(path, "cannot open: " + why);
    }
    if (fs::is_directory(st)) throw MeshError::in_file(path, "is a directory, not a mesh file");
    if (!fs::is_regular_file(st)) throw MeshError::in_file(path, "not a regular file");
    std::ifstream file(path, std::ios::in | std::ios::binary);
    if (!file) throw MeshError::in_file(path, std::string("cannot open: ") + std::strerror(errno));
    std::string content((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (file.bad()) throw MeshError::in_file(path, "read error");
    if (content.empty()) throw MeshError::in_file(path, "the file is empty");
    std::optional<Format> format = format_from_extension(path);
    if (!format) format = sniff_format(content);
    if (!format)
        throw MeshError::in_file(path, "unknown mesh format: the extension is none of .off .obj .ply .stl and the "
                                       "content is not recognised");
    return parse_mesh(content, *format, path);
}

} // namespace rayproof::meshio
