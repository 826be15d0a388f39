// fuzz/mesh_reader_fuzz.cpp — the mesh file readers (tools/meshio) on arbitrary bytes.
//
// Input layout: byte 0 selects the format (value % 4: OFF, OBJ, PLY, STL), the rest is the file,
// read through the stream API. The contract: read_mesh either returns a mesh or throws
// MeshError whose message starts with the stream's name. Anything else — a crash, another
// exception (std::bad_alloc included: declared counts must never drive allocations), undefined
// behaviour (ASan/UBSan), a hang — is a bug. A returned mesh must be well formed: every index
// in range, every coordinate finite, analyze() consistent with it, and reading the same bytes
// again gives the same mesh. And the validator must be the one that rejects: a MeshError saying
// that OpenMesh read a validated file differently ("please report it") is a hole in the
// validator, found (the fuzzer soon learnt to write "please report it" into files: the check
// looks at how the message begins, which is never file content). A broken contract prints what broke and aborts.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include <rayproof/meshio/meshio.hpp>

namespace {

using rayproof::meshio::Format;
using rayproof::meshio::MeshError;

[[noreturn]] void broken(const char* what, const std::string& detail = "")
{
    std::fprintf(stderr, "MESH READER CONTRACT BROKEN: %s %s\n", what, detail.c_str());
    std::abort();
}

rayproof::TriangleMesh<double> read(const std::string& content, Format format)
{
    std::istringstream in(content, std::ios::in | std::ios::binary);
    return rayproof::meshio::read_mesh(in, format, "fuzz");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    const Format format = static_cast<Format>(data[0] % 4);
    const std::string content(reinterpret_cast<const char*>(data) + 1, size - 1);
    rayproof::TriangleMesh<double> mesh;
    try {
        mesh = read(content, format);
    } catch (const MeshError& e) {
        const std::string what = e.what();
        if (what.compare(0, 4, "fuzz") != 0 || e.file() != "fuzz") broken("MeshError without the file name:", what);
        // The cross-check's messages, and only they, begin with "OpenMesh's <format> reader".
        if (e.message().rfind(std::string("OpenMesh's ") + rayproof::meshio::format_name(format) + " reader", 0) == 0)
            broken("OpenMesh disagrees with the validator:", what);
        return 0;
    }
    // Accepted: a well-formed mesh.
    const std::size_t nv = mesh.vertices.size();
    for (const auto& v : mesh.vertices)
        if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) broken("non-finite vertex");
    for (const auto& t : mesh.triangles)
        if (t[0] >= nv || t[1] >= nv || t[2] >= nv) broken("triangle index out of range");
    const auto stats = rayproof::meshio::analyze(mesh);
    if (stats.vertices != nv || stats.triangles != mesh.triangles.size() || stats.invalid_index != 0 ||
        stats.degenerate > stats.triangles || stats.repeated_index > stats.degenerate ||
        stats.boundary_edges + stats.non_manifold_edges + stats.misoriented_edges > stats.edges ||
        stats.unreferenced_vertices > nv || !std::isfinite(stats.signed_volume))
        broken("inconsistent MeshStats");
    const auto again = read(content, format);
    if (again.vertices != mesh.vertices || again.triangles != mesh.triangles) broken("not deterministic");
    return 0;
}
