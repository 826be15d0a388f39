// tools/meshio/src/openmesh_check.cpp — OpenMesh's reading of a file, compared with the
// validator's.
//
// OpenMesh's reader for the format runs on ParsedMesh::openmesh_input through a recording
// importer (no half-edge mesh: every face is kept as OpenMesh passes it, also non-manifold ones;
// OpenMesh's TriMesh would drop those or triangulate them behind our back). The recording must
// equal the validator's mesh: the same vertex count; each coordinate equal to the float of the
// file's token (strtof) or the float of its double (the two parses OpenMesh could make); the
// same faces, after OpenMesh's documented filters (OBJ: repeated indices removed, faces with
// fewer than three left dropped; STL: faces with coinciding merged corners dropped).
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/Options.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cstdio>
#include <locale>
#include <mutex>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "parsed_mesh.hpp"

namespace rayproof::meshio::detail {

namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// OpenMesh produced more than the validator found: stop it early (it may be looping on garbage).
struct TooMuch {};

class Recorder final : public OpenMesh::IO::BaseImporter {
public:
    Recorder(std::size_t max_vertices, std::size_t max_faces) : max_vertices_(max_vertices), max_faces_(max_faces) {}

    struct Point {
        double c[3];
        bool from_float;
    };
    std::vector<Point> points;
    std::vector<int> face_indices;
    std::vector<std::size_t> face_start{0};

    VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return push({{p[0], p[1], p[2]}, true}); }
    VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return push({{p[0], p[1], p[2]}, false}); }
    VertexHandle add_vertex() override { return push({{0, 0, 0}, true}); }
    void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override
    {
        if (vh.idx() >= 0 && static_cast<std::size_t>(vh.idx()) < points.size())
            points[static_cast<std::size_t>(vh.idx())] = {{p[0], p[1], p[2]}, true};
    }
    FaceHandle add_face(const VHandles& v) override
    {
        if (face_start.size() - 1 >= max_faces_) throw TooMuch{};
        for (const VertexHandle& h : v) face_indices.push_back(h.idx());
        face_start.push_back(face_indices.size());
        return FaceHandle(static_cast<int>(face_start.size() - 2));
    }
    std::size_t n_vertices() const override { return points.size(); }
    std::size_t n_faces() const override { return face_start.size() - 1; }
    std::size_t n_edges() const override { return 0; }

    // Everything else OpenMesh may report is not geometry: ignored.
    HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
    FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
    void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
    void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
    void set_face_texindex(FaceHandle, int) override {}
    void set_halfedge(VertexHandle, HalfedgeHandle) override {}
    void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
    void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
    void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
    void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
    void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
    void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
    void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
    void set_status(VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
    void set_next(HalfedgeHandle, HalfedgeHandle) override {}
    void set_face(HalfedgeHandle, FaceHandle) override {}
    void request_face_texcoords2D() override {}
    void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
    void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
    void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
    void set_status(HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
    void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
    void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
    void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
    void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
    void set_status(EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
    void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
    void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
    void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
    void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
    void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
    void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
    void set_status(FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
    void add_texture_information(int, std::string) override {}

private:
    VertexHandle push(const Point& p)
    {
        if (points.size() >= max_vertices_) throw TooMuch{};
        points.push_back(p);
        return VertexHandle(static_cast<int>(points.size() - 1));
    }
    std::size_t max_vertices_, max_faces_;
};

// The faces OpenMesh is expected to pass on, after its format's filter.
void expected_face(const ParsedMesh& m, std::size_t f, OpenMeshFaceFilter filter, std::vector<int>& out)
{
    out.clear();
    const std::uint32_t* b = m.face_indices.data() + m.face_start[f];
    const std::uint32_t* e = m.face_indices.data() + m.face_start[f + 1];
    switch (filter) {
    case OpenMeshFaceFilter::none:
        for (const std::uint32_t* i = b; i != e; ++i) out.push_back(static_cast<int>(*i));
        break;
    case OpenMeshFaceFilter::obj_unique: // OBJReader's remove_duplicated_vertices, then size > 2
        for (const std::uint32_t* i = b; i != e; ++i)
            if (std::find(out.begin(), out.end(), static_cast<int>(*i)) == out.end()) out.push_back(static_cast<int>(*i));
        if (out.size() < 3) out.clear();
        break;
    case OpenMeshFaceFilter::stl_nondegenerate:
        for (const std::uint32_t* i = b; i != e; ++i) out.push_back(static_cast<int>(*i));
        if (out.size() == 3 && (out[0] == out[1] || out[0] == out[2] || out[1] == out[2])) out.clear();
        break;
    }
}

bool same_coordinate(const Recorder::Point& p, int c, const ParsedMesh& m, std::size_t i)
{
    const double exact = m.vertices[i][c];
    if (!p.from_float) return p.c[c] == exact;
    const auto om = static_cast<float>(p.c[c]); // exact: it was a float
    return om == m.vertices_f[i][static_cast<std::size_t>(c)] || om == static_cast<float>(exact);
}

std::string point_text(const double* c)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", c[0], c[1], c[2]);
    return buf;
}

std::mutex& openmesh_mutex()
{
    static std::mutex m;
    return m;
}

// OpenMesh's diagnostic streams, silenced while it reads.
class QuietOpenMesh {
public:
    QuietOpenMesh() : err_(omerr().is_enabled()), log_(omlog().is_enabled()), out_(omout().is_enabled())
    {
        omerr().disable();
        omlog().disable();
        omout().disable();
    }
    ~QuietOpenMesh()
    {
        if (err_) omerr().enable();
        if (log_) omlog().enable();
        if (out_) omout().enable();
    }
    QuietOpenMesh(const QuietOpenMesh&) = delete;
    QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

private:
    bool err_, log_, out_;
};

} // namespace

void check_with_openmesh(const ParsedMesh& parsed, Format format, const std::string& name)
{
    const std::string reader = std::string("OpenMesh's ") + format_name(format) + " reader";
    const std::string report = " (the validator accepted the file: please report it)";

    std::size_t expected_faces = 0;
    std::vector<int> want;
    for (std::size_t f = 0; f < parsed.face_count(); ++f) {
        expected_face(parsed, f, parsed.face_filter, want);
        expected_faces += !want.empty();
    }

    Recorder rec(parsed.vertices.size(), expected_faces);
    bool ok = false;
    {
        const std::lock_guard<std::mutex> lock(openmesh_mutex());
        const QuietOpenMesh quiet;
        std::istringstream in(parsed.openmesh_input, std::ios::in | std::ios::binary);
        in.imbue(std::locale::classic());
        OpenMesh::IO::Options opt;
        if (parsed.openmesh_binary) opt += OpenMesh::IO::Options::Binary;
        try {
            ok = OpenMesh::IO::IOManager().read(in, parsed.openmesh_extension, rec, opt);
        } catch (const TooMuch&) {
            throw MeshError::in_file(name, reader + " read more vertices or faces than the file has" + report);
        } catch (const std::bad_alloc&) {
            throw MeshError::in_file(name, reader + " ran out of memory" + report);
        } catch (const std::exception& e) {
            throw MeshError::in_file(name, reader + " failed: " + e.what() + report);
        }
    }
    if (!ok) throw MeshError::in_file(name, reader + " rejected the file" + report);

    if (rec.points.size() != parsed.vertices.size())
        throw MeshError::in_file(name, reader + " read " + std::to_string(rec.points.size()) + " vertices, the validator " +
                                           std::to_string(parsed.vertices.size()) + report);
    for (std::size_t i = 0; i < parsed.vertices.size(); ++i) {
        const Recorder::Point& p = rec.points[i];
        if (!(same_coordinate(p, 0, parsed, i) && same_coordinate(p, 1, parsed, i) && same_coordinate(p, 2, parsed, i))) {
            const double mine[3] = {parsed.vertices[i].x, parsed.vertices[i].y, parsed.vertices[i].z};
            throw error_at(name, parsed.vertex_where[i],
                           reader + " reads vertex " + std::to_string(i) + " as " + point_text(p.c) + ", the validator as " +
                               point_text(mine) + report);
        }
    }
    std::size_t g = 0; // OpenMesh's face
    for (std::size_t f = 0; f < parsed.face_count(); ++f) {
        expected_face(parsed, f, parsed.face_filter, want);
        if (want.empty()) continue;
        const bool have = g + 1 < rec.face_start.size();
        const bool same = have && std::equal(want.begin(), want.end(), rec.face_indices.begin() + static_cast<std::ptrdiff_t>(rec.face_start[g]),
                                             rec.face_indices.begin() + static_cast<std::ptrdiff_t>(rec.face_start[g + 1]));
        if (!same)
            throw error_at(name, parsed.face_where[f],
                           reader + " reads face " + std::to_string(f) + " differently" + report);
        ++g;
    }
    if (g != rec.face_start.size() - 1)
        throw MeshError::in_file(name, reader + " read " + std::to_string(rec.face_start.size() - 1) +
                                           " faces, the validator " + std::to_string(g) + report);
}

} // namespace rayproof::meshio::detail
