// tools/meshio/tests/meshio_test_support.hpp — paths, temporary files and mesh comparisons for
// rayproof_meshio's tests.
#pragma once

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <rayproof/meshio/meshio.hpp>

namespace meshio_test {

namespace fs = std::filesystem;
using rayproof::TriangleMesh;
using rayproof::Vec3;
using rayproof::meshio::Format;
using rayproof::meshio::MeshError;

inline std::string data(const std::string& file) { return std::string(RAYPROOF_MESHIO_TEST_DATA) + "/" + file; }
inline std::string cgal(const std::string& file) { return std::string(RAYPROOF_CGAL_MESH_DIR) + "/" + file; }

/// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
public:
    TempDir()
    {
        static std::atomic<int> counter{0};
        path_ = fs::temp_directory_path() /
                ("rayproof_meshio_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    /// Writes content (bytes as given) to name in the directory; returns its path.
    std::string write(const std::string& name, const std::string& content) const
    {
        const fs::path p = path_ / name;
        std::ofstream out(p, std::ios::binary);
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        return p.string();
    }
    std::string path(const std::string& name) const { return (path_ / name).string(); }

private:
    fs::path path_;
};

inline std::string read_file(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The MeshError message read_mesh(path) throws, or "" if it loads.
inline std::string error_of(const std::string& path)
{
    try {
        (void)rayproof::meshio::read_mesh(path);
    } catch (const MeshError& e) {
        return e.what();
    }
    return "";
}

inline bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }
inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

} // namespace meshio_test
