// tools/meshio/mesh_info.cpp — rayproof-mesh-info: reads mesh files with rayproof_meshio and
// prints their MeshStats, one line per file; a malformed file prints its MeshError. Exit status
// 1 if any file failed to load.
#include <cstdio>
#include <iostream>
#include <sstream>

#include <rayproof/meshio/meshio.hpp>

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: rayproof-mesh-info FILE...\n");
        return 2;
    }
    int status = 0;
    for (int i = 1; i < argc; ++i) {
        try {
            const auto mesh = rayproof::meshio::read_mesh(argv[i]);
            const auto stats = rayproof::meshio::analyze(mesh);
            std::ostringstream line;
            line << argv[i] << ": " << stats << ", volume " << stats.signed_volume;
            std::cout << line.str() << '\n';
        } catch (const rayproof::meshio::MeshError& e) {
            std::cout << "error: " << e.what() << '\n';
            status = 1;
        }
    }
    return status;
}
