// rayproof/meshio/mesh_error.hpp — the one exception the mesh readers throw.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace rayproof::meshio {

/// A file that cannot be loaded: missing, unreadable, or malformed. what() is
///   "file:line: message"      for text (OFF, OBJ, ASCII STL, the header and ASCII body of PLY),
///   "file:byte N: message"    for binary data (binary STL, the body of binary PLY),
///   "file: message"           when no position applies (missing file, directory, empty file).
/// Lines are counted from 1; a byte offset is counted from 0, from the start of the file.
class MeshError : public std::runtime_error {
public:
    enum class Where { file, line, byte };

    static MeshError at_line(const std::string& file, std::uint64_t line, const std::string& message)
    {
        return MeshError(file, Where::line, line, message);
    }
    static MeshError at_byte(const std::string& file, std::uint64_t offset, const std::string& message)
    {
        return MeshError(file, Where::byte, offset, message);
    }
    static MeshError in_file(const std::string& file, const std::string& message)
    {
        return MeshError(file, Where::file, 0, message);
    }

    const std::string& file() const noexcept { return file_; }
    Where where() const noexcept { return where_; }
    /// The line (Where::line) or byte offset (Where::byte); 0 for Where::file.
    std::uint64_t position() const noexcept { return position_; }
    /// The message without the "file:position: " prefix.
    const std::string& message() const noexcept { return message_; }

private:
    MeshError(const std::string& file, Where where, std::uint64_t position, const std::string& message)
        : std::runtime_error(prefix(file, where, position) + message), file_(file), where_(where),
          position_(position), message_(message)
    {
    }
    static std::string prefix(const std::string& file, Where where, std::uint64_t position)
    {
        switch (where) {
        case Where::line: return file + ":" + std::to_string(position) + ": ";
        case Where::byte: return file + ":byte " + std::to_string(position) + ": ";
        case Where::file: break;
        }
        return file + ": ";
    }

    std::string file_;
    Where where_;
    std::uint64_t position_;
    std::string message_;
};

} // namespace rayproof::meshio
